/*
** adapt_analysis.c -- clip analysis (see adapt_analysis.h).
*/
#include "core/adapt_analysis.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/adapt_pose.h"

void adapt_clip_analyze(const adapt_clip *clip, const adapt_skeleton *s, int samples, adapt_clip_analysis *a) {
  memset(a, 0, sizeof *a);
  a->foot[0] = a->foot[1] = -1;
  a->cycle = clip->duration;
  a->velocity = clip->has_root_motion ? adapt_skeleton_root_to_model(s, clip->root_velocity) : adapt_v3(0, 0, 0);
  a->velocity.y = 0;
  a->speed = adapt_v3_length(a->velocity);
  for (int j = 0; j < s->joint_count; j++) {
    if (s->parts[j] == ADAPT_PART_FOOT_L && a->foot[0] < 0) a->foot[0] = j;
    if (s->parts[j] == ADAPT_PART_FOOT_R && a->foot[1] < 0) a->foot[1] = j;
  }
  if (a->foot[0] < 0 || a->foot[1] < 0 || !(clip->duration > 0)) return;
  if (samples <= 0) samples = 120;
  adapt_xform *local = malloc(sizeof(adapt_xform) * (size_t)s->joint_count), *model = malloc(sizeof(adapt_xform) * (size_t)s->joint_count);
  adapt_vec3 *pos = malloc(sizeof(adapt_vec3) * 2 * (size_t)(samples + 1));
  if (!local || !model || !pos) { free(local); free(model); free(pos); return; }
  for (int k = 0; k <= samples; k++) {
    float t = clip->duration * (float)k / (float)samples;
    adapt_sample_job job = {clip, s, t, false, true, local};
    adapt_sample_run(&job);
    adapt_l2m_job l2m = {s, local, model, NULL};
    adapt_l2m_run(&l2m);
    for (int f = 0; f < 2; f++) pos[k * 2 + f] = model[a->foot[f]].t;
  }
  float dt = clip->duration / (float)samples;
  if (!clip->has_root_motion) {
    /* an in-place clip (most third-party walks): its speed is how fast the
       low foot moves back under the body */
    adapt_vec3 sum = adapt_v3(0, 0, 0);
    int count = 0;
    for (int f = 0; f < 2; f++) {
      float low = INFINITY, high = -INFINITY;
      for (int k = 0; k <= samples; k++) { low = fminf(low, pos[k * 2 + f].y); high = fmaxf(high, pos[k * 2 + f].y); }
      float band = low + 0.15f * (high - low);
      for (int k = 0; k < samples; k++)
        if (pos[k * 2 + f].y <= band && pos[(k + 1) * 2 + f].y <= band) {
          sum = adapt_v3_add(sum, adapt_v3_scale(adapt_v3_sub(pos[(k + 1) * 2 + f], pos[k * 2 + f]), 1.0f / dt));
          count++;
        }
    }
    if (count) {
      adapt_vec3 v = adapt_v3_scale(sum, -1.0f / (float)count);
      v.y = 0;
      float height = fabsf(s->root_matrix[5]) > 0 ? 1.0f : 1.0f;
      (void)height;
      if (adapt_v3_length(v) > 0.05f * fmaxf(1.0f, adapt_v3_length(pos[0]))) { a->velocity = v; a->speed = adapt_v3_length(v); }
    }
  }
  for (int k = 0; k <= samples; k++) { /* the root moves with the clip */
    adapt_vec3 travel = adapt_v3_scale(a->velocity, clip->duration * (float)k / (float)samples);
    for (int f = 0; f < 2; f++) pos[k * 2 + f] = adapt_v3_add(pos[k * 2 + f], travel);
  }
  float limit = 0.2f * a->speed + 0.1f;
  for (int f = 0; f < 2; f++) {
    float low = INFINITY;
    for (int k = 0; k <= samples; k++) low = fminf(low, pos[k * 2 + f].y);
    /* contact flags, then the longest contact run (cyclic) */
    bool c[1024];
    int n = samples < 1024 ? samples : 1023;
    for (int k = 0; k < n; k++) {
      adapt_vec3 p0 = pos[k * 2 + f], p1 = pos[(k + 1) * 2 + f];
      float v = sqrtf((p1.x - p0.x) * (p1.x - p0.x) + (p1.z - p0.z) * (p1.z - p0.z)) / dt;
      c[k] = p0.y < low + 0.03f && v < limit;
    }
    int best_start = -1, best_len = 0;
    for (int k = 0; k < n; k++) {
      if (!c[k] || c[(k + n - 1) % n]) continue; /* runs start where contact begins */
      int len = 0;
      while (len < n && c[(k + len) % n]) len++;
      if (len > best_len) { best_len = len; best_start = k; }
    }
    if (best_start < 0 && n > 0 && c[0]) { best_start = 0; best_len = n; } /* always in contact */
    if (best_start < 0) continue;
    a->has_contact[f] = true;
    a->contact_start[f] = (float)best_start / (float)n;
    a->contact_end[f] = fmodf((float)(best_start + best_len) / (float)n, 1.0f);
    /* drift over the contact: the largest distance from where the foot landed */
    adapt_vec3 land = pos[best_start * 2 + f];
    float slide = 0;
    for (int i = 0; i < best_len; i++) {
      int k = (best_start + i) % n;
      adapt_vec3 p = pos[k * 2 + f];
      /* a contact run that wraps past the end of the clip continues one cycle on */
      if (best_start + i >= n) p = adapt_v3_add(p, adapt_v3_scale(a->velocity, clip->duration));
      float d = sqrtf((p.x - land.x) * (p.x - land.x) + (p.z - land.z) * (p.z - land.z));
      if (d > slide) slide = d;
    }
    a->foot_slide[f] = slide;
  }
  free(local);
  free(model);
  free(pos);
}

/* ---- gesture phases --------------------------------------------------------- */

void adapt_clip_gesture_syncs(const adapt_clip *clip, const adapt_skeleton *s, float out[7]) {
  const int samples = 100;
  float d = clip->duration > 0 ? clip->duration : 0;
  float extent[101], largest = 0;
  adapt_xform *first = malloc(sizeof(adapt_xform) * (size_t)s->joint_count), *pose = malloc(sizeof(adapt_xform) * (size_t)s->joint_count);
  if (first && pose && d > 0) {
    for (int k = 0; k <= samples; k++) {
      adapt_sample_job job = {clip, s, d * (float)k / (float)samples, false, true, k == 0 ? first : pose};
      adapt_sample_run(&job);
      float e = 0;
      for (int j = 0; j < s->joint_count; j++) {
        adapt_part p = (adapt_part)s->parts[j];
        if (p != ADAPT_PART_SPINE && p != ADAPT_PART_HEAD && p != ADAPT_PART_ARM_L && p != ADAPT_PART_ARM_R && p != ADAPT_PART_HAND_L &&
            p != ADAPT_PART_HAND_R)
          continue;
        const adapt_xform *now = k == 0 ? first : pose;
        float w = fabsf(adapt_q_dot(first[j].r, now[j].r));
        e += 2 * acosf(w > 1 ? 1 : w);
      }
      extent[k] = e;
      if (e > largest) largest = e;
    }
  }
  free(first);
  free(pose);
  float fr[7] = {0, 0.2f, 0.2f, 0.5f, 0.8f, 0.8f, 1};
  if (d > 0 && largest > 2 * ADAPT_PI / 180) {
    int rise = -1, fall = -1, peak = 0;
    for (int k = 0; k <= samples; k++) {
      if (extent[k] >= 0.8f * largest) { if (rise < 0) rise = k; fall = k; }
      if (extent[k] > extent[peak] + 1e-4f * largest) peak = k;
    }
    fr[1] = fr[2] = (float)rise / samples;
    fr[3] = (float)peak / samples;
    fr[4] = fr[5] = (float)fall / samples;
  }
  for (int i = 0; i < 7; i++) out[i] = fr[i] * d;
  for (int i = 1; i < 7; i++) if (out[i] < out[i - 1]) out[i] = out[i - 1];
}

/* ---- procedural head movements ---------------------------------------------- */

static float smooth01(float u) { u = u < 0 ? 0 : u > 1 ? 1 : u; return u * u * (3 - 2 * u); }

float adapt_head_curve(adapt_head_move move, int repeats, float u) {
  if (repeats < 1) repeats = 1;
  if (u <= 0 || u >= 1) return 0;
  switch (move) {
    case ADAPT_HEAD_NOD: { float s = sinf(ADAPT_PI * (float)repeats * u); return s * s; }
    case ADAPT_HEAD_SHAKE: return sinf(2 * ADAPT_PI * (float)repeats * u) * smooth01(u * 6) * smooth01((1 - u) * 6);
    case ADAPT_HEAD_TILT: return smooth01(u / 0.25f) * smooth01((1 - u) / 0.25f);
  }
  return 0;
}

void adapt_head_syncs(adapt_head_move move, int repeats, float out[7]) {
  if (repeats < 1) repeats = 1;
  float r = (float)repeats;
  switch (move) {
    case ADAPT_HEAD_NOD: { /* peaks at (k + 1/2) / repeats */
      float first = 0.5f / r, last = 1 - 0.5f / r;
      float u[7] = {0, first * 0.6f, first * 0.6f, first, last, last + 0.4f * (1 - last), 1};
      memcpy(out, u, sizeof u);
      break;
    }
    case ADAPT_HEAD_SHAKE: { /* extremes at (k/2 + 1/4) / repeats */
      float first = 0.25f / r, last = 1 - 0.25f / r;
      float u[7] = {0, first * 0.6f, first * 0.6f, first, last, last + 0.4f * (1 - last), 1};
      memcpy(out, u, sizeof u);
      break;
    }
    case ADAPT_HEAD_TILT: {
      float u[7] = {0, 0.25f, 0.25f, 0.25f, 0.75f, 0.75f, 1};
      memcpy(out, u, sizeof u);
      break;
    }
  }
}

float adapt_head_duration(adapt_head_move move, int repeats) {
  if (repeats < 1) repeats = 1;
  return move == ADAPT_HEAD_TILT ? 1.2f : 0.6f * (float)repeats;
}
