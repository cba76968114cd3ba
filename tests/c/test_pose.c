/*
** test_pose.c -- the 28-byte pose serialization, local-to-model, joint masks.
*/
#include <string.h>

#include "core/adapt_pose.h"
#include "test_util.h"

static void serialization_is_28_bytes_little_endian(void **state) {
  (void)state;
  adapt_xform pose[3];
  for (int i = 0; i < 3; i++) {
    pose[i].t = adapt_v3(1.0f + (float)i, -2.5f, 0.125f);
    pose[i].r = adapt_q_normalize(adapt_q(0.1f * (float)i, 0.2f, -0.3f, 0.9f));
  }
  assert_int_equal(sizeof(adapt_xform), 28);
  assert_int_equal(adapt_pose_serialize(pose, 3, NULL, 0), 84);
  unsigned char buf[84], small[80];
  assert_int_equal(adapt_pose_serialize(pose, 3, small, sizeof small), 84); /* too small: size only */
  assert_int_equal(adapt_pose_serialize(pose, 3, buf, sizeof buf), 84);
  /* 1.0f is 0x3f800000: bytes 00 00 80 3f at offset 0; -2.5f is 0xc0200000 */
  const unsigned char one[4] = {0x00, 0x00, 0x80, 0x3f}, m25[4] = {0x00, 0x00, 0x20, 0xc0};
  assert_memory_equal(buf, one, 4);
  assert_memory_equal(buf + 4, m25, 4);
  /* second joint starts at byte 28 with 2.0f = 0x40000000 */
  const unsigned char two[4] = {0x00, 0x00, 0x00, 0x40};
  assert_memory_equal(buf + 28, two, 4);
  adapt_xform back[3];
  assert_true(adapt_pose_deserialize(back, 3, buf, sizeof buf));
  assert_memory_equal(back, pose, sizeof pose);
  assert_false(adapt_pose_deserialize(back, 3, buf, 83));
}

static adapt_skeleton *arm(bool scaled) {
  static const char *names[] = {"shoulder", "elbow", "wrist"};
  static const int parents[] = {-1, 0, 1};
  adapt_xform rest[3] = {adapt_xform_identity(), adapt_xform_identity(), adapt_xform_identity()};
  rest[0].t = adapt_v3(0, 1, 0);
  rest[1].t = adapt_v3(0, 0, 0.3f);
  rest[2].t = adapt_v3(0, 0, 0.25f);
  adapt_vec3 scale[3] = {{1, 1, 1}, {2, 2, 2}, {1, 1, 1}};
  adapt_skeleton_desc d = {0};
  d.joint_count = 3; d.parents = parents; d.names = names; d.rest = rest;
  if (scaled) d.rest_scale = scale;
  return adapt_skeleton_make(&d, NULL);
}

static void local_to_model_chain(void **state) {
  (void)state;
  adapt_skeleton *s = arm(false);
  adapt_xform local[3], model[3];
  float mats[3][16];
  adapt_pose_rest(s, local);
  local[0].r = adapt_q_axis_angle(adapt_v3(0, 1, 0), ADAPT_PI / 2); /* shoulder turns: +Z becomes +X */
  local[1].r = adapt_q_axis_angle(adapt_v3(0, 1, 0), ADAPT_PI / 2);
  adapt_l2m_job job = {s, local, model, mats};
  assert_true(adapt_l2m_validate(&job));
  assert_true(adapt_l2m_run(&job));
  assert_vec3_near(model[1].t, 0.3, 1, 0, 1e-6);
  assert_vec3_near(model[2].t, 0.3, 1, -0.25, 1e-6); /* elbow turned further: +Z -> -Z after 180 */
  assert_near(mats[2][12], 0.3, 1e-6);
  assert_near(mats[2][14], -0.25, 1e-6);
  adapt_l2m_job bad = {s, local, NULL, NULL};
  assert_false(adapt_l2m_validate(&bad));
  assert_false(adapt_l2m_run(&bad));
  adapt_skeleton_destroy(s);
}

static void local_to_model_with_scale(void **state) {
  (void)state;
  adapt_skeleton *s = arm(true);
  assert_true(s->has_scale);
  adapt_xform local[3], model[3];
  float mats[3][16];
  adapt_pose_rest(s, local);
  adapt_l2m_job job = {s, local, model, mats};
  assert_true(adapt_l2m_run(&job));
  /* the elbow's scale of 2 doubles the wrist's offset */
  assert_vec3_near(model[2].t, 0, 1, 0.8, 1e-6);
  adapt_l2m_job no_matrices = {s, local, model, NULL};
  memset(model, 0, sizeof model);
  assert_true(adapt_l2m_run(&no_matrices));
  assert_vec3_near(model[2].t, 0, 1, 0.8, 1e-6);
  adapt_skeleton_destroy(s);
}

static void joint_masks(void **state) {
  (void)state;
  static const char *names[] = {"hips", "spine", "head", "arm_l", "hand_l", "thigh_l"};
  static const int parents[] = {-1, 0, 1, 1, 3, 0};
  adapt_skeleton_desc d = {0};
  d.joint_count = 6; d.parents = parents; d.names = names;
  adapt_skeleton *s = adapt_skeleton_make(&d, NULL);
  adapt_joint_mask m;
  adapt_mask_clear(&m, s);
  adapt_mask_set_below(&m, s, 1, true);  /* spine and everything above it */
  adapt_mask_set(&m, 4, false);          /* minus the hand */
  adapt_mask_finish(&m);
  assert_int_equal(m.covered_count, 3);
  assert_int_equal(m.joints[0], 1);
  assert_int_equal(m.joints[1], 2);
  assert_int_equal(m.joints[2], 3);
  adapt_mask_clear(&m, s);
  adapt_mask_set_part(&m, s, ADAPT_PART_LEG_L, true);
  adapt_mask_finish(&m);
  assert_int_equal(m.covered_count, 1);
  assert_int_equal(m.joints[0], 5);
  adapt_mask_all(&m, s);
  assert_int_equal(m.covered_count, 6);
  adapt_skeleton_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(serialization_is_28_bytes_little_endian),
    cmocka_unit_test(local_to_model_chain),
    cmocka_unit_test(local_to_model_with_scale),
    cmocka_unit_test(joint_masks),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
