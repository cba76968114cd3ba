/*
** adapt_ground.c -- the environment and the ground under it (see
** adapt_ground.h).
*/
#include "world/world_state.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool adapt_world_add_environment(adapt_world *w, const char *name, adapt_xform at, adapt_error *err) {
  world_ground *g = &w->ground;
  if (g->count == ADAPT_MAX_ENVIRONMENT) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "world: more than %d environment pieces", ADAPT_MAX_ENVIRONMENT);
    return false;
  }
  const adapt_model *m = adapt_world_load_model(w, name, err);
  if (!m) return false;
  g->items[g->count].model = m;
  g->items[g->count++].transform = at;
  return true;
}

bool adapt_world_add_block(adapt_world *w, adapt_vec3 at, adapt_vec3 size, float heading, const float color[3], adapt_error *err) {
  world_ground *g = &w->ground;
  if (!isfinite(at.x + at.y + at.z + heading) || !(size.x > 0 && size.y > 0 && size.z > 0) || !isfinite(size.x + size.y + size.z)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "add_block: at and heading must be finite, and each size positive");
    return false;
  }
  if (g->count == ADAPT_MAX_ENVIRONMENT) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "world: more than %d environment pieces", ADAPT_MAX_ENVIRONMENT);
    return false;
  }
  adapt_model *m = adapt_model_alloc();
  adapt_mesh *mesh = m ? calloc(1, sizeof *mesh) : NULL;
  adapt_vertex *v = mesh ? calloc(24, sizeof *v) : NULL;
  uint32_t *idx = v ? calloc(36, sizeof *idx) : NULL;
  if (!idx) { free(v); free(mesh); free(m); adapt_error_set(err, ADAPT_ERR_NOMEM, "add_block: out of memory"); return false; }
  snprintf(m->path, sizeof m->path, "block %d", g->count);
  snprintf(mesh->name, sizeof mesh->name, "block");
  mesh->vertices = v;
  mesh->indices = idx;
  mesh->vertex_count = 24;
  mesh->index_count = 36;
  mesh->skin = -1;
  m->meshes = mesh;
  m->mesh_count = 1;
  float hx = size.x / 2, hz = size.z / 2;
  m->bounds_min = adapt_v3(-hx, 0, -hz);
  m->bounds_max = adapt_v3(hx, size.y, hz);
  /* six faces, each four corners (counter-clockwise seen from outside) */
  static const float n[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int f = 0; f < 6; f++) {
    adapt_vec3 nn = adapt_v3(n[f][0], n[f][1], n[f][2]);
    adapt_vec3 u = fabsf(nn.y) > 0.5f ? adapt_v3(1, 0, 0) : adapt_v3(0, 1, 0);
    adapt_vec3 t = adapt_v3_cross(nn, u); /* u x ... so that (u, t) turn counter-clockwise about n */
    for (int k = 0; k < 4; k++) {
      float a = (k == 1 || k == 2) ? 1.0f : -1.0f, b = (k >= 2) ? 1.0f : -1.0f;
      adapt_vec3 p = adapt_v3_add(nn, adapt_v3_add(adapt_v3_scale(u, a), adapt_v3_scale(t, b)));
      adapt_vertex *q = &v[f * 4 + k];
      q->pos[0] = p.x * hx;
      q->pos[1] = (p.y + 1) * 0.5f * size.y;
      q->pos[2] = p.z * hz;
      q->normal[0] = nn.x; q->normal[1] = nn.y; q->normal[2] = nn.z;
      for (int c = 0; c < 3; c++) q->color[c] = color[c];
      q->color[3] = 1;
    }
    const uint32_t quad[6] = {0, 1, 2, 0, 2, 3};
    for (int k = 0; k < 6; k++) idx[f * 6 + k] = (uint32_t)(f * 4) + quad[k];
  }
  g->owned[g->count] = m;
  g->items[g->count].model = m;
  g->items[g->count++].transform = (adapt_xform){at, adapt_q_axis_angle(adapt_v3(0, 1, 0), heading)};
  return true;
}

void world_ground_destroy(adapt_world *w) {
  world_ground_free(w);
  for (int i = 0; i < w->ground.count; i++) { adapt_model_destroy(w->ground.owned[i]); w->ground.owned[i] = NULL; }
}

int adapt_world_environment_count(const adapt_world *w) { return w->ground.count; }
const adapt_environment_item *adapt_world_environment(const adapt_world *w, int i) {
  return i >= 0 && i < w->ground.count ? &w->ground.items[i] : NULL;
}

void world_ground_free(adapt_world *w) {
  free(w->ground.tris);
  w->ground.tris = NULL;
  w->ground.tri_count = 0;
}

bool adapt_world_environment_triangles(const adapt_world *w, float **verts, int *nv, int **tris, int *nt, adapt_error *err) {
  const world_ground *g = &w->ground;
  int vc = 0, tc = 0;
  for (int i = 0; i < g->count; i++) {
    const adapt_model *m = g->items[i].model;
    for (int k = 0; k < m->mesh_count; k++)
      if (m->meshes[k].skin < 0) { vc += m->meshes[k].vertex_count; tc += m->meshes[k].index_count / 3; }
  }
  if (tc == 0) { adapt_error_set(err, ADAPT_ERR_INVALID, "ground: the world has no environment triangles"); return false; }
  *verts = malloc(sizeof(float) * 3 * (size_t)vc);
  *tris = malloc(sizeof(int) * 3 * (size_t)tc);
  if (!*verts || !*tris) { free(*verts); free(*tris); adapt_error_set(err, ADAPT_ERR_NOMEM, "ground: out of memory"); return false; }
  int v = 0, t = 0;
  for (int i = 0; i < g->count; i++) {
    const adapt_model *m = g->items[i].model;
    adapt_xform x = g->items[i].transform;
    for (int k = 0; k < m->mesh_count; k++) {
      const adapt_mesh *mesh = &m->meshes[k];
      if (mesh->skin >= 0) continue;
      int base = v;
      for (int q = 0; q < mesh->vertex_count; q++, v++) {
        adapt_vec3 p = adapt_xform_point(x, adapt_v3(mesh->vertices[q].pos[0], mesh->vertices[q].pos[1], mesh->vertices[q].pos[2]));
        (*verts)[v * 3] = p.x; (*verts)[v * 3 + 1] = p.y; (*verts)[v * 3 + 2] = p.z;
      }
      for (int q = 0; q + 2 < mesh->index_count; q += 3, t++) {
        (*tris)[t * 3] = base + (int)mesh->indices[q];
        (*tris)[t * 3 + 1] = base + (int)mesh->indices[q + 1];
        (*tris)[t * 3 + 2] = base + (int)mesh->indices[q + 2];
      }
    }
  }
  *nv = v;
  *nt = t;
  return true;
}

/* Gathers the triangles again after the environment changed. */
static void build_cache(adapt_world *w) {
  world_ground *g = &w->ground;
  world_ground_free(w);
  g->built_from = g->count;
  float *verts;
  int *tris, nv, nt;
  if (!adapt_world_environment_triangles(w, &verts, &nv, &tris, &nt, NULL)) return;
  g->tris = malloc(sizeof(float) * 9 * (size_t)nt);
  if (g->tris) {
    for (int t = 0; t < nt; t++)
      for (int k = 0; k < 3; k++) memcpy(&g->tris[t * 9 + k * 3], &verts[tris[t * 3 + k] * 3], sizeof(float) * 3);
    g->tri_count = nt;
  }
  free(verts);
  free(tris);
}

void world_ground_prepare(adapt_world *w) {
  world_ground *g = &w->ground;
  if (g->count && (g->built_from != g->count || !g->tris)) build_cache(w);
}

bool adapt_world_ground_height(const adapt_world *cw, float x, float z, float y, float *height) {
  adapt_world *w = (adapt_world *)cw; /* the cache is not part of the world's observable state */
  world_ground *g = &w->ground;
  if (!g->count) return false;
  if (g->built_from != g->count) build_cache(w); /* an environment without triangles stays empty: no rebuild */
  bool found = false;
  float best = -INFINITY, top = y + 0.5f;
  for (int t = 0; t < g->tri_count; t++) {
    const float *a = &g->tris[t * 9], *b = a + 3, *c = a + 6;
    /* barycentric in the xz plane */
    float d = (b[2] - c[2]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[2] - c[2]);
    if (fabsf(d) < 1e-9f) continue;
    float l1 = ((b[2] - c[2]) * (x - c[0]) + (c[0] - b[0]) * (z - c[2])) / d;
    float l2 = ((c[2] - a[2]) * (x - c[0]) + (a[0] - c[0]) * (z - c[2])) / d;
    float l3 = 1 - l1 - l2;
    if (l1 < -1e-5f || l2 < -1e-5f || l3 < -1e-5f) continue;
    float h = l1 * a[1] + l2 * b[1] + l3 * c[1];
    if (h <= top && h > best) { best = h; found = true; }
  }
  if (found) *height = best;
  return found;
}

bool adapt_world_segment_blocked(const adapt_world *cw, adapt_vec3 a, adapt_vec3 b, float *tout) {
  adapt_world *w = (adapt_world *)cw; /* the cache is not part of the world's observable state */
  world_ground *g = &w->ground;
  if (!g->count) return false;
  if (g->built_from != g->count) build_cache(w);
  adapt_vec3 d = adapt_v3_sub(b, a);
  float len = adapt_v3_length(d);
  if (len < 1e-6f) return false;
  float margin = 0.01f / len, best = INFINITY;
  float lo[3] = {fminf(a.x, b.x), fminf(a.y, b.y), fminf(a.z, b.z)}, hi[3] = {fmaxf(a.x, b.x), fmaxf(a.y, b.y), fmaxf(a.z, b.z)};
  for (int i = 0; i < g->tri_count; i++) {
    const float *v = &g->tris[i * 9];
    /* the triangle's box against the segment's first (most are far away) */
    bool apart = false;
    for (int k = 0; k < 3 && !apart; k++) {
      float mn = fminf(v[k], fminf(v[3 + k], v[6 + k])), mx = fmaxf(v[k], fmaxf(v[3 + k], v[6 + k]));
      apart = mx < lo[k] || mn > hi[k];
    }
    if (apart) continue;
    /* Moller-Trumbore */
    adapt_vec3 p0 = adapt_v3(v[0], v[1], v[2]), e1 = adapt_v3(v[3] - v[0], v[4] - v[1], v[5] - v[2]), e2 = adapt_v3(v[6] - v[0], v[7] - v[1], v[8] - v[2]);
    adapt_vec3 h = adapt_v3_cross(d, e2);
    float det = adapt_v3_dot(e1, h);
    if (fabsf(det) < 1e-12f) continue;
    float inv = 1.0f / det;
    adapt_vec3 s = adapt_v3_sub(a, p0);
    float u = adapt_v3_dot(s, h) * inv;
    if (u < 0 || u > 1) continue;
    adapt_vec3 q = adapt_v3_cross(s, e1);
    float vv = adapt_v3_dot(d, q) * inv;
    if (vv < 0 || u + vv > 1) continue;
    float t = adapt_v3_dot(e2, q) * inv;
    if (t > margin && t < 1 - margin && t < best) best = t;
  }
  if (best == INFINITY) return false;
  if (tout) *tout = best;
  return true;
}
