/*
** glb_writer.h -- a tiny glTF 2.0 binary writer for the asset generators.
**
** Collects one binary buffer and the JSON document (cJSON), then writes a
** .glb. Accessors are appended with min/max where glTF requires them.
** Generator-only code: it aborts with a message on out-of-memory or I/O
** failure, since a half-written asset must never reach the build.
*/
#ifndef GLB_WRITER_H
#define GLB_WRITER_H

#include <cjson/cJSON.h>
#include <stddef.h>
#include <stdint.h>

typedef struct glb_writer {
  cJSON *root;
  cJSON *nodes, *meshes, *accessors, *views, *skins, *animations, *materials;
  unsigned char *bin;
  size_t bin_len, bin_cap;
} glb_writer;

void glb_init(glb_writer *w, const char *generator);
/* type: "SCALAR", "VEC3", ...; component: 5126 float, 5123 u16, 5125 u32.
** Returns the accessor index. with_minmax adds min/max (needed for POSITION
** and animation inputs). */
int glb_accessor(glb_writer *w, const void *data, int count, const char *type, int component, int with_minmax, int target);
int glb_add_node(glb_writer *w, cJSON *node); /* takes ownership; returns index */
void glb_add_child(glb_writer *w, int parent, int child);
int glb_add_material(glb_writer *w, const char *name, float r, float g, float b);
void glb_set_scene(glb_writer *w, const int *roots, int count);
void glb_write(glb_writer *w, const char *path); /* writes and frees everything */

#endif
