/*
** bench.c -- benchmark registry and the benchmarks:
**   sample   clip sampling and local-to-model, per joint and per character
**   blend    the blend kernel (2 and 5 inputs, ns per joint) and the default
**            humanoid graph (us per character at 1, 150, 500, 1000 characters)
*/
#include "bench.h"
#include "adapt_transitions.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "core/adapt_blend.h"
#include "io/adapt_gltf.h"
#include "core/adapt_clip.h"
#include "world/adapt_body.h"
#include "world/adapt_world.h"
#include "anim/adapt_coord.h"
#include "anim/adapt_graph.h"
#include "core/adapt_model.h"
#include "core/adapt_pose.h"

#ifndef ADAPT_ASSETS_BUILD_DIR
#define ADAPT_ASSETS_BUILD_DIR "build/assets"
#endif

double bench_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

double bench_median(double *v, int n) {
  qsort(v, (size_t)n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* volatile sink so the compiler keeps the work */
static volatile float sink;

static int bench_sample(int argc, char **argv) {
  (void)argc; (void)argv;
  adapt_error err;
  adapt_model *m = adapt_model_load(ADAPT_ASSETS_BUILD_DIR "/humanoid.glb", &err);
  if (!m) { fprintf(stderr, "bench sample: %s\n", err.message); return 1; }
  const adapt_skeleton *s = m->skeleton;
  const adapt_clip *walk = adapt_model_find_clip(m, "walk");
  adapt_xform local[ADAPT_MAX_JOINTS], model[ADAPT_MAX_JOINTS];
  enum { REPS = 9, ITER = 20000 };
  double t_sample[REPS], t_l2m[REPS];
  for (int r = 0; r < REPS; r++) {
    double t0 = bench_now();
    for (int i = 0; i < ITER; i++) {
      adapt_sample_job job = {walk, s, (float)i * 0.0137f, true, true, local};
      adapt_sample_run(&job);
      sink += local[3].r.x;
    }
    double t1 = bench_now();
    for (int i = 0; i < ITER; i++) {
      local[0].t.x = (float)i * 1e-6f;
      adapt_l2m_job job = {s, local, model, NULL};
      adapt_l2m_run(&job);
      sink += model[s->joint_count - 1].t.y;
    }
    double t2 = bench_now();
    t_sample[r] = (t1 - t0) / ITER;
    t_l2m[r] = (t2 - t1) / ITER;
  }
  double sample = bench_median(t_sample, REPS), l2m = bench_median(t_l2m, REPS);
  printf("%-28s %12s %12s\n", "humanoid (26 joints)", "us/character", "ns/joint");
  printf("%-28s %12.3f %12.2f\n", "sample walk clip", sample * 1e6, sample * 1e9 / s->joint_count);
  printf("%-28s %12.3f %12.2f\n", "local-to-model", l2m * 1e6, l2m * 1e9 / s->joint_count);
  printf("bench sample us_per_character=%.4f ns_per_joint=%.3f joints=%d\n", sample * 1e6, sample * 1e9 / s->joint_count, s->joint_count);
  printf("bench l2m us_per_character=%.4f ns_per_joint=%.3f joints=%d\n", l2m * 1e6, l2m * 1e9 / s->joint_count, s->joint_count);
  adapt_model_destroy(m);
  return 0;
}

/* The reference the kernel is measured against: the plain scalar blend of
** DESIGN section 3 as anyone would first write it (per joint, per input: the
** weighted position, the hemisphere flip by a branch, then one normalize). */
static void blend_reference(const adapt_blend_input *in, int n, int joints, adapt_xform *out) {
  float wsum = 0.0f;
  for (int i = 0; i < n; i++) wsum += in[i].weight;
  for (int j = 0; j < joints; j++) {
    adapt_vec3 t = {0, 0, 0};
    adapt_quat q = {0, 0, 0, 0}, ref = in[0].pose[j].r;
    for (int i = 0; i < n; i++) {
      const adapt_xform *x = &in[i].pose[j];
      float w = in[i].weight / wsum;
      t = adapt_v3_add(t, adapt_v3_scale(x->t, w));
      if (adapt_q_dot(x->r, ref) < 0.0f) w = -w;
      q.x += w * x->r.x; q.y += w * x->r.y; q.z += w * x->r.z; q.w += w * x->r.w;
    }
    out[j].t = t;
    out[j].r = adapt_q_normalize(q);
  }
}

/* ns per joint of an n-input blend over many joints, every input covering
** every joint with a positive weight (the full kernel path); `reference`
** times blend_reference on the same data instead. */
static double blend_ns_per_joint(int inputs, bool reference) {
  enum { JOINTS = 256, REPS = 9 }; /* 5 inputs x 256 joints x 28 B = 36 KB: cache-resident, as a character's poses are */
  static adapt_xform poses[5][JOINTS], out[JOINTS], rest[JOINTS];
  for (int i = 0; i < inputs; i++)
    for (int j = 0; j < JOINTS; j++) {
      poses[i][j].t = adapt_v3((float)i, (float)j * 0.01f, 0.5f);
      poses[i][j].r = adapt_q_euler_xyz(0.1f * (float)i, 0.003f * (float)j, -0.2f * (float)i);
      if ((i + j) % 3 == 0) poses[i][j].r = adapt_q(-poses[i][j].r.x, -poses[i][j].r.y, -poses[i][j].r.z, -poses[i][j].r.w);
      rest[j] = adapt_xform_identity();
    }
  adapt_blend_input in[5];
  for (int i = 0; i < inputs; i++) { in[i].pose = poses[i]; in[i].covers = NULL; in[i].weight = 0.2f + 0.1f * (float)i; }
  adapt_blend_job job = {JOINTS, inputs, in, rest, out, NULL, NULL};
  double t[REPS];
  int iters = 6000;
  for (int r = 0; r < REPS; r++) {
    double t0 = bench_now();
    if (reference)
      for (int k = 0; k < iters; k++) { in[0].weight = 0.2f + (float)(k & 7) * 1e-3f; blend_reference(in, inputs, JOINTS, out); sink += out[k & 255].r.w; }
    else
      for (int k = 0; k < iters; k++) { in[0].weight = 0.2f + (float)(k & 7) * 1e-3f; adapt_blend_run(&job); sink += out[k & 255].r.w; }
    t[r] = (bench_now() - t0) / ((double)iters * JOINTS);
  }
  return bench_median(t, REPS) * 1e9;
}

adapt_world *bench_world(adapt_error *err) {
  adapt_world_desc d;
  memset(&d, 0, sizeof d);
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  d.asset_paths[1] = ADAPT_SOURCE_ASSETS_DIR;
  return adapt_world_make(&d, err);
}

static int bench_blend(int argc, char **argv) {
  (void)argc; (void)argv;
  /* kernel and reference alternate, so both see the same machine load */
  double b2 = 0, b5 = 0, r2 = 0, r5 = 0;
  for (int round = 0; round < 2; round++) {
    b2 += blend_ns_per_joint(2, false); r2 += blend_ns_per_joint(2, true);
    b5 += blend_ns_per_joint(5, false); r5 += blend_ns_per_joint(5, true);
  }
  b2 /= 2; b5 /= 2; r2 /= 2; r5 /= 2;
  printf("%-34s %10s %12s %8s\n", "blend kernel", "ns/joint", "scalar ref", "ratio");
  printf("%-34s %10.2f %12.2f %8.3f\n", "2 inputs", b2, r2, b2 / r2);
  printf("%-34s %10.2f %12.2f %8.3f\n", "5 inputs", b5, r5, b5 / r5);
  printf("bench blend2 ns_per_joint=%.3f reference_ns_per_joint=%.3f ratio=%.3f\n", b2, r2, b2 / r2);
  printf("bench blend5 ns_per_joint=%.3f reference_ns_per_joint=%.3f ratio=%.3f\n", b5, r5, b5 / r5);

  /* the default humanoid graph (Figure 3), walking with a gesture half faded
     in and gaze on: 3 of 6 choreographers updated, 3 bypassed */
  static const int counts[] = {1, 150, 500, 1000};
  printf("\n%-34s %10s %14s %14s\n", "default graph (walk+gesture+gaze)", "agents", "us/character", "steps/s");
  for (size_t c = 0; c < sizeof counts / sizeof counts[0]; c++) {
    adapt_error err;
    adapt_world *w = bench_world(&err);
    if (!w) { fprintf(stderr, "bench blend: %s\n", err.message); return 1; }
    size_t bytes = 0, shadow_joints = 0;
    for (int i = 0; i < counts[c]; i++) {
      char name[32];
      snprintf(name, sizeof name, "agent%d", i);
      adapt_character_desc cd = {.name = name, .model = "humanoid", .position = {(float)(i % 40), 0, (float)(i / 40)}};
      adapt_character_id id = adapt_world_spawn(w, &cd, &err);
      if (!id) { fprintf(stderr, "bench blend: %s\n", err.message); adapt_world_destroy(w); return 1; }
      adapt_character *ch = adapt_world_character(w, id);
      adapt_body_play(w, id, "walk", true, 1.0f, NULL);
      adapt_value v[2] = {{ADAPT_VALUE_STRING, {.string = "idle_look"}}, {ADAPT_VALUE_BOOL, {.boolean = true}}};
      adapt_message m = {"play", 2, v};
      adapt_coord_send(ch->coord, "gesture", &m, NULL);
      adapt_coord_set_weight_now(ch->coord, "gesture", 0.5f, NULL);
      adapt_coord_set_weight_now(ch->coord, "gaze", 1.0f, NULL);
      adapt_character_set_root_motion(w, id, false); /* keep them in place */
      bytes = adapt_coord_bytes(ch->coord);
      shadow_joints = adapt_coord_graph(ch->coord)->shadow_joints;
    }
    adapt_world_step(w); /* warm up */
    int steps = counts[c] >= 500 ? 20 : counts[c] >= 150 ? 60 : 2000;
    double t[7];
    for (int r = 0; r < 7; r++) {
      double t0 = bench_now();
      for (int k = 0; k < steps; k++) adapt_world_step(w);
      t[r] = (bench_now() - t0) / steps;
    }
    double per_step = bench_median(t, 7), us = per_step * 1e6 / counts[c];
    adapt_coord_stats st = adapt_world_last_stats(w);
    printf("%-34s %10d %14.3f %14.1f\n", "", counts[c], us, 1.0 / per_step);
    printf("bench graph agents=%d us_per_character=%.4f updated=%d skipped=%d\n", counts[c], us, st.updated / counts[c], st.skipped / counts[c]);
    if (c == 0) {
      printf("bench memory bytes_per_character=%zu shadow_joints=%zu bytes_per_shadow_joint=28 shadow_bytes=%zu\n", bytes, shadow_joints, shadow_joints * 28);
    }
    adapt_world_destroy(w);
  }
  return 0;
}

int bench_nav(int argc, char **argv);

/* Step k's target for a reach (in front of the right shoulder, circling) or
** a gaze (swinging side to side at head height). */
static adapt_value moving_target(const char *node, int k, bool far) {
  float a = (float)k * 0.05f;
  /* far: 2.5 m ahead, out of the arm's reach (an agent that walked away) */
  adapt_value v = {ADAPT_VALUE_VEC3, {.vec3 = adapt_v3(-0.3f + 0.1f * sinf(a), 1.2f + 0.1f * cosf(a), far ? 2.5f : 0.4f)}};
  if (node && !strcmp(node, "gaze")) v.as.vec3 = adapt_v3(2 * sinf(a), 1.6f, 2);
  return v;
}

/* Seconds per world step of one humanoid, with `node` aimed at a moving
** target (node NULL: nothing aimed; the baseline). */
/* The humanoid in a bench world, or the reason it could not be made and exit 1. */
static adapt_character_id bench_subject(adapt_world **w) {
  adapt_error err;
  *w = bench_world(&err);
  adapt_character_desc cd = {.name = "subject", .model = "humanoid"};
  adapt_character_id id = *w ? adapt_world_spawn(*w, &cd, &err) : 0;
  if (!id) { fprintf(stderr, "bench: %s\n", err.message); exit(1); }
  return id;
}

static double step_cost(const char *node, int steps) {
  adapt_world *w;
  adapt_character_id id = bench_subject(&w);
  adapt_character *c = adapt_world_character(w, id);
  double t = 0;
  for (int k = 0; k < steps + 60; k++) {
    adapt_value v = moving_target(node, k, false);
    adapt_message m = {"set_target", 1, &v};
    if (node) adapt_coord_send(c->coord, node, &m, NULL);
    double t0 = bench_now();
    adapt_world_step(w);
    if (k >= 60) t += bench_now() - t0;
  }
  adapt_world_destroy(w);
  return t / steps;
}

/* Seconds per solve of the humanoid's `node` alone: its type's update
** called directly on the walking pose, in the character's real context (its
** coordinator for flags), the target moving every call. */
static double solve_cost(const char *node, int solves, bool far) {
  adapt_world *w;
  adapt_character_id id = bench_subject(&w);
  adapt_body_play(w, id, "walk", true, 1.0f, NULL);
  for (int k = 0; k < 30; k++) adapt_world_step(w);
  adapt_character *c = adapt_world_character(w, id);
  const adapt_graph *g = adapt_coord_graph(c->coord);
  const adapt_graph_node *n = &g->nodes[adapt_graph_find_node(g, node)];
  const adapt_skeleton *s = c->model->skeleton;
  void *state = calloc(1, n->type->state_size);
  adapt_choreo_setup setup = {s, c->model, &n->mask, n->params, n->name, n->type->user};
  adapt_error err;
  if (!n->type->init(state, &setup, &err)) { fprintf(stderr, "bench: %s\n", err.message); exit(1); }
  static adapt_xform scratch[ADAPT_MAX_JOINTS], out[ADAPT_MAX_JOINTS];
  adapt_choreo_context ctx = {.skeleton = s, .model = c->model, .shadow = &n->mask, .node = n->name, .root_position = c->position,
                              .heading = c->heading, .dt = 1.0f / 60, .scratch = scratch, .type_user = n->type->user, .coord = c->coord};
  double t0 = 0;
  for (int k = 0; k < solves + 60; k++) {
    if (k == 60) t0 = bench_now();
    adapt_value v = moving_target(node, k, far);
    adapt_message m = {"set_target", 1, &v};
    n->type->message(state, &ctx, &m, NULL);
    n->type->update(state, &ctx, c->local, out);
  }
  double t = (bench_now() - t0) / solves;
  if (n->type->destroy) n->type->destroy(state);
  free(state);
  adapt_world_destroy(w);
  return t;
}

/* reach and gaze: microseconds per solve, the solver alone and as the extra
** cost of a world step (with its blend node, messages and coordinator) */
static int bench_solvers(const char *which) {
  double base[7], with[7], alone[7], away[7];
  bool reach = !strcmp(which, "reach");
  for (int r = 0; r < 7; r++) {
    base[r] = step_cost(NULL, 3000);
    with[r] = step_cost(which, 3000);
    alone[r] = solve_cost(which, 20000, false);
    away[r] = reach ? solve_cost(which, 20000, true) : 0;
  }
  double b = bench_median(base, 7), x = bench_median(with, 7), a = bench_median(alone, 7), f = bench_median(away, 7);
  printf("%-8s step without %.3f us, with %.3f us: %.3f us more per step; the solve alone %.3f us\n", which, b * 1e6, x * 1e6,
         (x - b) * 1e6, a * 1e6);
  if (reach) {
    printf("%-8s a target out of reach: %.3f us per solve\n", which, f * 1e6);
    printf("bench %s us_per_solve=%.4f us_per_solve_unreachable=%.4f us_per_step_extra=%.4f\n", which, a * 1e6, f * 1e6, (x - b) * 1e6);
  } else {
    printf("bench %s us_per_solve=%.4f us_per_step_extra=%.4f\n", which, a * 1e6, (x - b) * 1e6);
  }
  return 0;
}
static int bench_reach(int argc, char **argv) { (void)argc; (void)argv; return bench_solvers("reach"); }
static int bench_gaze(int argc, char **argv) { (void)argc; (void)argv; return bench_solvers("gaze"); }

/* Foot slide: the clips' own (from the analysis at load), then planted
** feet through starts, stops and turns (tools/measure/adapt_transitions.h). */
static int bench_foot_slide(int argc, char **argv) {
  /* model=FILE [clip=NAME] [clips=own|humanoid] [rig=PROFILE]: a rig's clip, as a world
     stands it (normalised; the clip library retargeted onto it unless
     clips=own), its planted feet's slide per stride */
  const char *model = NULL, *clip = "walk", *library = "humanoid", *rig = NULL;
  for (int i = 0; i < argc; i++) {
    if (!strncmp(argv[i], "model=", 6)) model = argv[i] + 6;
    else if (!strncmp(argv[i], "clip=", 5)) clip = argv[i] + 5;
    else if (!strncmp(argv[i], "clips=", 6)) library = strcmp(argv[i] + 6, "own") ? argv[i] + 6 : NULL;
    else if (!strncmp(argv[i], "rig=", 4)) rig = argv[i] + 4;
    else { fprintf(stderr, "bench foot_slide: unknown argument %s (model=FILE clip=NAME clips=own|humanoid rig=PROFILE)\n", argv[i]); return 2; }
  }
  if (model) {
    adapt_world_desc wd = {0};
    wd.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
    wd.asset_paths[1] = ADAPT_SOURCE_ASSETS_DIR;
    adapt_error err;
    adapt_world *w = adapt_world_make(&wd, &err);
    const adapt_model *m = w ? adapt_world_load_model_scaled(w, model, rig, library, 1.0f, &err) : NULL;
    int k = m ? adapt_model_find_clip_index(m, clip) : -1;
    if (!m || k < 0) {
      fprintf(stderr, "bench foot_slide: %s\n", !m ? err.message : "no such clip");
      adapt_world_destroy(w);
      return 1;
    }
    const adapt_clip_analysis *a = &m->analysis[k];
    printf("bench foot_slide model=%s clip=%s clips=%s cm_per_stride=%.2f left_cm=%.2f right_cm=%.2f contacts=%d%d speed=%.3f\n", model, clip,
           library ? library : "own", 100 * fmaxf(a->foot_slide[0], a->foot_slide[1]), 100 * a->foot_slide[0], 100 * a->foot_slide[1],
           a->has_contact[0], a->has_contact[1], (double)a->speed);
    adapt_world_destroy(w);
    return 0;
  }
  /* the clips' own foot slide, from the analysis at load */
  adapt_error err;
  adapt_model *m = adapt_model_load(ADAPT_ASSETS_BUILD_DIR "/humanoid.glb", &err);
  if (!m) { fprintf(stderr, "bench locomotion: %s\n", err.message); return 1; }
  const char *names[] = {"walk", "jog", "run"};
  for (int i = 0; i < 3; i++) {
    const adapt_clip_analysis *a = &m->analysis[adapt_model_find_clip_index(m, names[i])];
    float cm = 100 * fmaxf(a->foot_slide[0], a->foot_slide[1]);
    printf("bench foot_slide clip=%s cm_per_stride=%.2f\n", names[i], cm);
  }
  /* planted feet through transitions, with the humanoid's own graph */
  adapt_world_desc wd = {0};
  wd.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  wd.asset_paths[1] = ADAPT_SOURCE_ASSETS_DIR;
  for (int t = 0; t < ADAPT_TRANSITION_COUNT; t++) {
    adapt_transition_slide r;
    adapt_error err;
    if (!adapt_transition_measure(&wd, NULL, (adapt_transition)t, &r, &err)) { fprintf(stderr, "bench foot_slide: %s\n", err.message); return 1; }
    printf("bench foot_slide transition=%s cm_per_transition=%.2f max_foot_speed=%.3f planted=%d\n", adapt_transition_names[t],
           100 * r.slide, r.max_speed, r.planted);
  }
  adapt_model_destroy(m);
  return 0;
}

/* Locomotion: characters driven diagonally (walk, strafe and jog share the
** blend) through the default humanoid graph; the whole world step per
** character, and how many clips the locomotion node sampled. Then the foot
** slide of a character walking at 1.4 m/s. */
static int bench_locomotion(int argc, char **argv) {
  (void)argc; (void)argv;
  static const int counts[] = {1, 150, 500, 1000};
  printf("%-30s %8s %14s %14s\n", "locomotion (1.9 m/s diagonal)", "agents", "us/character", "steps/s");
  for (size_t c = 0; c < sizeof counts / sizeof counts[0]; c++) {
    adapt_error err;
    adapt_world *w = bench_world(&err);
    if (!w) { fprintf(stderr, "bench locomotion: %s\n", err.message); return 1; }
    adapt_vec3 v = adapt_v3(1.1f, 0, 1.55f);
    for (int i = 0; i < counts[c]; i++) {
      char name[32];
      snprintf(name, sizeof name, "walker%d", i);
      adapt_character_desc cd = {.name = name, .model = "humanoid", .position = {(float)(i % 40), 0, (float)(i / 40)}};
      adapt_character_id id = adapt_world_spawn(w, &cd, &err);
      if (!id) { fprintf(stderr, "bench locomotion: %s\n", err.message); adapt_world_destroy(w); return 1; }
      adapt_character_drive(w, id, &v);
      adapt_character_face(w, id, ADAPT_FACE_FIXED, adapt_v3(0, 0, 0), 0, 0); /* facing +Z: the velocity is diagonal in its frame */
    }
    for (int k = 0; k < 30; k++) adapt_world_step(w); /* weights settle */
    int steps = counts[c] >= 500 ? 20 : counts[c] >= 150 ? 60 : 2000;
    double t[7];
    for (int r = 0; r < 7; r++) {
      double t0 = bench_now();
      for (int k = 0; k < steps; k++) adapt_world_step(w);
      t[r] = (bench_now() - t0) / steps;
    }
    double per_step = bench_median(t, 7), us = per_step * 1e6 / counts[c];
    printf("%-30s %8d %14.3f %14.1f\n", "", counts[c], us, 1.0 / per_step);
    printf("bench locomotion agents=%d us_per_character=%.4f\n", counts[c], us);
    adapt_world_destroy(w);
  }
  return bench_foot_slide(0, NULL);
}

int bench_steer(int argc, char **argv);
int bench_behavior(int argc, char **argv);
int bench_fidelity(int argc, char **argv);
int bench_footsteps(int argc, char **argv);
int bench_footstep_plan(int argc, char **argv);

static const bench_entry benches[] = {
  {"sample", "clip sampling and local-to-model on the built-in humanoid", bench_sample},
  {"blend", "blend kernel (2, 5 inputs) against a scalar reference, and the default graph at 1..1000 characters", bench_blend},
  {"locomotion", "velocity-driven locomotion at 1..1000 characters; clip foot slide", bench_locomotion},
  {"foot_slide", "foot slide of the clips, and of planted feet through start, stop, turn90, turn180; model=FILE [clip= clips=own rig=] for a rig's", bench_foot_slide},
  {"nav", "navigation layer vs raw DetourCrowd, circle and random crowds, 10..1000 agents", bench_nav},
  {"reach", "CCD reach toward a moving target: us per solve", bench_reach},
  {"gaze", "gaze toward a moving target: us per solve", bench_gaze},
  {"steer", "SteerBench metrics over the standard scenarios [--backend local] [SteerSuite.xml ...]", bench_steer},
  {"behavior", "behavior ticks of the wander personal tree at 100 and 1000 agents: us per agent tick", bench_behavior},
  {"footsteps", "characters on footprints against velocity-driven walkers, 1..500: us per character (planner excluded)", bench_footsteps},
  {"footstep_plan", "the footstep planner over a 10 m course, open and stepping stones: ms per plan", bench_footstep_plan},
  {"fidelity", "the full-fidelity sweep (Figure 10): update rate against agents [--agents N,N,...] [--seconds S] [--threads 1,2] [--plot F.png]", bench_fidelity},
};
static const int bench_count = (int)(sizeof benches / sizeof benches[0]);

int bench_main(int argc, char **argv) {
  if (argc < 1 || strcmp(argv[0], "--list") == 0 || strcmp(argv[0], "-l") == 0 || strcmp(argv[0], "--help") == 0 || strcmp(argv[0], "-h") == 0) {
    if (argc < 1) fprintf(stderr, "usage: adapt bench NAME | --list\n");
    else if (argv[0][1] == 'h' || argv[0][2] == 'h') printf("usage: adapt bench NAME [its options] | --list\n");
    for (int i = 0; i < bench_count; i++) printf("%-12s %s\n", benches[i].name, benches[i].summary);
    return argc < 1 ? 2 : 0;
  }
  for (int i = 0; i < bench_count; i++)
    if (strcmp(argv[0], benches[i].name) == 0) return benches[i].run(argc - 1, argv + 1);
  fprintf(stderr, "adapt bench: no benchmark named '%s' (adapt bench --list shows them)\n", argv[0]);
  return 2;
}
