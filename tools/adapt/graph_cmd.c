/*
** graph_cmd.c -- `adapt graph FILE [--model NAME] [--order] [--derive] [--dot]`
**
** Validates a graph file against a model's skeleton (the file's "skeleton"
** field, else --model, else "humanoid") and prints "ok: ..." or the error
** naming the file and node (exit 1). --order prints the evaluation order, one
** node per line; --derive prints the order the automatic derivation gives the
** file's choreographers (with C_d, C_v and S); --dot prints Graphviz DOT.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim/adapt_graph.h"
#include "world/adapt_world.h"

#ifndef ADAPT_ASSET_DIRS
#define ADAPT_ASSET_DIRS ""
#endif

static const char usage[] = "usage: adapt graph FILE.json [--model NAME] [--order] [--derive] [--dot]\n";

static char *read_file(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (s && fread(s, 1, (size_t)n, f) != (size_t)n) { free(s); s = NULL; }
  if (s) s[n] = '\0';
  fclose(f);
  return s;
}

int graph_main(int argc, char **argv) {
  const char *file = NULL, *model_name = NULL;
  bool order = false, derive = false, dot = false;
  for (int i = 0; i < argc; i++) {
    if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) { fputs(usage, stdout); return 0; }
    if (strcmp(argv[i], "--order") == 0) order = true;
    else if (strcmp(argv[i], "--derive") == 0) derive = true;
    else if (strcmp(argv[i], "--dot") == 0) dot = true;
    else if (strcmp(argv[i], "--model") == 0 && i + 1 < argc) model_name = argv[++i];
    else if (argv[i][0] == '-') { fprintf(stderr, "adapt graph: unknown option %s\n%s", argv[i], usage); return 2; }
    else if (!file) file = argv[i];
    else { fprintf(stderr, "adapt graph: one file at a time\n%s", usage); return 2; }
  }
  if (!file) { fputs(usage, stderr); return 2; }
  char *text = read_file(file);
  if (!text) { fprintf(stderr, "adapt graph: cannot read %s\n", file); return 2; }
  const char *end = NULL;
  cJSON *doc = cJSON_ParseWithOpts(text, &end, false);
  if (!doc) {
    int line = 1;
    for (const char *p = text; end && p < end; p++) line += *p == '\n';
    fprintf(stderr, "adapt graph: %s:%d: not valid JSON\n", file, line);
    free(text);
    return 1;
  }
  free(text);
  const cJSON *sk = cJSON_GetObjectItemCaseSensitive(doc, "skeleton");
  if (!model_name) model_name = cJSON_IsString(sk) ? sk->valuestring : "humanoid";

  /* a world only for asset lookup, the model and the registry */
  adapt_world_desc wd;
  memset(&wd, 0, sizeof wd);
  char dirs[ADAPT_MAX_ASSET_PATHS][512];
  int n = 0;
  const char *lists[2] = {getenv("ADAPT_ASSET_PATH"), ADAPT_ASSET_DIRS};
  for (int l = 0; l < 2; l++)
    for (const char *p = lists[l]; p && *p && n < ADAPT_MAX_ASSET_PATHS;) {
      const char *colon = strchr(p, ':');
      size_t len = colon ? (size_t)(colon - p) : strlen(p);
      if (len && len < 512) { memcpy(dirs[n], p, len); dirs[n][len] = '\0'; wd.asset_paths[n] = dirs[n]; n++; }
      p = colon ? colon + 1 : NULL;
    }
  adapt_error err;
  adapt_world *w = adapt_world_make(&wd, &err);
  const adapt_model *m = w ? adapt_world_load_model(w, model_name, &err) : NULL;
  if (!m) { fprintf(stderr, "adapt graph: %s\n", err.message); cJSON_Delete(doc); adapt_world_destroy(w); return 2; }
  adapt_graph *g = adapt_graph_build(doc, file, m, adapt_world_registry(w), &err);
  int status = 0;
  if (!g) {
    fprintf(stderr, "adapt graph: %s\n", err.message);
    status = 1;
  } else {
    if (!order && !derive && !dot)
      printf("ok: graph '%s' on %s (%d joints): %d nodes, %d choreographers and filters, %d weights\n", g->name, model_name,
             m->skeleton->joint_count, g->node_count, g->slot_count, g->weight_count);
    if (order)
      for (int k = 0; k < g->node_count; k++) printf("%s\n", g->nodes[g->order[k]].name);
    if (derive) {
      adapt_joint_mask masks[ADAPT_MAX_NODES];
      int idx[ADAPT_MAX_NODES], count = 0, sorted[ADAPT_MAX_NODES];
      for (int i = 0; i < g->node_count; i++)
        if (g->nodes[i].kind == ADAPT_NODE_CHOREO && g->nodes[i].type->kind != ADAPT_FILTER) { masks[count] = g->nodes[i].mask; idx[count++] = i; }
      adapt_graph_derive_order(m->skeleton, masks, count, sorted);
      printf("%-20s %5s %5s %8s\n", "choreographer", "C_d", "C_v", "S");
      for (int k = 0; k < count; k++) {
        adapt_specificity sp;
        adapt_graph_specificity(m->skeleton, &masks[sorted[k]], &sp);
        printf("%-20s %5d %5d %8.3f\n", g->nodes[idx[sorted[k]]].name, sp.depth, sp.coverage, (double)sp.specificity);
      }
    }
    if (dot) {
      char *d = adapt_graph_dot(g);
      if (d) fputs(d, stdout);
      free(d);
    }
    adapt_graph_destroy(g);
  }
  cJSON_Delete(doc);
  adapt_world_destroy(w);
  return status;
}
