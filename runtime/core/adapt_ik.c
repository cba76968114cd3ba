/*
** adapt_ik.c -- two-bone IK.
*/
#include "core/adapt_ik.h"

#include <math.h>

bool adapt_two_bone_validate(const adapt_two_bone_job *j) {
  if (!j || !j->skeleton || !j->local || !j->model) return false;
  const adapt_skeleton *s = j->skeleton;
  return j->end > 0 && j->end < s->joint_count && s->parents[j->end] == j->middle && j->middle >= 0 && s->parents[j->middle] == j->top &&
         j->top >= 0;
}

/* Recomputes model space for joint and its descendants: in depth-first order
** they follow it, up to the first joint whose parent comes before it. */
static void refresh_below(const adapt_skeleton *s, adapt_xform *local, adapt_xform *model, int joint) {
  model[joint] = adapt_xform_mul(model[s->parents[joint]], local[joint]);
  for (int i = joint + 1; i < s->joint_count && s->parents[i] >= joint; i++) model[i] = adapt_xform_mul(model[s->parents[i]], local[i]);
}

/* atan2 of the cross and dot products: as exact for small angles as for
** large ones (acos of the dot loses half the digits near 0, which a second
** pass that starts nearly there would turn into noise). */
static float angle_between(adapt_vec3 u, adapt_vec3 v) {
  return atan2f(adapt_v3_length(adapt_v3_cross(u, v)), adapt_v3_dot(u, v));
}

/*
** The classic two-joint solution: with the chain a-b-c and target t, the
** interior angles at a and b are set by the law of cosines for the clamped
** distance |t - a|, both rotations about the normal of the plane the chain
** bends in, then the chain swings about a so c points at t. Rotations are
** applied in each joint's own frame.
*/
static float two_bone_pass(const adapt_two_bone_job *j);

/* The swing about a is worked out from the chain before it bends, so one
** pass can leave a few millimetres; a second pass, from nearly there, takes
** the rest (it runs only when the first left more than a millimetre of a
** reachable target). */
float adapt_two_bone_run(const adapt_two_bone_job *j) {
  if (!adapt_two_bone_validate(j)) return INFINITY;
  float left = two_bone_pass(j);
  if (left > 1e-3f) left = two_bone_pass(j);
  return left;
}

static float two_bone_pass(const adapt_two_bone_job *j) {
  const adapt_skeleton *s = j->skeleton;
  adapt_xform *L = j->local, *M = j->model;
  adapt_vec3 a = M[j->top].t, b = M[j->middle].t, c = M[j->end].t, t = j->target;
  adapt_quat end_rot = M[j->end].r, a_gr = M[j->top].r, b_gr = M[j->middle].r;
  float lab = adapt_v3_length(adapt_v3_sub(b, a)), lcb = adapt_v3_length(adapt_v3_sub(c, b));
  if (lab < 1e-5f || lcb < 1e-5f) return adapt_v3_length(adapt_v3_sub(c, t));
  float keep = j->soften > 0 ? j->soften : 0.999f;
  float lat = adapt_v3_length(adapt_v3_sub(t, a));
  float lo = fabsf(lab - lcb) + 1e-4f, hi = keep * (lab + lcb);
  lat = lat < lo ? lo : lat > hi ? hi : lat;
  float ac_ab_0 = angle_between(adapt_v3_sub(c, a), adapt_v3_sub(b, a));
  float ba_bc_0 = angle_between(adapt_v3_sub(a, b), adapt_v3_sub(c, b));
  float ac_at_0 = angle_between(adapt_v3_sub(c, a), adapt_v3_sub(t, a));
  float x = (lcb * lcb - lab * lab - lat * lat) / (-2 * lab * lat), y = (lat * lat - lab * lab - lcb * lcb) / (-2 * lab * lcb);
  float ac_ab_1 = acosf(x > 1 ? 1 : x < -1 ? -1 : x), ba_bc_1 = acosf(y > 1 ? 1 : y < -1 ? -1 : y);
  adapt_vec3 axis0 = adapt_v3_cross(adapt_v3_sub(c, a), adapt_v3_sub(b, a));
  if (adapt_v3_length(axis0) < 1e-6f) axis0 = adapt_q_rotate(b_gr, adapt_v3(1, 0, 0)); /* straight: bend about the middle's x */
  axis0 = adapt_v3_normalize(axis0);
  adapt_vec3 axis1 = adapt_v3_cross(adapt_v3_sub(c, a), adapt_v3_sub(t, a));
  adapt_quat r2 = adapt_q_identity();
  if (adapt_v3_length(axis1) > 1e-7f) r2 = adapt_q_axis_angle(adapt_q_rotate(adapt_q_conj(a_gr), adapt_v3_normalize(axis1)), ac_at_0);
  adapt_quat r0 = adapt_q_axis_angle(adapt_q_rotate(adapt_q_conj(a_gr), axis0), ac_ab_1 - ac_ab_0);
  adapt_quat r1 = adapt_q_axis_angle(adapt_q_rotate(adapt_q_conj(b_gr), axis0), ba_bc_1 - ba_bc_0);
  L[j->top].r = adapt_q_normalize(adapt_q_mul(L[j->top].r, adapt_q_mul(r0, r2)));
  L[j->middle].r = adapt_q_normalize(adapt_q_mul(L[j->middle].r, r1));
  refresh_below(s, L, M, j->top);
  /* the end keeps its model orientation */
  L[j->end].r = adapt_q_normalize(adapt_q_mul(adapt_q_conj(M[j->middle].r), end_rot));
  refresh_below(s, L, M, j->end);
  return adapt_v3_length(adapt_v3_sub(M[j->end].t, t));
}
