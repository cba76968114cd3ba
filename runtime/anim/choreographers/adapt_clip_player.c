/*
** adapt_clip_player.c -- the "clip_player" generator (see the header).
*/
#include "anim/choreographers/adapt_clip_player.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/adapt_clip.h"
/* ---- clip_player ------------------------------------------------------------ */

typedef struct clip_player {
  int clip;            /* -1: holds its last pose */
  float time, speed;
  bool loop, finished;
} clip_player;

static const char *const clip_player_commands[] = {"play", "stop", "set_speed", NULL};

static bool clip_player_validate(const adapt_choreo_setup *s, adapt_error *err) {
  const char *clip = adapt_param_string(s->params, "clip");
  if (clip && s->model && !adapt_model_find_clip(s->model, clip)) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "clip_player '%s': the model has no clip named '%s'", s->node, clip);
    return false;
  }
  return true;
}

static bool clip_player_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  (void)err;
  clip_player *p = state;
  p->clip = -1;
  p->speed = 1.0f;
  p->loop = true;
  const char *clip = adapt_param_string(s->params, "clip");
  const cJSON *loop = cJSON_GetObjectItemCaseSensitive(s->params, "loop");
  if (cJSON_IsBool(loop)) p->loop = cJSON_IsTrue(loop);
  if (clip && s->model) p->clip = adapt_model_find_clip_index(s->model, clip);
  return true;
}

static bool clip_player_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  clip_player *p = state;
  if (strcmp(m->command, "play") == 0) {
    int k;
    bool loop;
    float speed;
    if (!adapt_message_play(m, ctx->model, &k, &loop, &speed, err)) return false;
    p->clip = k;
    p->loop = loop;
    p->speed = speed;
    p->time = speed < 0 ? ctx->model->clips[k]->duration : 0.0f;
    p->finished = false;
    return true;
  }
  if (strcmp(m->command, "stop") == 0) { p->clip = -1; return true; }
  if (strcmp(m->command, "set_speed") == 0) {
    double speed;
    if (!adapt_message_number(m, 0, 1, &speed, err)) return false;
    p->speed = (float)speed;
    return true;
  }
  adapt_error_set(err, ADAPT_ERR_INVALID, "clip_player: unknown command '%s'", m->command);
  return false;
}

static void clip_player_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  clip_player *p = state;
  const adapt_joint_mask *mask = ctx->shadow;
  if (p->clip < 0) return; /* holds its last pose (the rest pose before the first play) */
  const adapt_clip *clip = ctx->model->clips[p->clip];
  float t0 = p->time, t1 = t0 + ctx->dt * p->speed;
  if (!p->loop) {
    if (t1 >= clip->duration || t1 <= 0) {
      t1 = t1 <= 0 ? 0 : clip->duration;
      if (!p->finished) { p->finished = true; adapt_choreo_raise(ctx, "done_animation"); }
    }
  }
  int root = clip->root_joint;
  if (root >= 0 && mask->covers[root] && t1 != t0) {
    ctx->root_delta = t1 > t0 ? adapt_clip_root_delta(clip, t0, t1, p->loop)
                              : adapt_v3_scale(adapt_clip_root_delta(clip, t1, t0, p->loop), -1.0f);
    ctx->has_root_delta = true;
  }
  p->time = t1;
  adapt_sample_job job = {clip, ctx->skeleton, t1, p->loop, true, ctx->scratch};
  adapt_sample_run(&job);
  for (int k = 0; k < mask->covered_count; k++) out[k] = ctx->scratch[mask->joints[k]];
}


const adapt_choreo_type adapt_clip_player_type = {"clip_player", ADAPT_GENERATOR, sizeof(clip_player), clip_player_commands, clip_player_validate, NULL,
                                                   clip_player_init, NULL, clip_player_message, clip_player_update, NULL, NULL, false };
