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

/* Recomputes model space below top (its depth-first subtree follows it),
** but for the chain's own joints, which the pass has set. */
static void refresh_below(const adapt_skeleton *s, const adapt_xform *local, adapt_xform *model, int top, int middle, int end) {
  for (int i = top + 1; i < s->joint_count && s->parents[i] >= top; i++)
    if (i != middle && i != end) model[i] = adapt_xform_mul(model[s->parents[i]], local[i]);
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

/* The half-angle cosine and sine of an angle whose cosine and sine are c and s. */
static void half_angle(float c, float s, float *ch, float *sh) {
  float ch2 = (1.0f + c) * 0.5f;
  *ch = ch2 > 0 ? sqrtf(ch2) : 0.0f;
  if (*ch > 1e-3f) *sh = s / (2.0f * *ch); /* exact for small turns */
  else { float sh2 = (1.0f - c) * 0.5f; *sh = (s < 0 ? -1.0f : 1.0f) * (sh2 > 0 ? sqrtf(sh2) : 0.0f); }
}

/* q (a turn in model space) as a joint whose model rotation is r sees it,
** conj(r) q r: the same angle, about its axis turned back by r. */
static adapt_quat turn_in(adapt_quat r, adapt_quat q) {
  adapt_vec3 a = adapt_q_rotate(adapt_q_conj(r), adapt_v3(q.x, q.y, q.z));
  return adapt_q(a.x, a.y, a.z, q.w);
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
  float bch, bsh;
  half_angle(cos1 * cos0 + sin1 * sin0, sin1 * cos0 - cos1 * sin0, &bch, &bsh);
  adapt_quat bend = adapt_q_normalize(adapt_q(axis.x * bsh, axis.y * bsh, axis.z * bsh, bch));
  adapt_vec3 c1 = adapt_v3_add(b, adapt_q_rotate(bend, bc));
  /* then the whole chain swings about a onto the target: the shortest arc
     from c1 - a to t - a (a half-way vector's, normalised) */
  adapt_quat swing = adapt_q_from_to(adapt_v3_sub(c1, a), adapt_v3_sub(t, a));
  /* each turn taken into its joint's own frame: a joint whose model rotation
     is r turned by q (model space) has local l conj(r) q r, and the model
     rotations follow without the products down the chain: the top's is
     swing a_gr, the middle's swing bend b_gr, the end's as it was */
  L[j->middle].r = adapt_q_normalize(adapt_q_mul(L[j->middle].r, turn_in(b_gr, bend)));
  L[j->top].r = adapt_q_normalize(adapt_q_mul(L[j->top].r, turn_in(a_gr, swing)));
  adapt_quat top_r = adapt_q_mul(swing, a_gr), mid_r = adapt_q_mul(swing, adapt_q_mul(bend, b_gr));
  L[j->end].r = adapt_q_normalize(adapt_q_mul(adapt_q_conj(mid_r), end_rot));
  M[j->top].r = top_r;
  M[j->middle] = (adapt_xform){adapt_v3_add(a, adapt_q_rotate(swing, adapt_v3_sub(b, a))), mid_r};
  M[j->end] = (adapt_xform){adapt_v3_add(M[j->middle].t, adapt_q_rotate(mid_r, L[j->end].t)), end_rot};
  refresh_below(s, L, M, j->top, j->middle, j->end);
  return adapt_v3_length(adapt_v3_sub(M[j->end].t, t));
}
