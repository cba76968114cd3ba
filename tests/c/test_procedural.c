/*
** test_procedural.c -- gaze and reach: targets reached within their limits,
** limits respected, out-of-range reaches stretched toward the target, and the
** same reach over a standing, walking and sitting torso.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "world/adapt_body.h"
#include "world/adapt_world.h"
#include "test_util.h"

static adapt_world *world_with(adapt_character_id *id) {
  adapt_world_desc d = {0};
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  d.asset_paths[1] = ADAPT_SOURCE_ASSETS;
  adapt_world *w = adapt_world_make(&d, NULL);
  adapt_character_desc cd = {.name = "subject", .model = "humanoid"};
  *id = adapt_world_spawn(w, &cd, NULL);
  assert_true(*id != 0);
  return w;
}

static int send_point(adapt_world *w, adapt_character_id id, const char *node, adapt_vec3 p) {
  adapt_value v = {ADAPT_VALUE_VEC3, {.vec3 = p}};
  adapt_message m = {"set_target", 1, &v};
  adapt_error err;
  int n = adapt_coord_send(adapt_world_character(w, id)->coord, node, &m, &err);
  if (n < 0) fail_msg("%s", err.message);
  return n;
}

static float flag(adapt_world *w, adapt_character_id id, const char *name) { return adapt_coord_flag(adapt_world_character(w, id)->coord, name); }

/* The head's yaw relative to the hips, degrees. */
static float head_yaw(adapt_world *w, adapt_character_id id) {
  const adapt_character *c = adapt_world_character(w, id);
  const adapt_skeleton *s = c->model->skeleton;
  int head = adapt_skeleton_find(s, "head"), hips = adapt_skeleton_find(s, "hips");
  adapt_vec3 fh = adapt_q_rotate(adapt_character_model_pose(c)[head].r, adapt_v3(0, 0, 1)), fp = adapt_q_rotate(adapt_character_model_pose(c)[hips].r, adapt_v3(0, 0, 1));
  return (atan2f(fh.x, fh.z) - atan2f(fp.x, fp.z)) * 180 / ADAPT_PI;
}

static void gaze_within_limits(void **state) {
  (void)state;
  adapt_character_id id;
  adapt_world *w = world_with(&id);
  /* 45 degrees to the left at eye height: inside the limits, the gaze gets
     there but for the neck's 10 degree threshold */
  send_point(w, id, "gaze", adapt_v3(2.0f, 1.62f, 2.0f));
  for (int i = 0; i < 120; i++) adapt_world_step(w);
  float e = flag(w, id, "gaze_error") * 180 / ADAPT_PI;
  print_message("gaze at 45 degrees: %.1f degrees off, head yaw %.1f\n", (double)e, (double)head_yaw(w, id));
  assert_true(e < 15.0f); /* the neck-head threshold (10) leaves a little by design */
  /* straight behind: the turn stops at the limits (spine 90 + neck-head 55) */
  send_point(w, id, "gaze", adapt_v3(0.01f, 1.62f, -3.0f));
  for (int i = 0; i < 180; i++) adapt_world_step(w);
  float yaw = fabsf(head_yaw(w, id));
  print_message("gaze behind: head yaw %.1f degrees (gaze limit 145, plus the idle's own head turn of up to 6)\n", (double)yaw);
  assert_true(yaw <= 145.0f + 6.0f);
  assert_true(yaw > 100.0f);
  adapt_world_destroy(w);
}

/* The head's forward above the horizontal, degrees. */
static float head_elevation(adapt_world *w, adapt_character_id id) {
  const adapt_character *c = adapt_world_character(w, id);
  int head = adapt_skeleton_find(c->model->skeleton, "head");
  adapt_vec3 f = adapt_q_rotate(adapt_character_model_pose(c)[head].r, adapt_v3(0, 0, 1));
  return asinf(fmaxf(-1, fminf(1, f.y))) * 180 / ADAPT_PI;
}

/* Up and down, and up and to the side at once: each segment's pitch about
** its joints' own right, composed with the yaw down the chain. */
static void gaze_pitches_up_and_down(void **state) {
  (void)state;
  struct { adapt_vec3 at; float lo, hi; const char *what; } cases[] = {
    {{0, 1.62f + 1.68f, 2}, 20, 50, "40 degrees up"},    /* tan 40 * 2 m */
    {{0, 1.62f - 1.15f, 2}, -35, -12, "30 degrees down"}, /* tan 30 * 2 m */
    {{1.41f, 1.62f + 1.15f, 1.41f}, 12, 40, "30 up, 45 to the left"},
  };
  for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
    adapt_character_id id;
    adapt_world *w = world_with(&id);
    send_point(w, id, "gaze", cases[k].at);
    for (int i = 0; i < 120; i++) adapt_world_step(w);
    float e = flag(w, id, "gaze_error") * 180 / ADAPT_PI, up = head_elevation(w, id);
    print_message("gaze %s: head %.1f degrees above the horizontal, %.1f off the target\n", cases[k].what, (double)up, (double)e);
    assert_true(up > cases[k].lo && up < cases[k].hi);
    assert_true(e < 15.0f); /* the neck-head threshold (10) leaves a little by design */
    adapt_world_destroy(w);
  }
}

/* The torso's turn from the hips (degrees, mean over the last half second)
** while driven forward at speed and gazing at a point 90 degrees to the right. */
static float torso_turn_at(float speed, float *running) {
  adapt_character_id id;
  adapt_world *w = world_with(&id);
  adapt_vec3 v = adapt_v3(0, 0, speed);
  adapt_character_drive(w, id, &v);
  adapt_character_face(w, id, ADAPT_FACE_FIXED, adapt_v3(0, 0, 0), 0, 0);
  for (int i = 0; i < 60; i++) adapt_world_step(w);
  *running = flag(w, id, "is_running");
  float sum = 0;
  int n = 0;
  for (int i = 0; i < 120; i++) {
    const adapt_character *c = adapt_world_character(w, id);
    send_point(w, id, "gaze", adapt_v3(c->position.x - 5, 1.6f, c->position.z)); /* 90 degrees to the right */
    adapt_world_step(w);
    if (i < 90) continue;
    const adapt_skeleton *s = c->model->skeleton;
    int chest = adapt_skeleton_find(s, "chest"), hips = adapt_skeleton_find(s, "hips");
    adapt_vec3 fc = adapt_q_rotate(adapt_character_model_pose(c)[chest].r, adapt_v3(0, 0, 1)), fh = adapt_q_rotate(adapt_character_model_pose(c)[hips].r, adapt_v3(0, 0, 1));
    sum += fabsf(atan2f(fc.x, fc.z) - atan2f(fh.x, fh.z)) * 180 / ADAPT_PI;
    n++;
  }
  adapt_world_destroy(w);
  return sum / (float)n;
}

static void gaze_narrows_while_running(void **state) {
  (void)state;
  float was_running, is_running;
  float calm = torso_turn_at(1.2f, &was_running), run = torso_turn_at(4.5f, &is_running);
  print_message("torso turned %.1f degrees walking, %.1f running, toward a target at 90 (spine limit 90, a third while running)\n",
                (double)calm, (double)run);
  assert_near(was_running, 0, 0);
  assert_near(is_running, 1, 0);
  /* walking: (90 - 30 threshold) * 0.75 = 45 degrees; running: narrowed to 30 */
  assert_true(calm > 40.0f);
  assert_true(run <= 30.0f + 5.0f);
  assert_true(calm - run > 8.0f);
}

static int reach_frames(adapt_world *w, adapt_character_id id, adapt_vec3 (*target)(adapt_world *, adapt_character_id), int max) {
  for (int i = 1; i <= max; i++) {
    send_point(w, id, "reach", target(w, id));
    adapt_world_step(w);
    if (flag(w, id, "reach_error") < 0.01f) return i;
  }
  return -1;
}

static adapt_vec3 in_front(adapt_world *w, adapt_character_id id) {
  const adapt_character *c = adapt_world_character(w, id);
  adapt_xform root = adapt_character_root(c);
  return adapt_xform_point(root, adapt_v3(-0.25f, 1.1f, 0.4f)); /* right of the chest, ahead */
}

static adapt_vec3 low_in_front(adapt_world *w, adapt_character_id id) {
  const adapt_character *c = adapt_world_character(w, id);
  adapt_xform root = adapt_character_root(c);
  return adapt_xform_point(root, adapt_v3(-0.35f, 0.8f, 0.1f)); /* over the lap */
}

static void reach_targets(void **state) {
  (void)state;
  const adapt_vec3 pts[4] = {{-0.35f, 1.2f, 0.4f}, {-0.1f, 1.5f, 0.45f}, {-0.55f, 1.0f, 0.1f}, {-0.2f, 0.9f, 0.35f}};
  for (int k = 0; k < 4; k++) {
    adapt_character_id id;
    adapt_world *w = world_with(&id);
    send_point(w, id, "reach", pts[k]);
    int frames = -1;
    for (int i = 1; i <= 120 && frames < 0; i++) {
      adapt_world_step(w);
      if (flag(w, id, "reach_error") < 0.01f) frames = i;
    }
    print_message("reach (%.2f, %.2f, %.2f): %s within 1 cm after %d frames\n", (double)pts[k].x, (double)pts[k].y, (double)pts[k].z,
                  frames > 0 ? "reached" : "NOT", frames);
    assert_true(frames > 0 && frames <= 60);
    /* limits: the forearm and upper arm no further from rest than 150 degrees, the clavicle than 25 */
    const adapt_character *c = adapt_world_character(w, id);
    const adapt_skeleton *s = c->model->skeleton;
    int clav = adapt_skeleton_find(s, "clavicle_r"), ua = adapt_skeleton_find(s, "upper_arm_r");
    assert_true(adapt_q_angle(c->local[clav].r, s->rest[clav].r) <= 25.0f * ADAPT_PI / 180 + 1e-3f);
    assert_true(adapt_q_angle(c->local[ua].r, s->rest[ua].r) <= 150.0f * ADAPT_PI / 180 + 1e-3f);
    adapt_world_destroy(w);
  }
}

static void out_of_range_stretches_toward(void **state) {
  (void)state;
  adapt_character_id id;
  adapt_world *w = world_with(&id);
  adapt_vec3 far = adapt_v3(-3, 1.4f, 2);
  send_point(w, id, "reach", far);
  for (int i = 0; i < 90; i++) adapt_world_step(w);
  const adapt_character *c = adapt_world_character(w, id);
  const adapt_skeleton *s = c->model->skeleton;
  adapt_vec3 shoulder, hand;
  adapt_character_joint_world(w, id, adapt_skeleton_find(s, "upper_arm_r"), &shoulder);
  adapt_character_joint_world(w, id, adapt_skeleton_find(s, "fingers_r"), &hand);
  adapt_vec3 arm = adapt_v3_sub(hand, shoulder), line = adapt_v3_normalize(adapt_v3_sub(far, shoulder));
  float along = adapt_v3_dot(arm, line), off = adapt_v3_length(adapt_v3_sub(arm, adapt_v3_scale(line, along)));
  print_message("out of range: hand %.2f m along the line to the target, %.1f cm off it (arm 0.62 m)\n", (double)along, (double)off * 100);
  assert_true(along > 0.55f);
  assert_true(off < 0.06f);
  assert_true(flag(w, id, "reached") == 0);
  adapt_world_destroy(w);
}

/* The same reach over three torsos: standing, walking, sitting. */
static void reach_over_any_torso(void **state) {
  (void)state;
  for (int mode = 0; mode < 3; mode++) {
    adapt_character_id id;
    adapt_world *w = world_with(&id);
    if (mode == 1) { adapt_vec3 v = adapt_v3(0, 0, 1.2f); adapt_character_drive(w, id, &v); }
    if (mode == 2) {
      adapt_message m = {"sit_down", 0, NULL};
      adapt_coord_send(adapt_world_character(w, id)->coord, "sitting", &m, NULL);
      for (int i = 0; i < 100; i++) adapt_world_step(w);
    }
    for (int i = 0; i < 30; i++) adapt_world_step(w);
    int frames = reach_frames(w, id, mode == 2 ? low_in_front : in_front, 120);
    const char *name[3] = {"standing", "walking", "sitting"};
    print_message("reach over a %s torso: within 1 cm after %d frames\n", name[mode], frames);
    assert_true(frames > 0);
    /* and it stays there while the torso moves */
    float worst = 0;
    for (int i = 0; i < 60; i++) {
      send_point(w, id, "reach", (mode == 2 ? low_in_front : in_front)(w, id));
      adapt_world_step(w);
      worst = fmaxf(worst, flag(w, id, "reach_error"));
    }
    print_message("  held for 1 s within %.1f mm\n", (double)worst * 1000);
    assert_true(worst < 0.03f);
    adapt_world_destroy(w);
  }
}

/* ---- recorded input (BVH) --------------------------------------------------- */

#include "io/adapt_bvh.h"

static void every_cmu_file_loads(void **state) {
  (void)state;
  static const struct { const char *file; int joints, frames; } files[] = {
    {"01_01.bvh", 31, 2752}, {"131_01.bvh", 31, 994}, {"131_03.bvh", 31, 1102}, {"pirouette.bvh", 43, 592}};
  for (size_t i = 0; i < sizeof files / sizeof files[0]; i++) {
    char path[512];
    snprintf(path, sizeof path, "%s/bvh-cmu/%s", ADAPT_THIRDPARTY_DIR, files[i].file);
    adapt_error err;
    adapt_bvh *b = adapt_bvh_load(path, &err);
    if (!b) fail_msg("%s", err.message);
    assert_int_equal(b->joint_count, files[i].joints);
    assert_int_equal(b->frame_count, files[i].frames);
    assert_near(b->frame_time, 1.0 / 120, 1e-5);
    adapt_xform local[ADAPT_BVH_MAX_JOINTS];
    adapt_bvh_sample(b, 1.234f, true, local);
    for (int j = 0; j < b->joint_count; j++) assert_near(adapt_q_dot(local[j].r, local[j].r), 1, 1e-4);
    adapt_bvh_destroy(b);
  }
}

static void bad_bvh_names_its_line(void **state) {
  (void)state;
  char path[] = "/tmp/adapt-bvh-XXXXXX";
  int fd = mkstemp(path);
  const char *text = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
                     " End Site\n {\n OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 2\nFrame Time: 0.01\n0 0 0 0 0 0\n0 0 0 0 0\n";
  assert_true(write(fd, text, strlen(text)) == (ssize_t)strlen(text));
  close(fd);
  adapt_error err;
  assert_null(adapt_bvh_load(path, &err));
  char want[300];
  snprintf(want, sizeof want, "%s:15:", path); /* the second motion line has 5 values for 6 channels */
  if (!strstr(err.message, want)) fail_msg("expected '%s' in: %s", want, err.message);
  FILE *f = fopen(path, "w");
  fputs("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 zero\n", f);
  fclose(f);
  assert_null(adapt_bvh_load(path, &err));
  snprintf(want, sizeof want, "%s:4: expected a number (got 'zero')", path);
  if (!strstr(err.message, want)) fail_msg("expected '%s' in: %s", want, err.message);
  unlink(path);
}

/* The paper's Kinect demo with recorded data: the recording drives the upper
** body while locomotion keeps the legs of a walking character. */
static void recording_over_walking_legs(void **state) {
  (void)state;
  char json[2048];
  snprintf(json, sizeof json,
           "{\"output\":\"mix\",\"weights\":{\"mocap\":1},\"nodes\":["
           "{\"name\":\"locomotion\",\"choreographer\":\"locomotion\"},"
           "{\"name\":\"mocap\",\"choreographer\":\"recording\",\"params\":{\"file\":\"%s/bvh-cmu/01_01.bvh\"},"
           " \"shadow\":{\"below\":\"spine1\"}},"
           "{\"name\":\"mix\",\"blend\":[{\"from\":\"locomotion\"},{\"from\":\"mocap\",\"weight\":\"mocap\"}]}]}",
           ADAPT_THIRDPARTY_DIR);
  cJSON *doc = cJSON_Parse(json);
  const char *plain = "{\"output\":\"locomotion\",\"nodes\":[{\"name\":\"locomotion\",\"choreographer\":\"locomotion\"}]}";
  cJSON *plain_doc = cJSON_Parse(plain);
  adapt_world_desc d = {0};
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  adapt_world *w = adapt_world_make(&d, NULL);
  adapt_error err;
  adapt_character_desc a = {.name = "performer", .model = "humanoid", .graph_doc = doc, .graph_source = "kinect demo"};
  adapt_character_desc b = {.name = "walker", .model = "humanoid", .position = {2, 0, 0}, .graph_doc = plain_doc, .graph_source = "plain"};
  adapt_character_id ia = adapt_world_spawn(w, &a, &err), ib = adapt_world_spawn(w, &b, &err);
  if (!ia || !ib) fail_msg("%s", err.message);
  adapt_vec3 v = adapt_v3(0, 0, 1.4f);
  adapt_character_drive(w, ia, &v);
  adapt_character_drive(w, ib, &v);
  const adapt_skeleton *s = adapt_world_character(w, ia)->model->skeleton;
  int legs[3] = {adapt_skeleton_find(s, "thigh_l"), adapt_skeleton_find(s, "shin_r"), adapt_skeleton_find(s, "foot_l")};
  int arm = adapt_skeleton_find(s, "upper_arm_l");
  float arm_diff = 0;
  for (int i = 0; i < 240; i++) {
    adapt_world_step(w);
    const adapt_character *ca = adapt_world_character(w, ia), *cb = adapt_world_character(w, ib);
    for (int k = 0; k < 3; k++) assert_quat_near(ca->local[legs[k]].r, cb->local[legs[k]].r, 1e-5);
    arm_diff = fmaxf(arm_diff, adapt_q_angle(ca->local[arm].r, cb->local[arm].r));
    /* bone lengths: only rotations are copied */
    for (int j = 1; j < s->joint_count; j++)
      assert_near(adapt_v3_length(adapt_v3_sub(adapt_character_model_pose(ca)[j].t, adapt_character_model_pose(ca)[s->parents[j]].t)), s->bone_length[j], 1e-4);
  }
  print_message("recorded upper body over walking legs: arms differ from plain walking by up to %.0f degrees\n", (double)(arm_diff * 180 / ADAPT_PI));
  assert_true(arm_diff > 0.3f);
  adapt_world_destroy(w);
  cJSON_Delete(doc);
  cJSON_Delete(plain_doc);
}

/* ---- physical reaction ------------------------------------------------------ */

/* One blow of `impulse` N s at the chest of a standing character, watched
   for a second beside an unstruck twin. */
static void strike(float impulse, float *moved_out, float *stretch_out, float *residual_out, float *first_out, float *max_out) {
  adapt_world_desc d = {0};
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  d.asset_paths[1] = ADAPT_SOURCE_ASSETS;
  adapt_world *w = adapt_world_make(&d, NULL);
  adapt_character_desc ca = {.name = "struck", .model = "humanoid"}, cb = {.name = "twin", .model = "humanoid", .position = {3, 0, 0}};
  adapt_character_id a = adapt_world_spawn(w, &ca, NULL), b = adapt_world_spawn(w, &cb, NULL);
  for (int i = 0; i < 10; i++) adapt_world_step(w);
  adapt_value args[2] = {{ADAPT_VALUE_VEC3, {.vec3 = adapt_v3(0, 1.4f, 0.1f)}}, {ADAPT_VALUE_VEC3, {.vec3 = adapt_v3(0, 0, -impulse)}}};
  adapt_message m = {"hit", 2, args};
  adapt_error err;
  assert_int_equal(adapt_coord_send(adapt_world_character(w, a)->coord, "reaction", &m, &err), 1);
  const adapt_skeleton *s = adapt_world_character(w, a)->model->skeleton;
  int head = adapt_skeleton_find(s, "head");
  float stretch = 0, residual = 0, first_energy = NAN, max_energy = -INFINITY, moved = 0;
  bool done = false;
  for (int i = 0; i < 60; i++) { /* 1 s: buckle 0.3 s, recover 0.5 s */
    adapt_world_step(w);
    adapt_coord *c = adapt_world_character(w, a)->coord;
    stretch = fmaxf(stretch, adapt_coord_flag(c, "ragdoll_stretch"));
    residual = fmaxf(residual, adapt_coord_flag(c, "ragdoll_residual"));
    float e = adapt_coord_flag(c, "ragdoll_energy");
    if (isnan(first_energy)) first_energy = e;
    max_energy = fmaxf(max_energy, e);
    adapt_vec3 pa, pb;
    adapt_character_joint_world(w, a, head, &pa);
    adapt_character_joint_world(w, b, head, &pb);
    moved = fmaxf(moved, adapt_v3_length(adapt_v3_sub(adapt_v3_sub(pa, pb), adapt_v3(-3, 0, 0))));
    adapt_coord_event ev;
    while (adapt_coord_pop_event(c, &ev)) done = done || !strcmp(ev.name, "done_reacting");
  }
  assert_true(done);
  /* back to the animation: the same pose as the twin */
  const adapt_character *A = adapt_world_character(w, a), *B = adapt_world_character(w, b);
  for (int j = 0; j < s->joint_count; j++) assert_quat_near(A->local[j].r, B->local[j].r, 1e-4);
  adapt_world_destroy(w);
  *moved_out = moved, *stretch_out = stretch, *residual_out = residual, *first_out = first_energy, *max_out = max_energy;
}

static void ragdoll_buckles_and_recovers(void **state) {
  (void)state;
  float last_moved = 0;
  const float impulses[] = {5, 40, 400}; /* a shove, a heavy blow, far beyond anything real */
  for (int k = 0; k < 3; k++) {
    float moved, stretch, residual, first, most;
    strike(impulses[k], &moved, &stretch, &residual, &first, &most);
    print_message("ragdoll, %g N s: head knocked %.1f cm, bones within %.3f%% (passes alone %.1f%%), energy %.2f J at the blow, at most %.2f J after\n",
                  (double)impulses[k], (double)moved * 100, (double)stretch * 100, (double)residual * 100, (double)first, (double)most);
    assert_true(moved > 0.05f);
    assert_true(moved >= last_moved); /* a harder blow moves the head at least as far */
    assert_true(stretch <= 0.01f);
    assert_true(first > 0);
    assert_true(most <= first * 1.01f + 1e-3f); /* kinetic plus potential never grows: no explosion */
    last_moved = moved;
  }
}

static void thrown_ball_hits(void **state) {
  (void)state;
  adapt_character_id id;
  adapt_world *w = world_with(&id);
  adapt_error err;
  /* from 4 m in front, at chest height, toward the character */
  adapt_prop_id ball = adapt_world_throw(w, adapt_v3(0, 1.5f, 4), adapt_v3(0, 1.0f, -9), 0.11f, 0.45f, &err);
  assert_true(ball != 0);
  bool hit = false;
  float moved = 0;
  int head = adapt_skeleton_find(adapt_world_character(w, id)->model->skeleton, "head");
  adapt_vec3 start;
  adapt_character_joint_world(w, id, head, &start);
  for (int i = 0; i < 60; i++) {
    adapt_world_step(w);
    adapt_coord_event ev;
    while (adapt_coord_pop_event(adapt_world_character(w, id)->coord, &ev)) hit = hit || !strcmp(ev.name, "prop_hit");
    adapt_vec3 p;
    adapt_character_joint_world(w, id, head, &p);
    moved = fmaxf(moved, adapt_v3_length(adapt_v3_sub(p, start)));
  }
  print_message("thrown ball: %s, head moved up to %.1f cm\n", hit ? "hit" : "missed", (double)moved * 100);
  assert_true(hit);
  assert_true(moved > 0.02f);
  assert_int_equal(adapt_world_throw(w, adapt_v3(NAN, 0, 0), adapt_v3(0, 0, 0), 0.1f, 1, &err), 0);
  /* a removed prop's handle stays dead when its slot is reused */
  adapt_prop_id a = adapt_world_place(w, adapt_v3(3, 0.1f, 3), 0.1f, 0.5f, &err);
  assert_true(a != 0 && adapt_world_remove_prop(w, a));
  adapt_prop_id b = adapt_world_place(w, adapt_v3(3, 0.1f, 3), 0.1f, 0.5f, &err);
  assert_true(b != 0 && b != a);
  assert_null(adapt_world_prop(w, a));
  assert_false(adapt_world_remove_prop(w, a));
  assert_non_null(adapt_world_prop(w, b));
  adapt_world_destroy(w);
}

/* The widest that vertices sharing a rest position (the seams where one
** bone's box meets the next) come apart in the character's current pose,
** skinned on the CPU as the renderer does on the GPU. */
static float widest_seam(const adapt_character *c) {
  const adapt_model *m = c->model;
  float worst = 0;
  for (int k = 0; k < m->mesh_count; k++) {
    const adapt_mesh *mesh = &m->meshes[k];
    if (mesh->skin < 0) continue;
    const adapt_skin *skin = &m->skins[mesh->skin];
    float joint_m[64][16];
    for (int i = 0; i < skin->joint_count && i < 64; i++) {
      float pm[16];
      adapt_xform x = adapt_character_model_pose(c)[skin->joints[i]];
      adapt_m4_from_trs(pm, x.t, x.r, adapt_v3(1, 1, 1));
      adapt_m4_mul(joint_m[i], pm, skin->inverse_bind[i]);
    }
    adapt_vec3 *skinned = malloc(sizeof(adapt_vec3) * (size_t)mesh->vertex_count);
    for (int v = 0; v < mesh->vertex_count; v++) {
      const adapt_vertex *vx = &mesh->vertices[v];
      adapt_vec3 p = adapt_v3(vx->pos[0], vx->pos[1], vx->pos[2]), sum = adapt_v3(0, 0, 0);
      for (int q = 0; q < 4; q++)
        if (vx->weights[q] > 0) sum = adapt_v3_add(sum, adapt_v3_scale(adapt_m4_point(joint_m[vx->joints[q]], p), vx->weights[q]));
      skinned[v] = sum;
    }
    for (int a = 0; a < mesh->vertex_count; a++)
      for (int b = a + 1; b < mesh->vertex_count; b++) {
        const float *pa = mesh->vertices[a].pos, *pb = mesh->vertices[b].pos;
        float d2 = (pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) + (pa[2] - pb[2]) * (pa[2] - pb[2]);
        if (d2 < 1e-10f) worst = fmaxf(worst, adapt_v3_length(adapt_v3_sub(skinned[a], skinned[b])));
      }
    free(skinned);
  }
  return worst;
}

/* The built-in humanoid bends as one surface: twisted hard by a gaze to the
** side, bent by sitting and by a reach, no seam opens by more than a millimetre. */
static void humanoid_bends_in_one_piece(void **state) {
  (void)state;
  adapt_character_id id;
  adapt_world *w = world_with(&id);
  float rest = widest_seam(adapt_world_character(w, id));
  send_point(w, id, "gaze", adapt_v3(3, 1.6f, -1.5f)); /* behind, over the left shoulder */
  send_point(w, id, "reach", adapt_v3(-0.5f, 1.5f, 0.3f));
  for (int i = 0; i < 120; i++) adapt_world_step(w);
  float twisted = widest_seam(adapt_world_character(w, id));
  adapt_error err;
  assert_true(adapt_body_sit_down(w, id, &err));
  for (int i = 0; i < 120; i++) adapt_world_step(w);
  float seated = widest_seam(adapt_world_character(w, id));
  print_message("widest seam: %.2f mm at rest, %.2f mm twisted and reaching, %.2f mm seated\n", (double)rest * 1000,
                (double)twisted * 1000, (double)seated * 1000);
  assert_true(rest < 1e-4f);
  assert_true(twisted < 0.001f);
  assert_true(seated < 0.001f);
  adapt_world_destroy(w);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(gaze_within_limits),
    cmocka_unit_test(gaze_pitches_up_and_down),
    cmocka_unit_test(gaze_narrows_while_running),
    cmocka_unit_test(humanoid_bends_in_one_piece),
    cmocka_unit_test(reach_targets),
    cmocka_unit_test(out_of_range_stretches_toward),
    cmocka_unit_test(reach_over_any_torso),
    cmocka_unit_test(every_cmu_file_loads),
    cmocka_unit_test(bad_bvh_names_its_line),
    cmocka_unit_test(recording_over_walking_legs),
    cmocka_unit_test(ragdoll_buckles_and_recovers),
    cmocka_unit_test(thrown_ball_hits),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
