/*
** adapt_jump.c -- the "jump" node type; its contract is in adapt_jump.h.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "anim/choreographers/adapt_jump.h"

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
  j->clip = adapt_param_clip(s, "clip", "jump");
  if (j->clip < 0) { adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "jump '%s': the model has no jump clip", s->node); return false; }
  adapt_param_name(s, "weight", "jump", j->weight);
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
  if (!j->active) { adapt_choreo_sample_shadow(ctx, j->clip, 0, false, out); return; }
  j->time += ctx->dt;
  /* the recorded clip's own travel is removed; the root flies to the target */
  adapt_choreo_sample_shadow(ctx, j->clip, j->time, false, out);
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
  "jump", ADAPT_GENERATOR, sizeof(jumping), jump_commands, NULL, NULL, jump_init, NULL, jump_message, jump_update, NULL, jump_busy, false };
