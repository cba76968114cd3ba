/*
** adapt_camera.c -- views: projection and framing (no GL).
*/
#include "world/adapt_camera.h"

#include <math.h>

void adapt_camera_view_proj(const adapt_camera *cam, int width, int height, float out[16]) {
  float proj[16], view[16];
  float fovy = cam->fovy > 0 ? cam->fovy : 50.0f * ADAPT_PI / 180.0f;
  adapt_m4_perspective(proj, fovy, (float)width / (float)(height > 0 ? height : 1), 0.05f, 300.0f);
  adapt_m4_look_at(view, cam->eye, cam->target, adapt_v3(0, 1, 0));
  adapt_m4_mul(out, proj, view);
}

bool adapt_camera_project(const adapt_camera *cam, int width, int height, adapt_vec3 p, float *px, float *py) {
  float vp[16];
  adapt_camera_view_proj(cam, width, height, vp);
  float x = vp[0] * p.x + vp[4] * p.y + vp[8] * p.z + vp[12];
  float y = vp[1] * p.x + vp[5] * p.y + vp[9] * p.z + vp[13];
  float w = vp[3] * p.x + vp[7] * p.y + vp[11] * p.z + vp[15];
  if (w <= 1e-6f) return false;
  *px = (x / w * 0.5f + 0.5f) * (float)width;
  *py = (1.0f - (y / w * 0.5f + 0.5f)) * (float)height;
  return true;
}

bool adapt_camera_character_bounds(const adapt_world *w, adapt_vec3 *lo, adapt_vec3 *hi) {
  adapt_character_id ids[1024];
  int n = adapt_world_characters(w, ids, 1024);
  if (n > 1024) n = 1024;
  *lo = adapt_v3(1e30f, 1e30f, 1e30f);
  *hi = adapt_v3(-1e30f, -1e30f, -1e30f);
  for (int i = 0; i < n; i++) {
    const adapt_character *c = adapt_world_character_const(w, ids[i]);
    adapt_xform root = adapt_character_root(c);
    adapt_vec3 a = c->model->bounds_min, b = c->model->bounds_max;
    if (a.x > b.x) a = b = adapt_v3(0, 0, 0);
    for (int k = 0; k < 8; k++) {
      adapt_vec3 p = adapt_xform_point(root, adapt_v3(k & 1 ? b.x : a.x, k & 2 ? b.y : a.y, k & 4 ? b.z : a.z));
      *lo = adapt_v3(fminf(lo->x, p.x), fminf(lo->y, p.y), fminf(lo->z, p.z));
      *hi = adapt_v3(fmaxf(hi->x, p.x), fmaxf(hi->y, p.y), fmaxf(hi->z, p.z));
    }
  }
  return n > 0;
}

adapt_camera adapt_camera_frame_world(const adapt_world *w) {
  adapt_vec3 lo, hi;
  bool characters = adapt_camera_character_bounds(w, &lo, &hi);
  if (!characters) {
    for (int i = 0; i < adapt_world_environment_count(w); i++) {
      const adapt_environment_item *e = adapt_world_environment(w, i);
      adapt_vec3 a = adapt_v3_add(e->model->bounds_min, e->transform.t), b = adapt_v3_add(e->model->bounds_max, e->transform.t);
      lo = adapt_v3(fminf(lo.x, a.x), fminf(lo.y, a.y), fminf(lo.z, a.z));
      hi = adapt_v3(fmaxf(hi.x, b.x), fmaxf(hi.y, b.y), fmaxf(hi.z, b.z));
    }
    if (lo.x > hi.x) { lo = adapt_v3(-2, 0, -2); hi = adapt_v3(2, 2, 2); }
  }
  adapt_vec3 center = adapt_v3_scale(adapt_v3_add(lo, hi), 0.5f);
  float radius = 0.5f * adapt_v3_length(adapt_v3_sub(hi, lo));
  float least = characters ? fminf(1.5f, fmaxf(0.3f, 1.5f * (hi.y - lo.y))) : 1.5f; /* a small animal is framed close */
  if (radius < least) radius = least;
  float dist = radius / tanf(25.0f * ADAPT_PI / 180.0f) + fminf(1.0f, radius * 2.0f / 3.0f);
  adapt_camera cam;
  cam.target = center;
  adapt_vec3 dir = adapt_v3_normalize(adapt_v3(0.45f, 0.55f, 1.0f)); /* in front (+Z), left, above */
  cam.eye = adapt_v3_add(center, adapt_v3_scale(dir, dist));
  cam.fovy = 50.0f * ADAPT_PI / 180.0f;
  return cam;
}

void adapt_camera_fog(const adapt_world *w, const adapt_camera *cam, float *near, float *far) {
  adapt_vec3 lo, hi;
  float beyond = 0;
  if (adapt_camera_character_bounds(w, &lo, &hi)) {
    adapt_vec3 center = adapt_v3_scale(adapt_v3_add(lo, hi), 0.5f);
    beyond = adapt_v3_length(adapt_v3_sub(center, cam->eye)) + adapt_v3_length(adapt_v3_sub(hi, lo));
  }
  *near = fmaxf(25.0f, beyond);
  *far = *near + fmaxf(60.0f, *near);
}
