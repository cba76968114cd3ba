/*
** test_rig.c -- rig profiles and normalisation (io/adapt_rig.h): profiles
** that are wrong say which key; a rig that faces +x, or is 100 times too
** big, is stood up facing +z in metres by inference alone; tags given by
** name and by index reach the skeleton (and the joints below them); clip
** roles name clips.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/adapt_model.h"
#include "core/adapt_pose.h"
#include "core/adapt_retarget.h"
#include "io/adapt_gltf.h"
#include "io/adapt_rig.h"
#include "test_util.h"

#define HUMANOID ADAPT_ASSETS_BUILD_DIR "/humanoid.glb"
#define FIGURE ADAPT_THIRDPARTY_DIR "/gltf-khronos/RiggedFigure.glb"
#define FOX ADAPT_THIRDPARTY_DIR "/gltf-khronos/Fox.glb"

static adapt_model *load(const char *path) {
  adapt_error err;
  adapt_model *m = adapt_model_load(path, &err);
  if (!m) fail_msg("%s", err.message);
  return m;
}

static void rest_positions(const adapt_model *m, adapt_vec3 *out) {
  adapt_xform local[ADAPT_MAX_JOINTS], model[ADAPT_MAX_JOINTS];
  adapt_pose_rest(m->skeleton, local);
  adapt_l2m_job job = {m->skeleton, local, model, NULL};
  assert_true(adapt_l2m_run(&job));
  for (int j = 0; j < m->skeleton->joint_count; j++) out[j] = model[j].t;
}

static void expect_refused(const char *json, const char *needle) {
  adapt_rig_profile p;
  adapt_error err;
  if (adapt_rig_profile_parse(json, "p.rig.json", &p, &err)) fail_msg("accepted: %s", json);
  if (!strstr(err.message, "p.rig.json") || !strstr(err.message, needle)) fail_msg("for %s: '%s' lacks '%s'", json, err.message, needle);
}

static void profiles_name_what_is_wrong(void **state) {
  (void)state;
  adapt_rig_profile p;
  adapt_error err;
  const char *ok = "{\"tags\": {\"joint3\": \"head\", \"7\": \"hand.l\"}, \"up\": \"+y\", \"forward\": \"-x\", \"height\": 1.7,"
                   " \"feet\": {\"left\": \"a\", \"right\": \"b\"}, \"clips\": {\"walk\": \"Walking\"}, \"_note\": \"mine\"}";
  if (!adapt_rig_profile_parse(ok, "p.rig.json", &p, &err)) fail_msg("%s", err.message);
  assert_int_equal(p.tag_count, 2);
  assert_int_equal(p.tags[0].index, -1);
  assert_int_equal(p.tags[1].index, 7);
  assert_int_equal(p.tags[1].part, ADAPT_PART_HAND_L);
  assert_true(p.has_forward);
  assert_vec3_near(p.forward, -1, 0, 0, 0);
  assert_near(p.height, 1.7, 1e-6);
  assert_string_equal(p.feet[1], "b");
  assert_string_equal(p.clips[ADAPT_ROLE_WALK], "Walking");
  expect_refused("{\"frwd\": \"+x\"}", "unknown key \"frwd\"");
  expect_refused("{\"tags\": {\"Head\": \"hed\"}}", "\"tags\".\"Head\": 'hed' is not a tag");
  expect_refused("{\"up\": \"y\"}", "\"up\" is an axis");
  expect_refused("{\"scale\": -2}", "\"scale\" is a number");
  expect_refused("{\"scale\": 2, \"height\": 1.8}", "not both");
  expect_refused("{\"up\": \"+y\", \"forward\": \"-y\"}", "across");
  expect_refused("{\"feet\": {\"middle\": \"x\"}}", "\"feet\".\"middle\"");
  expect_refused("{\"clips\": {\"dance\": \"x\"}}", "\"clips\".\"dance\"");
  expect_refused("[1, 2]", "not a JSON object");
}

/* The humanoid as built stands as it should: nothing to change. */
static void builtin_humanoid_is_already_standard(void **state) {
  (void)state;
  adapt_model *m = load(HUMANOID);
  adapt_rig_report r;
  adapt_error err;
  assert_true(adapt_rig_infer(m, NULL, &r, &err));
  assert_vec3_near(r.forward, 0, 0, 1, 0);
  assert_true(r.humanoid);
  assert_near(r.scale, 1, 0);
  assert_string_equal(r.missing, "");
  assert_false(adapt_rig_changes(m, NULL, &r));
  adapt_model_destroy(m);
}

/* The humanoid turned to face +x and made 100 times its size (a file in
** centimetres that faces sideways): inference alone turns it back and makes
** it 1.75 m, every joint where the original's is (scaled). */
static void a_sideways_giant_stands_up(void **state) {
  (void)state;
  adapt_model *m = load(HUMANOID);
  adapt_error err;
  adapt_rig_report turn = {0};
  turn.up = adapt_v3(0, 1, 0);
  turn.forward = adapt_v3(-1, 0, 0); /* "the file faces -x": turned so that -x goes to +z, +z to +x */
  turn.scale = 100;
  for (int k = 0; k < ADAPT_ROLE_COUNT; k++) turn.role_clip[k] = -1;
  adapt_model *sideways = adapt_rig_normalized(m, NULL, &turn, &err);
  if (!sideways) fail_msg("%s", err.message);
  adapt_rig_report r;
  assert_true(adapt_rig_infer(sideways, NULL, &r, &err));
  print_message("turned giant: forward (%g, %g, %g) from %s, height %.1f, scale %.5f (%s)\n", (double)r.forward.x, (double)r.forward.y,
                (double)r.forward.z, r.forward_from, (double)r.height, (double)r.scale, r.scale_from);
  assert_vec3_near(r.forward, 1, 0, 0, 0);
  assert_true(r.humanoid);
  assert_true(adapt_rig_changes(sideways, NULL, &r));
  adapt_model *n = adapt_rig_normalized(sideways, NULL, &r, &err);
  if (!n) fail_msg("%s", err.message);
  adapt_vec3 a[ADAPT_MAX_JOINTS], b[ADAPT_MAX_JOINTS];
  rest_positions(m, a);
  rest_positions(n, b);
  float k = 1.75f * 100.0f / r.height; /* n is 1.75 m tall: the original times 1.75 over its own height */
  for (int j = 0; j < m->skeleton->joint_count; j++)
    if (adapt_v3_length(adapt_v3_sub(adapt_v3_scale(a[j], k), b[j])) > 1e-3f)
      fail_msg("joint %s at (%.3f, %.3f, %.3f), the original's scaled at (%.3f, %.3f, %.3f)", m->skeleton->names[j], (double)b[j].x, (double)b[j].y,
               (double)b[j].z, (double)(a[j].x * k), (double)(a[j].y * k), (double)(a[j].z * k));
  assert_near(n->bounds_max.y - n->bounds_min.y, 1.75, 0.02);
  /* and it walks forward: the walk clip's travel is +z again */
  int walk = adapt_model_find_clip_index(n, "walk");
  assert_true(walk >= 0);
  assert_true(n->analysis[walk].velocity.z > 0.5f);
  assert_true(fabsf(n->analysis[walk].velocity.x) < 0.05f);
  adapt_model_destroy(n);
  adapt_model_destroy(sideways);
  adapt_model_destroy(m);
}

/* RiggedFigure names its joints without sides: hands and feet tagged by a
** profile, by name and by index, reach the skeleton and the joints below. */
static void profile_tags_and_roles(void **state) {
  (void)state;
  if (access(FIGURE, R_OK) != 0 || access(FOX, R_OK) != 0) { skip(); return; }
  adapt_model *m = load(FIGURE);
  const adapt_skeleton *s = m->skeleton;
  adapt_rig_report r;
  adapt_error err;
  assert_true(adapt_rig_infer(m, NULL, &r, &err));
  assert_non_null(strstr(r.missing, "hand.l"));
  assert_non_null(strstr(r.missing, "foot.r"));
  /* its last leg joints (feet) by name, its last arm joints (hands) by index */
  int la = adapt_skeleton_find(s, "leg_joint_L_5"), ra = adapt_skeleton_find(s, "leg_joint_R_5");
  int lw = adapt_skeleton_find(s, "arm_joint_L_3"), rw = adapt_skeleton_find(s, "arm_joint_R_3");
  if (la < 0 || ra < 0 || lw < 0 || rw < 0) fail_msg("RiggedFigure: its joints are not named as they were");
  char json[1024];
  snprintf(json, sizeof json, "{\"feet\": {\"left\": \"%s\", \"right\": \"%s\"}, \"tags\": {\"%d\": \"hand.l\", \"%d\": \"hand.r\"}}", s->names[la], s->names[ra], lw, rw);
  adapt_rig_profile p;
  if (!adapt_rig_profile_parse(json, "fig.rig.json", &p, &err)) fail_msg("%s", err.message);
  assert_true(adapt_rig_infer(m, &p, &r, &err));
  assert_string_equal(r.missing, "");
  adapt_model *n = adapt_rig_normalized(m, &p, &r, &err);
  if (!n) fail_msg("%s", err.message);
  assert_int_equal(n->skeleton->parts[la], ADAPT_PART_FOOT_L);
  assert_int_equal(n->skeleton->parts[ra], ADAPT_PART_FOOT_R);
  assert_int_equal(n->skeleton->parts[lw], ADAPT_PART_HAND_L);
  for (int j = 0; j < s->joint_count; j++) /* below a wrist: the hand, unless its name says otherwise */
    if (j != lw && adapt_skeleton_is_below(s, j, lw) && adapt_part_from_name(s->names[j]) == ADAPT_PART_NONE) assert_int_equal(n->skeleton->parts[j], ADAPT_PART_HAND_L);
  adapt_model_destroy(n);
  /* a joint it lacks is named */
  assert_true(adapt_rig_profile_parse("{\"tags\": {\"no_such_joint\": \"head\"}}", "fig.rig.json", &p, &err));
  assert_false(adapt_rig_infer(m, &p, &r, &err));
  assert_non_null(strstr(err.message, "no_such_joint"));
  adapt_model_destroy(m);
  /* the fox: 79 units tall, not a humanoid: centimetres; its Run plays walk */
  m = load(FOX);
  assert_true(adapt_rig_profile_parse("{\"clips\": {\"walk\": \"Run\", \"idle\": \"Survey\"}}", "fox.rig.json", &p, &err));
  assert_true(adapt_rig_infer(m, &p, &r, &err));
  assert_false(r.humanoid);
  assert_near(r.scale, 0.01, 1e-6);
  n = adapt_rig_normalized(m, &p, &r, &err);
  if (!n) fail_msg("%s", err.message);
  assert_int_equal(adapt_model_find_clip_index(n, "walk"), adapt_model_find_clip_index(n, "Run"));
  assert_int_equal(adapt_model_find_clip_index(n, "idle"), adapt_model_find_clip_index(n, "Survey"));
  assert_true(n->bounds_max.y - n->bounds_min.y < 1.0f);
  assert_true(adapt_rig_profile_parse("{\"clips\": {\"run\": \"Gallop\"}}", "fox.rig.json", &p, &err));
  assert_false(adapt_rig_infer(m, &p, &r, &err));
  assert_non_null(strstr(err.message, "Gallop"));
  adapt_model_destroy(n);
  adapt_model_destroy(m);
}

/* The clip library retargeted onto the humanoid itself gives back its own
** motion (every joint within 1 cm of the original through the walk, the
** same travel), and onto a copy 1.3 times its size the same motion scaled:
** the hips travel 1.3 times as far, planted feet stay planted. */
static void retargeting_returns_the_motion(void **state) {
  (void)state;
  adapt_model *m = load(HUMANOID);
  adapt_error err;
  adapt_model *same = adapt_retarget_model(m, m, &err);
  if (!same) fail_msg("%s", err.message);
  assert_int_equal(same->clip_count, m->clip_count);
  int walk = adapt_model_find_clip_index(m, "walk"), w2 = adapt_model_find_clip_index(same, "walk");
  adapt_xform la[ADAPT_MAX_JOINTS], lb[ADAPT_MAX_JOINTS], ma[ADAPT_MAX_JOINTS], mb[ADAPT_MAX_JOINTS];
  float worst = 0;
  for (int k = 0; k <= 20; k++) {
    float t = m->clips[walk]->duration * (float)k / 20.0f;
    adapt_sample_job a = {m->clips[walk], m->skeleton, t, true, true, la}, b = {same->clips[w2], same->skeleton, t, true, true, lb};
    adapt_sample_run(&a);
    adapt_sample_run(&b);
    adapt_l2m_job ja = {m->skeleton, la, ma, NULL}, jb = {same->skeleton, lb, mb, NULL};
    adapt_l2m_run(&ja);
    adapt_l2m_run(&jb);
    for (int j = 0; j < m->skeleton->joint_count; j++) worst = fmaxf(worst, adapt_v3_length(adapt_v3_sub(ma[j].t, mb[j].t)));
  }
  print_message("walk retargeted onto itself: every joint within %.2f mm\n", (double)worst * 1000);
  assert_true(worst < 0.01f);
  assert_near(same->analysis[w2].speed, m->analysis[walk].speed, 0.02);
  assert_true(same->analysis[w2].has_contact[0] && same->analysis[w2].has_contact[1]);
  adapt_model *big = adapt_model_scaled(m, 1.3f, &err), *onto = big ? adapt_retarget_model(big, m, &err) : NULL;
  if (!onto) fail_msg("%s", err.message);
  int w3 = adapt_model_find_clip_index(onto, "walk");
  assert_near(onto->analysis[w3].speed, 1.3 * m->analysis[walk].speed, 0.05);
  assert_true(onto->analysis[w3].foot_slide[0] < 0.03f && onto->analysis[w3].foot_slide[1] < 0.03f);
  /* a rig without feet cannot take it, and says which tag */
  adapt_model *fig = access(FIGURE, R_OK) == 0 ? load(FIGURE) : NULL;
  if (fig) {
    assert_null(adapt_retarget_model(fig, m, &err));
    assert_non_null(strstr(err.message, "foot.l"));
    adapt_model_destroy(fig);
  }
  adapt_model_destroy(onto);
  adapt_model_destroy(big);
  adapt_model_destroy(same);
  adapt_model_destroy(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(profiles_name_what_is_wrong),
    cmocka_unit_test(builtin_humanoid_is_already_standard),
    cmocka_unit_test(a_sideways_giant_stands_up),
    cmocka_unit_test(profile_tags_and_roles),
    cmocka_unit_test(retargeting_returns_the_motion),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
