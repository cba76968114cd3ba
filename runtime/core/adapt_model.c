/*
** adapt_model.c -- model lifetime and queries. Loading is in adapt_gltf.cpp.
*/
#include "core/adapt_model.h"

#include <stdlib.h>
#include <string.h>

void adapt_model_destroy(adapt_model *m) {
  if (!m) return;
  for (int i = 0; i < m->clip_count; i++) adapt_clip_destroy(m->clips[i]);
  free(m->clips);
  free(m->analysis);
  for (int i = 0; i < m->skin_count; i++) { free(m->skins[i].joints); free(m->skins[i].inverse_bind); }
  free(m->skins);
  for (int i = 0; i < m->mesh_count; i++) { free(m->meshes[i].vertices); free(m->meshes[i].indices); }
  free(m->meshes);
  adapt_skeleton_destroy(m->skeleton);
  free(m);
}

int adapt_model_find_clip_index(const adapt_model *m, const char *name) {
  for (int i = 0; name && i < m->clip_count; i++)
    if (strcmp(m->clips[i]->name, name) == 0) return i;
  return -1;
}

const adapt_clip *adapt_model_find_clip(const adapt_model *m, const char *name) {
  int i = adapt_model_find_clip_index(m, name);
  return i < 0 ? NULL : m->clips[i];
}

int adapt_model_triangle_count(const adapt_model *m) {
  int n = 0;
  for (int i = 0; i < m->mesh_count; i++) n += m->meshes[i].index_count / 3;
  return n;
}
