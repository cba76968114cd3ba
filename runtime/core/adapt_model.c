/*
** adapt_model.c -- model lifetime and queries. Loading is in adapt_gltf.cpp.
*/
#include "core/adapt_model.h"

#include <math.h>
#include <stdatomic.h>
#include <stdio.h>

#include "core/adapt_analysis.h"
#include "core/adapt_clip.h"

#include <stdlib.h>
#include <string.h>

adapt_model *adapt_model_alloc(void) {
  static atomic_uint_least64_t next = 1;
  adapt_model *m = calloc(1, sizeof *m);
  if (m) m->serial = atomic_fetch_add(&next, 1);
  return m;
}

void adapt_model_destroy(adapt_model *m) {
  if (!m) return;
  for (int i = 0; i < m->clip_count; i++) adapt_clip_destroy(m->clips[i]);
  free(m->clips);
  free(m->analysis);
  for (int i = 0; i < m->skin_count; i++) { free(m->skins[i].joints); free(m->skins[i].inverse_bind); }
  free(m->skins);
  for (int i = 0; i < m->mesh_count; i++) { free(m->meshes[i].vertices); free(m->meshes[i].indices); }
  free(m->meshes);
  for (int i = 0; i < m->texture_count; i++) free(m->textures[i].rgba);
  free(m->textures);
  adapt_skeleton_destroy(m->skeleton);
  free(m);
}

int adapt_model_find_clip_index(const adapt_model *m, const char *name) {
  for (int i = 0; name && i < m->clip_count; i++)
    if (strcmp(m->clips[i]->name, name) == 0) return i;
  static const char *const roles[3] = {"walk", "run", "idle"};
  for (int r = 0; name && r < 3; r++)
    if (!strcmp(name, roles[r]) && m->role[r] > 0 && m->role[r] <= m->clip_count) return m->role[r] - 1;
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

/* The skeleton again, its rest translations and root translation scaled. */
static adapt_skeleton *scaled_skeleton(const adapt_skeleton *s, float k, adapt_error *err) {
  int n = s->joint_count;
  int parents[ADAPT_MAX_JOINTS];
  const char *names[ADAPT_MAX_JOINTS];
  adapt_xform rest[ADAPT_MAX_JOINTS];
  for (int j = 0; j < n; j++) {
    parents[j] = s->parents[j];
    names[j] = s->names[j];
    rest[j] = s->rest[j];
    rest[j].t = adapt_v3_scale(rest[j].t, k);
  }
  float root[16];
  memcpy(root, s->root_matrix, sizeof root);
  root[12] *= k; root[13] *= k; root[14] *= k;
  adapt_skeleton_desc d = {n, parents, names, rest, s->rest_scale, root, NULL, 0};
  adapt_skeleton *out = adapt_skeleton_make(&d, err);
  if (out) memcpy((uint8_t *)out->parts, s->parts, (size_t)n); /* its tags as they were (profiles included) */
  return out;
}

static void scale_translations(const adapt_track *t, float *values, size_t count, void *ud) {
  float k = *(const float *)ud;
  if (t->channel == ADAPT_CHANNEL_TRANSLATION)
    for (size_t q = 0; q < count; q++) values[q] *= k;
}

static adapt_clip *scaled_clip(const adapt_clip *c, const adapt_skeleton *s, float k, adapt_error *err) {
  return adapt_clip_edited(c, s, scale_translations, &k, !c->has_root_motion, err);
}

adapt_model *adapt_model_scaled(const adapt_model *m, float k, adapt_error *err) {
  if (!(k >= 1e-4f && k <= 1e4f)) { adapt_error_set(err, ADAPT_ERR_INVALID, "scale: %g is outside 0.0001..10000", (double)k); return NULL; }
  adapt_model *o = adapt_model_alloc();
  if (!o) { adapt_error_set(err, ADAPT_ERR_NOMEM, "scale: out of memory"); return NULL; }
  snprintf(o->path, sizeof o->path, "%s", m->path);
  o->bounds_min = adapt_v3_scale(m->bounds_min, k);
  o->bounds_max = adapt_v3_scale(m->bounds_max, k);
  if (m->skeleton && !(o->skeleton = scaled_skeleton(m->skeleton, k, err))) goto fail;
  if (m->clip_count) {
    o->clips = calloc((size_t)m->clip_count, sizeof *o->clips);
    o->analysis = calloc((size_t)m->clip_count + 1, sizeof *o->analysis);
    if (!o->clips || !o->analysis) goto nomem;
    for (int i = 0; i < m->clip_count; i++) {
      if (!(o->clips[i] = scaled_clip(m->clips[i], o->skeleton, k, err))) goto fail;
      o->clip_count = i + 1;
      adapt_clip_analyze(o->clips[i], o->skeleton, 0, &o->analysis[i]);
    }
  }
  if (m->skin_count) {
    o->skins = calloc((size_t)m->skin_count, sizeof *o->skins);
    if (!o->skins) goto nomem;
    o->skin_count = m->skin_count;
    for (int i = 0; i < m->skin_count; i++) {
      const adapt_skin *a = &m->skins[i];
      adapt_skin *b = &o->skins[i];
      b->joint_count = a->joint_count;
      b->joints = malloc(sizeof(int16_t) * (size_t)(a->joint_count ? a->joint_count : 1));
      b->inverse_bind = malloc(sizeof(float[16]) * (size_t)(a->joint_count ? a->joint_count : 1));
      if (!b->joints || !b->inverse_bind) goto nomem;
      memcpy(b->joints, a->joints, sizeof(int16_t) * (size_t)a->joint_count);
      memcpy(b->inverse_bind, a->inverse_bind, sizeof(float[16]) * (size_t)a->joint_count);
      for (int j = 0; j < a->joint_count; j++) { b->inverse_bind[j][12] *= k; b->inverse_bind[j][13] *= k; b->inverse_bind[j][14] *= k; }
    }
  }
  if (m->mesh_count) {
    o->meshes = calloc((size_t)m->mesh_count, sizeof *o->meshes);
    if (!o->meshes) goto nomem;
    o->mesh_count = m->mesh_count;
    for (int i = 0; i < m->mesh_count; i++) {
      const adapt_mesh *a = &m->meshes[i];
      adapt_mesh *b = &o->meshes[i];
      *b = *a;
      b->vertices = malloc(sizeof(adapt_vertex) * (size_t)(a->vertex_count ? a->vertex_count : 1));
      b->indices = malloc(sizeof(uint32_t) * (size_t)(a->index_count ? a->index_count : 1));
      if (!b->vertices || !b->indices) { free(b->vertices); free(b->indices); b->vertices = NULL; b->indices = NULL; goto nomem; }
      memcpy(b->vertices, a->vertices, sizeof(adapt_vertex) * (size_t)a->vertex_count);
      memcpy(b->indices, a->indices, sizeof(uint32_t) * (size_t)a->index_count);
      for (int v = 0; v < a->vertex_count; v++)
        for (int c = 0; c < 3; c++) b->vertices[v].pos[c] *= k;
    }
  }
  if (m->texture_count) {
    o->textures = calloc((size_t)m->texture_count, sizeof *o->textures);
    if (!o->textures) goto nomem;
    o->texture_count = m->texture_count;
    for (int i = 0; i < m->texture_count; i++) {
      const adapt_texture *a = &m->textures[i];
      size_t bytes = (size_t)a->width * (size_t)a->height * 4;
      o->textures[i] = (adapt_texture){a->width, a->height, malloc(bytes ? bytes : 1)};
      if (!o->textures[i].rgba) goto nomem;
      memcpy(o->textures[i].rgba, a->rgba, bytes);
    }
  }
  snprintf(o->warning, sizeof o->warning, "%s", m->warning);
  memcpy(o->role, m->role, sizeof o->role);
  return o;
nomem:
  adapt_error_set(err, ADAPT_ERR_NOMEM, "scale: out of memory");
fail:
  adapt_model_destroy(o);
  return NULL;
}
