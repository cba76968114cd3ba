/*
** test_locomotion.c -- the clip library's analysis and the velocity-driven
** locomotion: weights at canonical velocities, planted feet (foot slide per
** stride), is_running, and the play override.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "world/adapt_world.h"
#include "io/adapt_gltf.h"
#include "anim/choreographers/adapt_locomotion.h"
#include "test_util.h"
#include "adapt_transitions.h"

static adapt_model *humanoid;

static int setup(void **state) {
  (void)state;
  humanoid = adapt_model_load(ADAPT_ASSETS_BUILD_DIR "/humanoid.glb", NULL);
  return humanoid ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  adapt_model_destroy(humanoid);
  return 0;
}

static void clip_library(void **state) {
  (void)state;
  static const char *names[] = {"idle", "idle_look", "walk", "jog", "run", "strafe_left", "strafe_right", "walk_backward",
                                "turn_left", "turn_right", "beat", "point", "shrug", "wave", "G1", "G2", "phone_at_ear",
                                "sit_down", "sit_idle", "stand_up", "jump"};
  for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
    if (adapt_model_find_clip_index(humanoid, names[i]) < 0) fail_msg("the humanoid has no clip '%s'", names[i]);
  struct { const char *name; float vx, vz; } moving[] = {{"walk", 0, 1.4f}, {"jog", 0, 2.5f}, {"run", 0, 4.0f},
                                                         {"walk_backward", 0, -1.0f}, {"strafe_left", 1.0f, 0}, {"strafe_right", -1.0f, 0}};
  for (size_t i = 0; i < sizeof moving / sizeof moving[0]; i++) {
    int k = adapt_model_find_clip_index(humanoid, moving[i].name);
    const adapt_clip_analysis *a = &humanoid->analysis[k];
    assert_vec3_near(a->velocity, moving[i].vx, 0, moving[i].vz, 1e-3);
    assert_true(a->has_contact[0] && a->has_contact[1]);
    print_message("%-14s cycle %.2f s, left foot down %.2f-%.2f, slide %.1f / %.1f mm\n", moving[i].name, (double)a->cycle,
                  (double)a->contact_start[0], (double)a->contact_end[0], (double)a->foot_slide[0] * 1000, (double)a->foot_slide[1] * 1000);
    assert_true(a->foot_slide[0] <= 0.02f && a->foot_slide[1] <= 0.02f);
  }
  /* sitting keeps its hips travel in the pose; walking has root motion */
  assert_false(adapt_model_find_clip(humanoid, "sit_down")->has_root_motion);
  assert_true(adapt_model_find_clip(humanoid, "walk")->has_root_motion);
}

static float weight_of(const char *clip, float vx, float vz) {
  static const char *clips[] = {"idle", "walk", "jog", "run", "walk_backward", "strafe_left", "strafe_right"};
  float w[16];
  const char *names[16];
  int n = adapt_locomotion_weights(humanoid, clips, 7, vx, vz, w, names);
  float sum = 0, got = 0;
  for (int i = 0; i < n; i++) { sum += w[i]; if (!strcmp(names[i], clip)) got = w[i]; }
  assert_near(sum, 1, 1e-4);
  return got;
}

static void weights_at_canonical_velocities(void **state) {
  (void)state;
  assert_near(weight_of("idle", 0, 0), 1, 1e-4);
  assert_near(weight_of("walk", 0, 1.4f), 1, 1e-3);
  assert_near(weight_of("jog", 0, 2.5f), 1, 1e-3);
  assert_near(weight_of("run", 0, 4.0f), 1, 1e-3);
  assert_near(weight_of("walk_backward", 0, -1.0f), 1, 1e-3);
  assert_near(weight_of("strafe_left", 1.0f, 0), 1, 1e-3);
  assert_near(weight_of("strafe_right", -1.0f, 0), 1, 1e-3);
  /* in between: the neighbours share */
  float w = weight_of("walk", 0, 1.95f), j = weight_of("jog", 0, 1.95f);
  assert_true(w > 0.3f && w < 0.7f && j > 0.3f && j < 0.7f);
  assert_true(weight_of("idle", 0, 0.7f) > 0.3f && weight_of("walk", 0, 0.7f) > 0.3f);
  /* diagonal: forward and sideways, nothing backward */
  assert_true(weight_of("walk", 0.7f, 0.7f) > 0.2f && weight_of("strafe_left", 0.7f, 0.7f) > 0.2f);
  assert_near(weight_of("walk_backward", 0.7f, 0.7f), 0, 1e-3);
}

/* Drives a humanoid at (vx, vz) and measures how far the left foot drifts
** while down (the worst contact); *contacts says how many contacts of over
** 0.1 s were found in the 6 s measured. */
static float drive_and_measure_slide(float vx, float vz, float *running_flag, int *contacts) {
  adapt_world_desc d = {0};
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  d.asset_paths[1] = ADAPT_SOURCE_ASSETS;
  adapt_world *w = adapt_world_make(&d, NULL);
  adapt_character_desc cd = {.name = "runner", .model = "humanoid"};
  adapt_character_id id = adapt_world_spawn(w, &cd, NULL);
  assert_true(id != 0);
  adapt_vec3 v = adapt_v3(vx, 0, vz);
  adapt_character_drive(w, id, &v);
  adapt_character *c = adapt_world_character(w, id);
  adapt_character_face(w, id, ADAPT_FACE_FIXED, adapt_v3(0, 0, 0), 0, atan2f(vx, vz));
  adapt_character_set_heading(w, id, atan2f(vx, vz));
  int foot = adapt_skeleton_find(c->model->skeleton, "foot_l");
  for (int i = 0; i < 120; i++) adapt_world_step(w); /* weights settle */
  enum { N = 360 };
  adapt_vec3 p[N];
  float low = INFINITY;
  for (int i = 0; i < N; i++) {
    adapt_world_step(w);
    adapt_character_joint_world(w, id, foot, &p[i]);
    low = fminf(low, p[i].y);
  }
  float worst = 0;
  *contacts = 0;
  const float dt = 1.0f / 60.0f, slow = 0.2f * sqrtf(vx * vx + vz * vz) + 0.1f; /* as the clip analysis defines contact */
  for (int i = 1; i < N;) { /* each contact: low and slow */
    int start = i;
    while (i < N && p[i].y < low + 0.03f &&
           sqrtf((p[i].x - p[i - 1].x) * (p[i].x - p[i - 1].x) + (p[i].z - p[i - 1].z) * (p[i].z - p[i - 1].z)) / dt < slow)
      i++;
    if (i - start > 6) {
      (*contacts)++;
      for (int k = start; k < i; k++) {
        float dx = p[k].x - p[start].x, dz = p[k].z - p[start].z;
        worst = fmaxf(worst, sqrtf(dx * dx + dz * dz));
      }
    }
    i++;
  }
  if (running_flag) *running_flag = adapt_coord_flag(c->coord, "is_running");
  adapt_world_destroy(w);
  return worst;
}

static void feet_stay_planted(void **state) {
  (void)state;
  float running;
  int contacts;
  float walk = drive_and_measure_slide(0, 1.4f, &running, &contacts);
  print_message("foot slide while walking at 1.4 m/s: %.1f mm per stride over %d contacts\n", (double)walk * 1000, contacts);
  assert_true(contacts >= 4); /* about one stride a second: the measure saw the feet down */
  assert_true(walk <= 0.02f);
  assert_near(running, 0, 0);
  float between = drive_and_measure_slide(0, 1.95f, NULL, &contacts);
  print_message("foot slide between walk and jog (1.95 m/s): %.1f mm per stride over %d contacts\n", (double)between * 1000, contacts);
  assert_true(contacts >= 4);
  assert_true(between <= 0.05f); /* phases synchronized: the blend keeps its feet */
  float run = drive_and_measure_slide(0, 4.0f, &running, &contacts);
  print_message("foot slide running at 4 m/s: %.1f mm per stride over %d contacts\n", (double)run * 1000, contacts);
  assert_true(contacts >= 4);
  assert_true(run <= 0.03f);
  assert_near(running, 1, 0);
}

/* ---- gesture, sitting, jump ------------------------------------------- */

static adapt_world *world_with(int n, adapt_character_id *ids) {
  adapt_world_desc d = {0};
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  d.asset_paths[1] = ADAPT_SOURCE_ASSETS;
  adapt_world *w = adapt_world_make(&d, NULL);
  for (int i = 0; i < n; i++) {
    char name[16];
    snprintf(name, sizeof name, "c%d", i);
    adapt_character_desc cd = {.name = name, .model = "humanoid", .position = {(float)i * 3, 0, 0}};
    ids[i] = adapt_world_spawn(w, &cd, NULL);
    assert_true(ids[i] != 0);
  }
  return w;
}

static int send(adapt_world *w, adapt_character_id id, const char *node, const char *cmd, const adapt_value *args, int argc, adapt_error *err) {
  adapt_message m = {cmd, argc, args};
  return adapt_coord_send(adapt_world_character(w, id)->coord, node, &m, err);
}

static bool pop(adapt_world *w, adapt_character_id id, const char *name) {
  adapt_coord_event e;
  while (adapt_coord_pop_event(adapt_world_character(w, id)->coord, &e))
    if (!strcmp(e.name, name)) return true;
  return false;
}

/* Largest angular speed of any joint between two poses dt apart (rad/s). */
static float angular_speed(const adapt_xform *a, const adapt_xform *b, int n, float dt) {
  float worst = 0;
  for (int j = 0; j < n; j++) worst = fmaxf(worst, adapt_q_angle(a[j].r, b[j].r) / dt);
  return worst;
}

static void gesture_leaves_the_legs(void **state) {
  (void)state;
  adapt_character_id id[2];
  adapt_world *w = world_with(2, id);
  adapt_vec3 v = adapt_v3(0, 0, 1.4f);
  adapt_character_drive(w, id[0], &v);
  adapt_character_drive(w, id[1], &v);
  for (int i = 0; i < 30; i++) adapt_world_step(w);
  adapt_error err;
  adapt_value wave = {ADAPT_VALUE_STRING, {.string = "wave"}}, bad = {ADAPT_VALUE_STRING, {.string = "moonwalk"}};
  assert_int_equal(send(w, id[0], "gesture", "play", &wave, 1, &err), 1);
  assert_int_equal(send(w, id[0], "gesture", "play", &bad, 1, &err), -1);
  assert_non_null(strstr(err.message, "no clip named 'moonwalk'"));
  const adapt_skeleton *s = adapt_world_character(w, id[0])->model->skeleton;
  const int legs[] = {adapt_skeleton_find(s, "thigh_l"), adapt_skeleton_find(s, "shin_r"), adapt_skeleton_find(s, "foot_l")};
  int arm = adapt_skeleton_find(s, "upper_arm_r");
  float arm_diff = 0, worst = 0;
  adapt_xform prev[ADAPT_MAX_JOINTS];
  memcpy(prev, adapt_world_character(w, id[0])->local, sizeof(adapt_xform) * (size_t)s->joint_count);
  bool done = false;
  for (int i = 0; i < 200; i++) {
    adapt_world_step(w);
    const adapt_character *a = adapt_world_character(w, id[0]), *b = adapt_world_character(w, id[1]);
    for (int k = 0; k < 3; k++) assert_quat_near(a->local[legs[k]].r, b->local[legs[k]].r, 1e-5);
    arm_diff = fmaxf(arm_diff, adapt_q_angle(a->local[arm].r, b->local[arm].r));
    worst = fmaxf(worst, angular_speed(prev, a->local, s->joint_count, 1.0f / 60.0f));
    memcpy(prev, a->local, sizeof(adapt_xform) * (size_t)s->joint_count);
    done = done || pop(w, id[0], "done_animation");
  }
  assert_true(arm_diff > 1.0f); /* the arm went up */
  assert_true(done);
  float cur;
  assert_true(adapt_coord_weight(adapt_world_character(w, id[0])->coord, "gesture", &cur, NULL));
  assert_near(cur, 0, 1e-6); /* faded back out: the walking arm swing returns */
  print_message("gesture: fastest joint %.1f rad/s\n", (double)worst);
  assert_true(worst < 20.0f);
  adapt_world_destroy(w);
}

static void sit_and_stand(void **state) {
  (void)state;
  adapt_character_id id;
  adapt_world *w = world_with(1, &id);
  for (int i = 0; i < 30; i++) adapt_world_step(w);
  const adapt_character *c = adapt_world_character(w, id);
  const adapt_skeleton *s = c->model->skeleton;
  int hips = adapt_skeleton_find(s, "hips"), foot[2] = {adapt_skeleton_find(s, "foot_l"), adapt_skeleton_find(s, "foot_r")};
  adapt_vec3 start[2], p;
  for (int f = 0; f < 2; f++) adapt_character_joint_world(w, id, foot[f], &start[f]);
  adapt_error err;
  assert_int_equal(send(w, id, "sitting", "sit_down", NULL, 0, &err), 1);
  float slide = 0, worst = 0;
  adapt_xform prev[ADAPT_MAX_JOINTS];
  memcpy(prev, c->local, sizeof(adapt_xform) * (size_t)s->joint_count);
  bool sat = false, stood = false;
  for (int i = 0; i < 60 * 6; i++) {
    if (i == 60 * 3) assert_int_equal(send(w, id, "sitting", "stand_up", NULL, 0, &err), 1);
    adapt_world_step(w);
    for (int f = 0; f < 2; f++) {
      adapt_character_joint_world(w, id, foot[f], &p);
      slide = fmaxf(slide, sqrtf((p.x - start[f].x) * (p.x - start[f].x) + (p.z - start[f].z) * (p.z - start[f].z)));
    }
    worst = fmaxf(worst, angular_speed(prev, c->local, s->joint_count, 1.0f / 60.0f));
    memcpy(prev, c->local, sizeof(adapt_xform) * (size_t)s->joint_count);
    adapt_coord_event e;
    while (adapt_coord_pop_event(c->coord, &e)) {
      if (!strcmp(e.name, "done_sitting")) {
        sat = true;
        adapt_character_joint_world(w, id, hips, &p);
        assert_near(p.y, 0.50, 0.03);
        assert_near(adapt_coord_flag(c->coord, "is_sitting"), 1, 0);
      }
      if (!strcmp(e.name, "done_standing")) stood = true;
    }
  }
  assert_true(sat && stood);
  assert_near(adapt_coord_flag(c->coord, "is_sitting"), 0, 0);
  float loco, sit;
  adapt_coord_weight(c->coord, "locomotion", &loco, NULL);
  adapt_coord_weight(c->coord, "sitting", &sit, NULL);
  assert_near(loco, 1, 1e-6);
  assert_near(sit, 0, 1e-6);
  print_message("sit down and stand up: feet moved %.1f mm, fastest joint %.1f rad/s\n", (double)slide * 1000, (double)worst);
  assert_true(slide < 0.02f);
  assert_true(worst < 20.0f);
  adapt_world_destroy(w);
}

static void jump_lands_on_target(void **state) {
  (void)state;
  const adapt_vec3 targets[3] = {{0, 0, 0.8f}, {0, 0, 1.6f}, {0.6f, 0, 2.0f}};
  for (int t = 0; t < 3; t++) {
    adapt_character_id id;
    adapt_world *w = world_with(1, &id);
    adapt_character *c = adapt_world_character(w, id);
    c->heading = atan2f(targets[t].x, targets[t].z);
    adapt_character_face(w, id, ADAPT_FACE_FIXED, adapt_v3(0, 0, 0), 0, c->heading);
    adapt_value at = {ADAPT_VALUE_VEC3, {.vec3 = targets[t]}};
    adapt_error err;
    assert_int_equal(send(w, id, "jump", "jump", &at, 1, &err), 1);
    bool landed = false;
    for (int i = 0; i < 120 && !landed; i++) {
      adapt_world_step(w);
      landed = pop(w, id, "done_jumping");
    }
    assert_true(landed);
    float miss = sqrtf((c->position.x - targets[t].x) * (c->position.x - targets[t].x) + (c->position.z - targets[t].z) * (c->position.z - targets[t].z));
    print_message("jump to %.1f m: landed %.1f mm off\n", (double)adapt_v3_length(targets[t]), (double)miss * 1000);
    assert_true(miss < 0.05f);
    adapt_world_destroy(w);
  }
}

/* Feet on the plaza's ramp (tilted 8 degrees), standing and walking across. */
static void feet_on_uneven_ground(void **state) {
  (void)state;
  adapt_world_desc d = {0};
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  d.asset_paths[1] = ADAPT_SOURCE_ASSETS;
  adapt_world *w = adapt_world_make(&d, NULL);
  assert_true(adapt_world_add_environment(w, "plaza", adapt_xform_identity(), NULL));
  adapt_character_desc cd = {.name = "hiker", .model = "humanoid", .position = {-9, 0, -2.0f}};
  adapt_character_id id = adapt_world_spawn(w, &cd, NULL);
  const adapt_skeleton *s = adapt_world_character(w, id)->model->skeleton;
  int foot[2] = {adapt_skeleton_find(s, "foot_l"), adapt_skeleton_find(s, "foot_r")};
  const float ankle = 0.08f; /* the humanoid's ankle height over its sole */
  float worst_stand = 0, worst_walk = 0;
  for (int i = 0; i < 60; i++) adapt_world_step(w);
  for (int i = 0; i < 30; i++) {
    adapt_world_step(w);
    for (int f = 0; f < 2; f++) {
      adapt_vec3 p;
      float g;
      adapt_character_joint_world(w, id, foot[f], &p);
      assert_true(adapt_world_ground_height(w, p.x, p.z, p.y, &g));
      worst_stand = fmaxf(worst_stand, fabsf(p.y - ankle - g));
    }
  }
  adapt_vec3 v = adapt_v3(0, 0, 0.8f);
  adapt_character_drive(w, id, &v);
  adapt_vec3 prev[2];
  for (int f = 0; f < 2; f++) adapt_character_joint_world(w, id, foot[f], &prev[f]);
  for (int i = 0; i < 150; i++) { /* 2.5 s up the slope */
    adapt_world_step(w);
    for (int f = 0; f < 2; f++) {
      adapt_vec3 p;
      float g;
      adapt_character_joint_world(w, id, foot[f], &p);
      float speed = sqrtf((p.x - prev[f].x) * (p.x - prev[f].x) + (p.z - prev[f].z) * (p.z - prev[f].z)) * 60;
      float rise = fabsf(p.y - prev[f].y) * 60; /* a foot lifting (a step) is not planted */
      prev[f] = p;
      if (!adapt_world_ground_height(w, p.x, p.z, p.y, &g)) continue;
      if (speed < 0.05f && rise < 0.05f && p.y - ankle - g < 0.02f) /* planted: under 5 cm/s, not lifting, not a heel raise */
        worst_walk = fmaxf(worst_walk, fabsf(p.y - ankle - g));
    }
  }
  float g;
  adapt_world_ground_height(w, -9, adapt_world_character(w, id)->position.z, 1, &g);
  print_message("on the ramp: standing feet within %.1f mm of the ground, planted walking feet within %.1f mm (ground rose to %.2f m)\n",
                (double)worst_stand * 1000, (double)worst_walk * 1000, (double)g);
  assert_true(g > 0.2f); /* it really walked up */
  assert_true(worst_stand <= 0.01f);
  assert_true(worst_walk <= 0.015f); /* the walk's stance sinks the ankle ~1.2 cm below its standing height */
  adapt_world_destroy(w);
}

/* Planted feet through starts, stops and turns: locked by the foot_ik
** filter, they slide at most 5 cm per transition (the bench reports the
** figures); with locking off, the start drags a foot over 10 cm, so the
** measure sees what it is there to see. */
static void feet_locked_through_transitions(void **state) {
  (void)state;
  adapt_world_desc d = {0};
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  d.asset_paths[1] = ADAPT_SOURCE_ASSETS;
  adapt_error err;
  for (int t = 0; t < ADAPT_TRANSITION_COUNT; t++) {
    adapt_transition_slide r;
    if (!adapt_transition_measure(&d, NULL, (adapt_transition)t, &r, &err)) fail_msg("%s", err.message);
    print_message("%-8s planted foot slid %.1f cm at most, at up to %.2f m/s, over %d plants\n", adapt_transition_names[t],
                  (double)r.slide * 100, (double)r.max_speed, r.planted);
    assert_true(r.planted >= 1);
    assert_true(r.slide <= 0.05f);
  }
  /* the same graph with locking off */
  char src[600], dst[] = "/tmp/adapt-nolock-XXXXXX.graph.json";
  snprintf(src, sizeof src, "%s/humanoid.graph.json", ADAPT_SOURCE_ASSETS);
  FILE *in = fopen(src, "rb");
  assert_non_null(in);
  char text[16384];
  size_t n = fread(text, 1, sizeof text - 1, in);
  fclose(in);
  text[n] = '\0';
  cJSON *doc = cJSON_Parse(text);
  assert_non_null(doc);
  cJSON *node;
  cJSON_ArrayForEach(node, cJSON_GetObjectItem(doc, "nodes")) {
    const cJSON *filter = cJSON_GetObjectItem(node, "filter");
    if (cJSON_IsString(filter) && !strcmp(filter->valuestring, "foot_ik")) {
      cJSON *params = cJSON_AddObjectToObject(node, "params");
      cJSON_AddFalseToObject(params, "lock");
    }
  }
  int fd = mkstemps(dst, 11);
  assert_true(fd >= 0);
  char *out = cJSON_Print(doc);
  assert_true(write(fd, out, strlen(out)) == (ssize_t)strlen(out));
  close(fd);
  free(out);
  cJSON_Delete(doc);
  adapt_transition_slide loose;
  if (!adapt_transition_measure(&d, dst, ADAPT_START, &loose, &err)) fail_msg("%s", err.message);
  unlink(dst);
  print_message("without locking, the start drags a planted foot %.1f cm\n", (double)loose.slide * 100);
  assert_true(loose.slide > 0.10f);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(clip_library),
    cmocka_unit_test(weights_at_canonical_velocities),
    cmocka_unit_test(feet_stay_planted),
    cmocka_unit_test(feet_locked_through_transitions),
    cmocka_unit_test(gesture_leaves_the_legs),
    cmocka_unit_test(sit_and_stand),
    cmocka_unit_test(jump_lands_on_target),
    cmocka_unit_test(feet_on_uneven_ground),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
