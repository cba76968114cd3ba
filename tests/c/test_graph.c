/*
** test_graph.c -- building, validating and ordering pose graphs; every
** malformed-graph error; the paper's Figure 4/5 derivation; rearranging.
*/
#include <stdlib.h>
#include <string.h>

#include "anim/adapt_graph.h"
#include "io/adapt_gltf.h"
#include "test_util.h"

static adapt_registry reg;
static adapt_model *humanoid;

static int setup(void **state) {
  (void)state;
  adapt_registry_init(&reg);
  humanoid = adapt_model_load(ADAPT_ASSETS_BUILD_DIR "/humanoid.glb", NULL);
  return humanoid ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  adapt_model_destroy(humanoid);
  return 0;
}

static adapt_graph *build(const char *json, adapt_error *err) {
  cJSON *doc = cJSON_Parse(json);
  if (!doc) fail_msg("test JSON does not parse: %s", json);
  adapt_graph *g = adapt_graph_build(doc, "test.json", humanoid, &reg, err);
  cJSON_Delete(doc);
  return g;
}

static void order_of(const adapt_graph *g, char *out, size_t cap) {
  out[0] = '\0';
  for (int k = 0; k < g->node_count; k++) {
    strncat(out, g->nodes[g->order[k]].name, cap - strlen(out) - 2);
    if (k + 1 < g->node_count) strncat(out, " ", cap - strlen(out) - 1);
  }
}

static void humanoid_graph_is_figure_3(void **state) {
  (void)state;
  adapt_error err;
  adapt_graph *g = adapt_graph_load(ADAPT_SOURCE_ASSETS "/humanoid.graph.json", humanoid, &reg, &err);
  if (!g) fail_msg("%s", err.message);
  char order[512];
  order_of(g, order, sizeof order);
  assert_string_equal(order, "sitting locomotion jump gesture body jump_blend feet gesture_blend gaze gaze_blend reach reach_blend reach_l reach_l_blend reaction reaction_blend head head_blend");
  assert_int_equal(g->slot_count, 10); /* 9 choreographers (a reach per arm) and the foot_ik filter */
  assert_int_equal(g->weight_count, 9);
  const adapt_graph_node *gaze = &g->nodes[adapt_graph_find_node(g, "gaze")];
  assert_int_equal(gaze->type->kind, ADAPT_TRANSFORMER);
  assert_int_equal(gaze->mask.covered_count, 5); /* spine, spine1, chest, neck, head */
  const adapt_graph_node *gb = &g->nodes[adapt_graph_find_node(g, "gesture_blend")];
  assert_true(gb->inputs[0].complement);       /* the (1 - w, w) node */
  assert_int_equal(gb->inputs[0].weight, gb->inputs[1].weight);
  assert_int_equal(g->nodes[g->output].mask.covered_count, 26);
  char *dot = adapt_graph_dot(g);
  assert_non_null(strstr(dot, "digraph \"humanoid\""));
  assert_non_null(strstr(dot, "\"gesture_blend\" -> \"gaze\""));
  assert_non_null(strstr(dot, "\"feet\" [shape=diamond"));
  assert_non_null(strstr(dot, "label=\"1 - gesture\""));
  free(dot);
  adapt_graph_destroy(g);
}

/* Every validation error, each naming the file and (where there is one) the node. */
static void malformed_graphs(void **state) {
  (void)state;
  static const struct { const char *json, *expect; } cases[] = {
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"blend\":[\"b\",\"c\"]},{\"name\":\"b\",\"choreographer\":\"passthrough\",\"input\":\"a\"},"
     "{\"name\":\"c\",\"choreographer\":\"clip_player\"}]}", "cycle through nodes a, b"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"passthrough\",\"input\":\"ghost\"}]}", "node 'a': input 'ghost' is not a node"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"blend\":[\"b\",\"ghost\"]},{\"name\":\"b\",\"choreographer\":\"clip_player\"}]}", "node 'a': blend input 2 comes from 'ghost'"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"moonwalker\"}]}", "node 'a': unknown choreographer type 'moonwalker'"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\",\"shadow\":{\"joints\":[\"tail\"]}}]}", "node 'a': shadow.joints: the skeleton has no joint named 'tail'"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\",\"shadow\":{\"parts\":[\"wing.l\"]}}]}", "unknown body part 'wing.l'"},
    {"{\"output\":\"a\",\"weights\":{\"gaze\":0},\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\"}]}", "weight 'gaze' is given a value but no blend input uses it"},
    {"{\"output\":\"b\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\"},{\"name\":\"b\",\"choreographer\":\"clip_player\",\"input\":\"a\"}]}", "node 'b': 'clip_player' is a generator and takes no input"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"passthrough\"}]}", "node 'a': a transformer needs an 'input' node"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\",\"shadwo\":{}}]}", "node 'a': unknown field 'shadwo'"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\"},{\"name\":\"a\",\"choreographer\":\"clip_player\"}]}", "node 'a': two nodes have this name"},
    {"{\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\"}]}", "'output' must name the final node"},
    {"{\"output\":\"z\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\"}]}", "output 'z' is not a node"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"blend\":[\"b\"]},{\"name\":\"b\",\"choreographer\":\"clip_player\"}]}", "node 'a': 'blend' must list 2 to"},
    {"{\"output\":\"f\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\"},{\"name\":\"f\",\"filter\":\"clamp\",\"input\":\"a\",\"shadow\":{\"all\":true},\"params\":{\"limits\":{}}}]}", "a filter covers what its input covers"},
    {"{\"output\":\"f\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\"},{\"name\":\"f\",\"filter\":\"clamp\",\"input\":\"a\",\"params\":{\"limits\":{\"elbow\":{\"swing\":10}}}}]}", "clamp 'f': no joint named 'elbow'"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\",\"params\":{\"clip\":\"tango\"}}]}", "no clip named 'tango'"},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"filter\":\"clip_player\"}]}", "'clip_player' is a choreographer: use \"choreographer\""},
    {"{\"output\":\"a\",\"nodes\":[{\"name\":\"a\",\"choreographer\":\"clip_player\",\"shadow\":{\"all\":true,\"exclude_below\":\"hips\"}}]}", "the shadow covers no joint"},
    {"{\"output\":\"a\",\"nodes\":[]}", "'nodes' must be a non-empty list"},
    {"[1,2]", "a graph must be an object"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    adapt_error err;
    adapt_graph *g = build(cases[i].json, &err);
    if (g) { adapt_graph_destroy(g); fail_msg("case %zu built but should fail with '%s'", i, cases[i].expect); }
    if (!strstr(err.message, "test.json")) fail_msg("case %zu: the message does not name the file: %s", i, err.message);
    if (!strstr(err.message, cases[i].expect)) fail_msg("case %zu: expected '%s' in: %s", i, cases[i].expect, err.message);
  }
  adapt_error err;
  assert_null(adapt_graph_load("/nonexistent/graph.json", humanoid, &reg, &err));
  assert_int_equal(err.status, ADAPT_ERR_IO);
}

/* The paper's Figure 4/5: on a 32-joint model, locomotion (full body),
** gesture (upper body), gaze tracking (spine to head) and reaching (one arm)
** derive to the order locomotion, gesture, gaze, reaching. */
static void figure_5_derivation(void **state) {
  (void)state;
  static const char *names[32] = {
    "hips", "spine", "spine1", "spine2", "chest", "neck", "head", "head_end",
    "clavicle_l", "upper_arm_l", "forearm_l", "hand_l", "finger1_l", "finger2_l",
    "clavicle_r", "upper_arm_r", "forearm_r", "hand_r", "finger1_r", "finger2_r",
    "thigh_l", "shin_l", "foot_l", "toes_l", "toe_end_l",
    "thigh_r", "shin_r", "foot_r", "toes_r", "toe_end_r", "jaw", "eye_l"};
  static const int parents[32] = {-1, 0, 1, 2, 3, 4, 5, 6, 4, 8, 9, 10, 11, 12, 4, 14, 15, 16, 17, 18,
                                  0, 20, 21, 22, 23, 0, 25, 26, 27, 28, 6, 6};
  adapt_skeleton_desc d = {0};
  d.joint_count = 32; d.parents = parents; d.names = names;
  adapt_model m;
  memset(&m, 0, sizeof m);
  m.skeleton = adapt_skeleton_make(&d, NULL);
  assert_non_null(m.skeleton);
  const char *nodes =
    "[{\"name\":\"reaching\",\"choreographer\":\"passthrough\",\"shadow\":{\"below\":\"clavicle_r\",\"exclude\":[\"finger1_r\",\"finger2_r\"]}},"
    " {\"name\":\"gaze\",\"choreographer\":\"passthrough\",\"shadow\":{\"joints\":[\"spine1\",\"spine2\",\"chest\",\"neck\",\"head\"]}},"
    " {\"name\":\"locomotion\",\"choreographer\":\"clip_player\",\"shadow\":{\"all\":true}},"
    " {\"name\":\"gesture\",\"choreographer\":\"clip_player\",\"shadow\":{\"below\":\"spine\"}}]";
  cJSON *list = cJSON_Parse(nodes);
  adapt_error err;
  cJSON *doc = adapt_graph_derive(list, "fig5", "fig5", &m, &reg, &err);
  if (!doc) fail_msg("%s", err.message);
  adapt_graph *g = adapt_graph_build(doc, "fig5", &m, &reg, &err);
  if (!g) fail_msg("%s", err.message);
  char order[512];
  order_of(g, order, sizeof order);
  assert_string_equal(order, "locomotion gesture blend_gesture gaze blend_gaze reaching blend_reaching");
  assert_string_equal(g->nodes[g->output].name, "blend_reaching");
  assert_string_equal(g->nodes[g->nodes[adapt_graph_find_node(g, "reaching")].input].name, "blend_gaze");
  /* the numbers behind the order */
  adapt_specificity sp[4];
  const char *which[4] = {"locomotion", "gesture", "gaze", "reaching"};
  for (int i = 0; i < 4; i++) {
    adapt_graph_specificity(m.skeleton, &g->nodes[adapt_graph_find_node(g, which[i])].mask, &sp[i]);
    print_message("%-10s C_d=%d C_v=%d S=%.3f\n", which[i], sp[i].depth, sp[i].coverage, (double)sp[i].specificity);
  }
  assert_int_equal(sp[0].coverage, 32);
  assert_int_equal(sp[2].coverage, 5);
  assert_int_equal(sp[3].coverage, 4);
  for (int i = 1; i < 4; i++) assert_true(sp[i - 1].specificity < sp[i].specificity);
  adapt_graph_destroy(g);
  cJSON_Delete(doc);
  cJSON_Delete(list);
  adapt_skeleton_destroy(m.skeleton);
}

static void swap_rearranges_priority(void **state) {
  (void)state;
  adapt_error err;
  adapt_graph *g = adapt_graph_load(ADAPT_SOURCE_ASSETS "/humanoid.graph.json", humanoid, &reg, &err);
  assert_non_null(g);
  assert_true(adapt_graph_swap(g, "gaze", "reach", &err));
  char order[512];
  order_of(g, order, sizeof order);
  assert_string_equal(order, "sitting locomotion jump gesture body jump_blend feet gesture_blend reach gaze_blend gaze reach_blend reach_l reach_l_blend reaction reaction_blend head head_blend");
  /* reach now re-solves on the gesture blend, gaze on top of reach; each kept its weight */
  int gb = adapt_graph_find_node(g, "gaze_blend"), rb = adapt_graph_find_node(g, "reach_blend");
  assert_string_equal(g->nodes[g->nodes[gb].inputs[1].from].name, "reach");
  assert_string_equal(g->weight_names[g->nodes[gb].inputs[1].weight], "reach");
  assert_string_equal(g->weight_names[g->nodes[gb].inputs[0].weight], "reach"); /* its complement follows */
  assert_string_equal(g->nodes[g->nodes[rb].inputs[1].from].name, "gaze");
  assert_string_equal(g->nodes[g->nodes[adapt_graph_find_node(g, "gaze")].input].name, "gaze_blend");
  assert_int_equal(g->version, 1);
  assert_false(adapt_graph_swap(g, "gaze", "body", &err));
  assert_non_null(strstr(err.message, "must both be choreographers"));
  assert_false(adapt_graph_swap(g, "gaze", "nobody", &err));
  /* swapping back restores the original order */
  assert_true(adapt_graph_swap(g, "gaze", "reach", &err));
  order_of(g, order, sizeof order);
  assert_string_equal(order, "sitting locomotion jump gesture body jump_blend feet gesture_blend gaze gaze_blend reach reach_blend reach_l reach_l_blend reaction reaction_blend head head_blend");
  adapt_graph_destroy(g);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(humanoid_graph_is_figure_3),
    cmocka_unit_test(malformed_graphs),
    cmocka_unit_test(figure_5_derivation),
    cmocka_unit_test(swap_rearranges_priority),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
