/*
** bench.h -- `adapt bench NAME`: the home of every benchmark.
**
** Each benchmark prints a readable table and, for every figure, one line
**   bench NAME key=value ...
** that scripts can grep. Times are medians over repeated runs of wall-clock
** time (CLOCK_MONOTONIC); run them on a quiet machine, or compare ratios
** measured in one run.
*/
#ifndef ADAPT_BENCH_H
#define ADAPT_BENCH_H

typedef struct bench_entry {
  const char *name;
  const char *summary;
  int (*run)(int argc, char **argv);
} bench_entry;

int bench_main(int argc, char **argv);

/* Shared helpers for benchmark files. */
double bench_now(void);
double bench_median(double *values, int n); /* sorts values */
#include "world/adapt_world.h"
/* A world over the built-in assets; NULL (err says why) on failure. */
adapt_world *bench_world(adapt_error *err);

#include "nav/adapt_nav.h"
/* Seconds per step of raw DetourCrowd (only its update, nothing of the
** navigation layer) on desc's mesh with n agents walking starts -> goals for
** steps steps; -1 with err on failure (bench_detour.cpp). */
double bench_detour_raw(const adapt_nav_build_desc *desc, const adapt_vec3 *starts, const adapt_vec3 *goals, int n, int steps,
                        float dt, adapt_error *err);

#endif
