/*
** test_math.c -- vectors, quaternions, matrices, and the weighted quaternion
** blend of DESIGN section 3 against independent references.
*/
#include "test_util.h"

static adapt_quat yaw(float deg) { return adapt_q_axis_angle(adapt_v3(0, 1, 0), deg * ADAPT_PI / 180); }

static void rotate_matches_matrix(void **state) {
  (void)state;
  adapt_quat q = adapt_q_normalize(adapt_q(0.3f, -0.5f, 0.2f, 0.78f));
  float m[16];
  adapt_m4_from_trs(m, adapt_v3(0, 0, 0), q, adapt_v3(1, 1, 1));
  adapt_vec3 v = adapt_v3(0.7f, -1.2f, 2.5f);
  adapt_vec3 a = adapt_q_rotate(q, v), b = adapt_m4_point(m, v);
  assert_vec3_near(a, b.x, b.y, b.z, 1e-5);
  /* 90 degrees about Y takes +Z to +X */
  adapt_vec3 z = adapt_q_rotate(yaw(90), adapt_v3(0, 0, 1));
  assert_vec3_near(z, 1, 0, 0, 1e-6);
}

static void mul_composes(void **state) {
  (void)state;
  adapt_quat a = adapt_q_euler_xyz(0.3f, 0.1f, -0.4f), b = adapt_q_euler_xyz(-0.2f, 0.9f, 0.5f);
  adapt_vec3 v = adapt_v3(1, 2, 3);
  adapt_vec3 r1 = adapt_q_rotate(adapt_q_mul(a, b), v), r2 = adapt_q_rotate(a, adapt_q_rotate(b, v));
  assert_vec3_near(r1, r2.x, r2.y, r2.z, 1e-5);
}

static void from_to_and_yaw(void **state) {
  (void)state;
  adapt_vec3 from = adapt_v3(0, -1, 0), to = adapt_v3(1, 1, 0);
  adapt_vec3 r = adapt_q_rotate(adapt_q_from_to(from, to), from);
  assert_vec3_near(r, 0.70710678, 0.70710678, 0, 1e-5);
  adapt_vec3 back = adapt_q_rotate(adapt_q_from_to(adapt_v3(0, 0, 1), adapt_v3(0, 0, -1)), adapt_v3(0, 0, 1));
  assert_vec3_near(back, 0, 0, -1, 1e-5);
  assert_near(adapt_q_yaw(yaw(37)), 37 * ADAPT_PI / 180, 1e-5);
}

static void matrix_invert_and_decompose(void **state) {
  (void)state;
  float m[16], inv[16], id[16];
  adapt_quat q = adapt_q_euler_xyz(0.4f, -1.1f, 0.25f);
  adapt_m4_from_trs(m, adapt_v3(1, 2, -3), q, adapt_v3(2, 0.5f, 3));
  assert_true(adapt_m4_invert(inv, m));
  adapt_m4_mul(id, m, inv);
  for (int i = 0; i < 16; i++) assert_near(id[i], (i % 5) == 0 ? 1 : 0, 1e-5);
  adapt_vec3 t, s;
  adapt_quat r;
  adapt_m4_decompose(m, &t, &r, &s);
  assert_vec3_near(t, 1, 2, -3, 1e-6);
  assert_vec3_near(s, 2, 0.5, 3, 1e-5);
  assert_quat_near(r, q, 1e-5);
  float zero[16] = {0};
  assert_false(adapt_m4_invert(inv, zero));
}

/* --- the blend ----------------------------------------------------------- */

/* Reference 1: for two inputs, the normalized weighted sum is nlerp; at equal
** weights it coincides with slerp's midpoint, computed here in double from
** the axis-angle form. */
static void blend_two_equal_is_slerp_midpoint(void **state) {
  (void)state;
  adapt_quat a = adapt_q_euler_xyz(0.2f, 0.7f, -0.3f), b = adapt_q_euler_xyz(-0.5f, 0.1f, 0.9f);
  adapt_quat q[2] = {a, b};
  float w[2] = {0.5f, 0.5f};
  adapt_quat blended = adapt_q_blend(q, w, 2);
  /* slerp(a, b, 0.5) = a * (a^-1 b)^0.5 */
  adapt_quat d = adapt_q_mul(adapt_q_conj(a), b);
  if (d.w < 0) d = adapt_q(-d.x, -d.y, -d.z, -d.w);
  double angle = 2 * acos((double)d.w), s = sin(angle / 2);
  adapt_vec3 axis = adapt_v3((float)(d.x / s), (float)(d.y / s), (float)(d.z / s));
  adapt_quat half = adapt_q_axis_angle(axis, (float)(angle / 2));
  assert_quat_near(blended, adapt_q_mul(a, half), 1e-5);
}

/* Hand-computed: identity and 90 degrees about Y, equal weights: 45 degrees. */
static void blend_hand_computed(void **state) {
  (void)state;
  adapt_quat q[2] = {adapt_q_identity(), yaw(90)};
  float w[2] = {1, 1};
  adapt_quat r = adapt_q_blend(q, w, 2);
  assert_quat_near(r, yaw(45), 1e-6);
  /* weights (0.75, 0.25) on (0, 90): sum (0,0.25*0.7071,0,0.75+0.25*0.7071) normalized */
  float w2[2] = {0.75f, 0.25f};
  r = adapt_q_blend(q, w2, 2);
  double y = 0.25 * sin(ADAPT_PI / 4), ww = 0.75 + 0.25 * cos(ADAPT_PI / 4), n = sqrt(y * y + ww * ww);
  assert_quat_near(r, adapt_q(0, (float)(y / n), 0, (float)(ww / n)), 1e-6);
}

/* Hemisphere: -q is the same rotation as q; blending must not care. */
static void blend_hemisphere_flip(void **state) {
  (void)state;
  adapt_quat b = yaw(60), nb = adapt_q(-b.x, -b.y, -b.z, -b.w);
  adapt_quat q1[2] = {adapt_q_identity(), b}, q2[2] = {adapt_q_identity(), nb};
  float w[2] = {0.5f, 0.5f};
  adapt_quat r1 = adapt_q_blend(q1, w, 2), r2 = adapt_q_blend(q2, w, 2);
  assert_quat_near(r1, yaw(30), 1e-6);
  assert_quat_near(r2, yaw(30), 1e-6);
  /* without the flip the naive sum of (1,0) and -(cos30, sin30) would give ~165 degrees */
}

/* The result is unit length whatever the weights (normalization is mandatory),
** and weights summing above one give the same result as their normalization. */
static void blend_normalizes(void **state) {
  (void)state;
  adapt_quat q[3] = {yaw(10), adapt_q_euler_xyz(0.3f, 0, 0), adapt_q_euler_xyz(0, 0, -0.4f)};
  float w[3] = {2.0f, 3.0f, 5.0f}, wn[3] = {0.2f, 0.3f, 0.5f};
  adapt_quat r = adapt_q_blend(q, w, 3), rn = adapt_q_blend(q, wn, 3);
  assert_near(adapt_q_dot(r, r), 1.0, 1e-6);
  assert_quat_near(r, rn, 1e-6);
}

/* Same-axis rotations: the blend stays on that axis. A single input is copied.
** No input or zero weights give the identity. */
static void blend_degenerate_cases(void **state) {
  (void)state;
  adapt_quat q[3] = {yaw(10), yaw(20), yaw(30)};
  float w[3] = {1, 1, 1};
  adapt_quat r = adapt_q_blend(q, w, 3);
  assert_near(r.x, 0, 1e-7);
  assert_near(r.z, 0, 1e-7);
  assert_near(adapt_q_yaw(r), 20 * ADAPT_PI / 180, 1e-5);
  float one = 0.3f;
  assert_quat_near(adapt_q_blend(q, &one, 1), q[0], 1e-6);
  float zero[3] = {0, 0, 0};
  assert_quat_near(adapt_q_blend(q, zero, 3), adapt_q_identity(), 0);
  assert_quat_near(adapt_q_blend(q, w, 0), adapt_q_identity(), 0);
}

/* The Hamilton product as DESIGN writes it, one component at a time. */
static adapt_quat scalar_q_mul(adapt_quat a, adapt_quat b) {
  return adapt_q(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                 a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
}

/* adapt_xform_mul and adapt_q_mul (four lanes at a time where the compiler
** has vectors) are the scalar composition p.t + rotate(p.r, c.t), p.r * c.r
** to the bit. */
static void xform_mul_is_the_scalar_composition(void **state) {
  (void)state;
  unsigned seed = 7;
  for (int n = 0; n < 20000; n++) {
    float v[14];
    for (int k = 0; k < 14; k++) { seed = seed * 1664525u + 1013904223u; v[k] = (float)(seed >> 8) / (float)(1u << 23) - 1.0f; }
    adapt_xform p = {{v[0] * 5, v[1] * 5, v[2] * 5}, adapt_q_normalize(adapt_q(v[3], v[4], v[5], v[6]))};
    adapt_xform c = {{v[7], v[8], v[9]}, adapt_q_normalize(adapt_q(v[10], v[11], v[12], v[13]))};
    adapt_xform got = adapt_xform_mul(p, c);
    adapt_vec3 t = adapt_v3_add(p.t, adapt_q_rotate(p.r, c.t));
    adapt_quat r = scalar_q_mul(p.r, c.r), q = adapt_q_mul(p.r, c.r);
    assert_memory_equal(&got.t, &t, sizeof t);
    assert_memory_equal(&got.r, &r, sizeof r);
    assert_memory_equal(&q, &r, sizeof r);
  }
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(rotate_matches_matrix),
    cmocka_unit_test(xform_mul_is_the_scalar_composition),
    cmocka_unit_test(mul_composes),
    cmocka_unit_test(from_to_and_yaw),
    cmocka_unit_test(matrix_invert_and_decompose),
    cmocka_unit_test(blend_two_equal_is_slerp_midpoint),
    cmocka_unit_test(blend_hand_computed),
    cmocka_unit_test(blend_hemisphere_flip),
    cmocka_unit_test(blend_normalizes),
    cmocka_unit_test(blend_degenerate_cases),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
