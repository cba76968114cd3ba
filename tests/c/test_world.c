/*
** test_world.c -- handles, spawning, clip playback with root motion, the RNG
** and asset resolution.
*/
#include <stdlib.h>
#include <string.h>

#include "world/adapt_trace.h"
#include "world/adapt_body.h"
#include "world/adapt_props.h"
#include "world/adapt_world.h"
#include "test_util.h"

static adapt_world *make(uint64_t seed) {
  adapt_world_desc d = {0};
  d.seed = seed;
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  adapt_error err;
  adapt_world *w = adapt_world_make(&d, &err);
  if (!w) fail_msg("%s", err.message);
  return w;
}

static adapt_character_id spawn(adapt_world *w, const char *name, float x, float z, float heading) {
  adapt_character_desc d = {.name = name, .model = "humanoid", .position = {x, 0, z}, .heading = heading};
  adapt_error err;
  adapt_character_id id = adapt_world_spawn(w, &d, &err);
  if (!id) fail_msg("%s", err.message);
  return id;
}

static void handles_detect_stale_ids(void **state) {
  (void)state;
  adapt_world *w = make(1);
  adapt_character_id a = spawn(w, "a", 0, 0, 0), b = spawn(w, "b", 1, 0, 0);
  assert_int_not_equal(a, b);
  assert_int_equal(adapt_world_find(w, "b"), b);
  assert_true(adapt_world_despawn(w, a));
  assert_null(adapt_world_character(w, a));
  assert_false(adapt_world_despawn(w, a));
  adapt_character_id c = spawn(w, "c", 2, 0, 0); /* reuses a's slot with a new generation */
  assert_int_not_equal(c, a);
  assert_null(adapt_world_character(w, a));
  assert_non_null(adapt_world_character(w, c));
  adapt_character_id ids[4];
  assert_int_equal(adapt_world_characters(w, ids, 4), 2);
  assert_int_equal(ids[0], b); /* spawn order, not slot order */
  assert_int_equal(ids[1], c);
  assert_null(adapt_world_character(w, 0));
  assert_null(adapt_world_character(w, 0xffffffffu));
  adapt_world_destroy(w);
}

/* A slot used 65535 times is spent: its handles never come round again, so
** the first handle into it stays stale for ever (it used to name the object
** made 65535 uses later). */
static void handles_never_wrap(void **state) {
  (void)state;
  adapt_world *w = make(1);
  adapt_error err;
  adapt_prop_id first = adapt_world_place(w, adapt_v3(0, 0, 0), 0.1f, 1.0f, &err);
  assert_int_not_equal(first, 0);
  assert_true(adapt_world_remove_prop(w, first));
  for (int i = 0; i < 70000; i++) {
    adapt_prop_id p = adapt_world_place(w, adapt_v3(0, 0, 0), 0.1f, 1.0f, &err);
    if (p == first) fail_msg("use %d of the slot gave back the first handle", i + 2);
    assert_null(adapt_world_prop(w, first));
    assert_true(adapt_world_remove_prop(w, p));
  }
  adapt_world_destroy(w);
}

static void spawn_errors(void **state) {
  (void)state;
  adapt_world *w = make(1);
  adapt_error err;
  spawn(w, "dup", 0, 0, 0);
  adapt_character_desc d = {.name = "dup", .model = "humanoid", .position = {0, 0, 0}, .heading = 0};
  assert_int_equal(adapt_world_spawn(w, &d, &err), 0);
  assert_non_null(strstr(err.message, "already exists"));
  adapt_character_desc missing = {.name = "m", .model = "no_such_model", .position = {0, 0, 0}, .heading = 0};
  assert_int_equal(adapt_world_spawn(w, &missing, &err), 0);
  assert_int_equal(err.status, ADAPT_ERR_NOT_FOUND);
  assert_non_null(strstr(err.message, "no_such_model"));
  adapt_character_desc nan_pos = {.name = "n", .model = "humanoid", .position = {NAN, 0, 0}, .heading = 0};
  assert_int_equal(adapt_world_spawn(w, &nan_pos, &err), 0);
  adapt_character_desc stat = {.name = "s", .model = "plaza", .position = {0, 0, 0}, .heading = 0};
  assert_int_equal(adapt_world_spawn(w, &stat, &err), 0);
  assert_non_null(strstr(err.message, "no skeleton"));
  adapt_world_desc bad = {0};
  bad.dt = -1;
  assert_null(adapt_world_make(&bad, &err));
  adapt_world_destroy(w);
}

static void walk_root_motion_follows_heading(void **state) {
  (void)state;
  adapt_world *w = make(1);
  /* heading +90 degrees: forward is +X */
  adapt_character_id id = spawn(w, "walker", 1, 2, ADAPT_PI / 2);
  adapt_error err;
  assert_true(adapt_body_play(w, id, "walk", true, 1.0f, &err));
  for (int i = 0; i < 120; i++) adapt_world_step(w); /* 2 s */
  const adapt_character *c = adapt_world_character(w, id);
  assert_near(adapt_world_time(w), 2.0, 1e-9);
  assert_vec3_near(c->position, 1 + 2.8, 0, 2, 0.01);
  assert_near(c->velocity.x, 1.4, 0.15);
  /* the hips stay over the root (root motion extracted) */
  adapt_vec3 hips;
  assert_true(adapt_character_joint_world(w, id, 0, &hips));
  assert_near(hips.x, c->position.x, 0.05);
  assert_near(hips.y, 0.87, 0.05); /* the walk rides 8.5 cm low */
  assert_false(adapt_body_play(w, id, "moonwalk", true, 1.0f, &err));
  assert_non_null(strstr(err.message, "moonwalk"));
  assert_non_null(strstr(err.message, "walk")); /* lists the clips that exist */
  adapt_world_destroy(w);
}

static void rng_is_seeded(void **state) {
  (void)state;
  adapt_world *a = make(42), *b = make(42), *c = make(43);
  int same_c = 0;
  for (int i = 0; i < 100; i++) {
    double x = adapt_world_random(a), y = adapt_world_random(b), z = adapt_world_random(c);
    assert_true(x == y);
    assert_true(x >= 0 && x < 1);
    same_c += x == z;
  }
  assert_true(same_c < 3);
  adapt_world_destroy(a); adapt_world_destroy(b); adapt_world_destroy(c);
}

static void trace_lines_are_deterministic(void **state) {
  (void)state;
  char *lines[2];
  for (int run = 0; run < 2; run++) {
    adapt_world *w = make(7);
    adapt_character_id id = spawn(w, "t", 0, 0, 0.3f);
    adapt_body_play(w, id, "walk", true, 1.0f, NULL);
    for (int i = 0; i < 30; i++) adapt_world_step(w);
    lines[run] = adapt_trace_format(w, true);
    adapt_world_destroy(w);
  }
  assert_string_equal(lines[0], lines[1]);
  assert_non_null(strstr(lines[0], "\"frame\":30"));
  assert_non_null(strstr(lines[0], "\"name\":\"t\""));
  assert_non_null(strstr(lines[0], "\"pose\":[["));
  free(lines[0]); free(lines[1]);
}

/* A crowd animated on 1, 2 and 4 threads ends in the same poses, bit for
** bit: walkers gazing at and reaching for each other, facing each other,
** one sitting. */
static void threads_change_nothing(void **state) {
  (void)state;
  enum { N = 24, STEPS = 240 };
  static adapt_xform poses[3][N][ADAPT_MAX_JOINTS];
  static const int counts[3] = {1, 2, 4};
  for (int r = 0; r < 3; r++) {
    adapt_world_desc d = {0};
    d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
    d.asset_paths[1] = ADAPT_SOURCE_ASSETS;
    d.threads = counts[r];
    adapt_world *w = adapt_world_make(&d, NULL);
    assert_non_null(w);
    adapt_character_id ids[N];
    for (int i = 0; i < N; i++) {
      char name[16];
      snprintf(name, sizeof name, "c%d", i);
      adapt_character_desc cd = {.name = name, .model = "humanoid", .position = {(float)(i % 6) * 1.5f, 0, (float)(i / 6) * 1.5f}};
      ids[i] = adapt_world_spawn(w, &cd, NULL);
      assert_true(ids[i] != 0);
    }
    adapt_error err;
    for (int i = 0; i < N; i++) {
      adapt_character_id other = ids[(i + 1) % N];
      if (i % 3 == 0) { adapt_vec3 v = adapt_v3(0.3f * (float)(i % 5) - 0.6f, 0, 1.2f); adapt_character_drive(w, ids[i], &v); }
      if (i % 3 == 1) adapt_character_face(w, ids[i], ADAPT_FACE_CHARACTER, adapt_v3(0, 0, 0), other, 0);
      assert_true(adapt_body_gaze_at(w, ids[i], (adapt_target){ADAPT_TARGET_CHARACTER, {0, 0, 0}, other}, &err));
      if (i % 4 == 2) assert_true(adapt_body_reach_for(w, ids[i], (adapt_target){ADAPT_TARGET_CHARACTER, {0, 0, 0}, other}, &err));
    }
    assert_true(adapt_body_sit_down(w, ids[5], &err));
    for (int k = 0; k < STEPS; k++) adapt_world_step(w);
    for (int i = 0; i < N; i++) {
      const adapt_character *c = adapt_world_character(w, ids[i]);
      memcpy(poses[r][i], adapt_character_model_pose(c), sizeof(adapt_xform) * (size_t)c->model->skeleton->joint_count);
      poses[r][i][ADAPT_MAX_JOINTS - 1].t = c->position; /* and where it is */
    }
    adapt_world_destroy(w);
  }
  assert_memory_equal(poses[0], poses[1], sizeof poses[0]);
  assert_memory_equal(poses[0], poses[2], sizeof poses[0]);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(threads_change_nothing),
    cmocka_unit_test(handles_detect_stale_ids),
    cmocka_unit_test(handles_never_wrap),
    cmocka_unit_test(spawn_errors),
    cmocka_unit_test(walk_root_motion_follows_heading),
    cmocka_unit_test(rng_is_seeded),
    cmocka_unit_test(trace_lines_are_deterministic),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
