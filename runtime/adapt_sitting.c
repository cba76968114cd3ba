/*
** adapt_sitting.c -- the "sitting" and "jump" generators (full body).
**
** sitting: a state machine standing -> sitting_down -> sitting -> standing_up
** -> standing over the clips params.down / .idle / .up (default sit_down,
** sit_idle, stand_up), raising done_sitting and done_standing. While it is
** not standing it takes the lower body from locomotion: it raises its own
** weight (params.weight, default "sitting") and lowers params.replaces
** (default "locomotion"), and gives them back once standing. The clips keep
** the feet where they stand (leg IK in the clip), which is what removes the
** foot slide of the stand-to-sit blend: both ends of every fade are poses
** with the same planted feet. Publishes is_sitting (from sit_down until
** fully standing again) and is_seated (while fully seated).
**
** jump: jump(target) plays params.clip (default "jump") over the body with
** the root travelling on the clip's flight phase toward target (a point), so
** it lands there whatever the distance (the recorded clip flies 1.2 m); it
** supersedes locomotion by raising its weight (params.weight, default "jump")
** for the clip's duration, and raises done_jumping on landing.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "adapt_choreo.h"

typedef enum { STANDING, SITTING_DOWN, SITTING, STANDING_UP } sit_state;

typedef struct sitting {
  sit_state state;
  int down, idle, up;
  float time;
  char weight[ADAPT_NAME_MAX], replaces[ADAPT_NAME_MAX];
} sitting;

static const char *const sit_commands[] = {"sit_down", "stand_up", NULL};

static int clip_param(const adapt_choreo_setup *s, const char *key, const char *fallback) {
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(s->params, key);
  return adapt_model_find_clip_index(s->model, cJSON_IsString(v) ? v->valuestring : fallback);
}

static void name_param(const adapt_choreo_setup *s, const char *key, const char *fallback, char *out) {
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(s->params, key);
  snprintf(out, ADAPT_NAME_MAX, "%s", cJSON_IsString(v) ? v->valuestring : fallback);
}

static bool sit_validate(const adapt_choreo_setup *s, adapt_error *err) {
  if (clip_param(s, "down", "sit_down") < 0 || clip_param(s, "idle", "sit_idle") < 0 || clip_param(s, "up", "stand_up") < 0) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "sitting '%s': the model lacks its clips (params down, idle, up; default sit_down, sit_idle, stand_up)", s->node);
    return false;
  }
  return true;
}

static bool sit_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  sitting *st = state;
  if (!sit_validate(s, err)) return false;
  st->down = clip_param(s, "down", "sit_down");
  st->idle = clip_param(s, "idle", "sit_idle");
  st->up = clip_param(s, "up", "stand_up");
  name_param(s, "weight", "sitting", st->weight);
  name_param(s, "replaces", "locomotion", st->replaces);
  return true;
}

static bool sit_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  sitting *st = state;
  if (!strcmp(m->command, "sit_down")) {
    if (st->state == SITTING || st->state == SITTING_DOWN) return true;
    st->state = SITTING_DOWN;
    st->time = 0;
    adapt_choreo_set_weight(ctx, st->weight, 1, 4.0f);
    adapt_choreo_set_weight(ctx, st->replaces, 0, 4.0f);
    adapt_choreo_set_flag(ctx, "is_sitting", 1);
    return true;
  }
  if (!strcmp(m->command, "stand_up")) {
    if (st->state == STANDING || st->state == STANDING_UP) return true;
    st->state = STANDING_UP;
    adapt_choreo_set_flag(ctx, "is_seated", 0);
    st->time = 0;
    return true;
  }
  adapt_error_set(err, ADAPT_ERR_INVALID, "sitting: unknown command '%s'", m->command);
  return false;
}

static void sample_into(adapt_choreo_context *ctx, int clip, float t, bool loop, adapt_xform *out) {
  adapt_sample_job job = {ctx->model->clips[clip], ctx->skeleton, t, loop, true, ctx->scratch};
  adapt_sample_run(&job);
  for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = ctx->scratch[ctx->shadow->joints[k]];
}

static void sit_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  sitting *st = state;
  st->time += ctx->dt;
  switch (st->state) {
    case STANDING:
      sample_into(ctx, st->up, ctx->model->clips[st->up]->duration, false, out); /* the standing end pose */
      break;
    case SITTING_DOWN:
      sample_into(ctx, st->down, st->time, false, out);
      if (st->time >= ctx->model->clips[st->down]->duration) { st->state = SITTING; st->time = 0; adapt_choreo_set_flag(ctx, "is_seated", 1); adapt_choreo_raise(ctx, "done_sitting"); }
      break;
    case SITTING:
      sample_into(ctx, st->idle, st->time, true, out);
      break;
    case STANDING_UP:
      sample_into(ctx, st->up, st->time, false, out);
      if (st->time >= ctx->model->clips[st->up]->duration) {
        st->state = STANDING;
        adapt_choreo_set_weight(ctx, st->weight, 0, 4.0f);
        adapt_choreo_set_weight(ctx, st->replaces, 1, 4.0f);
        adapt_choreo_set_flag(ctx, "is_sitting", 0);
        adapt_choreo_raise(ctx, "done_standing");
      }
      break;
  }
}

static bool sit_busy(const void *state) { return ((const sitting *)state)->state != STANDING; }

const adapt_choreo_type adapt_sitting_type = {
  "sitting", ADAPT_GENERATOR, sizeof(sitting), sit_commands, sit_validate, NULL, sit_init, NULL, sit_message, sit_update, NULL, sit_busy,
};

/* ---- jump ------------------------------------------------------------------- */

typedef struct jumping {
  int clip;
  bool active;
  float time, take_off, landing; /* seconds into the clip */
  adapt_vec3 start, target;      /* world */
  float done_u;                  /* fraction of the travel already applied */
  char weight[ADAPT_NAME_MAX];
} jumping;

static const char *const jump_commands[] = {"jump", NULL};

static bool jump_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  jumping *j = state;
  j->clip = clip_param(s, "clip", "jump");
  if (j->clip < 0) { adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "jump '%s': the model has no jump clip", s->node); return false; }
  name_param(s, "weight", "jump", j->weight);
  /* the flight: from where the feet leave the ground to where they touch it
     again (the clip analysis's contact end and start) */
  const adapt_clip_analysis *a = &s->model->analysis[j->clip];
  float d = s->model->clips[j->clip]->duration;
  j->take_off = 0.30f * d;
  j->landing = 0.72f * d;
  if (a->has_contact[0] && a->contact_start[0] > 0.1f) j->landing = a->contact_start[0] * d;
  return true;
}

static bool jump_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  jumping *j = state;
  if (m->argc < 1 || m->argv[0].type != ADAPT_VALUE_VEC3) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "jump: give the point to land on, {x, y, z}");
    return false;
  }
  j->active = true;
  j->time = 0;
  j->done_u = 0;
  j->start = ctx->root_position;
  j->target = m->argv[0].as.vec3;
  adapt_choreo_set_weight(ctx, j->weight, 1, 8.0f);
  return true;
}

static void jump_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  jumping *j = state;
  const adapt_clip *clip = ctx->model->clips[j->clip];
  if (!j->active) { sample_into(ctx, j->clip, 0, false, out); return; }
  j->time += ctx->dt;
  /* the recorded clip's own travel is removed; the root flies to the target */
  sample_into(ctx, j->clip, j->time, false, out);
  for (int k = 0; k < ctx->shadow->covered_count; k++)
    if (ctx->shadow->joints[k] == clip->root_joint) { out[k].t.x = clip->root_start.x; out[k].t.z = clip->root_start.z; }
  float u = (j->time - j->take_off) / (j->landing - j->take_off);
  u = u < 0 ? 0 : u > 1 ? 1 : u;
  if (u > j->done_u) {
    adapt_vec3 travel = adapt_v3_sub(j->target, j->start);
    travel.y = 0;
    adapt_vec3 step = adapt_v3_scale(travel, u - j->done_u);
    /* world -> the skeleton root's frame (the world applies heading and root matrix back) */
    step = adapt_q_rotate(adapt_q_axis_angle(adapt_v3(0, 1, 0), -ctx->heading), step);
    step = adapt_skeleton_model_to_root(ctx->skeleton, step);
    ctx->root_delta = step;
    ctx->has_root_delta = true;
    j->done_u = u;
  }
  if (j->time >= clip->duration) {
    j->active = false;
    adapt_choreo_set_weight(ctx, j->weight, 0, 4.0f);
    adapt_choreo_raise(ctx, "done_jumping");
  }
}

static bool jump_busy(const void *state) { return ((const jumping *)state)->active; }

const adapt_choreo_type adapt_jump_type = {
  "jump", ADAPT_GENERATOR, sizeof(jumping), jump_commands, NULL, NULL, jump_init, NULL, jump_message, jump_update, NULL, jump_busy,
};
