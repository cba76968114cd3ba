/*
** adapt_foot_ik.c -- the "foot_ik" node type; its contract is in adapt_foot_ik.h.
*/
#include <math.h>

#include "anim/choreographers/adapt_foot_ik.h"
#include "core/adapt_ik.h"

typedef struct foot_ik {
  int foot[2], knee[2], hip[2], pelvis;
  float offset;      /* smoothed pelvis offset */
  bool started;
} foot_ik;

static bool fik_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  foot_ik *f = state;
  f->foot[0] = f->foot[1] = -1;
  for (int j = 0; j < s->skeleton->joint_count; j++) {
    if (s->skeleton->parts[j] == ADAPT_PART_FOOT_L && f->foot[0] < 0) f->foot[0] = j;
    if (s->skeleton->parts[j] == ADAPT_PART_FOOT_R && f->foot[1] < 0) f->foot[1] = j;
  }
  for (int k = 0; k < 2; k++) {
    if (f->foot[k] < 0 || (f->knee[k] = s->skeleton->parents[f->foot[k]]) < 0 || (f->hip[k] = s->skeleton->parents[f->knee[k]]) < 0) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "foot_ik '%s': the skeleton needs joints tagged foot.l and foot.r, each two joints below a hip", s->node);
      return false;
    }
  }
  f->pelvis = 0;
  return true;
}

static void fik_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  foot_ik *f = state;
  float probe;
  if (!ctx->ground || !ctx->ground(ctx->ground_ud, ctx->root_position.x, ctx->root_position.z, ctx->root_position.y, &probe)) return; /* no environment */
  const adapt_skeleton *s = ctx->skeleton;
  adapt_xform *model = ctx->scratch;
  adapt_l2m_job l2m = {s, out, model, NULL};
  adapt_l2m_run(&l2m);
  adapt_xform root = {ctx->root_position, adapt_q_axis_angle(adapt_v3(0, 1, 0), ctx->heading)};
  float floor_y;
  if (!ctx->ground(ctx->ground_ud, root.t.x, root.t.z, root.t.y, &floor_y)) floor_y = root.t.y;
  float delta[2] = {0, 0};
  bool ok = true;
  for (int k = 0; k < 2; k++) {
    adapt_vec3 w = adapt_xform_point(root, model[f->foot[k]].t);
    float g;
    if (!ctx->ground(ctx->ground_ud, w.x, w.z, w.y, &g)) { ok = false; continue; }
    delta[k] = g - root.t.y; /* the animation assumed the floor at the root's height */
  }
  float want = fminf(delta[0], delta[1]);
  float k = f->started ? 1.0f - expf(-ctx->dt / 0.03f) : 1.0f; /* smooth the pelvis a little (30 ms) */
  f->offset += (want - f->offset) * k;
  f->started = true;
  /* pelvis down (or up) by the lower foot's offset, then each leg to its ground */
  adapt_quat inv_root = adapt_q_conj(root.r);
  out[f->pelvis].t = adapt_v3_add(out[f->pelvis].t, adapt_skeleton_model_to_root(s, adapt_q_rotate(inv_root, adapt_v3(0, f->offset, 0))));
  adapt_l2m_run(&l2m);
  for (int q = 0; q < 2; q++) {
    adapt_vec3 target = adapt_v3_add(model[f->foot[q]].t, adapt_q_rotate(inv_root, adapt_v3(0, delta[q] - f->offset, 0)));
    adapt_two_bone_job job = {s, out, model, f->hip[q], f->knee[q], f->foot[q], target, 0};
    adapt_two_bone_run(&job);
  }
  adapt_choreo_set_flag(ctx, "feet_grounded", ok ? 1.0f : 0.0f);
}

const adapt_choreo_type adapt_foot_ik_type = {
  "foot_ik", ADAPT_FILTER, sizeof(foot_ik), NULL, NULL, NULL, fik_init, NULL, NULL, fik_update, NULL, NULL,
};
