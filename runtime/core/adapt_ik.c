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

/*
** The classic two-joint solution, in one pass and without trigonometry:
** with the chain a-b-c and target t, the middle joint bends about the normal
** of the plane the chain bends in until |c - a| is the clamped distance
** |t - a| (the law of cosines gives the interior angle at b it needs), then
** the top joint swings the bent chain about a, by the shortest arc from
** c - a to t - a, so c lands on t. Each angle is carried as its cosine and
** sine, taken from dot and cross products (exact near 0 and near pi alike);
** a rotation by the difference of two angles comes from the difference
** formulas and the half-angle ones. Rotations are applied in each joint's
** own frame; the end keeps its model orientation.
*/

/* The quaternion turning by an angle whose cosine and sine are c and s
** about the unit axis. */
static adapt_quat turn_about(adapt_vec3 axis, float c, float s) {
  float ch2 = (1.0f + c) * 0.5f, ch = ch2 > 0 ? sqrtf(ch2) : 0.0f, sh;
  if (ch > 1e-3f) sh = s / (2.0f * ch); /* exact for small turns */
  else { float sh2 = (1.0f - c) * 0.5f; sh = (s < 0 ? -1.0f : 1.0f) * (sh2 > 0 ? sqrtf(sh2) : 0.0f); }
  return adapt_q_normalize(adapt_q(axis.x * sh, axis.y * sh, axis.z * sh, ch));
}

static float two_bone_pass(const adapt_two_bone_job *j);

/* One pass leaves float rounding; a second runs only when the first left
** more than a millimetre (a chain whose joints do not rotate as assumed). */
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
  adapt_vec3 ba = adapt_v3_sub(a, b), bc = adapt_v3_sub(c, b);
  float lab = adapt_v3_length(ba), lcb = adapt_v3_length(bc);
  if (lab < 1e-5f || lcb < 1e-5f) return adapt_v3_length(adapt_v3_sub(c, t));
  float keep = j->soften > 0 ? j->soften : 0.999f;
  float lat = adapt_v3_length(adapt_v3_sub(t, a));
  float lo = fabsf(lab - lcb) + 1e-4f, hi = keep * (lab + lcb);
  lat = lat < lo ? lo : lat > hi ? hi : lat;
  /* the interior angle at b now (cos0, sin0) and the one it needs (cos1, sin1) */
  float inv = 1.0f / (lab * lcb);
  adapt_vec3 n = adapt_v3_cross(adapt_v3_sub(c, a), adapt_v3_sub(b, a)); /* the bend plane's normal */
  float cos0 = adapt_v3_dot(ba, bc) * inv, sin0 = adapt_v3_length(adapt_v3_cross(ba, bc)) * inv;
  float cos1 = (lab * lab + lcb * lcb - lat * lat) * 0.5f * inv;
  cos1 = cos1 > 1 ? 1 : cos1 < -1 ? -1 : cos1;
  float sin1 = sqrtf(fmaxf(0.0f, 1.0f - cos1 * cos1));
  float nl = adapt_v3_length(n);
  adapt_vec3 axis = nl >= 1e-6f ? adapt_v3_scale(n, 1.0f / nl) : adapt_v3_normalize(adapt_q_axis_x(b_gr)); /* straight: about the middle's x */
  /* the middle opens by angle1 - angle0 about the normal (model space) */
  adapt_quat bend = turn_about(axis, cos1 * cos0 + sin1 * sin0, sin1 * cos0 - cos1 * sin0);
  adapt_vec3 c1 = adapt_v3_add(b, adapt_q_rotate(bend, bc));
  /* then the whole chain swings about a onto the target */
  adapt_quat swing = adapt_q_from_to(adapt_v3_sub(c1, a), adapt_v3_sub(t, a));
  L[j->middle].r = adapt_q_normalize(adapt_q_mul(L[j->middle].r, adapt_q_mul(adapt_q_conj(b_gr), adapt_q_mul(bend, b_gr))));
  L[j->top].r = adapt_q_normalize(adapt_q_mul(L[j->top].r, adapt_q_mul(adapt_q_conj(a_gr), adapt_q_mul(swing, a_gr))));
  /* the end keeps its model orientation: its new local from the middle's new model rotation */
  int parent = s->parents[j->top];
  adapt_quat top_r = adapt_q_mul(parent >= 0 ? M[parent].r : adapt_q_identity(), L[j->top].r);
  adapt_quat mid_r = adapt_q_mul(top_r, L[j->middle].r);
  L[j->end].r = adapt_q_normalize(adapt_q_mul(adapt_q_conj(mid_r), end_rot));
  refresh_below(s, L, M, j->top);
  return adapt_v3_length(adapt_v3_sub(M[j->end].t, t));
}
