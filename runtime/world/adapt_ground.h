/*
** adapt_ground.h -- a world's environment (static models placed in it) and
** the ground under the characters.
**
** The ground is every triangle of the environment's unskinned meshes, in
** world space, gathered once after the environment changes. Ray casts go
** straight down.
*/
#ifndef ADAPT_GROUND_H
#define ADAPT_GROUND_H

#include "world/adapt_character.h"

#define ADAPT_MAX_ENVIRONMENT 256

typedef struct adapt_environment_item {
  const adapt_model *model;
  adapt_xform transform;
} adapt_environment_item;

/* Loads a model (adapt_world_load_model) and places it. */
bool adapt_world_add_environment(adapt_world *world, const char *name, adapt_xform at, adapt_error *err);
/* A box made in place (the world owns it): its base's centre at `at` on the
** ground, size x (width), y (height), z (depth) in metres, turned by heading
** about +Y, of one colour (linear RGB). It is drawn, stood on (the ground),
** and built into navmeshes made after it, like a loaded model. */
bool adapt_world_add_block(adapt_world *world, adapt_vec3 at, adapt_vec3 size, float heading, const float color[3], adapt_error *err);
int adapt_world_environment_count(const adapt_world *world);
const adapt_environment_item *adapt_world_environment(const adapt_world *world, int index); /* NULL past the end */

/* Height of the environment under (x, z): the highest surface at or below
** y + 0.5 m. False where there is none (or no environment). */
bool adapt_world_ground_height(const adapt_world *world, float x, float z, float y, float *height);
/* Whether the segment a-b crosses the environment (a wall, a pillar, the
** ground between); *t, when not NULL, gets the first crossing's fraction of
** the way from a. The ends themselves (within 1 cm) do not count. */
bool adapt_world_segment_blocked(const adapt_world *world, adapt_vec3 a, adapt_vec3 b, float *t);

/* Every environment triangle in world space: *verts (3 floats a vertex) and
** *tris (3 indices a triangle), malloc'd for the caller to free. False with
** err when there are none. */
bool adapt_world_environment_triangles(const adapt_world *world, float **verts, int *vertex_count, int **tris, int *triangle_count,
                                       adapt_error *err);

#endif
