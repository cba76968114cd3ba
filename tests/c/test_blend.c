/*
** test_blend.c -- the blend job against hand-computed values (DESIGN
** section 3): coverage renormalization, sums above one, hemisphere flip,
** final normalization, the two-input (1-w, w) case, zero-weight fallback.
*/
#include <math.h>
#include <string.h>

#include "core/adapt_blend.h"
#include "test_util.h"

static adapt_quat yaw(float deg) { return adapt_q_axis_angle(adapt_v3(0, 1, 0), deg * ADAPT_PI / 180); }
static adapt_xform X(float x, adapt_quat r) { adapt_xform t = {{x, 0, 0}, r}; return t; }

static const adapt_xform rest3[3] = {{{0, 0, 0}, {0, 0, 0, 1}}, {{0, 0, 0}, {0, 0, 0, 1}}, {{9, 9, 9}, {0, 0, 0, 1}}};

static void two_input_one_minus_w(void **state) {
  (void)state;
  adapt_xform a[3] = {X(0, yaw(0)), X(0, yaw(0)), X(0, yaw(0))}, b[3] = {X(4, yaw(90)), X(4, yaw(90)), X(4, yaw(90))};
  float w = 0.25f;
  adapt_blend_input in[2] = {{a, NULL, 1 - w}, {b, NULL, w}};
  adapt_xform out[3];
  adapt_blend_job job = {3, 2, in, rest3, out, NULL, NULL};
  assert_true(adapt_blend_run(&job));
  assert_vec3_near(out[0].t, 1.0, 0, 0, 1e-6);
  /* 0.75 * identity + 0.25 * yaw90, normalized */
  double y = 0.25 * sin(ADAPT_PI / 4), ww = 0.75 + 0.25 * cos(ADAPT_PI / 4), n = sqrt(y * y + ww * ww);
  assert_quat_near(out[1].r, adapt_q(0, (float)(y / n), 0, (float)(ww / n)), 1e-6);
}

/* Joint 0 is covered by both, joint 1 only by b, joint 2 by neither. */
static void coverage_renormalizes(void **state) {
  (void)state;
  adapt_xform a[3] = {X(0, yaw(0)), X(100, yaw(0)), X(100, yaw(0))}, b[3] = {X(2, yaw(60)), X(6, yaw(60)), X(100, yaw(0))};
  uint8_t ca[3] = {1, 0, 0}, cb[3] = {1, 1, 0}, oc[3];
  adapt_blend_input in[2] = {{a, ca, 0.5f}, {b, cb, 0.5f}};
  adapt_xform out[3];
  float weights[6];
  adapt_blend_job job = {3, 2, in, rest3, out, oc, weights};
  assert_true(adapt_blend_run(&job));
  assert_vec3_near(out[0].t, 1, 0, 0, 1e-6);
  assert_quat_near(out[0].r, yaw(30), 1e-6);
  /* only b covers joint 1: copied, as if its weight were 1 */
  assert_vec3_near(out[1].t, 6, 0, 0, 0);
  assert_quat_near(out[1].r, yaw(60), 0);
  /* nobody covers joint 2: the fallback, marked uncovered */
  assert_vec3_near(out[2].t, 9, 9, 9, 0);
  assert_int_equal(oc[0], 1); assert_int_equal(oc[1], 1); assert_int_equal(oc[2], 0);
  assert_near(weights[0], 0.5, 1e-6); assert_near(weights[1], 0.5, 1e-6);
  assert_near(weights[2], 0.0, 0);   assert_near(weights[3], 1.0, 0);
}

static void sums_above_one_normalize(void **state) {
  (void)state;
  adapt_xform a[1] = {X(0, yaw(0))}, b[1] = {X(3, yaw(90))}, c[1] = {X(6, yaw(45))};
  adapt_blend_input big[3] = {{a, NULL, 2}, {b, NULL, 3}, {c, NULL, 5}}, unit[3] = {{a, NULL, 0.2f}, {b, NULL, 0.3f}, {c, NULL, 0.5f}};
  adapt_xform o1[1], o2[1];
  adapt_blend_job j1 = {1, 3, big, rest3, o1, NULL, NULL}, j2 = {1, 3, unit, rest3, o2, NULL, NULL};
  assert_true(adapt_blend_run(&j1));
  assert_true(adapt_blend_run(&j2));
  assert_vec3_near(o1[0].t, 0.9 + 3.0, 0, 0, 1e-5);
  assert_vec3_near(o1[0].t, o2[0].t.x, o2[0].t.y, o2[0].t.z, 1e-6);
  assert_quat_near(o1[0].r, o2[0].r, 1e-6);
  assert_near(adapt_q_dot(o1[0].r, o1[0].r), 1, 1e-6); /* normalized */
}

static void hemisphere_flip(void **state) {
  (void)state;
  adapt_quat q = yaw(80), nq = adapt_q(-q.x, -q.y, -q.z, -q.w);
  adapt_xform a[1] = {X(0, yaw(0))}, b[1] = {X(0, nq)};
  adapt_blend_input in[2] = {{a, NULL, 0.5f}, {b, NULL, 0.5f}};
  adapt_xform out[1];
  adapt_blend_job job = {1, 2, in, rest3, out, NULL, NULL};
  assert_true(adapt_blend_run(&job));
  assert_quat_near(out[0].r, yaw(40), 1e-6);
}

/* A faded-out input still fills joints no weighted input covers. */
static void zero_weight_fills_uncovered_joints(void **state) {
  (void)state;
  adapt_xform base[2] = {X(1, yaw(0)), X(1, yaw(10))}, top[2] = {X(5, yaw(50)), X(5, yaw(50))};
  uint8_t cbase[2] = {1, 1}, ctop[2] = {1, 0};
  adapt_blend_input in[2] = {{base, cbase, 0.0f}, {top, ctop, 1.0f}};
  adapt_xform out[2];
  adapt_blend_job job = {2, 2, in, rest3, out, NULL, NULL};
  assert_true(adapt_blend_run(&job));
  assert_vec3_near(out[0].t, 5, 0, 0, 0);   /* the upper layer wins where it covers */
  assert_vec3_near(out[1].t, 1, 0, 0, 0);   /* the base keeps the rest (the legs) */
  assert_quat_near(out[1].r, yaw(10), 0);
}

static void validation(void **state) {
  (void)state;
  adapt_xform a[1] = {X(0, yaw(0))}, out[1];
  adapt_blend_input bad[1] = {{a, NULL, -1}};
  adapt_blend_job job = {1, 1, bad, rest3, out, NULL, NULL};
  assert_false(adapt_blend_validate(&job));
  assert_false(adapt_blend_run(&job));
  adapt_blend_input ok[1] = {{a, NULL, 1}};
  adapt_blend_job none = {1, 0, ok, rest3, out, NULL, NULL};
  assert_false(adapt_blend_validate(&none));
  adapt_blend_job nofallback = {1, 1, ok, NULL, out, NULL, NULL};
  assert_false(adapt_blend_validate(&nofallback));
}

/* The uniform kernel (four lanes, or eight where the processor has AVX2:
** two joints at a time, the last of an odd count alone) against the scalar
** definition, for 2..5 inputs and 1..9 joints of random poses, hemispheres
** mixed. */
static void uniform_kernel_matches_the_definition(void **state) {
  (void)state;
  unsigned seed = 99;
  adapt_xform poses[5][9], out[9], rest[9];
  for (int j = 0; j < 9; j++) rest[j] = adapt_xform_identity();
  for (int round = 0; round < 400; round++) {
    int n = 2 + round % 4, joints = 1 + (round / 4) % 9;
    float v[8];
    adapt_blend_input in[5];
    float wsum = 0;
    for (int i = 0; i < n; i++) {
      for (int j = 0; j < joints; j++) {
        for (int k = 0; k < 8; k++) { seed = seed * 1664525u + 1013904223u; v[k] = (float)(seed >> 8) / (float)(1u << 23) - 1.0f; }
        poses[i][j].t = adapt_v3(v[0] * 3, v[1] * 3, v[2] * 3);
        poses[i][j].r = adapt_q_normalize(adapt_q(v[3], v[4], v[5], v[6]));
      }
      in[i] = (adapt_blend_input){poses[i], NULL, 0.1f + 0.2f * (float)i};
      wsum += in[i].weight;
    }
    adapt_blend_job job = {joints, n, in, rest, out, NULL, NULL};
    assert_true(adapt_blend_run(&job));
    for (int j = 0; j < joints; j++) {
      double t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 0};
      const adapt_quat r0 = poses[0][j].r;
      for (int i = 0; i < n; i++) {
        double w = in[i].weight / wsum;
        const adapt_xform *x = &poses[i][j];
        t[0] += w * x->t.x; t[1] += w * x->t.y; t[2] += w * x->t.z;
        if (adapt_q_dot(x->r, r0) < 0) w = -w;
        q[0] += w * x->r.x; q[1] += w * x->r.y; q[2] += w * x->r.z; q[3] += w * x->r.w;
      }
      double len = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      assert_vec3_near(out[j].t, t[0], t[1], t[2], 2e-6);
      assert_quat_near(out[j].r, adapt_q((float)(q[0] / len), (float)(q[1] / len), (float)(q[2] / len), (float)(q[3] / len)), 2e-6);
    }
  }
}

/* A layer over a body (two inputs, the first covering every joint, the
** second some) takes a path of its own: the body copied, the layer's joints
** blended. It must give the general path's result to the bit (the general
** path runs when a per-joint weight view is asked for), with the body
** weighted or faded out, hemispheres mixed, over random coverages. */
static void layer_blend_is_the_general_path(void **state) {
  (void)state;
  unsigned seed = 7;
  enum { J = 13 };
  adapt_xform body[J], layer[J], fast[J], general[J], rest[J];
  uint8_t covers[J], fast_cov[J], general_cov[J];
  float weights[J * 2];
  for (int j = 0; j < J; j++) rest[j] = adapt_xform_identity();
  int layered = 0;
  for (int round = 0; round < 300; round++) {
    float v[8];
    for (int j = 0; j < J; j++) {
      for (int k = 0; k < 8; k++) { seed = seed * 1664525u + 1013904223u; v[k] = (float)(seed >> 8) / (float)(1u << 23) - 1.0f; }
      body[j] = (adapt_xform){adapt_v3(v[0], v[1], v[2]), adapt_q_normalize(adapt_q(v[3], v[4], v[5], v[6]))};
      layer[j] = (adapt_xform){adapt_v3(v[4], v[0], v[7]), adapt_q_normalize(adapt_q(v[7], v[1], v[2], v[0]))};
      covers[j] = v[7] > 0;
      layered += covers[j];
    }
    float w = (float)(round % 11) / 10.0f; /* 0 (the body faded out) .. 1 */
    adapt_blend_input in[2] = {{body, NULL, 1.0f - w}, {layer, covers, w + 0.05f}};
    adapt_blend_job a = {J, 2, in, rest, fast, fast_cov, NULL}, b = {J, 2, in, rest, general, general_cov, weights};
    assert_true(adapt_blend_run(&a));
    assert_true(adapt_blend_run(&b));
    assert_memory_equal(fast, general, sizeof fast);
    assert_memory_equal(fast_cov, general_cov, sizeof fast_cov);
  }
  assert_true(layered > 300 && layered < 300 * J - 300);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(two_input_one_minus_w),
    cmocka_unit_test(coverage_renormalizes),
    cmocka_unit_test(sums_above_one_normalize),
    cmocka_unit_test(hemisphere_flip),
    cmocka_unit_test(zero_weight_fills_uncovered_joints),
    cmocka_unit_test(validation),
    cmocka_unit_test(uniform_kernel_matches_the_definition),
    cmocka_unit_test(layer_blend_is_the_general_path),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
