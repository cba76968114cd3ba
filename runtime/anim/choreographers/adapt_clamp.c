/*
** adapt_clamp.c -- the "clamp" filter (see the header).
*/
#include "anim/choreographers/adapt_clamp.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- clamp: swing/twist limits --------------------------------------------- */

typedef struct clamp_limit {
  int16_t joint;
  adapt_vec3 axis;     /* bone direction in the joint's rest frame */
  float swing, twist;  /* radians */
} clamp_limit;

typedef struct clamp_state {
  int count;
  clamp_limit limits[ADAPT_MAX_JOINTS];
} clamp_state;

static bool clamp_read(const adapt_choreo_setup *s, clamp_state *st, adapt_error *err) {
  const cJSON *limits = cJSON_GetObjectItemCaseSensitive(s->params, "limits");
  if (!cJSON_IsObject(limits)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "clamp '%s': params.limits must be an object {joint = {swing=, twist=}}", s->node);
    return false;
  }
  const cJSON *e;
  int n = 0;
  cJSON_ArrayForEach(e, limits) {
    int j = adapt_skeleton_find(s->skeleton, e->string);
    if (j < 0) {
      adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "clamp '%s': no joint named '%s'", s->node, e->string);
      return false;
    }
    double swing = 180, twist = 180;
    if (!cJSON_IsObject(e) || (!adapt_param_number(e, "swing", &swing) && !adapt_param_number(e, "twist", &twist))) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "clamp '%s': limit for '%s' needs swing and/or twist (degrees)", s->node, e->string);
      return false;
    }
    adapt_param_number(e, "swing", &swing);
    adapt_param_number(e, "twist", &twist);
    if (swing < 0 || twist < 0) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "clamp '%s': limits for '%s' must be >= 0", s->node, e->string);
      return false;
    }
    if (st && n < ADAPT_MAX_JOINTS) {
      clamp_limit *l = &st->limits[n];
      l->joint = (int16_t)j;
      l->swing = (float)(swing * ADAPT_PI / 180);
      l->twist = (float)(twist * ADAPT_PI / 180);
      /* the bone: towards the first child, else along the offset from the parent */
      adapt_vec3 axis = s->skeleton->rest[j].t;
      for (int c = j + 1; c < s->skeleton->joint_count; c++)
        if (s->skeleton->parents[c] == j) { axis = s->skeleton->rest[c].t; break; }
      if (adapt_v3_length(axis) < 1e-6f) axis = adapt_v3(0, 1, 0);
      l->axis = adapt_v3_normalize(axis);
    }
    n++;
  }
  if (st) st->count = n;
  return true;
}

static bool clamp_validate(const adapt_choreo_setup *s, adapt_error *err) { return clamp_read(s, NULL, err); }
static bool clamp_init(void *state, const adapt_choreo_setup *s, adapt_error *err) { return clamp_read(s, state, err); }

static void clamp_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  clamp_state *st = state;
  for (int i = 0; i < st->count; i++) {
    const clamp_limit *l = &st->limits[i];
    adapt_quat rest = ctx->skeleton->rest[l->joint].r;
    adapt_quat q = adapt_q_mul(adapt_q_conj(rest), out[l->joint].r); /* relative to rest */
    if (q.w < 0) q = adapt_q(-q.x, -q.y, -q.z, -q.w);
    /* twist: the rotation about the bone axis; swing: what is left */
    float d = q.x * l->axis.x + q.y * l->axis.y + q.z * l->axis.z;
    adapt_quat twist = adapt_q_normalize(adapt_q(l->axis.x * d, l->axis.y * d, l->axis.z * d, q.w));
    adapt_quat swing = adapt_q_mul(q, adapt_q_conj(twist));
    float ta = 2.0f * atan2f(fabsf(d), twist.w);
    if (ta > l->twist) twist = adapt_q_axis_angle(adapt_v3_scale(l->axis, d < 0 ? -1.0f : 1.0f), l->twist);
    if (swing.w < 0) swing = adapt_q(-swing.x, -swing.y, -swing.z, -swing.w);
    float sa = 2.0f * acosf(fminf(1.0f, swing.w));
    if (sa > l->swing) {
      adapt_vec3 axis = adapt_v3(swing.x, swing.y, swing.z);
      swing = adapt_q_axis_angle(axis, l->swing);
    }
    out[l->joint].r = adapt_q_normalize(adapt_q_mul(rest, adapt_q_mul(swing, twist)));
  }
}


const adapt_choreo_type adapt_clamp_type = {"clamp", ADAPT_FILTER, sizeof(clamp_state), NULL, clamp_validate, NULL, clamp_init, NULL, NULL, clamp_update, NULL, NULL, false };
