/*
** bench_steer.c -- `adapt bench steer [--backend detour|local] [--json FILE]
** [FILE.xml ...]`: the SteerBench-style table over the standard scenarios
** and any SteerSuite test cases given, each labelled by its file's name;
** then one summary line:
**   bench steer files=N all_arrived=K collision_free=M both=B
** (files: the SteerSuite files given, loaded or refused; both: every agent
** arrived and no collision). --json writes the whole table.
*/
#include <stdio.h>
#include <string.h>

#include "steer/adapt_steer.h"
#include "bench.h"

typedef struct tally { int files, all_arrived, collision_free, both; FILE *json; int rows; } tally;

static void json_row(tally *t, const char *name, const char *backend, const adapt_steer_metrics *m, const char *error) {
  if (!t->json) return;
  fprintf(t->json, "%s\n  {\"scenario\": \"", t->rows++ ? "," : "");
  for (const char *c = name; *c; c++) fprintf(t->json, *c == '"' || *c == '\\' ? "\\%c" : "%c", *c);
  fprintf(t->json, "\", \"backend\": \"%s\"", backend);
  if (error) {
    fputs(", \"error\": \"", t->json);
    for (const char *c = error; *c; c++) fprintf(t->json, *c == '"' || *c == '\\' ? "\\%c" : "%c", *c);
    fputs("\"}", t->json);
    return;
  }
  fprintf(t->json, ", \"agents\": %d, \"arrived\": %d, \"arrived_percent\": %.1f, \"collisions\": %d, \"collision_time\": %.3f, "
          "\"mean_time\": %.3f, \"max_time\": %.3f, \"finish_time\": %.3f, \"path_length\": %.2f, \"path_ratio\": %.3f, \"energy\": %.2f, \"composite\": %.3f}",
          m->agents, m->arrived, m->agents ? 100.0 * m->arrived / m->agents : 0.0, m->collisions, (double)m->collision_time, (double)m->mean_time,
          (double)m->max_time, (double)m->completion_time, (double)m->path_length, (double)m->path_ratio, (double)m->energy, (double)m->composite);
}

static void row(const adapt_steer_scenario *s, const char *backend, tally *t, bool counted) {
  adapt_steer_metrics m;
  adapt_error err;
  if (!adapt_steer_run(s, backend, 1.0f / 60.0f, &m, &err)) {
    printf("%-26s error: %s\n", s->name, err.message);
    json_row(t, s->name, backend, NULL, err.message);
    return;
  }
  printf("%-26s %6d %7.1f%% %8d %9.2f %8.2f %8.2f %9.2f %7.2f %10.1f %10.2f %8.2f\n", s->name, m.agents, m.agents ? 100.0 * m.arrived / m.agents : 0.0,
         m.collisions, (double)m.collision_time, (double)m.mean_time, (double)m.max_time, (double)m.completion_time, (double)m.path_ratio,
         (double)m.energy, (double)m.composite, m.wall_seconds);
  printf("bench steer scenario=%s backend=%s agents=%d arrived=%d collisions=%d collision_time=%.3f mean_time=%.3f max_time=%.3f "
         "completion_time=%.3f path_length=%.2f path_ratio=%.3f energy=%.2f composite=%.3f\n",
         s->name, backend, m.agents, m.arrived, m.collisions, (double)m.collision_time, (double)m.mean_time, (double)m.max_time,
         (double)m.completion_time, (double)m.path_length, (double)m.path_ratio, (double)m.energy, (double)m.composite);
  fflush(stdout);
  json_row(t, s->name, backend, &m, NULL);
  if (!counted) return;
  bool all = m.arrived == m.agents, clean = m.collisions == 0;
  t->all_arrived += all;
  t->collision_free += clean;
  t->both += all && clean;
}

int bench_steer(int argc, char **argv) {
  const char *backend = "detour", *json = NULL;
  int first_file = argc;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--backend") && i + 1 < argc) backend = argv[++i];
    else if (!strcmp(argv[i], "--json") && i + 1 < argc) json = argv[++i];
    else { first_file = i; break; }
  }
  tally t = {0, 0, 0, 0, NULL, 0};
  if (json && !(t.json = fopen(json, "w"))) { fprintf(stderr, "bench steer: cannot write %s\n", json); return 1; }
  if (t.json) fputs("[", t.json);
  printf("backend: %s\n%-26s %6s %8s %8s %9s %8s %8s %9s %7s %10s %10s %8s\n", backend, "scenario", "agents", "arrived", "collide", "coll. s",
         "mean s", "max s", "finish s", "path/l", "energy", "composite", "wall s");
  for (const char *const *name = adapt_steer_builtin_names; *name; name++) {
    adapt_steer_scenario s;
    adapt_error err;
    if (!adapt_steer_builtin(*name, 0, 1, &s, &err)) { fprintf(stderr, "bench steer: %s\n", err.message); return 1; }
    row(&s, backend, &t, false);
    adapt_steer_free(&s);
  }
  for (int i = first_file; i < argc; i++) {
    adapt_steer_scenario s;
    adapt_error err;
    t.files++;
    fprintf(stderr, "bench steer: %d/%d %s\n", i - first_file + 1, argc - first_file, argv[i]);
    if (!adapt_steer_load_steersuite(argv[i], 1, &s, &err)) {
      printf("%-26s error: %s\n", argv[i], err.message);
      json_row(&t, argv[i], backend, NULL, err.message);
      continue;
    }
    row(&s, backend, &t, true);
    adapt_steer_free(&s);
  }
  if (t.json) { fputs("\n]\n", t.json); fclose(t.json); }
  printf("bench steer files=%d all_arrived=%d collision_free=%d both=%d backend=%s\n", t.files, t.all_arrived, t.collision_free, t.both, backend);
  return 0;
}
