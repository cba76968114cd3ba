/*
** bench_steer.c -- `adapt bench steer [--backend detour|local] [--json FILE]
** [--plot FILE.png] [--short] [FILE.xml ...]`: the SteerBench-style table over the
** SteerSuite test cases given, each labelled by its file's name (without
** files: the nine standard scenarios); then one summary line:
**   bench steer files=N all_arrived=K collision_free=M both=B
** (files: the rows run, loaded or refused; both: every agent arrived and no
** collision). --json writes the whole table, --plot a bar chart of arrival
** and collisions per row. A run ends at the file's own limit (its goals'
** timeDurations) where it gives one, else at 3x the longest walk + 30 s;
** --short uses the second everywhere.
*/
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/adapt_plot.h"
#include "steer/adapt_steer.h"
#include "bench.h"

typedef struct plot_row { char label[72]; double arrived, collisions; bool refused; } plot_row;

typedef struct tally {
  int files, all_arrived, collision_free, both;
  FILE *json;
  int rows;
  plot_row *plot; /* for --plot: one per row run or refused */
  int plot_rows, plot_cap;
} tally;

static void plot_add(tally *t, const char *name, double arrived, double collisions, bool refused) {
  if (t->plot_cap < 0) return;
  if (t->plot_rows == t->plot_cap) {
    int cap = t->plot_cap ? t->plot_cap * 2 : 64;
    plot_row *p = realloc(t->plot, sizeof *p * (size_t)cap);
    if (!p) { t->plot_cap = -1; return; }
    t->plot = p;
    t->plot_cap = cap;
  }
  plot_row *r = &t->plot[t->plot_rows++];
  const char *base = strrchr(name, '/') ? strrchr(name, '/') + 1 : name;
  snprintf(r->label, sizeof r->label, "%s", base);
  r->arrived = arrived;
  r->collisions = collisions;
  r->refused = refused;
}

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
  fprintf(t->json, ", \"agents\": %d, \"arrived\": %d, \"arrived_percent\": %.1f, \"collisions\": %d, \"obstacle_collisions\": %d, \"collision_time\": %.3f, "
          "\"mean_time\": %.3f, \"max_time\": %.3f, \"finish_time\": %.3f, \"path_length\": %.2f, \"path_ratio\": %.3f, \"energy\": %.2f, \"composite\": %.3f, \"retries\": %d, \"emit_wait\": %.3f, \"time_limit\": %.0f}",
          m->agents, m->arrived, m->agents ? 100.0 * m->arrived / m->agents : 0.0, m->collisions, m->obstacle_collisions, (double)m->collision_time, (double)m->mean_time,
          (double)m->max_time, (double)m->completion_time, (double)m->path_length, (double)m->path_ratio, (double)m->energy, (double)m->composite, m->retries, (double)m->emit_wait, (double)m->time_limit);
}

static void row(const adapt_steer_scenario *s, const char *backend, tally *t) {
  fprintf(stderr, "bench steer: %s (%d agents)\n", s->name, s->agent_count);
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
  printf("bench steer scenario=%s backend=%s agents=%d arrived=%d collisions=%d obstacle_collisions=%d collision_time=%.3f mean_time=%.3f max_time=%.3f "
         "completion_time=%.3f path_length=%.2f path_ratio=%.3f energy=%.2f composite=%.3f retries=%d emit_wait=%.3f time_limit=%.0f\n",
         s->name, backend, m.agents, m.arrived, m.collisions, m.obstacle_collisions, (double)m.collision_time, (double)m.mean_time, (double)m.max_time,
         (double)m.completion_time, (double)m.path_length, (double)m.path_ratio, (double)m.energy, (double)m.composite, m.retries, (double)m.emit_wait, (double)m.time_limit);
  fflush(stdout);
  json_row(t, s->name, backend, &m, NULL);
  plot_add(t, s->name, m.agents ? 100.0 * m.arrived / m.agents : 0.0, m.collisions, false);
  t->files++;
  bool all = m.arrived == m.agents, clean = m.collisions == 0;
  t->all_arrived += all;
  t->collision_free += clean;
  t->both += all && clean;
}

int bench_steer(int argc, char **argv) {
  const char *backend = "detour", *json = NULL, *plot = NULL;
  bool short_limits = false;
  int first_file = argc;
  for (int i = 0; i < argc; i++) {
    if (!strcmp(argv[i], "--backend") && i + 1 < argc) backend = argv[++i];
    else if (!strcmp(argv[i], "--json") && i + 1 < argc) json = argv[++i];
    else if (!strcmp(argv[i], "--plot") && i + 1 < argc) plot = argv[++i];
    else if (!strcmp(argv[i], "--short")) short_limits = true;
    else { first_file = i; break; }
  }
  tally t = {0, 0, 0, 0, NULL, 0, NULL, 0, 0};
  if (plot) { /* found out now, not after a long run */
    FILE *f = fopen(plot, "wb");
    if (!f) { fprintf(stderr, "bench steer: cannot write the plot %s: %s\n", plot, strerror(errno)); return 1; }
    fclose(f);
  }
  if (json && !(t.json = fopen(json, "w"))) { fprintf(stderr, "bench steer: cannot write %s\n", json); return 1; }
  if (t.json) fputs("[", t.json);
  printf("backend: %s\n%-26s %6s %8s %8s %9s %8s %8s %9s %7s %10s %10s %8s\n", backend, "scenario", "agents", "arrived", "collide", "coll. s",
         "mean s", "max s", "finish s", "path/l", "energy", "composite", "wall s");
  for (const char *const *name = adapt_steer_builtin_names; first_file == argc && *name; name++) {
    adapt_steer_scenario s;
    adapt_error err;
    if (!adapt_steer_builtin(*name, 0, 1, &s, &err)) { fprintf(stderr, "bench steer: %s\n", err.message); return 1; }
    row(&s, backend, &t);
    adapt_steer_free(&s);
  }
  for (int i = first_file; i < argc; i++) {
    adapt_steer_scenario s;
    adapt_error err;
    fprintf(stderr, "bench steer: %d/%d %s\n", i - first_file + 1, argc - first_file, argv[i]);
    if (!adapt_steer_load_steersuite(argv[i], 1, &s, &err)) {
      printf("%-26s error: %s\n", argv[i], err.message);
      json_row(&t, argv[i], backend, NULL, err.message);
      t.files++;
      plot_add(&t, argv[i], 0, 0, true);
      continue;
    }
    if (short_limits) s.time_limit = s.short_limit;
    row(&s, backend, &t);
    adapt_steer_free(&s);
  }
  if (t.json) { fputs("\n]\n", t.json); fclose(t.json); }
  printf("bench steer files=%d all_arrived=%d collision_free=%d both=%d backend=%s\n", t.files, t.all_arrived, t.collision_free, t.both, backend);
  int status = 0;
  if (plot) {
    adapt_error err;
    if (t.plot_cap < 0 || t.plot_rows == 0) { fprintf(stderr, "bench steer: --plot: %s\n", t.plot_cap < 0 ? "out of memory" : "nothing was run"); status = 1; }
    else {
      const char **labels = malloc(sizeof *labels * (size_t)t.plot_rows * 2), **notes = labels ? labels + t.plot_rows : NULL;
      double *v = malloc(sizeof *v * (size_t)t.plot_rows * 2);
      if (!labels || !v) { fprintf(stderr, "bench steer: --plot: out of memory\n"); status = 1; }
      else {
        for (int r = 0; r < t.plot_rows; r++) { labels[r] = t.plot[r].label; notes[r] = t.plot[r].refused ? "refused (see the table)" : NULL; v[r] = t.plot[r].arrived; v[t.plot_rows + r] = t.plot[r].collisions; }
        char title[160];
        snprintf(title, sizeof title, "bench steer, backend %s: %d of %d rows all arrived with no collision", backend, t.both, t.files);
        adapt_bars b = {0};
        b.title = title;
        b.labels = labels;
        b.notes = notes;
        b.rows = t.plot_rows;
        b.panels[0] = (adapt_bar_panel){"arrived %", v, 100, false, 100};
        b.panels[1] = (adapt_bar_panel){"collisions (log)", v + t.plot_rows, 0, true, 0};
        b.panel_count = 2;
        if (adapt_bars_write_png(&b, plot, &err)) printf("plot: %s\n", plot);
        else { fprintf(stderr, "bench steer: --plot: %s\n", err.message); status = 1; }
      }
      free(labels);
      free(v);
    }
  }
  free(t.plot);
  return status;
}
