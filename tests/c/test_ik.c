/*
** test_ik.c -- two-bone IK (core/adapt_ik): a reachable target is met, the
** end keeps its model orientation, local and model poses stay consistent,
** an unreachable target gets the chain straightened toward it, and a
** target the chain is already at changes nothing.
*/
#include <math.h>
#include <string.h>

#include "core/adapt_ik.h"
#include "test_util.h"

/* pelvis - hip - knee - ankle - toe, a leg hanging from a pelvis 1 m up */
static adapt_skeleton *leg(void) {
  static const char *names[] = {"pelvis", "hip", "knee", "ankle", "toe"};
  static const int parents[] = {-1, 0, 1, 2, 3};
  adapt_xform rest[5];
  for (int i = 0; i < 5; i++) rest[i] = adapt_xform_identity();
  rest[0].t = adapt_v3(0, 1, 0);
  rest[1].t = adapt_v3(0.1f, -0.05f, 0);
  rest[2].t = adapt_v3(0, -0.45f, 0);
  rest[3].t = adapt_v3(0, -0.42f, 0);
  rest[4].t = adapt_v3(0, -0.05f, 0.12f);
  adapt_skeleton_desc d = {0};
  d.joint_count = 5; d.parents = parents; d.names = names; d.rest = rest;
  return adapt_skeleton_make(&d, NULL);
}

static unsigned seed = 12345;
static float uniform(float lo, float hi) { /* a fixed LCG: the same cases every run */
  seed = seed * 1664525u + 1013904223u;
  return lo + (hi - lo) * (float)(seed >> 8) / (float)(1u << 24);
}

/* the angle between two rotations, exact near 0 (adapt_q_angle's acos is not) */
static float turned(adapt_quat a, adapt_quat b) {
  adapt_quat d = adapt_q_mul(adapt_q_conj(a), b);
  return 2.0f * atan2f(sqrtf(d.x * d.x + d.y * d.y + d.z * d.z), fabsf(d.w));
}

static void model_of(const adapt_skeleton *s, const adapt_xform *local, adapt_xform *model) {
  adapt_l2m_job job = {s, local, model, NULL};
  assert_true(adapt_l2m_run(&job));
}

/* a random posture: the hip turned any way within 60 degrees, the knee bent 5..120 */
static void posture(const adapt_skeleton *s, adapt_xform *local) {
  adapt_pose_rest(s, local);
  local[1].r = adapt_q_axis_angle(adapt_v3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)), uniform(-1.0f, 1.0f));
  local[2].r = adapt_q_axis_angle(adapt_v3(1, uniform(-0.2f, 0.2f), 0), uniform(0.09f, 2.1f));
  local[3].r = adapt_q_axis_angle(adapt_v3(uniform(-1, 1), 1, uniform(-1, 1)), uniform(-0.5f, 0.5f));
}

static void reachable_targets_are_met(void **state) {
  (void)state;
  adapt_skeleton *s = leg();
  const float thigh = 0.45f, shin = 0.42f;
  float worst = 0, worst_turn = 0, worst_model = 0;
  for (int n = 0; n < 2000; n++) {
    adapt_xform local[5], model[5], check[5];
    posture(s, local);
    model_of(s, local, model);
    adapt_quat end_before = model[3].r;
    /* a target at 0.2..0.97 of full extension from the hip, any direction below it */
    adapt_vec3 dir = adapt_v3_normalize(adapt_v3(uniform(-1, 1), uniform(-1, -0.1f), uniform(-1, 1)));
    float dist = uniform(fabsf(thigh - shin) + 0.1f, 0.97f * (thigh + shin));
    adapt_vec3 target = adapt_v3_add(model[1].t, adapt_v3_scale(dir, dist));
    adapt_two_bone_job job = {s, local, model, 1, 2, 3, target, 0};
    float left = adapt_two_bone_run(&job);
    float actual = adapt_v3_length(adapt_v3_sub(model[3].t, target));
    worst = fmaxf(worst, fmaxf(left, actual));
    worst_turn = fmaxf(worst_turn, turned(end_before, model[3].r));
    model_of(s, local, check); /* the model pose it left matches its local pose */
    for (int j = 0; j < 5; j++) worst_model = fmaxf(worst_model, adapt_v3_length(adapt_v3_sub(check[j].t, model[j].t)));
  }
  print_message("worst %g m, end turned %g rad, model %g m\n", worst, worst_turn, worst_model);
  assert_true(worst < 2e-4f);       /* metres: a fifth of a millimetre at most */
  assert_true(worst_turn < 1e-4f);  /* radians: the foot keeps its orientation */
  assert_true(worst_model < 1e-5f);
  adapt_skeleton_destroy(s);
}

static void unreachable_targets_straighten_the_chain_toward_them(void **state) {
  (void)state;
  adapt_skeleton *s = leg();
  for (int n = 0; n < 200; n++) {
    adapt_xform local[5], model[5];
    posture(s, local);
    model_of(s, local, model);
    adapt_vec3 dir = adapt_v3_normalize(adapt_v3(uniform(-1, 1), uniform(-1, 0.2f), uniform(-1, 1)));
    adapt_vec3 target = adapt_v3_add(model[1].t, adapt_v3_scale(dir, uniform(1.0f, 3.0f)));
    adapt_two_bone_job job = {s, local, model, 1, 2, 3, target, 0};
    float left = adapt_two_bone_run(&job);
    /* the ankle on the line from the hip to the target, at 0.999 of the leg's length */
    adapt_vec3 to_ankle = adapt_v3_sub(model[3].t, model[1].t);
    assert_near(adapt_v3_length(to_ankle), 0.999f * 0.87f, 1e-4);
    assert_true(adapt_v3_length(adapt_v3_cross(adapt_v3_normalize(to_ankle), dir)) < 1e-3f);
    assert_near(left, adapt_v3_length(adapt_v3_sub(target, model[3].t)), 1e-5);
  }
  adapt_skeleton_destroy(s);
}

static void a_target_already_met_changes_nothing(void **state) {
  (void)state;
  adapt_skeleton *s = leg();
  adapt_xform local[5], model[5], before[5];
  posture(s, local);
  model_of(s, local, model);
  memcpy(before, model, sizeof before);
  adapt_two_bone_job job = {s, local, model, 1, 2, 3, model[3].t, 0};
  assert_true(adapt_two_bone_run(&job) < 1e-5f);
  for (int j = 0; j < 5; j++) {
    assert_true(adapt_v3_length(adapt_v3_sub(before[j].t, model[j].t)) < 1e-5f);
    assert_true(turned(before[j].r, model[j].r) < 1e-4f);
  }
  adapt_two_bone_job bad = {s, local, model, 1, 3, 2, model[3].t, 0}; /* not a chain */
  assert_false(adapt_two_bone_validate(&bad));
  assert_true(isinf(adapt_two_bone_run(&bad)));
  adapt_skeleton_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(reachable_targets_are_met),
    cmocka_unit_test(unreachable_targets_straighten_the_chain_toward_them),
    cmocka_unit_test(a_target_already_met_changes_nothing),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
