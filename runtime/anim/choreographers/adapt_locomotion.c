/*
** adapt_locomotion.c -- the "locomotion" node type; its contract is in adapt_locomotion.h.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/adapt_blend.h"
#include "anim/choreographers/adapt_locomotion.h"

#define LOCO_MAX_CLIPS 16

typedef struct locomotion {
  int count;
  int clip[LOCO_MAX_CLIPS];
  float vx[LOCO_MAX_CLIPS], vz[LOCO_MAX_CLIPS]; /* clip velocity, character frame */
  float speed[LOCO_MAX_CLIPS], angle[LOCO_MAX_CLIPS]; /* the same in polar form (atan2 once, at init) */
  float weight[LOCO_MAX_CLIPS];
  int idle, turn_left, turn_right;             /* indices into clip[], -1 none */
  /* the gradient band's per-pair angle differences (band_prepare, once the
     clips are known), and its last query and answer (a repeated query, as
     when the velocity command has not changed, is answered from them) */
  float band_dp[LOCO_MAX_CLIPS][LOCO_MAX_CLIPS];
  float band_q[2], band_w[LOCO_MAX_CLIPS];
  bool band_cached;
  float phase, idle_time, last_heading, run_speed;
  bool started;
  /* play override */
  int forced;
  float forced_time, forced_speed;
  bool forced_loop, forced_done;
  char weight_name[ADAPT_NAME_MAX];            /* its own weight (params.weight, default "locomotion") */
} locomotion;

static void band_prepare(locomotion *l);

static const char *const loco_commands[] = {"play", "stop", "auto", "set_speed", "give_way", NULL};

static int add(locomotion *l, const adapt_model *m, int k) {
  if (l->count == LOCO_MAX_CLIPS || k < 0) return -1;
  for (int i = 0; i < l->count; i++) if (l->clip[i] == k) return i;
  const adapt_clip_analysis *a = &m->analysis[k];
  l->clip[l->count] = k;
  l->vx[l->count] = a->velocity.x; /* model space: the character's frame */
  l->vz[l->count] = a->velocity.z;
  l->speed[l->count] = sqrtf(a->velocity.x * a->velocity.x + a->velocity.z * a->velocity.z);
  l->angle[l->count] = atan2f(a->velocity.x, a->velocity.z);
  return l->count++;
}

static bool loco_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  locomotion *l = state;
  const adapt_model *m = s->model;
  l->idle = l->turn_left = l->turn_right = -1;
  l->forced = -1;
  l->run_speed = 3.0f;
  adapt_param_name(s, "weight", "locomotion", l->weight_name);
  const cJSON *rs = cJSON_GetObjectItemCaseSensitive(s->params, "run_speed");
  if (cJSON_IsNumber(rs)) l->run_speed = (float)rs->valuedouble;
  if (!m || !m->analysis) return true;
  const cJSON *list = cJSON_GetObjectItemCaseSensitive(s->params, "clips");
  if (cJSON_IsArray(list)) {
    const cJSON *e;
    cJSON_ArrayForEach(e, list) {
      int k = cJSON_IsString(e) ? adapt_model_find_clip_index(m, e->valuestring) : -1;
      if (k < 0) {
        adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "locomotion '%s': no clip named '%s'", s->node, cJSON_IsString(e) ? e->valuestring : "?");
        return false;
      }
      int i = add(l, m, k);
      if (i >= 0 && m->analysis[k].speed < 0.05f && l->idle < 0) l->idle = i;
    }
  } else {
    for (int k = 0; k < m->clip_count; k++) {
      const char *n = m->clips[k]->name;
      if (strstr(n, "turn")) continue;
      if (m->analysis[k].speed >= 0.2f && m->analysis[k].has_contact[0] && m->analysis[k].has_contact[1]) add(l, m, k);
      else if (l->idle < 0 && (strstr(n, "idle") || strstr(n, "Idle"))) l->idle = add(l, m, k);
    }
  }
  for (int k = 0; k < m->clip_count; k++) {
    if (!strcmp(m->clips[k]->name, "turn_left")) l->turn_left = add(l, m, k);
    if (!strcmp(m->clips[k]->name, "turn_right")) l->turn_right = add(l, m, k);
  }
  band_prepare(l);
  return true;
}

/* What the gradient band needs of each clip pair, computed once: the angle
** from clip i to clip j, wrapped to [-pi, pi]; an idle (zero speed) point
** takes its partner's direction. */
static void band_prepare(locomotion *l) {
  for (int i = 0; i < l->count; i++)
    for (int j = 0; j < l->count; j++) {
      float pis = l->speed[i], pia = l->angle[i], pjs = l->speed[j], pja = l->angle[j];
      float ai = pis < 1e-3f ? pja : pia;
      l->band_dp[i][j] = pjs < 1e-3f ? 0 : remainderf(pja - ai, 2 * ADAPT_PI);
    }
  l->band_cached = false;
}

/* Polar gradient-band weights of query (qx, qz) over the moving clips. */
static void gradient_band(locomotion *l, float qx, float qz, float *w) {
  const float alpha = 2.0f;
  if (l->band_cached && qx == l->band_q[0] && qz == l->band_q[1]) {
    memcpy(w, l->band_w, sizeof(float) * (size_t)l->count);
    return;
  }
  float qs = sqrtf(qx * qx + qz * qz), qa = atan2f(qx, qz);
  /* the query's angle from each clip's (the same remainderf the pairs would
     each call: from clip i's angle, or from clip j's when i is idle) */
  float dq_of[LOCO_MAX_CLIPS];
  for (int k = 0; k < l->count; k++) dq_of[k] = qs < 1e-3f ? 0 : remainderf(qa - l->angle[k], 2 * ADAPT_PI);
  float sum = 0;
  for (int i = 0; i < l->count; i++) {
    w[i] = 0;
    if (i == l->turn_left || i == l->turn_right) continue;
    float pis = l->speed[i];
    float h_min = 1.0f;
    for (int j = 0; j < l->count; j++) {
      if (j == i || j == l->turn_left || j == l->turn_right) continue;
      float pjs = l->speed[j];
      float mean = 0.5f * (pis + pjs);
      if (mean < 1e-4f) continue;
      /* angles from pi (band_prepare) */
      float dpj = l->band_dp[i][j];
      float dq = dq_of[pis < 1e-3f ? j : i];
      float pij[2] = {(pjs - pis) / mean, alpha * dpj}, piq[2] = {(qs - pis) / mean, alpha * dq};
      float len2 = pij[0] * pij[0] + pij[1] * pij[1];
      if (len2 < 1e-8f) continue;
      float h = 1.0f - (piq[0] * pij[0] + piq[1] * pij[1]) / len2;
      if (h < h_min) h_min = h;
    }
    w[i] = h_min > 0 ? h_min : 0;
    sum += w[i];
  }
  if (sum > 0) for (int i = 0; i < l->count; i++) w[i] /= sum;
  else if (l->idle >= 0) w[l->idle] = 1;
  l->band_q[0] = qx;
  l->band_q[1] = qz;
  memcpy(l->band_w, w, sizeof(float) * (size_t)l->count);
  l->band_cached = true;
}

static bool loco_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  locomotion *l = state;
  if (!strcmp(m->command, "auto") || !strcmp(m->command, "stop")) { l->forced = -1; return true; }
  if (!strcmp(m->command, "set_speed")) {
    double sp;
    if (!adapt_message_number(m, 0, 1, &sp, err)) return false;
    l->forced_speed = (float)sp;
    return true;
  }
  if (!strcmp(m->command, "give_way")) { /* give_way(on [, rate]): another node takes the body */
    bool on = m->argc > 0 && m->argv[0].type == ADAPT_VALUE_BOOL ? m->argv[0].as.boolean : true;
    double rate;
    if (!adapt_message_number(m, 1, 4.0, &rate, err)) return false;
    adapt_choreo_set_weight(ctx, l->weight_name, on ? 0.0f : 1.0f, (float)rate);
    return true;
  }
  if (!strcmp(m->command, "play")) {
    int k;
    bool loop;
    float speed;
    if (!adapt_message_play(m, ctx->model, &k, &loop, &speed, err)) return false;
    l->forced = k;
    l->forced_loop = loop;
    l->forced_speed = speed;
    l->forced_time = speed < 0 ? ctx->model->clips[k]->duration : 0;
    l->forced_done = false;
    return true;
  }
  adapt_error_set(err, ADAPT_ERR_INVALID, "locomotion: unknown command '%s'", m->command);
  return false;
}

static void loco_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  locomotion *l = state;
  const adapt_joint_mask *mask = ctx->shadow;
  const adapt_skeleton *s = ctx->skeleton;
  const int J = s->joint_count;
  if (l->forced >= 0) { /* the override: one clip with its root motion */
    const adapt_clip *clip = ctx->model->clips[l->forced];
    float t0 = l->forced_time, t1 = t0 + ctx->dt * l->forced_speed;
    if (!l->forced_loop && (t1 >= clip->duration || t1 <= 0)) {
      t1 = t1 <= 0 ? 0 : clip->duration;
      if (!l->forced_done) { l->forced_done = true; adapt_choreo_raise(ctx, "done_animation"); }
    }
    if (clip->root_joint >= 0 && mask->covers[clip->root_joint] && t1 != t0) {
      ctx->root_delta = t1 > t0 ? adapt_clip_root_delta(clip, t0, t1, l->forced_loop)
                                : adapt_v3_scale(adapt_clip_root_delta(clip, t1, t0, l->forced_loop), -1.0f);
      ctx->has_root_delta = true;
    }
    l->forced_time = t1;
    adapt_sample_job job = {clip, s, t1, l->forced_loop, true, ctx->scratch};
    adapt_sample_run(&job);
    for (int k = 0; k < mask->covered_count; k++) out[k] = ctx->scratch[mask->joints[k]];
    return;
  }
  if (l->count == 0) return;
  /* the root's velocity in the character's frame (= model space) */
  adapt_vec3 v = adapt_q_rotate(adapt_q_axis_angle(adapt_v3(0, 1, 0), -ctx->heading), ctx->root_velocity);
  float speed = sqrtf(v.x * v.x + v.z * v.z);
  float target[LOCO_MAX_CLIPS];
  /* slower than the slowest gait: play the gaits slower (feet stay planted)
     instead of mixing them with standing, which would slide the feet; only
     the last 0.3 m/s fade to idle */
  float slowest = INFINITY, rate = 1.0f;
  for (int i = 0; i < l->count; i++) {
    float sp = sqrtf(l->vx[i] * l->vx[i] + l->vz[i] * l->vz[i]);
    if (sp > 0.05f && i != l->turn_left && i != l->turn_right && sp < slowest) slowest = sp;
  }
  float qx = v.x, qz = v.z, standing = 0;
  if (speed > 1e-3f && slowest < INFINITY && speed < slowest) {
    rate = speed / slowest;
    qx *= slowest / speed;
    qz *= slowest / speed;
    standing = speed < 0.3f ? 1.0f - speed / 0.3f : 0.0f;
  }
  gradient_band(l, qx, qz, target);
  if (standing > 0 && l->idle >= 0) {
    for (int i = 0; i < l->count; i++) target[i] *= 1 - standing;
    target[l->idle] += standing;
  }
  /* turning on the spot */
  float omega = 0;
  if (l->started && ctx->dt > 0) omega = atan2f(sinf(ctx->heading - l->last_heading), cosf(ctx->heading - l->last_heading)) / ctx->dt;
  l->last_heading = ctx->heading;
  int turn = omega > 0.5f ? l->turn_left : omega < -0.5f ? l->turn_right : -1;
  if (turn >= 0 && speed < 0.3f) {
    float tw = fminf(1.0f, fabsf(omega) / 1.5f);
    for (int i = 0; i < l->count; i++) target[i] *= 1 - tw;
    target[turn] += tw;
  }
  float k = l->started && ctx->dt > 0 ? 1.0f - expf(-ctx->dt / 0.2f) : 1.0f;
  for (int i = 0; i < l->count; i++) l->weight[i] += (target[i] - l->weight[i]) * k;
  l->started = true;
  /* one normalized phase for the moving clips */
  float cycle = 0, wsum = 0;
  for (int i = 0; i < l->count; i++)
    if (i != l->idle && l->weight[i] > 1e-3f) { cycle += l->weight[i] * ctx->model->clips[l->clip[i]]->duration; wsum += l->weight[i]; }
  if (wsum > 0) l->phase = fmodf(l->phase + rate * ctx->dt / (cycle / wsum), 1.0f);
  l->idle_time += ctx->dt;
  /* sample the clips that count and blend them */
  adapt_xform poses[LOCO_MAX_CLIPS][ADAPT_MAX_JOINTS];
  adapt_blend_input ins[LOCO_MAX_CLIPS];
  int n = 0;
  for (int i = 0; i < l->count && n < ADAPT_MAX_BLEND_INPUTS; i++) {
    if (l->weight[i] <= 1e-3f) continue;
    const adapt_clip *clip = ctx->model->clips[l->clip[i]];
    const adapt_clip_analysis *a = &ctx->model->analysis[l->clip[i]];
    float t = i == l->idle ? l->idle_time : fmodf(l->phase + a->contact_start[0], 1.0f) * clip->duration;
    adapt_sample_job job = {clip, s, t, true, true, poses[n]};
    adapt_sample_run(&job);
    ins[n].pose = poses[n];
    ins[n].covers = NULL;
    ins[n].weight = l->weight[i];
    n++;
  }
  if (n == 0) return;
  adapt_blend_job bj = {J, n, ins, s->rest, ctx->scratch, NULL, NULL};
  adapt_blend_run(&bj);
  for (int q = 0; q < mask->covered_count; q++) out[q] = ctx->scratch[mask->joints[q]];
  adapt_choreo_set_flag(ctx, "is_running", speed > l->run_speed ? 1.0f : 0.0f);
}

/* Weights the node would give velocity (vx, vz) (character frame), for tests
** and the inspector. Returns the clip count; names[i] is clip i's name. */
int adapt_locomotion_weights(const adapt_model *model, const char *const *clips, int clip_count, float vx, float vz, float *weights,
                             const char **names) {
  locomotion l;
  memset(&l, 0, sizeof l);
  l.idle = l.turn_left = l.turn_right = -1;
  for (int i = 0; i < clip_count; i++) {
    int k = adapt_model_find_clip_index(model, clips[i]);
    int j = add(&l, model, k);
    if (j >= 0 && model->analysis[k].speed < 0.05f && l.idle < 0) l.idle = j;
  }
  band_prepare(&l);
  gradient_band(&l, vx, vz, weights);
  for (int i = 0; i < l.count; i++) names[i] = model->clips[l.clip[i]]->name;
  return l.count;
}

const adapt_choreo_type adapt_locomotion_type = {
  "locomotion", ADAPT_GENERATOR, sizeof(locomotion), loco_commands, NULL, NULL, loco_init, NULL, loco_message, loco_update, NULL, NULL, false };
