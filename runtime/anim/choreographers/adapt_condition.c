/*
** adapt_condition.c -- the "condition" filter (see the header).
*/
#include "anim/choreographers/adapt_condition.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- condition ------------------------------------------------------------ */

typedef struct condition_state {
  int joint, from;        /* from = -1: the model origin */
  float above, below;     /* NAN when unused */
  char flag[ADAPT_NAME_MAX], event[ADAPT_NAME_MAX];
  bool was_true;
} condition_state;

static bool condition_read(const adapt_choreo_setup *s, condition_state *st, adapt_error *err) {
  condition_state tmp;
  if (!st) st = &tmp;
  memset(st, 0, sizeof *st);
  const char *joint = adapt_param_string(s->params, "joint"), *from = adapt_param_string(s->params, "from");
  const char *flag = adapt_param_string(s->params, "flag"), *event = adapt_param_string(s->params, "event");
  st->joint = joint ? adapt_skeleton_find(s->skeleton, joint) : -1;
  if (st->joint < 0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "condition '%s': params.joint must name a joint (got '%s')", s->node, joint ? joint : "nothing");
    return false;
  }
  st->from = from ? adapt_skeleton_find(s->skeleton, from) : -1;
  if (from && st->from < 0) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "condition '%s': no joint named '%s'", s->node, from);
    return false;
  }
  double v;
  st->above = adapt_param_number(s->params, "above", &v) ? (float)v : NAN;
  st->below = adapt_param_number(s->params, "below", &v) ? (float)v : NAN;
  if (isnan(st->above) && isnan(st->below)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "condition '%s': give params.above or params.below (metres)", s->node);
    return false;
  }
  if (!flag && !event) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "condition '%s': give params.flag and/or params.event to publish", s->node);
    return false;
  }
  snprintf(st->flag, sizeof st->flag, "%s", flag ? flag : "");
  snprintf(st->event, sizeof st->event, "%s", event ? event : "");
  return true;
}

static bool condition_validate(const adapt_choreo_setup *s, adapt_error *err) { return condition_read(s, NULL, err); }
static bool condition_init(void *state, const adapt_choreo_setup *s, adapt_error *err) { return condition_read(s, state, err); }

static void condition_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)out;
  condition_state *st = state;
  adapt_l2m_job job = {ctx->skeleton, in, ctx->scratch, NULL};
  adapt_l2m_run(&job);
  adapt_vec3 a = ctx->scratch[st->joint].t, b = st->from >= 0 ? ctx->scratch[st->from].t : adapt_v3(0, 0, 0);
  float d = adapt_v3_length(adapt_v3_sub(a, b));
  bool now = (isnan(st->above) || d > st->above) && (isnan(st->below) || d < st->below);
  if (st->flag[0]) adapt_choreo_set_flag(ctx, st->flag, now ? 1.0f : 0.0f);
  if (now && !st->was_true && st->event[0]) adapt_choreo_raise(ctx, st->event);
  st->was_true = now;
}


const adapt_choreo_type adapt_condition_type = {"condition", ADAPT_FILTER, sizeof(condition_state), NULL, condition_validate, NULL, condition_init, NULL,
                                               NULL, condition_update, NULL, NULL, false };
