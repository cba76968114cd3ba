/*
** test_clip.c -- clip building, validation and sampling (LINEAR, STEP,
** CUBICSPLINE), looping, clamping and root motion.
*/
#include <math.h>
#include <string.h>

#include "core/adapt_clip.h"
#include "test_util.h"

static adapt_skeleton *two_joints(void) {
  static const char *names[] = {"root", "child"};
  static const int parents[] = {-1, 0};
  adapt_xform rest[2] = {adapt_xform_identity(), adapt_xform_identity()};
  rest[1].t = adapt_v3(0, 1, 0);
  adapt_skeleton_desc d = {0};
  d.joint_count = 2; d.parents = parents; d.names = names; d.rest = rest;
  return adapt_skeleton_make(&d, NULL);
}

static const float times3[] = {0.0f, 1.0f, 3.0f};
static const float trans3[] = {0, 0, 0, 2, 0, 1, 2, 4, 5};

static adapt_clip *make_clip(adapt_skeleton *s, adapt_interp interp) {
  static float rot[8];
  adapt_quat a = adapt_q_identity(), b = adapt_q_axis_angle(adapt_v3(0, 1, 0), ADAPT_PI / 2);
  memcpy(rot, &a, 16);
  memcpy(rot + 4, &b, 16);
  static const float rtimes[] = {0.0f, 2.0f};
  adapt_track_desc tracks[2] = {
    {0, ADAPT_CHANNEL_TRANSLATION, interp, 3, times3, trans3},
    {1, ADAPT_CHANNEL_ROTATION, interp, 2, rtimes, rot},
  };
  adapt_clip_desc d = {"test", s, 2, tracks, 0, false};
  adapt_error err;
  adapt_clip *c = adapt_clip_make(&d, &err);
  if (!c) fail_msg("%s", err.message);
  return c;
}

static adapt_xform sample(const adapt_clip *c, adapt_skeleton *s, float t, bool loop, int joint) {
  adapt_xform out[2];
  adapt_sample_job job = {c, s, t, loop, false, out};
  assert_true(adapt_sample_run(&job));
  return out[joint];
}

static void linear_at_and_between_keys(void **state) {
  (void)state;
  adapt_skeleton *s = two_joints();
  adapt_clip *c = make_clip(s, ADAPT_INTERP_LINEAR);
  assert_near(c->duration, 3.0, 0);
  assert_vec3_near(sample(c, s, 0, false, 0).t, 0, 0, 0, 1e-6);
  assert_vec3_near(sample(c, s, 1, false, 0).t, 2, 0, 1, 1e-6);
  assert_vec3_near(sample(c, s, 0.5f, false, 0).t, 1, 0, 0.5, 1e-6);
  assert_vec3_near(sample(c, s, 2, false, 0).t, 2, 2, 3, 1e-6);
  assert_vec3_near(sample(c, s, 3, false, 0).t, 2, 4, 5, 1e-6);
  /* rotation halfway between identity and 90 degrees: 45 degrees (nlerp of two) */
  assert_quat_near(sample(c, s, 1, false, 1).r, adapt_q_axis_angle(adapt_v3(0, 1, 0), ADAPT_PI / 4), 1e-6);
  /* past the rotation track's last key: holds its last value */
  assert_quat_near(sample(c, s, 2.5f, false, 1).r, adapt_q_axis_angle(adapt_v3(0, 1, 0), ADAPT_PI / 2), 1e-6);
  /* untracked channel keeps the rest value */
  assert_vec3_near(sample(c, s, 1, false, 1).t, 0, 1, 0, 0);
  adapt_clip_destroy(c);
  adapt_skeleton_destroy(s);
}

static void step_holds_previous_key(void **state) {
  (void)state;
  adapt_skeleton *s = two_joints();
  adapt_clip *c = make_clip(s, ADAPT_INTERP_STEP);
  assert_vec3_near(sample(c, s, 0.99f, false, 0).t, 0, 0, 0, 0);
  assert_vec3_near(sample(c, s, 1.0f, false, 0).t, 2, 0, 1, 0);
  assert_vec3_near(sample(c, s, 2.9f, false, 0).t, 2, 0, 1, 0);
  assert_vec3_near(sample(c, s, 3.0f, false, 0).t, 2, 4, 5, 0);
  adapt_clip_destroy(c);
  adapt_skeleton_destroy(s);
}

static void looping_and_clamping(void **state) {
  (void)state;
  adapt_skeleton *s = two_joints();
  adapt_clip *c = make_clip(s, ADAPT_INTERP_LINEAR);
  assert_near(adapt_clip_local_time(c, 3.5f, true), 0.5, 1e-6);
  assert_near(adapt_clip_local_time(c, -0.5f, true), 2.5, 1e-6);
  assert_near(adapt_clip_local_time(c, 7, false), 3, 0);
  assert_near(adapt_clip_local_time(c, -1, false), 0, 0);
  assert_vec3_near(sample(c, s, 3.5f, true, 0).t, 1, 0, 0.5, 1e-5);
  assert_vec3_near(sample(c, s, 9.0f, false, 0).t, 2, 4, 5, 0);
  adapt_clip_destroy(c);
  adapt_skeleton_destroy(s);
}

static void root_motion(void **state) {
  (void)state;
  adapt_skeleton *s = two_joints();
  adapt_clip *c = make_clip(s, ADAPT_INTERP_LINEAR);
  assert_int_equal(c->root_joint, 0);
  assert_vec3_near(c->root_end, 2, 4, 5, 0);
  /* horizontal travel only */
  assert_vec3_near(adapt_clip_root_delta(c, 0, 1, false), 2, 0, 1, 1e-6);
  /* looping: the average velocity, (2, 0, 5) per 3 s cycle, over 1.5 s */
  adapt_vec3 d = adapt_clip_root_delta(c, 2.0f, 3.5f, true);
  assert_vec3_near(d, (2 - 2) + 1, 0, (5 - 3) + 0.5, 1e-5);
  /* two whole cycles */
  assert_vec3_near(adapt_clip_root_delta(c, 0, 6, true), 4, 0, 10, 1e-5);
  /* extraction pins the root's x, z to their value at time 0 */
  adapt_xform out[2];
  adapt_sample_job job = {c, s, 2.0f, false, true, out};
  assert_true(adapt_sample_run(&job));
  assert_vec3_near(out[0].t, 0, 2, 0, 1e-6);
  adapt_clip_destroy(c);
  adapt_skeleton_destroy(s);
}

/* CUBICSPLINE: value at u with Hermite basis, in-tangent/value/out-tangent per key. */
static void cubic_spline(void **state) {
  (void)state;
  adapt_skeleton *s = two_joints();
  static const float t[] = {0.0f, 2.0f};
  /* key0: in (0,0,0) value (0,0,0) out (1,0,0); key1: in (0,0,0) value (4,0,0) out (0,0,0) */
  static const float v[] = {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0};
  adapt_track_desc tr = {0, ADAPT_CHANNEL_TRANSLATION, ADAPT_INTERP_CUBIC, 2, t, v};
  adapt_clip_desc d = {"cubic", s, 1, &tr, 0, false};
  adapt_clip *c = adapt_clip_make(&d, NULL);
  assert_non_null(c);
  /* u = 0.5, dt = 2: h00=.5 h10=.125 h01=.5 h11=-.125 -> 0 + .125*2*1 + .5*4 + 0 = 2.25 */
  assert_near(sample(c, s, 1.0f, false, 0).t.x, 2.25, 1e-6);
  assert_near(sample(c, s, 2.0f, false, 0).t.x, 4.0, 1e-6);
  adapt_clip_destroy(c);
  adapt_skeleton_destroy(s);
}

static void uniform_keys_fast_path_agrees(void **state) {
  (void)state;
  adapt_skeleton *s = two_joints();
  float t[31], v[31 * 3];
  for (int i = 0; i <= 30; i++) { t[i] = (float)i / 30.0f; v[i * 3] = sinf(t[i] * 3); v[i * 3 + 1] = 0; v[i * 3 + 2] = (float)i; }
  adapt_track_desc tr = {0, ADAPT_CHANNEL_TRANSLATION, ADAPT_INTERP_LINEAR, 31, t, v};
  adapt_clip_desc d = {"uniform", s, 1, &tr, 0, false};
  adapt_clip *c = adapt_clip_make(&d, NULL);
  assert_true(c->tracks[0].uniform_dt > 0);
  for (int k = 0; k < 300; k++) {
    float time = (float)k / 300.0f;
    int i = (int)(time * 30);
    if (i >= 30) i = 29;
    while (t[i + 1] <= time && i < 29) i++;
    while (t[i] > time && i > 0) i--;
    float u = (time - t[i]) / (t[i + 1] - t[i]);
    assert_near(sample(c, s, time, false, 0).t.z, v[i * 3 + 2] + (v[(i + 1) * 3 + 2] - v[i * 3 + 2]) * u, 1e-4);
  }
  adapt_clip_destroy(c);
  adapt_skeleton_destroy(s);
}

/* Tracks keyed at the same times share one key search (clip->shared_keys):
** every sample equals each track evaluated on its own, to the bit; a clip
** whose tracks differ in times, or one with a cubic track, takes the
** general path. */
static void shared_key_times_sample_as_each_track_alone(void **state) {
  (void)state;
  adapt_skeleton *s = two_joints();
  float t[12], tv[12 * 3], rv[12 * 4];
  for (int i = 0; i < 12; i++) {
    t[i] = 0.1f * (float)i + 0.013f * (float)(i * i); /* uneven: the binary search */
    tv[i * 3] = sinf((float)i); tv[i * 3 + 1] = 0.1f * (float)i; tv[i * 3 + 2] = cosf((float)i * 0.7f);
    adapt_quat q = adapt_q_axis_angle(adapt_v3(0.3f, 1, -0.2f), 0.4f * (float)i);
    memcpy(rv + i * 4, &q, sizeof q);
  }
  adapt_track_desc tracks[2] = {
    {0, ADAPT_CHANNEL_TRANSLATION, ADAPT_INTERP_LINEAR, 12, t, tv},
    {1, ADAPT_CHANNEL_ROTATION, ADAPT_INTERP_LINEAR, 12, t, rv},
  };
  adapt_clip_desc d = {"shared", s, 2, tracks, 0, false};
  adapt_clip *c = adapt_clip_make(&d, NULL);
  assert_non_null(c);
  assert_true(c->shared_keys);
  for (int k = -5; k <= 400; k++) {
    float time = (float)k * 0.0071f;
    adapt_xform out[2];
    adapt_sample_job job = {c, s, time, false, false, out};
    assert_true(adapt_sample_run(&job));
    float lt = adapt_clip_local_time(c, time, false), tr[3], rr[4];
    adapt_track_eval(&c->tracks[0], lt, tr);
    adapt_track_eval(&c->tracks[1], lt, rr);
    assert_memory_equal(&out[0].t, tr, sizeof tr);
    assert_memory_equal(&out[1].r, rr, sizeof rr);
  }
  adapt_clip_destroy(c);
  float t2[12];
  memcpy(t2, t, sizeof t2);
  t2[5] += 0.001f; /* one key elsewhere */
  tracks[1].times = t2;
  c = adapt_clip_make(&d, NULL);
  assert_false(c->shared_keys);
  adapt_clip_destroy(c);
  tracks[1].times = t;
  tracks[0].interp = tracks[1].interp = ADAPT_INTERP_STEP; /* the same times, but not linear */
  c = adapt_clip_make(&d, NULL);
  assert_false(c->shared_keys);
  adapt_clip_destroy(c);
  adapt_skeleton_destroy(s);
}

/* uniform in [0, 1), a fixed sequence */
static float test_rand(uint32_t *seed) {
  *seed = *seed * 1664525u + 1013904223u;
  return (float)(*seed >> 8) / 16777216.0f;
}

/* The batched sampler (four tracks at a time, adapt_clip.c) against each
** track evaluated alone, to the bit: nine rotation tracks (two groups and a
** padded one), six translation tracks, keys that flip hemisphere between
** neighbours, a key that is exactly another's opposite, uneven times;
** sampled before, on, between and after the keys, clamped and looped. */
static void batched_matches_tracks(void **state) {
  (void)state;
  enum { J = 9, K = 17 };
  static const char *names[J] = {"j0", "j1", "j2", "j3", "j4", "j5", "j6", "j7", "j8"};
  int parents[J];
  adapt_xform rest[J];
  for (int j = 0; j < J; j++) { parents[j] = j - 1; rest[j] = adapt_xform_identity(); rest[j].t = adapt_v3(0, 0.1f * (float)j, 0); }
  adapt_skeleton_desc sd = {0};
  sd.joint_count = J; sd.parents = parents; sd.names = names; sd.rest = rest;
  adapt_skeleton *s = adapt_skeleton_make(&sd, NULL);
  static float times[K], rv[J][K * 4], tv[6][K * 3];
  uint32_t seed = 7;
  for (int k = 0; k < K; k++) times[k] = 0.05f * (float)k + 0.002f * (float)(k % 3);
  for (int j = 0; j < J; j++)
    for (int k = 0; k < K; k++) {
      adapt_quat q = adapt_q_axis_angle(adapt_v3(test_rand(&seed) - 0.5f, test_rand(&seed) - 0.5f, test_rand(&seed) - 0.5f), 6.0f * test_rand(&seed));
      if (k % 2) q = adapt_q(-q.x, -q.y, -q.z, -q.w); /* the other hemisphere */
      if (j == 4 && k == 6) { adapt_quat p; memcpy(&p, rv[j] + 20, sizeof p); q = adapt_q(-p.x, -p.y, -p.z, -p.w); }
      memcpy(rv[j] + k * 4, &q, sizeof q);
    }
  for (int i = 0; i < 6; i++)
    for (int c = 0; c < K * 3; c++) tv[i][c] = 4.0f * test_rand(&seed) - 2.0f;
  adapt_track_desc tracks[J + 6];
  int n = 0, ti = 0;
  for (int j = 0; j < J; j++) {
    tracks[n++] = (adapt_track_desc){j, ADAPT_CHANNEL_ROTATION, ADAPT_INTERP_LINEAR, K, times, rv[j]};
    if (j % 3 != 2) tracks[n++] = (adapt_track_desc){j, ADAPT_CHANNEL_TRANSLATION, ADAPT_INTERP_LINEAR, K, times, tv[ti++]};
  }
  assert_int_equal(n, J + 6);
  adapt_clip_desc d = {"batched", s, n, tracks, 0, false};
  adapt_clip *c = adapt_clip_make(&d, NULL);
  assert_non_null(c);
  assert_true(c->shared_keys);
  assert_int_equal(c->rot_groups, 3);
  assert_int_equal(c->trans_groups, 2);
  for (int loop = 0; loop < 2; loop++)
    for (int k = -7; k <= 2 * K * 8; k++) {
      float time = k % 8 == 0 ? times[(k / 8 + K) % K] : (float)k * 0.0071f; /* on a key, else between */
      adapt_xform out[J];
      adapt_sample_job job = {c, s, time, loop == 1, false, out};
      assert_true(adapt_sample_run(&job));
      float lt = adapt_clip_local_time(c, time, loop == 1);
      for (int i = 0; i < n; i++) {
        float v[4];
        adapt_track_eval(&c->tracks[i], lt, v);
        const adapt_xform *x = &out[c->tracks[i].joint];
        if (c->tracks[i].channel == ADAPT_CHANNEL_ROTATION) assert_memory_equal(&x->r, v, 4 * sizeof(float));
        else assert_memory_equal(&x->t, v, 3 * sizeof(float));
      }
    }
  adapt_clip_destroy(c);
  adapt_skeleton_destroy(s);
}

static void rejects_bad_clips(void **state) {
  (void)state;
  adapt_skeleton *s = two_joints();
  adapt_error err;
  static const float bad_times[] = {0.0f, 1.0f, 1.0f};
  adapt_track_desc tr = {0, ADAPT_CHANNEL_TRANSLATION, ADAPT_INTERP_LINEAR, 3, bad_times, trans3};
  adapt_clip_desc d = {"bad", s, 1, &tr, 0, false};
  assert_null(adapt_clip_make(&d, &err));
  assert_non_null(strstr(err.message, "strictly increasing"));
  tr.times = times3;
  tr.joint = 7;
  assert_null(adapt_clip_make(&d, &err));
  assert_non_null(strstr(err.message, "outside the skeleton"));
  tr.joint = 0;
  float nan_values[9] = {0, 0, 0, NAN, 0, 0, 0, 0, 0};
  tr.values = nan_values;
  assert_null(adapt_clip_make(&d, &err));
  assert_non_null(strstr(err.message, "non-finite"));
  tr.values = trans3;
  tr.key_count = 0;
  assert_null(adapt_clip_make(&d, &err));
  assert_non_null(strstr(err.message, "no keys"));
  tr.key_count = 3;
  d.name = "";
  assert_null(adapt_clip_make(&d, &err));
  assert_non_null(strstr(err.message, "needs a name"));
  adapt_skeleton_destroy(s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(linear_at_and_between_keys),
    cmocka_unit_test(step_holds_previous_key),
    cmocka_unit_test(looping_and_clamping),
    cmocka_unit_test(root_motion),
    cmocka_unit_test(cubic_spline),
    cmocka_unit_test(uniform_keys_fast_path_agrees),
    cmocka_unit_test(shared_key_times_sample_as_each_track_alone),
    cmocka_unit_test(batched_matches_tracks),
    cmocka_unit_test(rejects_bad_clips),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
