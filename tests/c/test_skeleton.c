/*
** test_skeleton.c -- skeleton order, validation, bone lengths and body-part tags.
*/
#include <string.h>

#include "core/adapt_skeleton.h"
#include "test_util.h"

static adapt_skeleton *chain(void) {
  static const char *names[] = {"hips", "spine", "head", "thigh_l", "shin_l", "Bone.001"};
  static const int parents[] = {-1, 0, 1, 0, 3, 4};
  adapt_xform rest[6];
  for (int i = 0; i < 6; i++) rest[i] = adapt_xform_identity();
  rest[1].t = adapt_v3(0, 0.3f, 0);
  rest[2].t = adapt_v3(0, 0.4f, 0);
  rest[3].t = adapt_v3(0.1f, -0.05f, 0);
  rest[4].t = adapt_v3(0, -0.42f, 0);
  rest[5].t = adapt_v3(0, 0, 0.1f);
  adapt_skeleton_desc d = {0};
  d.joint_count = 6; d.parents = parents; d.names = names; d.rest = rest;
  adapt_error err;
  adapt_skeleton *s = adapt_skeleton_make(&d, &err);
  assert_non_null(s);
  return s;
}

static void builds_and_queries(void **state) {
  (void)state;
  adapt_skeleton *s = chain();
  assert_int_equal(s->joint_count, 6);
  assert_int_equal(adapt_skeleton_find(s, "shin_l"), 4);
  assert_int_equal(adapt_skeleton_find(s, "nope"), -1);
  assert_int_equal(adapt_skeleton_depth(s, 0), 0);
  assert_int_equal(adapt_skeleton_depth(s, 5), 3);
  assert_true(adapt_skeleton_is_below(s, 5, 3));
  assert_false(adapt_skeleton_is_below(s, 2, 3));
  assert_near(s->bone_length[0], 0, 0);
  assert_near(s->bone_length[4], 0.42, 1e-6);
  for (int i = 1; i < s->joint_count; i++) assert_true(s->parents[i] < i);
  /* a name without a part inherits its parent's */
  assert_int_equal(s->parts[5], ADAPT_PART_LEG_L);
  adapt_skeleton_destroy(s);
}

static void rejects_bad_descriptions(void **state) {
  (void)state;
  adapt_error err;
  const char *names[] = {"a", "b", "c"};
  int not_depth_first[] = {-1, 2, 0};
  adapt_skeleton_desc d = {0};
  d.joint_count = 3; d.parents = not_depth_first; d.names = names;
  assert_null(adapt_skeleton_make(&d, &err));
  assert_non_null(strstr(err.message, "depth-first"));
  int ok_parents[] = {-1, 0, 0};
  const char *dup[] = {"a", "b", "a"};
  d.parents = ok_parents; d.names = dup;
  assert_null(adapt_skeleton_make(&d, &err));
  assert_non_null(strstr(err.message, "used twice"));
  const char *empty[] = {"a", "", "c"};
  d.names = empty;
  assert_null(adapt_skeleton_make(&d, &err));
  assert_non_null(strstr(err.message, "no name"));
  d.names = names; d.joint_count = 0;
  assert_null(adapt_skeleton_make(&d, &err));
  d.joint_count = ADAPT_MAX_JOINTS + 1;
  assert_null(adapt_skeleton_make(&d, &err));
  assert_int_equal(err.status, ADAPT_ERR_INVALID);
}

/* Table-driven: names from the conventions the third-party rigs and mocap use. */
static void tags_from_names(void **state) {
  (void)state;
  static const struct { const char *name; adapt_part part; } cases[] = {
    {"hips", ADAPT_PART_ROOT}, {"Hips", ADAPT_PART_ROOT}, {"pelvis", ADAPT_PART_ROOT}, {"b_Hip_01", ADAPT_PART_ROOT},
    {"spine1", ADAPT_PART_SPINE}, {"chest", ADAPT_PART_SPINE}, {"torso_joint_2", ADAPT_PART_SPINE}, {"Abdomen", ADAPT_PART_SPINE},
    {"neck", ADAPT_PART_HEAD}, {"Head", ADAPT_PART_HEAD}, {"neck_joint_1", ADAPT_PART_HEAD},
    {"upper_arm_l", ADAPT_PART_ARM_L}, {"LeftArm", ADAPT_PART_ARM_L}, {"mixamorig:LeftForeArm", ADAPT_PART_ARM_L},
    {"arm_joint_R_2", ADAPT_PART_ARM_R}, {"Shoulder.R", ADAPT_PART_ARM_R}, {"lShldr", ADAPT_PART_ARM_L},
    {"rCollar", ADAPT_PART_ARM_R}, {"b_RightForeArm_07", ADAPT_PART_ARM_R}, {"clavicle_r", ADAPT_PART_ARM_R},
    {"hand_l", ADAPT_PART_HAND_L}, {"Palm2.L", ADAPT_PART_HAND_L}, {"RightHandIndex1", ADAPT_PART_HAND_R},
    {"thumb_r", ADAPT_PART_HAND_R}, {"lHand", ADAPT_PART_HAND_L},
    {"thigh_l", ADAPT_PART_LEG_L}, {"LeftUpLeg", ADAPT_PART_LEG_L}, {"UpperLeg.R", ADAPT_PART_LEG_R},
    {"LHipJoint", ADAPT_PART_LEG_L}, {"hip_R", ADAPT_PART_LEG_R}, {"leg_joint_L_3", ADAPT_PART_LEG_L}, {"rShin", ADAPT_PART_LEG_R},
    {"foot_r", ADAPT_PART_FOOT_R}, {"LeftToeBase", ADAPT_PART_FOOT_L}, {"Foot.L", ADAPT_PART_FOOT_L}, {"toes_l", ADAPT_PART_FOOT_L},
    {"Bone.001", ADAPT_PART_NONE}, {"b_Tail01_012", ADAPT_PART_NONE}, {"Root", ADAPT_PART_ROOT},
    {"LowerSpine", ADAPT_PART_SPINE},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    adapt_part got = adapt_part_from_name(cases[i].name);
    if (got != cases[i].part)
      fail_msg("'%s' tagged %s, expected %s", cases[i].name, adapt_part_name(got), adapt_part_name(cases[i].part));
  }
}

static void override_table_wins(void **state) {
  (void)state;
  const char *names[] = {"root", "tailbone", "weird_thing"};
  int parents[] = {-1, 0, 1};
  adapt_part_override o[] = {{"weird_thing", ADAPT_PART_HAND_R}, {"root", ADAPT_PART_SPINE}};
  adapt_skeleton_desc d = {0};
  d.joint_count = 3; d.parents = parents; d.names = names; d.overrides = o; d.override_count = 2;
  adapt_skeleton *s = adapt_skeleton_make(&d, NULL);
  assert_non_null(s);
  assert_int_equal(s->parts[0], ADAPT_PART_SPINE);
  assert_int_equal(s->parts[1], ADAPT_PART_SPINE); /* inherited from the overridden root */
  assert_int_equal(s->parts[2], ADAPT_PART_HAND_R);
  assert_int_equal(adapt_part_parse("hand.r"), ADAPT_PART_HAND_R);
  assert_int_equal(adapt_part_parse("elbow"), ADAPT_PART_NONE);
  adapt_skeleton_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(builds_and_queries),
    cmocka_unit_test(rejects_bad_descriptions),
    cmocka_unit_test(tags_from_names),
    cmocka_unit_test(override_table_wins),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
