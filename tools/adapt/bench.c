/*
** bench.c -- benchmark registry and the foundation benchmarks:
**   sample   clip sampling and local-to-model, per joint and per character
*/
#include "bench.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "adapt_clip.h"
#include "adapt_model.h"
#include "adapt_pose.h"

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

static const bench_entry benches[] = {
  {"sample", "clip sampling and local-to-model on the built-in humanoid", bench_sample},
};
static const int bench_count = (int)(sizeof benches / sizeof benches[0]);

int bench_main(int argc, char **argv) {
  if (argc < 1 || strcmp(argv[0], "--list") == 0 || strcmp(argv[0], "-l") == 0) {
    if (argc < 1) fprintf(stderr, "usage: adapt bench NAME | --list\n");
    for (int i = 0; i < bench_count; i++) printf("%-12s %s\n", benches[i].name, benches[i].summary);
    return argc < 1 ? 2 : 0;
  }
  for (int i = 0; i < bench_count; i++)
    if (strcmp(argv[0], benches[i].name) == 0) return benches[i].run(argc - 1, argv + 1);
  fprintf(stderr, "adapt bench: no benchmark named '%s' (adapt bench --list shows them)\n", argv[0]);
  return 2;
}
