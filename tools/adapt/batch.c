/*
** batch.c -- `adapt batch`: many seeds or scenes as independent headless runs.
**
**   adapt batch SCENE.lua... --seeds 1-8 [--frames N | --seconds S] [--out DIR]
**               [-- RUN OPTIONS]
** prints one `adapt run` command per (scene, seed), each with --no-render,
** --quiet, its seed and --summary DIR/STEM-seedS.json; paths are absolute and
** shell-quoted, so the lines run anywhere the same files exist (GNU parallel
** across cores or, with --sshlogin, hosts; a Slurm array job picks line
** $SLURM_ARRAY_TASK_ID). In RUN OPTIONS, {} stands for DIR/STEM-seedS (for
** example `-- --trace {}.jsonl`).
**
**   adapt batch --collect DIR
** reads every summary in DIR and prints one tab-separated table, a row per run
** (sorted by scene and seed): scene, seed, status, frames, seconds,
** wall_seconds, then each key of the scripts' `summary` results (sorted). Exit status 1
** when a run failed or a summary cannot be read.
*/
#include <cjson/cJSON.h>
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define MAX_SEEDS 100000

static int usage_error(const char *msg, const char *arg) {
  fprintf(stderr, "adapt batch: %s%s%s\n"
          "usage: adapt batch SCENE.lua... --seeds 1-8 [--frames N | --seconds S] [--out DIR] [-- RUN OPTIONS]\n"
          "       adapt batch --collect DIR\n", msg, arg ? " " : "", arg ? arg : "");
  return 2;
}

/* Writes s single-quoted for sh ('it'\''s'). */
static void put_quoted(const char *s) {
  putchar('\'');
  for (; *s; s++) {
    if (*s == '\'') fputs("'\\''", stdout);
    else putchar(*s);
  }
  putchar('\'');
}

/* An option of the run with every {} replaced by `stem`, quoted. */
static void put_substituted(const char *arg, const char *stem) {
  size_t cap = strlen(arg) + 1, stem_len = strlen(stem);
  for (const char *p = strstr(arg, "{}"); p; p = strstr(p + 2, "{}")) cap += stem_len;
  char *out = malloc(cap), *o = out;
  if (!out) { put_quoted(arg); return; }
  for (const char *p = arg; *p;) {
    if (p[0] == '{' && p[1] == '}') { memcpy(o, stem, stem_len); o += stem_len; p += 2; }
    else *o++ = *p++;
  }
  *o = '\0';
  put_quoted(out);
  free(out);
}

/* "1-8", "3", "1,4,9" or a mix ("1-3,10") into seeds[0..*n). */
static int parse_seeds(const char *spec, long long *seeds, int *n) {
  *n = 0;
  const char *p = spec;
  while (*p) {
    char *end;
    long long a = strtoll(p, &end, 10), b = a;
    if (end == p || a < 0) return 0;
    p = end;
    if (*p == '-') {
      b = strtoll(p + 1, &end, 10);
      if (end == p + 1 || b < a) return 0;
      p = end;
    }
    if (b - a + 1 > MAX_SEEDS - *n) return 0;
    for (long long s = a; s <= b; s++) seeds[(*n)++] = s;
    if (*p == ',') p++;
    else if (*p) return 0;
  }
  return *n > 0;
}

static int make_commands(const char *self, int argc, char **argv) {
  const char *scenes[256];
  int nscenes = 0, nseeds = 0;
  long long *seeds = malloc(sizeof *seeds * MAX_SEEDS);
  const char *frames = NULL, *seconds = NULL, *out = "batch";
  int extra = argc;
  if (!seeds) return usage_error("out of memory", NULL);
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (strcmp(a, "--") == 0) { extra = i + 1; break; }
    if (strcmp(a, "--seeds") == 0) {
      if (!v || !parse_seeds(v, seeds, &nseeds)) { free(seeds); return usage_error("--seeds needs seeds >= 0 like 1-8 or 1,5,9, got", v ? v : "nothing"); }
      i++;
    } else if (strcmp(a, "--frames") == 0 || strcmp(a, "--seconds") == 0) {
      char *end;
      if (!v || strtod(v, &end) < 0 || *end || end == v) { free(seeds); return usage_error(a[2] == 'f' ? "--frames needs a count, got" : "--seconds needs a number, got", v ? v : "nothing"); }
      if (a[2] == 'f') frames = v; else seconds = v;
      i++;
    } else if (strcmp(a, "--out") == 0) {
      if (!v) { free(seeds); return usage_error("--out needs a folder", NULL); }
      out = v;
      i++;
    } else if (a[0] == '-' && a[1]) {
      free(seeds);
      return usage_error("unknown option", a);
    } else {
      if (nscenes == 256) { free(seeds); return usage_error("at most 256 scenes; extra", a); }
      scenes[nscenes++] = a;
    }
  }
  if (nscenes == 0) { free(seeds); return usage_error("give one or more scene scripts", NULL); }
  if (nseeds == 0) { free(seeds); return usage_error("give --seeds (like 1-8)", NULL); }
  if (frames && seconds) { free(seeds); return usage_error("give --frames or --seconds, not both", NULL); }
  /* absolute paths: the commands may run from another folder or host */
  char exe[PATH_MAX], dir[PATH_MAX], scene[PATH_MAX];
  ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (len > 0) exe[len] = '\0';
  else snprintf(exe, sizeof exe, "%s", self);
  if (mkdir(out, 0777) != 0 && errno != EEXIST) {
    fprintf(stderr, "adapt batch: cannot create %s: %s\n", out, strerror(errno));
    free(seeds);
    return 2;
  }
  if (!realpath(out, dir)) { fprintf(stderr, "adapt batch: %s: %s\n", out, strerror(errno)); free(seeds); return 2; }
  for (int k = 0; k < nscenes; k++) {
    if (!realpath(scenes[k], scene) || access(scene, R_OK) != 0) {
      fprintf(stderr, "adapt batch: cannot read scene %s: %s\n", scenes[k], strerror(errno));
      free(seeds);
      return 2;
    }
  }
  for (int k = 0; k < nscenes; k++) {
    if (!realpath(scenes[k], scene)) continue;
    const char *base = strrchr(scene, '/');
    char name[PATH_MAX];
    snprintf(name, sizeof name, "%s", base ? base + 1 : scene);
    char *dot = strrchr(name, '.');
    if (dot && strcmp(dot, ".lua") == 0) *dot = '\0';
    for (int s = 0; s < nseeds; s++) {
      char stem[2 * PATH_MAX + 32], seed[32];
      snprintf(stem, sizeof stem, "%s/%s-seed%lld", dir, name, seeds[s]);
      snprintf(seed, sizeof seed, "%lld", seeds[s]);
      put_quoted(exe); fputs(" run ", stdout); put_quoted(scene);
      fputs(" --no-render --quiet --seed ", stdout); fputs(seed, stdout);
      if (frames) { fputs(" --frames ", stdout); put_quoted(frames); }
      if (seconds) { fputs(" --seconds ", stdout); put_quoted(seconds); }
      fputs(" --summary ", stdout);
      char summary[2 * PATH_MAX + 40];
      snprintf(summary, sizeof summary, "%s.json", stem);
      put_quoted(summary);
      for (int i = extra; i < argc; i++) { putchar(' '); put_substituted(argv[i], stem); }
      putchar('\n');
    }
  }
  free(seeds);
  return 0;
}

/* ---- collecting ------------------------------------------------------------ */

typedef struct run { cJSON *json; const char *scene; double seed; } run;

static int by_scene_seed(const void *a, const void *b) {
  const run *x = a, *y = b;
  int c = strcmp(x->scene, y->scene);
  if (c) return c;
  return (x->seed > y->seed) - (x->seed < y->seed);
}

static char *read_all(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  for (size_t got; buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0;) {
    n += got;
    if (n + 1 == cap) { char *more = realloc(buf, cap *= 2); if (!more) { free(buf); buf = NULL; } else buf = more; }
  }
  fclose(f);
  if (buf) buf[n] = '\0';
  return buf;
}

/* A cell: numbers as %g, strings up to their first line (an error's first
** line names it; the summary keeps the traceback), tabs as spaces, anything
** else as compact JSON; empty when absent. */
static void put_cell(const cJSON *v) {
  if (!v || cJSON_IsNull(v)) return;
  if (cJSON_IsNumber(v)) { printf("%.10g", v->valuedouble); return; }
  if (cJSON_IsBool(v)) { fputs(cJSON_IsTrue(v) ? "true" : "false", stdout); return; }
  char *text = cJSON_IsString(v) ? NULL : cJSON_PrintUnformatted(v);
  for (const char *p = text ? text : v->valuestring; p && *p && (text || *p != '\n'); p++) putchar(*p == '\t' || *p == '\n' ? ' ' : *p);
  free(text);
}

static int collect(const char *dirname) {
  DIR *d = opendir(dirname);
  if (!d) { fprintf(stderr, "adapt batch: cannot open %s: %s\n", dirname, strerror(errno)); return 2; }
  run *runs = NULL;
  int n = 0, cap = 0, bad = 0, failed = 0;
  for (struct dirent *e; (e = readdir(d));) {
    size_t len = strlen(e->d_name);
    if (len < 6 || strcmp(e->d_name + len - 5, ".json") != 0) continue;
    char path[PATH_MAX];
    snprintf(path, sizeof path, "%s/%s", dirname, e->d_name);
    char *text = read_all(path);
    cJSON *j = text ? cJSON_Parse(text) : NULL;
    free(text);
    const cJSON *status = cJSON_GetObjectItemCaseSensitive(j, "status"), *scene = cJSON_GetObjectItemCaseSensitive(j, "scene");
    if (!cJSON_IsString(status) || !cJSON_IsString(scene)) {
      fprintf(stderr, "adapt batch: %s is not a run summary (adapt run --summary)\n", path);
      cJSON_Delete(j);
      bad++;
      continue;
    }
    if (n == cap) {
      run *more = realloc(runs, sizeof *runs * (size_t)(cap = cap ? 2 * cap : 64));
      if (!more) { cJSON_Delete(j); bad++; break; }
      runs = more;
    }
    const cJSON *seed = cJSON_GetObjectItemCaseSensitive(j, "seed");
    runs[n++] = (run){j, scene->valuestring, cJSON_IsNumber(seed) ? seed->valuedouble : -1};
    if (strcmp(status->valuestring, "ok") != 0) failed++;
  }
  closedir(d);
  qsort(runs, (size_t)n, sizeof *runs, by_scene_seed);
  /* result columns: every key any run's result has, in order of first sight */
  const char *keys[256];
  int nkeys = 0;
  for (int i = 0; i < n; i++) {
    const cJSON *r = cJSON_GetObjectItemCaseSensitive(runs[i].json, "result"), *k;
    if (!cJSON_IsObject(r)) continue;
    cJSON_ArrayForEach(k, r) {
      int seen = 0;
      for (int m = 0; m < nkeys && !seen; m++) seen = strcmp(keys[m], k->string) == 0;
      if (!seen && nkeys < 256) keys[nkeys++] = k->string;
    }
  }
  /* alphabetical: a Lua table's keys come in no fixed order */
  for (int m = 1; m < nkeys; m++)
    for (int k = m; k > 0 && strcmp(keys[k - 1], keys[k]) > 0; k--) { const char *t = keys[k]; keys[k] = keys[k - 1]; keys[k - 1] = t; }
  static const char *fixed[] = {"scene", "seed", "status", "frames", "seconds", "wall_seconds", "error"};
  for (size_t c = 0; c < sizeof fixed / sizeof *fixed; c++) printf("%s%s", c ? "\t" : "", fixed[c]);
  for (int m = 0; m < nkeys; m++) printf("\t%s", keys[m]);
  putchar('\n');
  for (int i = 0; i < n; i++) {
    for (size_t c = 0; c < sizeof fixed / sizeof *fixed; c++) {
      if (c) putchar('\t');
      put_cell(cJSON_GetObjectItemCaseSensitive(runs[i].json, fixed[c]));
    }
    const cJSON *r = cJSON_GetObjectItemCaseSensitive(runs[i].json, "result");
    for (int m = 0; m < nkeys; m++) { putchar('\t'); put_cell(cJSON_IsObject(r) ? cJSON_GetObjectItemCaseSensitive(r, keys[m]) : NULL); }
    putchar('\n');
  }
  fprintf(stderr, "adapt batch: %d runs, %d ok, %d failed%s\n", n, n - failed, failed, bad ? ", and unreadable summaries (above)" : "");
  for (int i = 0; i < n; i++) cJSON_Delete(runs[i].json);
  free(runs);
  if (n == 0 && !bad) { fprintf(stderr, "adapt batch: no summaries in %s\n", dirname); return 1; }
  return failed || bad ? 1 : 0;
}

int batch_main(const char *self, int argc, char **argv) {
  if (argc >= 1 && (strcmp(argv[0], "--help") == 0 || strcmp(argv[0], "-h") == 0)) {
    usage_error("many seeds or scenes as independent headless runs", NULL);
    return 0;
  }
  if (argc >= 1 && strcmp(argv[0], "--collect") == 0) {
    if (argc != 2) return usage_error("--collect takes one folder", NULL);
    return collect(argv[1]);
  }
  return make_commands(self, argc, argv);
}
