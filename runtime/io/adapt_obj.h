/*
** adapt_obj.h -- Wavefront OBJ triangles (for navigation meshes), read with
** Debian's tinyobjloader inside a C++ shim. Polygons are triangulated.
*/
#ifndef ADAPT_OBJ_H
#define ADAPT_OBJ_H

#include <stdbool.h>

#include "core/adapt_status.h"

typedef struct adapt_triangles {
  float *vertices;     /* x, y, z per vertex */
  int vertex_count;
  int *indices;        /* 3 per triangle */
  int triangle_count;
} adapt_triangles;

/* Fills out (caller frees with adapt_triangles_free); false with err naming
** the file and line on a bad file. */
bool adapt_obj_load(const char *path, adapt_triangles *out, adapt_error *err);
void adapt_triangles_free(adapt_triangles *t);

#endif
