/*
** adapt_reach.c -- the "reach" node type; its contract is in adapt_reach.h.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "anim/choreographers/adapt_reach.h"

#define MAX_CHAIN 12

typedef struct reach {
  int count, chain[MAX_CHAIN], effector; /* chain top .. the hand */
  float limit[MAX_CHAIN], limit_cos[MAX_CHAIN]; /* radians from rest; the cosine of half of it */
  adapt_quat last[MAX_CHAIN];            /* last step's local rotations */
  adapt_quat solution[MAX_CHAIN];        /* last step's solve, where the arm is going (the speed limit between) */
  bool has_last, has_solution, has_target, reached, letting_go;
  float release;                         /* seconds left letting go */
  adapt_vec3 target;                     /* world */
  int iterations;
  float tolerance, relax, max_speed;
  char weight[ADAPT_NAME_MAX];
  char error_flag[ADAPT_NAME_MAX], reached_flag[ADAPT_NAME_MAX]; /* "reach_error", "reached" + params.suffix */
} reach;

static const char *const reach_commands[] = {"set_target", "set", NULL};

static float default_limit(const char *name) {
  if (strstr(name, "clavicle") || strstr(name, "Shoulder") || strstr(name, "shoulder") || strstr(name, "Collar")) return 25;
  if (strstr(name, "upper") || strstr(name, "Upper") || strstr(name, "Arm") || strstr(name, "arm")) {
    if (strstr(name, "fore") || strstr(name, "Fore") || strstr(name, "Lower") || strstr(name, "lower")) return 150;
    return 150;
  }
  if (strstr(name, "hand") || strstr(name, "Hand") || strstr(name, "wrist") || strstr(name, "Palm")) return 80;
  return 90;
}

static bool reach_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  reach *r = state;
  const adapt_skeleton *sk = s->skeleton;
  /* the hand: the shadow's deepest joint tagged hand with a covered child */
  int hand = -1;
  for (int k = 0; k < s->shadow->covered_count; k++) {
    int j = s->shadow->joints[k];
    adapt_part p = (adapt_part)sk->parts[j];
    if ((p == ADAPT_PART_HAND_L || p == ADAPT_PART_HAND_R) && (hand < 0 || adapt_skeleton_depth(sk, j) < adapt_skeleton_depth(sk, hand))) hand = j;
  }
  if (hand < 0) { adapt_error_set(err, ADAPT_ERR_INVALID, "reach '%s': the shadow has no joint tagged hand.l or hand.r", s->node); return false; }
  r->effector = -1;
  for (int j = hand + 1; j < sk->joint_count && r->effector < 0; j++)
    if (sk->parents[j] == hand) r->effector = j;
  int top = hand;
  if (r->effector < 0) { /* a hand with nothing below it (girl.glb's palms): it is the effector, the arm above it turns */
    r->effector = hand;
    top = sk->parents[hand];
  }
  int chain[MAX_CHAIN], n = 0;
  for (int j = top; j >= 0 && s->shadow->covers[j] && n < MAX_CHAIN; j = sk->parents[j]) chain[n++] = j;
  if (n == 0) { adapt_error_set(err, ADAPT_ERR_INVALID, "reach '%s': the hand '%s' has no child joint and no arm joint above it in the shadow", s->node, sk->names[hand]); return false; }
  r->count = n;
  for (int k = 0; k < n; k++) r->chain[k] = chain[n - 1 - k]; /* top first */
  const cJSON *limits = cJSON_GetObjectItemCaseSensitive(s->params, "limits");
  for (int k = 0; k < n; k++) {
    const cJSON *l = cJSON_GetObjectItemCaseSensitive(limits, sk->names[r->chain[k]]);
    r->limit[k] = (float)(cJSON_IsNumber(l) ? l->valuedouble : default_limit(sk->names[r->chain[k]])) * ADAPT_PI / 180.0f;
    r->limit_cos[k] = cosf(0.5f * fminf(r->limit[k], ADAPT_PI));
  }
  const cJSON *v;
  r->iterations = (v = cJSON_GetObjectItemCaseSensitive(s->params, "iterations")) && cJSON_IsNumber(v) ? (int)v->valuedouble : 100;
  r->tolerance = (v = cJSON_GetObjectItemCaseSensitive(s->params, "tolerance")) && cJSON_IsNumber(v) ? (float)v->valuedouble : 0.01f;
  r->relax = (v = cJSON_GetObjectItemCaseSensitive(s->params, "relax")) && cJSON_IsNumber(v) ? (float)v->valuedouble : 0.05f;
  r->max_speed = (v = cJSON_GetObjectItemCaseSensitive(s->params, "max_speed")) && cJSON_IsNumber(v) ? (float)v->valuedouble : 6.0f;
  const cJSON *w = cJSON_GetObjectItemCaseSensitive(s->params, "weight");
  snprintf(r->weight, sizeof r->weight, "%s", cJSON_IsString(w) ? w->valuestring : "reach");
  const char *suffix = adapt_param_string(s->params, "suffix");
  snprintf(r->error_flag, sizeof r->error_flag, "reach_error%s", suffix ? suffix : "");
  snprintf(r->reached_flag, sizeof r->reached_flag, "reached%s", suffix ? suffix : "");
  return true;
}

/* set(parameter, value): iterations, tolerance, relax or max_speed */
static bool reach_set(reach *r, const adapt_message *m, adapt_error *err) {
  if (m->argc != 2 || m->argv[0].type != ADAPT_VALUE_STRING || m->argv[1].type != ADAPT_VALUE_NUMBER || !isfinite(m->argv[1].as.number) ||
      m->argv[1].as.number < 0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "set: give the parameter and a number not below 0");
    return false;
  }
  const char *key = m->argv[0].as.string;
  double v = m->argv[1].as.number;
  if (!strcmp(key, "iterations")) r->iterations = v > 1000 ? 1000 : (int)v;
  else if (!strcmp(key, "tolerance")) r->tolerance = (float)v;
  else if (!strcmp(key, "relax")) r->relax = v > 1 ? 1.0f : (float)v;
  else if (!strcmp(key, "max_speed")) r->max_speed = (float)v;
  else { adapt_error_set(err, ADAPT_ERR_INVALID, "set: no reach parameter '%s' (iterations, tolerance, relax, max_speed)", key); return false; }
  return true;
}

static bool reach_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  reach *r = state;
  if (!strcmp(m->command, "set")) return reach_set(r, m, err);
  if (m->argc == 0 || m->argv[0].type == ADAPT_VALUE_NIL) {
    if (r->has_target) { r->letting_go = true; r->release = 1.0f; }
    r->has_solution = false;
    adapt_choreo_set_weight(ctx, r->weight, 0, 2.0f);
    return true;
  }
  if (m->argv[0].type != ADAPT_VALUE_VEC3) { adapt_error_set(err, ADAPT_ERR_INVALID, "set_target: give a point {x, y, z} or nothing"); return false; }
  r->target = m->argv[0].as.vec3;
  r->has_target = true;
  r->letting_go = false;
  r->reached = false;
  adapt_choreo_set_weight(ctx, r->weight, 1, 3.0f);
  return true;
}

/* model[] for the chain from index k down (the arm only: cheap). The chain
   runs parent to child, so each joint's parent is the one before it: kept
   in hand, not reloaded from the store just made. */
static void refresh(const adapt_skeleton *s, const adapt_xform *pose, adapt_xform *model, const reach *r, int from) {
  adapt_xform last = model[s->parents[r->chain[from]]];
  for (int k = from; k < r->count; k++) model[r->chain[k]] = last = adapt_xform_mul(last, pose[r->chain[k]]);
  model[r->effector] = adapt_xform_mul(last, pose[r->effector]);
}

/* Model space of the chain top's ancestors (root first): all the solve needs. */
static void ancestors(const adapt_skeleton *s, const adapt_xform *pose, adapt_xform *model, int joint) {
  int path[ADAPT_MAX_JOINTS], n = 0;
  for (int j = s->parents[joint]; j >= 0; j = s->parents[j]) path[n++] = j;
  adapt_xform last = s->root_xform; /* each the next one's parent */
  for (int k = n - 1; k >= 0; k--) {
    last = adapt_xform_mul(last, pose[path[k]]);
    model[path[k]] = last;
  }
}

static void reach_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  reach *r = state;
  const adapt_skeleton *s = ctx->skeleton;
  adapt_xform *pose = ctx->scratch;
  adapt_xform model[ADAPT_MAX_JOINTS];
  memcpy(pose, in, sizeof(adapt_xform) * (size_t)s->joint_count);
  if (!r->has_last) { for (int k = 0; k < r->count; k++) r->last[k] = in[r->chain[k]].r; r->has_last = true; }
  ancestors(s, pose, model, r->chain[0]); /* the chain's own model transforms when a solve needs them */
  adapt_quat solved[MAX_CHAIN];
  bool current = false; /* model[] holds the chain as pose has it */
  const adapt_xform root = {ctx->root_position, adapt_q_axis_angle(adapt_v3(0, 1, 0), ctx->heading)}; /* the character in the world */
  if (r->letting_go) { /* back to the animation, at the speed limit */
    for (int k = 0; k < r->count; k++) solved[k] = in[r->chain[k]].r;
    if ((r->release -= ctx->dt) <= 0) { r->has_target = false; r->letting_go = false; }
  } else if (r->has_target) {
    adapt_vec3 t = adapt_xform_point(adapt_xform_inverse(root), r->target);
    /* start from last step's solve: the speed limit keeps the arm short of
       it for a while, and solving again from the arm each step would redo
       what the last step did (from the arm the first time) */
    for (int k = 0; k < r->count; k++) pose[r->chain[k]].r = r->has_solution ? r->solution[k] : r->last[k];
    refresh(s, pose, model, r, 0);
    float previous = INFINITY;
    for (int it = 0; it < r->iterations; it++) {
      float e = adapt_v3_length(adapt_v3_sub(model[r->effector].t, t));
      if (e < r->tolerance * 0.5f) break;
      /* passes that no longer get closer (a target out of reach: the arm is
         as straight toward it as its limits allow) stop; the next step
         carries on from here */
      if (previous - e < 1e-4f) break;
      previous = e;
      /* from the hand up: turning joint k moves only what hangs below it, so
         the joints above keep their model transforms and the effector is
         carried along by each turn; one refresh per pass resyncs the rest */
      adapt_vec3 eff = model[r->effector].t;
      for (int k = r->count - 1; k >= 0; k--) {
        int j = r->chain[k];
        adapt_quat parent_r = model[s->parents[j]].r;
        /* relax toward the animated posture */
        pose[j].r = adapt_q_nlerp(pose[j].r, in[j].r, r->relax);
        adapt_quat relaxed = adapt_q_mul(parent_r, pose[j].r);
        eff = adapt_v3_add(model[j].t, adapt_q_rotate(adapt_q_mul(relaxed, adapt_q_conj(model[j].r)), adapt_v3_sub(eff, model[j].t)));
        adapt_vec3 to_eff = adapt_v3_sub(eff, model[j].t), to_tgt = adapt_v3_sub(t, model[j].t);
        float le = adapt_v3_length(to_eff), lt = adapt_v3_length(to_tgt);
        if (le < 1e-5f || lt < 1e-5f) { model[j].r = relaxed; continue; }
        /* the shortest arc from the effector's direction to the target's
           (adapt_q_from_to, with the lengths already in hand) */
        adapt_vec3 a = adapt_v3_scale(to_eff, 1.0f / le), b = adapt_v3_scale(to_tgt, 1.0f / lt);
        float d = adapt_v3_dot(a, b);
        adapt_quat turn;
        if (d < -0.999999f) turn = adapt_q_from_to(to_eff, to_tgt);
        else { adapt_vec3 c = adapt_v3_cross(a, b); turn = adapt_q_normalize(adapt_q(c.x, c.y, c.z, 1.0f + d)); }
        adapt_quat local = adapt_q_normalize(adapt_q_mul(adapt_q_conj(parent_r), adapt_q_mul(turn, relaxed)));
        /* the joint's limit: no further than limit[k] from rest (within it
           when the rotations' dot is above the half-limit's cosine: no arc
           cosine then) */
        bool held = false;
        if (fabsf(adapt_q_dot(local, s->rest[j].r)) < r->limit_cos[k]) {
          float ang = adapt_q_angle(local, s->rest[j].r);
          if (ang > r->limit[k]) { local = adapt_q_slerp(s->rest[j].r, local, r->limit[k] / ang); held = true; }
        }
        pose[j].r = local;
        if (held) { /* the effector turned as far as the limit let the joint go */
          adapt_quat turned = adapt_q_mul(parent_r, local);
          eff = adapt_v3_add(model[j].t, adapt_q_rotate(adapt_q_mul(turned, adapt_q_conj(relaxed)), to_eff));
        } else { /* the whole turn: the effector on the line to the target, as far out as it was */
          eff = adapt_v3_add(model[j].t, adapt_v3_scale(b, le));
        }
        /* (model[j] itself waits for the pass's refresh: nothing above the
           joint reads it) */
      }
      refresh(s, pose, model, r, 0);
    }
    for (int k = 0; k < r->count; k++) solved[k] = r->solution[k] = pose[r->chain[k]].r;
    r->has_solution = true;
    current = true; /* each pass ends with a refresh, and the first starts after one */
  } else {
    for (int k = 0; k < r->count; k++) solved[k] = in[r->chain[k]].r;
  }
  /* the speed limit, from last step's arm */
  float step = r->max_speed * ctx->dt, step_cos = cosf(0.5f * fminf(step, ADAPT_PI));
  for (int k = 0; k < r->count; k++) {
    adapt_quat q = solved[k];
    if (fabsf(adapt_q_dot(r->last[k], solved[k])) < step_cos) { /* (further than a step: only then the arc cosine) */
      float ang = adapt_q_angle(r->last[k], solved[k]);
      if (ang > step) { q = adapt_q_slerp(r->last[k], solved[k], step / ang); current = false; }
    }
    r->last[k] = q;
    pose[r->chain[k]].r = q;
  }
  if (r->has_target && !r->letting_go) {
    if (!current) refresh(s, pose, model, r, 0); /* the speed limit held the arm back: where it is */
    float e = adapt_v3_length(adapt_v3_sub(adapt_xform_point(root, model[r->effector].t), r->target));
    adapt_choreo_set_flag(ctx, r->error_flag, e);
    bool now = e <= r->tolerance;
    adapt_choreo_set_flag(ctx, r->reached_flag, now ? 1.0f : 0.0f);
    if (now && !r->reached) adapt_choreo_raise(ctx, "reached");
    r->reached = r->reached || now;
  }
  for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = pose[ctx->shadow->joints[k]];
}

static bool reach_busy(const void *state) { return ((const reach *)state)->has_target; }

const adapt_choreo_type adapt_reach_type = {
  "reach", ADAPT_TRANSFORMER, sizeof(reach), reach_commands, NULL, NULL, reach_init, NULL, reach_message, reach_update, NULL, reach_busy, false };
