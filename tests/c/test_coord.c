/*
** test_coord.c -- the coordinator: bypass skips updates, weight fades take
** the expected time, message relay, broadcast flags and events, filters,
** layering (upper body over legs), rearranging shared graphs at run time.
*/
#include <stdlib.h>
#include <string.h>

#include "anim/adapt_coord.h"
#include "io/adapt_gltf.h"
#include "test_util.h"

static adapt_registry reg;
static adapt_model *humanoid;
static adapt_graph *figure3;
static adapt_coord_scratch *scratch;

static int setup(void **state) {
  (void)state;
  adapt_registry_init(&reg);
  humanoid = adapt_model_load(ADAPT_ASSETS_BUILD_DIR "/humanoid.glb", NULL);
  if (!humanoid) return -1;
  adapt_error err;
  figure3 = adapt_graph_load(ADAPT_SOURCE_ASSETS "/humanoid.graph.json", humanoid, &reg, &err);
  scratch = adapt_coord_scratch_make();
  return figure3 && scratch ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  adapt_graph_destroy(figure3);
  adapt_coord_scratch_destroy(scratch);
  adapt_model_destroy(humanoid);
  return 0;
}

static adapt_coord *make(const adapt_graph *g) {
  adapt_error err;
  adapt_coord *c = adapt_coord_make(g, &err);
  if (!c) fail_msg("%s", err.message);
  return c;
}

static void step(adapt_coord *c, int n, adapt_xform *out) {
  adapt_coord_frame f = {{0, 0, 0}, {0, 0, 0}, 0, 1.0f / 60.0f, NULL, NULL, NULL};
  adapt_xform tmp[ADAPT_MAX_JOINTS];
  for (int i = 0; i < n; i++) adapt_coord_update(c, &f, scratch, out ? out : tmp, NULL);
}

static int send(adapt_coord *c, const char *node, const char *cmd, const char *clip, bool loop) {
  adapt_value v[2] = {{ADAPT_VALUE_STRING, {.string = clip}}, {ADAPT_VALUE_BOOL, {.boolean = loop}}};
  adapt_message m = {cmd, clip ? 2 : 0, v};
  adapt_error err;
  int n = adapt_coord_send(c, node, &m, &err);
  if (n < 0) print_message("send: %s\n", err.message);
  return n;
}

static void bypass_skips_updates(void **state) {
  (void)state;
  adapt_coord *c = make(figure3);
  step(c, 1, NULL);
  adapt_coord_stats st = adapt_coord_last_stats(c);
  /* only locomotion (and the foot_ik filter after it) run: sitting, jump,
     gesture and the five transformers (gaze, both reaches, reaction, head) are bypassed */
  assert_int_equal(st.updated, 2);
  assert_int_equal(st.skipped, 8);
  adapt_error err;
  assert_true(adapt_coord_set_weight_now(c, "gaze", 1, &err));
  assert_true(adapt_coord_set_weight_now(c, "gesture", 1, &err));
  step(c, 1, NULL);
  st = adapt_coord_last_stats(c);
  assert_int_equal(st.updated, 4);
  assert_int_equal(st.skipped, 6);
  adapt_coord_destroy(c);
}

static void weight_fades_take_the_expected_time(void **state) {
  (void)state;
  adapt_coord *c = make(figure3);
  adapt_error err;
  float cur, target;
  assert_true(adapt_coord_set_weight(c, "gesture", 1, 0, &err)); /* default 2.0 per second: 0.5 s */
  step(c, 15, NULL);
  assert_true(adapt_coord_weight(c, "gesture", &cur, &target));
  assert_near(cur, 0.5, 1e-4);
  assert_near(target, 1, 0);
  step(c, 14, NULL);
  assert_true(adapt_coord_weight(c, "gesture", &cur, NULL));
  assert_true(cur < 1.0f);
  step(c, 1, NULL);
  assert_true(adapt_coord_weight(c, "gesture", &cur, NULL));
  assert_near(cur, 1, 1e-6);
  /* a slower rate: 0.5 per second takes 2 s to fade out */
  assert_true(adapt_coord_set_weight(c, "gesture", 0, 0.5f, &err));
  step(c, 60, NULL);
  assert_true(adapt_coord_weight(c, "gesture", &cur, NULL));
  assert_near(cur, 0.5, 1e-4);
  step(c, 60, NULL);
  assert_true(adapt_coord_weight(c, "gesture", &cur, NULL));
  assert_near(cur, 0, 1e-6);
  assert_false(adapt_coord_set_weight(c, "charisma", 1, 0, &err));
  assert_non_null(strstr(err.message, "no weight named 'charisma'"));
  adapt_coord_destroy(c);
}

static void messages_are_relayed(void **state) {
  (void)state;
  adapt_coord *c = make(figure3);
  assert_int_equal(send(c, "gesture", "play", "walk", true), 1);
  assert_int_equal(send(c, NULL, "play", "idle", true), 2); /* locomotion and gesture take "play" */
  adapt_value v = {ADAPT_VALUE_STRING, {.string = "tango"}};
  adapt_message bad = {"play", 1, &v};
  adapt_error err;
  assert_int_equal(adapt_coord_send(c, "gesture", &bad, &err), -1);
  assert_non_null(strstr(err.message, "no clip named 'tango'"));
  adapt_message to_blend = {"play", 1, &v};
  assert_int_equal(adapt_coord_send(c, "body", &to_blend, &err), -1);
  assert_non_null(strstr(err.message, "does not accept"));
  assert_int_equal(adapt_coord_send(c, "nobody", &to_blend, &err), -1);
  adapt_message unknown = {"juggle", 0, NULL};
  assert_int_equal(adapt_coord_send(c, NULL, &unknown, &err), -1);
  assert_non_null(strstr(err.message, "no node of graph 'humanoid' accepts 'juggle'"));
  adapt_coord_destroy(c);
}

/* A gesture at full weight owns the upper body; the legs stay locomotion's. */
static void upper_body_layers_over_legs(void **state) {
  (void)state;
  adapt_coord *c = make(figure3);
  adapt_error err;
  send(c, "locomotion", "play", "walk", true);
  send(c, "gesture", "play", "idle_look", true);
  assert_true(adapt_coord_set_weight_now(c, "gesture", 1, &err));
  adapt_xform out[ADAPT_MAX_JOINTS], walk[ADAPT_MAX_JOINTS], look[ADAPT_MAX_JOINTS];
  step(c, 20, out);
  /* the legs: what they are without the gesture (the foot_ik filter holds planted feet) */
  adapt_coord *legs_only = make(figure3);
  send(legs_only, "locomotion", "play", "walk", true);
  adapt_xform plain[ADAPT_MAX_JOINTS];
  step(legs_only, 20, plain);
  adapt_coord_destroy(legs_only);
  const adapt_skeleton *s = humanoid->skeleton;
  adapt_sample_job jw = {adapt_model_find_clip(humanoid, "walk"), s, 20.0f / 60.0f, true, true, walk};
  adapt_sample_job jl = {adapt_model_find_clip(humanoid, "idle_look"), s, 20.0f / 60.0f, true, true, look};
  adapt_sample_run(&jw);
  adapt_sample_run(&jl);
  int head = adapt_skeleton_find(s, "head"), shin = adapt_skeleton_find(s, "shin_l"), spine1 = adapt_skeleton_find(s, "spine1");
  assert_quat_near(out[head].r, look[head].r, 1e-4);
  assert_quat_near(out[spine1].r, look[spine1].r, 1e-4);
  assert_quat_near(out[shin].r, plain[shin].r, 1e-4);
  assert_true(adapt_q_angle(out[spine1].r, plain[spine1].r) > 1e-3); /* and the gesture did change the upper body */
  (void)walk;
  adapt_coord_destroy(c);
}

static void events_and_flags(void **state) {
  (void)state;
  const char *json =
    "{\"output\":\"watch\",\"nodes\":["
    "{\"name\":\"locomotion\",\"choreographer\":\"clip_player\",\"params\":{\"clip\":\"idle\"}},"
    "{\"name\":\"watch\",\"filter\":\"condition\",\"input\":\"locomotion\","
    " \"params\":{\"joint\":\"hand_l\",\"from\":\"clavicle_l\",\"above\":0.3,\"flag\":\"arm_long\",\"event\":\"arm_extended\"}}]}";
  cJSON *doc = cJSON_Parse(json);
  adapt_error err;
  adapt_graph *g = adapt_graph_build(doc, "events.json", humanoid, &reg, &err);
  cJSON_Delete(doc);
  if (!g) fail_msg("%s", err.message);
  adapt_coord *c = make(g);
  step(c, 3, NULL);
  assert_near(adapt_coord_flag(c, "arm_long"), 1, 0);
  assert_near(adapt_coord_flag(c, "never_set"), 0, 0);
  adapt_coord_event e;
  assert_true(adapt_coord_pop_event(c, &e)); /* raised once, on the rising edge */
  assert_string_equal(e.name, "arm_extended");
  assert_string_equal(e.node, "watch");
  assert_false(adapt_coord_pop_event(c, &e));
  /* a clip played once raises done_animation when it ends (walk lasts 1 s) */
  send(c, "locomotion", "play", "walk", false);
  step(c, 59, NULL);
  assert_int_equal(adapt_coord_event_count(c), 0);
  step(c, 2, NULL);
  assert_true(adapt_coord_pop_event(c, &e));
  assert_string_equal(e.name, "done_animation");
  assert_string_equal(e.node, "locomotion");
  adapt_coord_destroy(c);
  adapt_graph_destroy(g);
}

static void clamp_filter_limits_joints(void **state) {
  (void)state;
  const char *json =
    "{\"output\":\"limits\",\"nodes\":["
    "{\"name\":\"locomotion\",\"choreographer\":\"clip_player\",\"params\":{\"clip\":\"walk\"}},"
    "{\"name\":\"limits\",\"filter\":\"clamp\",\"input\":\"locomotion\",\"params\":{\"limits\":{"
    " \"forearm_l\":{\"swing\":3,\"twist\":0}, \"thigh_r\":{\"swing\":5,\"twist\":0}}}}]}";
  cJSON *doc = cJSON_Parse(json);
  adapt_error err;
  adapt_graph *g = adapt_graph_build(doc, "clamp.json", humanoid, &reg, &err);
  cJSON_Delete(doc);
  if (!g) fail_msg("%s", err.message);
  adapt_coord *c = make(g);
  const adapt_skeleton *s = humanoid->skeleton;
  int fa = adapt_skeleton_find(s, "forearm_l"), th = adapt_skeleton_find(s, "thigh_r"), sh = adapt_skeleton_find(s, "shin_r");
  float max_fa = 0, max_th = 0, max_sh = 0;
  adapt_xform out[ADAPT_MAX_JOINTS];
  for (int i = 0; i < 60; i++) {
    step(c, 1, out);
    max_fa = fmaxf(max_fa, adapt_q_angle(out[fa].r, s->rest[fa].r));
    max_th = fmaxf(max_th, adapt_q_angle(out[th].r, s->rest[th].r));
    max_sh = fmaxf(max_sh, adapt_q_angle(out[sh].r, s->rest[sh].r));
  }
  assert_true(max_fa <= 3.0f * ADAPT_PI / 180 + 1e-4f);
  assert_true(max_th <= 5.0f * ADAPT_PI / 180 + 1e-4f);
  assert_true(max_sh > 20.0f * ADAPT_PI / 180); /* unlimited joints keep their motion */
  adapt_coord_destroy(c);
  adapt_graph_destroy(g);
}

static void rearranging_a_shared_graph(void **state) {
  (void)state;
  adapt_error err;
  adapt_graph *g = adapt_graph_load(ADAPT_SOURCE_ASSETS "/humanoid.graph.json", humanoid, &reg, &err);
  adapt_coord *a = make(g), *b = make(g);
  assert_true(adapt_coord_set_weight_now(a, "gaze", 1, &err));
  step(a, 5, NULL);
  step(b, 5, NULL);
  assert_true(adapt_graph_swap(g, "gaze", "reach", &err));
  adapt_xform out[ADAPT_MAX_JOINTS];
  step(a, 5, out); /* both keep running on the rearranged graph, with their own state */
  step(b, 5, NULL);
  assert_int_equal(adapt_coord_last_stats(a).updated, 3); /* locomotion, feet, gaze */
  assert_int_equal(adapt_coord_last_stats(b).updated, 2);
  for (int j = 0; j < humanoid->skeleton->joint_count; j++) assert_near(adapt_q_dot(out[j].r, out[j].r), 1, 1e-5);
  print_message("coordinator bytes per character: %zu (shadow joints %zu = %zu bytes)\n", adapt_coord_bytes(a),
                g->shadow_joints, g->shadow_joints * 28);
  assert_true(adapt_coord_bytes(a) < 16384); /* 9 choreographer states (the ragdoll the largest) and their shadows */
  adapt_coord_destroy(a);
  adapt_coord_destroy(b);
  adapt_graph_destroy(g);
}

static void contributions_mix_by_weight(void **state) {
  (void)state;
  adapt_coord *c = make(figure3);
  adapt_error err;
  adapt_coord_track_contributions(c, true);
  assert_true(adapt_coord_set_weight_now(c, "gesture", 0.25f, &err));
  step(c, 1, NULL);
  int S = figure3->slot_count, J = humanoid->skeleton->joint_count;
  float *w = calloc((size_t)(J * S), sizeof(float));
  assert_true(adapt_coord_contributions(c, w, J * S));
  int head = adapt_skeleton_find(humanoid->skeleton, "head"), shin = adapt_skeleton_find(humanoid->skeleton, "shin_l");
  int loco = figure3->nodes[adapt_graph_find_node(figure3, "locomotion")].slot, gest = figure3->nodes[adapt_graph_find_node(figure3, "gesture")].slot;
  assert_near(w[head * S + loco], 0.75, 1e-5);
  assert_near(w[head * S + gest], 0.25, 1e-5);
  assert_near(w[shin * S + loco], 1.0, 1e-6);
  assert_near(w[shin * S + gest], 0.0, 0);
  free(w);
  adapt_coord_destroy(c);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(bypass_skips_updates),
    cmocka_unit_test(weight_fades_take_the_expected_time),
    cmocka_unit_test(messages_are_relayed),
    cmocka_unit_test(upper_body_layers_over_legs),
    cmocka_unit_test(events_and_flags),
    cmocka_unit_test(clamp_filter_limits_joints),
    cmocka_unit_test(rearranging_a_shared_graph),
    cmocka_unit_test(contributions_mix_by_weight),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
