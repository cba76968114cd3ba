/*
** test_locomotion.c -- the clip library's analysis and the velocity-driven
** locomotion: weights at canonical velocities, planted feet (foot slide per
** stride), is_running, and the play override.
*/
#include <stdlib.h>
#include <string.h>

#include "adapt_world.h"
#include "test_util.h"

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

/* Drives a humanoid at (vx, vz) and measures how far a foot drifts while down. */
static float drive_and_measure_slide(float vx, float vz, float *running_flag) {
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
  c->heading = atan2f(vx, vz);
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
  const float dt = 1.0f / 60.0f, slow = 0.2f * sqrtf(vx * vx + vz * vz) + 0.1f; /* as the clip analysis defines contact */
  for (int i = 1; i < N;) { /* each contact: low and slow */
    int start = i;
    while (i < N && p[i].y < low + 0.03f &&
           sqrtf((p[i].x - p[i - 1].x) * (p[i].x - p[i - 1].x) + (p[i].z - p[i - 1].z) * (p[i].z - p[i - 1].z)) / dt < slow)
      i++;
    if (i - start > 6) {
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
  float walk = drive_and_measure_slide(0, 1.4f, &running);
  print_message("foot slide while walking at 1.4 m/s: %.1f mm per stride\n", (double)walk * 1000);
  assert_true(walk <= 0.02f);
  assert_near(running, 0, 0);
  float between = drive_and_measure_slide(0, 1.95f, NULL);
  print_message("foot slide between walk and jog (1.95 m/s): %.1f mm per stride\n", (double)between * 1000);
  assert_true(between <= 0.05f); /* phases synchronized: the blend keeps its feet */
  float run = drive_and_measure_slide(0, 4.0f, &running);
  print_message("foot slide running at 4 m/s: %.1f mm per stride\n", (double)run * 1000);
  assert_near(running, 1, 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(clip_library),
    cmocka_unit_test(weights_at_canonical_velocities),
    cmocka_unit_test(feet_stay_planted),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
