/*
** adapt_model.h -- a loaded asset: skeleton, clips, skins and triangle meshes.
**
** A model is immutable after loading and shared by every character made from
** it. Static meshes (environments, props) are baked into the model's space;
** skinned meshes keep bind-pose vertices whose joint indices refer to their
** skin, and each skin maps its joints onto the model's skeleton.
*/
#ifndef ADAPT_MODEL_H
#define ADAPT_MODEL_H

#include <stdint.h>

#include "core/adapt_analysis.h"
#include "core/adapt_clip.h"
#include "core/adapt_skeleton.h"

typedef struct adapt_vertex {
  float pos[3];
  float normal[3];
  float color[4];       /* linear RGBA */
  uint16_t joints[4];   /* indices into the mesh's skin joints */
  float weights[4];     /* sum to 1 for skinned meshes */
  float uv[2];          /* texture coordinates, glTF's: (0, 0) the image's top left */
} adapt_vertex;

typedef struct adapt_mesh {
  char name[ADAPT_NAME_MAX];
  int vertex_count, index_count;   /* triangles: index_count / 3 */
  adapt_vertex *vertices;
  uint32_t *indices;
  int skin;                        /* index into model skins, -1 for static */
  int texture;                     /* index into model textures (the base colour, which the
                                      vertex colour multiplies), or none when out of range */
} adapt_mesh;

/* A decoded base-colour image: 8-bit RGBA as stored (sRGB), rows from the top. */
typedef struct adapt_texture {
  int width, height;
  uint8_t *rgba;
} adapt_texture;

#define ADAPT_TEXTURE_MAX_SIDE 4096 /* larger images are left out (the mesh keeps its colour) */

typedef struct adapt_skin {
  int joint_count;
  int16_t *joints;                 /* skeleton joint index per skin joint */
  float (*inverse_bind)[16];       /* per skin joint */
} adapt_skin;

typedef struct adapt_model {
  char path[512];
  adapt_skeleton *skeleton;        /* NULL for models without a skin */
  int clip_count;
  adapt_clip **clips;
  adapt_clip_analysis *analysis; /* per clip, computed at load */
  int skin_count;
  adapt_skin *skins;
  int mesh_count;
  adapt_mesh *meshes;
  adapt_vec3 bounds_min, bounds_max; /* of all vertices in bind pose / model space */
  int texture_count;
  adapt_texture *textures;
  char warning[256];               /* the first thing the loader left out (an image it could
                                      not decode, one too large), else empty */
  int role[3];                     /* 1 + the clip playing walk, run and idle (a rig profile's
                                      "clips"), 0: none; found by those names when no clip has them */
  uint64_t serial;                 /* unique for the process's life (adapt_model_alloc): what
                                      caches key on, since a freed model's address is reused */
} adapt_model;

/* A cleared model with its serial, for loaders; NULL when out of memory. */
adapt_model *adapt_model_alloc(void);

/* Made by a loader (io/adapt_gltf.h); frees everything the model owns. */
void adapt_model_destroy(adapt_model *model);

/* Clip by name, or NULL; "walk", "run" and "idle" also name the clips a
** profile gave those roles when no clip is called so. */
const adapt_clip *adapt_model_find_clip(const adapt_model *model, const char *name);
int adapt_model_find_clip_index(const adapt_model *model, const char *name);
/* A copy of m `scale` times its size (0.6: a child of an adult's rig): the
** skeleton's rest translations, the clips' translation keys, the meshes and
** the inverse bind matrices scaled alike, body-part tags kept, every clip
** analysed again (so gaits travel `scale` times as fast). NULL with err for
** a scale outside 0.0001..10000 (centimetres to metres is 0.01) or out of
** memory. */
adapt_model *adapt_model_scaled(const adapt_model *m, float scale, adapt_error *err);
/* Total triangles over all meshes. */
int adapt_model_triangle_count(const adapt_model *model);

#endif
