/*
** adapt_trace.c -- JSON-lines traces with cJSON.
*/
#include "world/adapt_trace.h"
#include "anim/adapt_graph.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct adapt_trace {
  FILE *f;
  bool with_pose, with_graph, is_stdout;
  char path[512];
};

static double round6(double x) {
  double r = round(x * 1e6) / 1e6;
  return r == 0 ? 0 : r; /* no "-0" */
}

static cJSON *vec(const float *f, int n) {
  cJSON *a = cJSON_CreateArray();
  for (int i = 0; i < n; i++) cJSON_AddItemToArray(a, cJSON_CreateNumber(round6(f[i])));
  return a;
}

static cJSON *graph_state(const adapt_character *c) {
  const adapt_graph *g = adapt_coord_graph(c->coord);
  cJSON *o = cJSON_CreateObject(), *weights = cJSON_AddObjectToObject(o, "weights");
  for (int k = 0; k < g->weight_count; k++) {
    float now = 0;
    adapt_coord_weight(c->coord, g->weight_names[k], &now, NULL);
    cJSON_AddNumberToObject(weights, g->weight_names[k], round6(now));
  }
  cJSON *updated = cJSON_AddArrayToObject(o, "updated"), *bypassed = cJSON_AddArrayToObject(o, "bypassed");
  for (int k = 0; k < g->node_count; k++) {
    const adapt_graph_node *n = &g->nodes[g->order[k]];
    if (n->kind != ADAPT_NODE_CHOREO) continue;
    cJSON_AddItemToArray(adapt_coord_node_ran(c->coord, g->order[k]) ? updated : bypassed, cJSON_CreateString(n->name));
  }
  return o;
}

char *adapt_trace_format(const adapt_world *w, bool with_pose) { return adapt_trace_format_ex(w, with_pose, false); }

char *adapt_trace_format_ex(const adapt_world *w, bool with_pose, bool with_graph) {
  cJSON *o = cJSON_CreateObject();
  cJSON_AddNumberToObject(o, "frame", (double)adapt_world_frame(w));
  cJSON_AddNumberToObject(o, "t", round6(adapt_world_time(w)));
  cJSON *chars = cJSON_AddArrayToObject(o, "characters");
  adapt_character_id ids[1024];
  int n = adapt_world_characters(w, ids, 1024);
  for (int i = 0; i < n && i < 1024; i++) {
    const adapt_character *c = adapt_world_character_const(w, ids[i]);
    cJSON *co = cJSON_CreateObject();
    cJSON_AddStringToObject(co, "name", c->name);
    cJSON_AddItemToObject(co, "pos", vec(&c->position.x, 3));
    cJSON_AddNumberToObject(co, "heading", round6(c->heading));
    if (with_pose) {
      cJSON *pose = cJSON_AddArrayToObject(co, "pose");
      for (int j = 0; j < c->model->skeleton->joint_count; j++) cJSON_AddItemToArray(pose, vec(&c->local[j].t.x, 7));
    }
    if (with_graph) cJSON_AddItemToObject(co, "graph", graph_state(c));
    cJSON_AddItemToArray(chars, co);
  }
  const cJSON *notes = adapt_world_trace_notes(w);
  if (notes) cJSON_AddItemToObject(o, "notes", cJSON_Duplicate(notes, true));
  char *s = cJSON_PrintUnformatted(o);
  cJSON_Delete(o);
  return s;
}

void adapt_trace_set_graph(adapt_trace *t, bool with_graph) { t->with_graph = with_graph; }

adapt_trace *adapt_trace_open(const char *path, bool with_pose, adapt_error *err) {
  adapt_trace *t = calloc(1, sizeof *t);
  if (!t) { adapt_error_set(err, ADAPT_ERR_NOMEM, "trace: out of memory"); return NULL; }
  t->with_pose = with_pose;
  snprintf(t->path, sizeof t->path, "%s", path);
  if (strcmp(path, "-") == 0) { t->f = stdout; t->is_stdout = true; }
  else if (!(t->f = fopen(path, "w"))) {
    adapt_error_set(err, ADAPT_ERR_IO, "trace: cannot write %s: %s", path, strerror(errno));
    free(t);
    return NULL;
  }
  return t;
}

bool adapt_trace_frame(adapt_trace *t, const adapt_world *w, adapt_error *err) {
  char *line = adapt_trace_format_ex(w, t->with_pose, t->with_graph);
  if (!line) return adapt_error_set(err, ADAPT_ERR_NOMEM, "trace: out of memory") == ADAPT_OK;
  bool ok = fputs(line, t->f) >= 0 && fputc('\n', t->f) != EOF;
  free(line);
  if (!ok) adapt_error_set(err, ADAPT_ERR_IO, "trace: write to %s failed: %s", t->path, strerror(errno));
  return ok;
}

bool adapt_trace_close(adapt_trace *t, adapt_error *err) {
  if (!t) return true;
  bool ok = true;
  if (t->is_stdout) ok = fflush(t->f) == 0;
  else ok = fclose(t->f) == 0;
  if (!ok) adapt_error_set(err, ADAPT_ERR_IO, "trace: closing %s failed: %s", t->path, strerror(errno));
  free(t);
  return ok;
}
