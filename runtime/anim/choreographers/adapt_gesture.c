/*
** adapt_gesture.c -- the "gesture" node type; its contract is in adapt_gesture.h.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "anim/choreographers/adapt_gesture.h"

typedef struct gesture {
  int clip;             /* playing, -1 none */
  float time, fade, speed;
  char weight[ADAPT_NAME_MAX];
  bool fading, loop;     /* loop: held until stop (play's loop given as true) */
} gesture;

static const char *const gesture_commands[] = {"play", "stop", NULL};

static void gesture_coverage(const adapt_skeleton *s, const cJSON *params, adapt_joint_mask *m) {
  (void)params;
  int first_spine = -1;
  for (int j = 0; j < s->joint_count; j++) {
    adapt_part p = (adapt_part)s->parts[j];
    if (p == ADAPT_PART_SPINE && first_spine < 0) { first_spine = j; continue; }
    if (p == ADAPT_PART_SPINE || p == ADAPT_PART_HEAD || p == ADAPT_PART_ARM_L || p == ADAPT_PART_ARM_R || p == ADAPT_PART_HAND_L ||
        p == ADAPT_PART_HAND_R)
      m->covers[j] = 1;
  }
}

static bool gesture_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  (void)err;
  gesture *g = state;
  g->clip = -1;
  g->fade = 0.3f;
  snprintf(g->weight, sizeof g->weight, "gesture");
  const cJSON *w = cJSON_GetObjectItemCaseSensitive(s->params, "weight"), *f = cJSON_GetObjectItemCaseSensitive(s->params, "fade");
  if (cJSON_IsString(w)) snprintf(g->weight, sizeof g->weight, "%s", w->valuestring);
  if (cJSON_IsNumber(f) && f->valuedouble > 0) g->fade = (float)f->valuedouble;
  return true;
}

static bool gesture_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  gesture *g = state;
  if (!strcmp(m->command, "stop")) {
    if (g->clip >= 0) adapt_choreo_set_weight(ctx, g->weight, 0, 1.0f / g->fade);
    g->clip = -1;
    adapt_choreo_set_flag(ctx, "is_gesturing", 0);
    adapt_choreo_set_flag(ctx, "gesture_time", -1);
    return true;
  }
  int k;
  bool loop;
  float speed;
  double from;
  if (!adapt_message_play(m, ctx->model, &k, &loop, &speed, err) || !adapt_message_number(m, 3, 0, &from, err)) return false;
  if (!(speed >= 0.1f && speed <= 10) || !(from >= 0)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "gesture: speed must be 0.1..10 and the start time >= 0");
    return false;
  }
  g->clip = k;
  g->loop = loop && m->argc >= 2; /* only when asked: play(name) alone plays once */
  g->speed = speed;
  g->time = (float)from;
  g->fading = false;
  adapt_choreo_set_weight(ctx, g->weight, 1, g->speed / g->fade);
  adapt_choreo_set_flag(ctx, "is_gesturing", 1);
  adapt_choreo_set_flag(ctx, "gesture_time", g->time);
  return true;
}

static void gesture_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  gesture *g = state;
  if (g->clip < 0) return; /* holds its last pose while the weight fades */
  const adapt_clip *clip = ctx->model->clips[g->clip];
  g->time += ctx->dt * g->speed;
  if (g->loop && g->time >= clip->duration && clip->duration > 0) g->time = fmodf(g->time, clip->duration);
  adapt_choreo_set_flag(ctx, "gesture_time", g->time);
  if (!g->loop && !g->fading && g->time >= clip->duration - g->fade) {
    g->fading = true;
    adapt_choreo_set_weight(ctx, g->weight, 0, g->speed / g->fade);
  }
  float t = g->time < clip->duration ? g->time : clip->duration;
  adapt_sample_job job = {clip, ctx->skeleton, t, g->loop, true, ctx->scratch};
  adapt_sample_run(&job);
  for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = ctx->scratch[ctx->shadow->joints[k]];
  if (g->time >= clip->duration) {
    g->clip = -1;
    adapt_choreo_set_flag(ctx, "is_gesturing", 0);
    adapt_choreo_set_flag(ctx, "gesture_time", -1);
    adapt_choreo_raise(ctx, "done_animation");
  }
}

static bool gesture_busy(const void *state) { return ((const gesture *)state)->clip >= 0; }

const adapt_choreo_type adapt_gesture_type = {
  "gesture", ADAPT_GENERATOR, sizeof(gesture), gesture_commands, NULL, gesture_coverage, gesture_init, NULL, gesture_message,
  gesture_update, NULL, gesture_busy, false };
