/*
** bench_steer.c -- `adapt bench steer [--backend detour|local] [FILE.xml ...]`:
** the SteerBench-style table over the standard scenarios (and any SteerSuite
** test cases given).
*/
#include <stdio.h>
#include <string.h>

#include "steer/adapt_steer.h"
#include "bench.h"

static void row(const adapt_steer_scenario *s, const char *backend) {
  adapt_steer_metrics m;
  adapt_error err;
  if (!adapt_steer_run(s, backend, 1.0f / 60.0f, &m, &err)) { printf("%-26s error: %s\n", s->name, err.message); return; }
  printf("%-26s %6d %8d %8d %9.2f %9.2f %10.1f %10.1f %10.2f %8.2f\n", s->name, m.agents, m.arrived, m.collisions, (double)m.collision_time,
         (double)m.completion_time, (double)m.path_length, (double)m.energy, (double)m.composite, m.wall_seconds);
  printf("bench steer scenario=%s backend=%s agents=%d arrived=%d collisions=%d collision_time=%.3f completion_time=%.3f path_length=%.2f energy=%.2f composite=%.3f\n",
         s->name, backend, m.agents, m.arrived, m.collisions, (double)m.collision_time, (double)m.completion_time, (double)m.path_length,
         (double)m.energy, (double)m.composite);
  fflush(stdout);
}

int bench_steer(int argc, char **argv) {
  const char *backend = "detour";
  int first_file = argc;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--backend") && i + 1 < argc) backend = argv[++i];
    else { first_file = i; break; }
  }
  printf("backend: %s\n%-26s %6s %8s %8s %9s %9s %10s %10s %10s %8s\n", backend, "scenario", "agents", "arrived", "collide", "coll. s",
         "time s", "path m", "energy", "composite", "wall s");
  for (const char *const *name = adapt_steer_builtin_names; *name; name++) {
    adapt_steer_scenario s;
    adapt_error err;
    if (!adapt_steer_builtin(*name, 0, 1, &s, &err)) { fprintf(stderr, "bench steer: %s\n", err.message); return 1; }
    row(&s, backend);
    adapt_steer_free(&s);
  }
  for (int i = first_file; i < argc; i++) {
    adapt_steer_scenario s;
    adapt_error err;
    if (!adapt_steer_load_steersuite(argv[i], 1, &s, &err)) { printf("%-26s error: %s\n", argv[i], err.message); continue; }
    row(&s, backend);
    adapt_steer_free(&s);
  }
  return 0;
}
