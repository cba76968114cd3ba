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
static inline adapt_f4 turn_in(adapt_f4 r, adapt_f4 q) {
  adapt_f4 v = q;
  v[3] = 0;
  adapt_f4 a = adapt_f4_rotate(adapt_f4_conj(r), v);
  a[3] = q[3];
  return a;
}

/* The shortest arc from one direction to another (adapt_q_from_to). */
static inline adapt_f4 from_to(adapt_f4 from, adapt_f4 to) {
  float lf = adapt_f4_length3(from), lt = adapt_f4_length3(to);
  adapt_f4 a = lf > 0 ? from * (1.0f / lf) : from, b = lt > 0 ? to * (1.0f / lt) : to;
  float d = adapt_f4_dot3(a, b);
  if (d < -0.999999f) return adapt_f4_quat(adapt_q_from_to(adapt_f4_as_vec3(from), adapt_f4_as_vec3(to))); /* opposite */
  adapt_f4 c = adapt_f4_cross(a, b);
  c[3] = 1.0f + d;
  return adapt_f4_unit(c);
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
  adapt_f4 a = adapt_f4_vec3(M[j->top].t), b = adapt_f4_vec3(M[j->middle].t), c = adapt_f4_vec3(M[j->end].t), t = adapt_f4_vec3(j->target);
  adapt_f4 end_rot = adapt_f4_quat(M[j->end].r), a_gr = adapt_f4_quat(M[j->top].r), b_gr = adapt_f4_quat(M[j->middle].r);
  adapt_f4 ba = a - b, bc = c - b;
  float lab = adapt_f4_length3(ba), lcb = adapt_f4_length3(bc);
  if (lab < 1e-5f || lcb < 1e-5f) return adapt_f4_length3(c - t);
  float keep = j->soften > 0 ? j->soften : 0.999f;
  float lat = adapt_f4_length3(t - a);
  float lo = fabsf(lab - lcb) + 1e-4f, hi = keep * (lab + lcb);
  lat = lat < lo ? lo : lat > hi ? hi : lat;
  /* the interior angle at b now (cos0, sin0) and the one it needs (cos1, sin1) */
  float inv = 1.0f / (lab * lcb);
  adapt_f4 n = adapt_f4_cross(c - a, b - a); /* the bend plane's normal */
  float cos0 = adapt_f4_dot3(ba, bc) * inv, sin0 = adapt_f4_length3(adapt_f4_cross(ba, bc)) * inv;
  float cos1 = (lab * lab + lcb * lcb - lat * lat) * 0.5f * inv;
  cos1 = cos1 > 1 ? 1 : cos1 < -1 ? -1 : cos1;
  float sin1 = sqrtf(fmaxf(0.0f, 1.0f - cos1 * cos1));
  float nl = adapt_f4_length3(n);
  adapt_f4 axis;
  if (nl >= 1e-6f) axis = n * (1.0f / nl);
  else axis = adapt_f4_vec3(adapt_v3_normalize(adapt_q_axis_x(adapt_f4_as_quat(b_gr)))); /* straight: about the middle's x */
  /* the middle opens by angle1 - angle0 about the normal (model space) */
  float bch, bsh;
  half_angle(cos1 * cos0 + sin1 * sin0, sin1 * cos0 - cos1 * sin0, &bch, &bsh);
  adapt_f4 bend = axis * bsh;
  bend[3] = bch;
  bend = adapt_f4_unit(bend);
  adapt_f4 c1 = b + adapt_f4_rotate(bend, bc);
  /* then the whole chain swings about a onto the target */
  adapt_f4 swing = from_to(c1 - a, t - a);
  /* each turn taken into its joint's own frame: a joint whose model rotation
     is r turned by q (model space) has local l conj(r) q r, and the model
     rotations follow without the products down the chain: the top's is
     swing a_gr, the middle's swing bend b_gr, the end's as it was */
  adapt_f4 mid_l = adapt_f4_unit(adapt_f4_qmul(adapt_f4_quat(L[j->middle].r), turn_in(b_gr, bend)));
  adapt_f4 top_l = adapt_f4_unit(adapt_f4_qmul(adapt_f4_quat(L[j->top].r), turn_in(a_gr, swing)));
  adapt_f4 top_r = adapt_f4_qmul(swing, a_gr), mid_r = adapt_f4_qmul(swing, adapt_f4_qmul(bend, b_gr));
  adapt_f4 end_l = adapt_f4_unit(adapt_f4_qmul(adapt_f4_conj(mid_r), end_rot));
  adapt_f4 mid_t = a + adapt_f4_rotate(swing, b - a), end_t = mid_t + adapt_f4_rotate(mid_r, adapt_f4_vec3(L[j->end].t));
  L[j->middle].r = adapt_f4_as_quat(mid_l);
  L[j->top].r = adapt_f4_as_quat(top_l);
  L[j->end].r = adapt_f4_as_quat(end_l);
  M[j->top].r = adapt_f4_as_quat(top_r);
  M[j->middle] = (adapt_xform){adapt_f4_as_vec3(mid_t), adapt_f4_as_quat(mid_r)};
  M[j->end] = (adapt_xform){adapt_f4_as_vec3(end_t), adapt_f4_as_quat(end_rot)};
  refresh_below(s, L, M, j->top, j->middle, j->end);
  return adapt_f4_length3(end_t - t);
}
