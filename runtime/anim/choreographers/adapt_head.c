/*
** adapt_head.c -- the "head" node type; its contract is in adapt_head.h.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "anim/choreographers/adapt_head.h"
#include "core/adapt_analysis.h"

typedef struct head {
  bool active;
  adapt_head_move move;
  int repeats;
  float amplitude[3];   /* radians at amount 1, per move */
  float angle;          /* radians at the curve's peak for this movement */
  float time, duration;
  char weight[ADAPT_NAME_MAX];
} head;

static const char *const head_commands[] = {"move", "stop", NULL};
static const char *const MOVE_NAMES[] = {"nod", "shake", "tilt"};

static void head_coverage(const adapt_skeleton *s, const cJSON *params, adapt_joint_mask *m) {
  (void)params;
  for (int j = 0; j < s->joint_count; j++) if (s->parts[j] == ADAPT_PART_HEAD) m->covers[j] = 1;
}

static bool head_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  head *h = state;
  const float defaults[3] = {25, 35, 20};
  for (int i = 0; i < 3; i++) {
    double deg = defaults[i];
    adapt_param_number(s->params, MOVE_NAMES[i], &deg);
    if (!(deg >= 0 && deg <= 90)) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "head '%s': params.%s must be 0..90 degrees", s->node, MOVE_NAMES[i]);
      return false;
    }
    h->amplitude[i] = (float)deg * ADAPT_PI / 180;
  }
  adapt_param_name(s, "weight", "head", h->weight);
  return true;
}

static bool head_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  head *h = state;
  if (!strcmp(m->command, "stop")) {
    h->active = false;
    adapt_choreo_set_weight(ctx, h->weight, 0, 1000);
    adapt_choreo_set_flag(ctx, "is_moving_head", 0);
    adapt_choreo_set_flag(ctx, "head_time", -1);
    return true;
  }
  const char *kind;
  double amount, repeats, duration;
  if (!adapt_message_string(m, 0, &kind, err) || !adapt_message_number(m, 1, 0.5, &amount, err) ||
      !adapt_message_number(m, 2, 1, &repeats, err))
    return false;
  int move = -1;
  for (int i = 0; i < 3; i++) if (!strcmp(kind, MOVE_NAMES[i])) move = i;
  if (move < 0) { adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "head: no movement '%s' (nod, shake, tilt)", kind); return false; }
  if (!adapt_message_number(m, 3, adapt_head_duration((adapt_head_move)move, (int)repeats), &duration, err)) return false;
  if (!(amount >= 0 && amount <= 1) || !(repeats >= 1 && repeats <= 100) || !(duration > 0 && duration < 600)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "head: amount must be 0..1, repeats 1..100, duration 0..600 s");
    return false;
  }
  h->active = true;
  h->move = (adapt_head_move)move;
  h->repeats = (int)repeats;
  h->angle = (float)amount * h->amplitude[move];
  h->time = 0;
  h->duration = (float)duration;
  adapt_choreo_set_weight(ctx, h->weight, 1, 1000);
  adapt_choreo_set_flag(ctx, "is_moving_head", 1);
  adapt_choreo_set_flag(ctx, "head_time", 0);
  return true;
}

static void head_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  head *h = state;
  const adapt_joint_mask *sh = ctx->shadow;
  for (int k = 0; k < sh->covered_count; k++) out[k] = in[sh->joints[k]];
  if (!h->active) return;
  h->time += ctx->dt;
  float u = h->time / h->duration;
  float angle = h->angle * adapt_head_curve(h->move, h->repeats, u);
  adapt_choreo_set_flag(ctx, "head_time", h->time);
  if (u >= 1) {
    h->active = false;
    adapt_choreo_set_weight(ctx, h->weight, 0, 1000);
    adapt_choreo_set_flag(ctx, "is_moving_head", 0);
    adapt_choreo_set_flag(ctx, "head_time", -1);
    adapt_choreo_raise(ctx, "done_head");
    return;
  }
  if (sh->covered_count == 0) return;
  /* the model-space rotation of each joint's parent, then the angle spread
     over the joints about one model axis (right: +X turns +Z down; up;
     forward) */
  const adapt_skeleton *s = ctx->skeleton;
  adapt_xform model[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {s, in, model, NULL};
  adapt_l2m_run(&l2m);
  adapt_vec3 axis = h->move == ADAPT_HEAD_NOD ? adapt_v3(1, 0, 0) : h->move == ADAPT_HEAD_SHAKE ? adapt_v3(0, 1, 0) : adapt_v3(0, 0, 1);
  adapt_quat step = adapt_q_axis_angle(axis, angle / (float)sh->covered_count), turned = {0, 0, 0, 1};
  for (int k = 0; k < sh->covered_count; k++) {
    int j = sh->joints[k], p = s->parents[j];
    /* the parent as moved so far: turned (about the same axis) times its model rotation */
    adapt_quat parent = adapt_q_mul(turned, p >= 0 ? model[p].r : adapt_q_identity());
    turned = adapt_q_mul(step, turned);
    adapt_quat want = adapt_q_mul(turned, model[j].r);
    out[k].r = adapt_q_normalize(adapt_q_mul(adapt_q_conj(parent), want));
  }
}

static bool head_busy(const void *state) { return ((const head *)state)->active; }

const adapt_choreo_type adapt_head_type = {
  "head", ADAPT_TRANSFORMER, sizeof(head), head_commands, NULL, head_coverage, head_init, NULL, head_message,
  head_update, NULL, head_busy, false };
