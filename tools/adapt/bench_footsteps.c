/*
** bench_footsteps.c -- the footstep benchmarks:
**   footsteps       characters walking on footprints (the locomotion node's
**                   footstep mode, the planner excluded) against the same
**                   number walking velocity-driven, side by side in one run:
**                   us per character per step
**   footstep_plan   the footstep planner over a 10 m course: open ground,
**                   and stepping stones with gaps, ms per plan
*/
#include <math.h>
#include <stdio.h>

#include "bench.h"
#include "world/adapt_body.h"
#include "world/adapt_world.h"

static adapt_world *make_world(adapt_error *err) { return bench_world(err); }

/* n characters in a grid, 3 m apart; stepping: on 120 footprints each
** (0.55 m, curving gently), else driven at the walk's speed. */
static adapt_world *crowd(int n, bool stepping, adapt_error *err) {
  adapt_world *w = make_world(err);
  if (!w) return NULL;
  for (int i = 0; i < n; i++) {
    char name[32];
    snprintf(name, sizeof name, "walker%d", i);
    float x0 = 3.0f * (float)(i % 32), z0 = 3.0f * (float)(i / 32);
    adapt_character_desc cd = {.name = name, .model = "humanoid", .position = {x0, 0, z0}};
    adapt_character_id id = adapt_world_spawn(w, &cd, err);
    if (!id) { adapt_world_destroy(w); return NULL; }
    if (!stepping) {
      adapt_vec3 v = adapt_v3(0, 0, 1.1f);
      adapt_character_drive(w, id, &v);
      continue;
    }
    adapt_footprint steps[120];
    float x = x0, z = z0, h = 0;
    for (int k = 0; k < 120; k++) {
      adapt_foot foot = k % 2 == 0 ? ADAPT_FOOT_LEFT : ADAPT_FOOT_RIGHT;
      h += 0.05f * sinf(0.3f * (float)k);
      x += 0.55f * sinf(h);
      z += 0.55f * cosf(h);
      float side = foot == ADAPT_FOOT_LEFT ? 1.0f : -1.0f;
      steps[k] = (adapt_footprint){x + side * 0.09f * cosf(h), 0, z - side * 0.09f * sinf(h), h, foot, 0};
    }
    if (!adapt_body_follow_footsteps(w, id, steps, 120, err)) { adapt_world_destroy(w); return NULL; }
  }
  return w;
}

static double per_step(adapt_world *w, int steps) {
  double t[7];
  for (int r = 0; r < 7; r++) {
    double t0 = bench_now();
    for (int k = 0; k < steps; k++) adapt_world_step(w);
    t[r] = (bench_now() - t0) / steps;
  }
  return bench_median(t, 7);
}

int bench_footsteps(int argc, char **argv) {
  (void)argc; (void)argv;
  static const int counts[] = {1, 150, 500};
  printf("%-34s %8s %16s %16s %8s\n", "footsteps (the planner excluded)", "agents", "us/char stepping", "us/char driven", "ratio");
  for (size_t c = 0; c < sizeof counts / sizeof counts[0]; c++) {
    adapt_error err;
    adapt_world *a = crowd(counts[c], true, &err), *b = a ? crowd(counts[c], false, &err) : NULL;
    if (!a || !b) { fprintf(stderr, "bench footsteps: %s\n", err.message); adapt_world_destroy(a); return 1; }
    for (int k = 0; k < 30; k++) { adapt_world_step(a); adapt_world_step(b); }
    int steps = counts[c] >= 500 ? 10 : counts[c] >= 150 ? 30 : 600;
    double ta[5], tb[5]; /* alternating, so both see the same machine */
    for (int r = 0; r < 5; r++) { ta[r] = per_step(a, steps); tb[r] = per_step(b, steps); }
    double sa = bench_median(ta, 5) * 1e6 / counts[c], sb = bench_median(tb, 5) * 1e6 / counts[c];
    printf("%-34s %8d %16.2f %16.2f %8.2f\n", "", counts[c], sa, sb, sa / sb);
    printf("bench footsteps agents=%d us_per_character=%.3f driven_us_per_character=%.3f ratio=%.3f\n", counts[c], sa, sb, sa / sb);
    adapt_world_destroy(a);
    adapt_world_destroy(b);
  }
  return 0;
}

/* A 10 m stepping-stone course: stones 0.42 m square, zigzagging, with gaps of 0.18-0.3 m between them. */
static int stones(adapt_foot_patch *p) {
  int n = 0;
  p[n++] = (adapt_foot_patch){0, -0.6f, 0.8f, 0.8f, 0, 0}; /* where it starts */
  float z = 0.6f;
  for (int i = 0; z < 10.0f; i++) {
    float x = 0.25f * sinf(1.7f * (float)i) + (i % 2 ? 0.12f : -0.12f);
    p[n++] = (adapt_foot_patch){x, z, 0.21f, 0.21f, 0.2f * sinf((float)i), 0.15f};
    z += 0.6f + 0.06f * sinf(2.3f * (float)i);
  }
  p[n++] = (adapt_foot_patch){0, z + 0.6f, 0.8f, 0.8f, 0, 0.15f}; /* where it ends */
  return n;
}

int bench_footstep_plan(int argc, char **argv) {
  (void)argc; (void)argv;
  adapt_error err;
  adapt_world *w = make_world(&err);
  adapt_character_desc cd = {.name = "planner", .model = "humanoid", .position = {0, 0, -0.6f}};
  adapt_character_id id = w ? adapt_world_spawn(w, &cd, &err) : 0;
  if (!id) { fprintf(stderr, "bench footstep_plan: %s\n", err.message); adapt_world_destroy(w); return 1; }
  adapt_world_step(w);
  adapt_foot_patch patch[64];
  int np = stones(patch);
  struct { const char *name; adapt_footstep_surface s; adapt_vec3 goal; } cases[] = {
    {"open", {ADAPT_SURFACE_GROUND, NULL, 0}, {0, 0, 9.4f}},
    {"stones", {ADAPT_SURFACE_PATCHES, patch, np}, {patch[np - 1].x, 0.15f, patch[np - 1].z}},
  };
  printf("%-28s %8s %10s %10s %12s\n", "footstep_plan (10 m)", "course", "steps", "expanded", "ms/plan");
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
    adapt_footprint out[128];
    adapt_footplan_result res;
    double t[9];
    for (int r = 0; r < 9; r++) {
      double t0 = bench_now();
      if (!adapt_body_plan_footsteps(w, id, cases[c].goal, 0.2f, &cases[c].s, out, 128, &res, &err)) {
        fprintf(stderr, "bench footstep_plan: %s: %s\n", cases[c].name, err.message);
        adapt_world_destroy(w);
        return 1;
      }
      t[r] = bench_now() - t0;
    }
    double ms = bench_median(t, 9) * 1e3;
    printf("%-28s %8s %10d %10d %12.2f\n", "", cases[c].name, res.count, res.expanded, ms);
    printf("bench footstep_plan course=%s steps=%d expanded=%d ms_per_plan=%.3f\n", cases[c].name, res.count, res.expanded, ms);
  }
  adapt_world_destroy(w);
  return 0;
}
