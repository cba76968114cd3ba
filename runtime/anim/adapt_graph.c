/*
** adapt_graph.c -- building, validating, ordering and rearranging pose graphs.
*/
#include "anim/adapt_graph.h"
#include "anim/adapt_coord.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bool fail(adapt_error *err, adapt_status st, const char *source, const char *node, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

static bool fail(adapt_error *err, adapt_status st, const char *source, const char *node, const char *fmt, ...) {
  char msg[ADAPT_ERROR_MAX];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  if (node) adapt_error_set(err, st, "%s: node '%s': %s", source, node, msg);
  else adapt_error_set(err, st, "%s: %s", source, msg);
  return false;
}

static bool only_fields(const cJSON *obj, const char *const *allowed, const char *source, const char *node, const char *what,
                        adapt_error *err) {
  const cJSON *e;
  cJSON_ArrayForEach(e, obj) {
    bool ok = false;
    for (const char *const *a = allowed; *a && !ok; a++) ok = strcmp(*a, e->string) == 0;
    if (!ok) {
      char list[256] = "";
      size_t len = 0;
      for (const char *const *a = allowed; *a && len < sizeof list - 1; a++) len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", a == allowed ? "" : ", ", *a);
      return fail(err, ADAPT_ERR_INVALID, source, node, "unknown field '%s' in %s (allowed: %s)", e->string, what, list);
    }
  }
  return true;
}

/* ---- shadows ------------------------------------------------------------ */

typedef enum { BY_NAME, BY_SUBTREE, BY_PART } select_kind;

static bool apply_list(const cJSON *v, select_kind kind, bool covered, const adapt_skeleton *s, const char *source,
                       const char *node, const char *field, adapt_joint_mask *m, adapt_error *err) {
  if (!v) return true;
  const cJSON *one = v, *e;
  if (cJSON_IsString(v)) { /* a single name */
    e = one;
    goto single;
  }
  if (!cJSON_IsArray(v)) return fail(err, ADAPT_ERR_INVALID, source, node, "shadow.%s must be a string or a list of strings", field);
  cJSON_ArrayForEach(e, v) {
  single:
    if (!cJSON_IsString(e)) return fail(err, ADAPT_ERR_INVALID, source, node, "shadow.%s must list strings", field);
    if (kind == BY_PART) {
      adapt_part p = adapt_part_parse(e->valuestring);
      if (p == ADAPT_PART_NONE)
        return fail(err, ADAPT_ERR_NOT_FOUND, source, node, "shadow.%s: unknown body part '%s' (root, spine, head, arm.l, arm.r, hand.l, hand.r, leg.l, leg.r, foot.l, foot.r)", field, e->valuestring);
      adapt_mask_set_part(m, s, p, covered);
    } else {
      int j = adapt_skeleton_find(s, e->valuestring);
      if (j < 0) return fail(err, ADAPT_ERR_NOT_FOUND, source, node, "shadow.%s: the skeleton has no joint named '%s'", field, e->valuestring);
      if (kind == BY_SUBTREE) adapt_mask_set_below(m, s, j, covered);
      else adapt_mask_set(m, j, covered);
    }
    if (e == one) break;
  }
  return true;
}

bool adapt_graph_parse_shadow(const cJSON *spec, const adapt_skeleton *s, const char *source, const char *node,
                              adapt_joint_mask *m, adapt_error *err) {
  static const char *const fields[] = {"all", "joints", "below", "parts", "exclude", "exclude_below", "exclude_parts", NULL};
  adapt_mask_clear(m, s);
  if (!cJSON_IsObject(spec)) return fail(err, ADAPT_ERR_INVALID, source, node, "shadow must be an object");
  if (!only_fields(spec, fields, source, node, "shadow", err)) return false;
  const cJSON *all = cJSON_GetObjectItemCaseSensitive(spec, "all");
  if (all && !cJSON_IsBool(all)) return fail(err, ADAPT_ERR_INVALID, source, node, "shadow.all must be true or false");
  if (cJSON_IsTrue(all)) adapt_mask_all(m, s);
  if (!apply_list(cJSON_GetObjectItemCaseSensitive(spec, "joints"), BY_NAME, true, s, source, node, "joints", m, err) ||
      !apply_list(cJSON_GetObjectItemCaseSensitive(spec, "below"), BY_SUBTREE, true, s, source, node, "below", m, err) ||
      !apply_list(cJSON_GetObjectItemCaseSensitive(spec, "parts"), BY_PART, true, s, source, node, "parts", m, err) ||
      !apply_list(cJSON_GetObjectItemCaseSensitive(spec, "exclude"), BY_NAME, false, s, source, node, "exclude", m, err) ||
      !apply_list(cJSON_GetObjectItemCaseSensitive(spec, "exclude_below"), BY_SUBTREE, false, s, source, node, "exclude_below", m, err) ||
      !apply_list(cJSON_GetObjectItemCaseSensitive(spec, "exclude_parts"), BY_PART, false, s, source, node, "exclude_parts", m, err))
    return false;
  adapt_mask_finish(m);
  if (m->covered_count == 0) return fail(err, ADAPT_ERR_INVALID, source, node, "the shadow covers no joint");
  return true;
}

/* ---- order, coverage, slots --------------------------------------------- */

static int node_inputs(const adapt_graph_node *n, int *out) {
  if (n->kind == ADAPT_NODE_BLEND) {
    for (int i = 0; i < n->input_count; i++) out[i] = n->inputs[i].from;
    return n->input_count;
  }
  if (n->input >= 0) { out[0] = n->input; return 1; }
  return 0;
}

/* Kahn's algorithm, ties in declaration order. On a cycle, names its nodes. */
static bool compute_order(adapt_graph *g, adapt_error *err) {
  int indeg[ADAPT_MAX_NODES] = {0}, in[ADAPT_MAX_BLEND_INPUTS];
  for (int i = 0; i < g->node_count; i++) indeg[i] = node_inputs(&g->nodes[i], in);
  bool done[ADAPT_MAX_NODES] = {false};
  int n = 0;
  while (n < g->node_count) {
    int pick = -1;
    for (int i = 0; i < g->node_count && pick < 0; i++)
      if (!done[i] && indeg[i] == 0) pick = i;
    if (pick < 0) break;
    done[pick] = true;
    g->order[n++] = pick;
    for (int i = 0; i < g->node_count; i++) {
      int k = node_inputs(&g->nodes[i], in);
      for (int x = 0; x < k; x++)
        if (in[x] == pick) indeg[i]--;
    }
  }
  if (n == g->node_count) return true;
  char names[256] = "";
  size_t len = 0;
  for (int i = 0; i < g->node_count && len < sizeof names - 1; i++)
    if (!done[i]) len += (size_t)snprintf(names + len, sizeof names - len, "%s%s", len ? ", " : "", g->nodes[i].name);
  return fail(err, ADAPT_ERR_INVALID, g->source, NULL, "the graph has a cycle through nodes %s", names);
}

static void compute_coverage(adapt_graph *g) {
  for (int k = 0; k < g->node_count; k++) {
    adapt_graph_node *n = &g->nodes[g->order[k]];
    if (n->kind == ADAPT_NODE_BLEND) {
      adapt_mask_clear(&n->mask, g->skeleton);
      for (int i = 0; i < n->input_count; i++) {
        const adapt_joint_mask *m = &g->nodes[n->inputs[i].from].mask;
        for (int j = 0; j < m->joint_count; j++) n->mask.covers[j] |= m->covers[j];
      }
      adapt_mask_finish(&n->mask);
    } else if (n->type->kind == ADAPT_FILTER) {
      n->mask = g->nodes[n->input].mask;
    }
  }
}

/* ---- building ------------------------------------------------------------ */

static int find_node(const adapt_graph *g, const char *name) {
  for (int i = 0; name && i < g->node_count; i++)
    if (strcmp(g->nodes[i].name, name) == 0) return i;
  return -1;
}

int adapt_graph_find_node(const adapt_graph *g, const char *name) { return find_node(g, name); }

int adapt_graph_find_weight(const adapt_graph *g, const char *name) {
  for (int i = 0; name && i < g->weight_count; i++) /* the first byte first: most differ there */
    if (g->weight_names[i][0] == name[0] && strcmp(g->weight_names[i], name) == 0) return i;
  return -1;
}

static int declare_weight(adapt_graph *g, const char *name) {
  int k = adapt_graph_find_weight(g, name);
  if (k >= 0 || g->weight_count == ADAPT_MAX_WEIGHTS) return k;
  snprintf(g->weight_names[g->weight_count], ADAPT_NAME_MAX, "%s", name);
  g->weight_initial[g->weight_count] = 1.0f;
  return g->weight_count++;
}

void adapt_graph_destroy(adapt_graph *g) {
  if (!g) return;
  for (int i = 0; i < g->node_count; i++) cJSON_Delete(g->nodes[i].params);
  free(g);
}

static bool read_blend_input(adapt_graph *g, adapt_graph_node *n, const cJSON *e, int idx, adapt_error *err) {
  static const char *const fields[] = {"from", "weight", NULL};
  adapt_graph_input *in = &n->inputs[idx];
  in->weight = -1;
  in->constant = 1.0f;
  in->complement = false;
  const cJSON *from = e;
  if (cJSON_IsObject(e)) {
    if (!only_fields(e, fields, g->source, n->name, "a blend input", err)) return false;
    from = cJSON_GetObjectItemCaseSensitive(e, "from");
    const cJSON *w = cJSON_GetObjectItemCaseSensitive(e, "weight");
    if (cJSON_IsString(w)) {
      if (!w->valuestring[0]) return fail(err, ADAPT_ERR_INVALID, g->source, n->name, "blend input %d: empty weight name", idx + 1);
      in->weight = declare_weight(g, w->valuestring);
      if (in->weight < 0) return fail(err, ADAPT_ERR_INVALID, g->source, n->name, "more than %d weights", ADAPT_MAX_WEIGHTS);
    } else if (cJSON_IsNumber(w)) {
      if (!(w->valuedouble >= 0) || !isfinite(w->valuedouble))
        return fail(err, ADAPT_ERR_INVALID, g->source, n->name, "blend input %d: a constant weight must be >= 0", idx + 1);
      in->constant = (float)w->valuedouble;
    } else if (w) {
      return fail(err, ADAPT_ERR_INVALID, g->source, n->name, "blend input %d: weight must be a name or a number", idx + 1);
    }
  }
  if (!cJSON_IsString(from))
    return fail(err, ADAPT_ERR_INVALID, g->source, n->name, "blend input %d needs 'from' naming a node", idx + 1);
  in->from = find_node(g, from->valuestring);
  if (in->from < 0)
    return fail(err, ADAPT_ERR_NOT_FOUND, g->source, n->name, "blend input %d comes from '%s', which is not a node", idx + 1, from->valuestring);
  return true;
}

static bool finish(adapt_graph *g, const adapt_registry *reg, adapt_error *err) {
  (void)reg;
  if (!compute_order(g, err)) return false;
  compute_coverage(g);
  /* instance slots and the per-character state layout */
  g->slot_count = 0;
  g->state_bytes = 0;
  g->shadow_joints = 0;
  g->main_thread = false;
  for (int i = 0; i < g->node_count; i++) {
    adapt_graph_node *n = &g->nodes[i];
    n->slot = -1;
    if (n->kind == ADAPT_NODE_BLEND) continue;
    g->main_thread = g->main_thread || n->type->main_thread;
    n->slot = g->slot_count;
    g->slot_node[g->slot_count++] = i;
    n->state_offset = g->state_bytes;
    g->state_bytes += (n->type->state_size + 15) & ~(size_t)15;
    if (n->type->kind != ADAPT_FILTER) g->shadow_joints += (size_t)n->mask.covered_count;
  }
  return true;
}

adapt_graph *adapt_graph_build(const cJSON *doc, const char *source, const adapt_model *model, const adapt_registry *reg,
                               adapt_error *err) {
  static const char *const top_fields[] = {"name", "output", "nodes", "weights", "skeleton", NULL};
  static const char *const node_fields[] = {"name", "choreographer", "filter", "blend", "input", "shadow", "params", NULL};
  if (!source) source = "graph";
  if (!model || !model->skeleton) { fail(err, ADAPT_ERR_INVALID, source, NULL, "the model has no skeleton"); return NULL; }
  if (!cJSON_IsObject(doc)) { fail(err, ADAPT_ERR_INVALID, source, NULL, "a graph must be an object"); return NULL; }
  if (!only_fields(doc, top_fields, source, NULL, "the graph", err)) return NULL;
  adapt_graph *g = calloc(1, sizeof *g);
  if (!g) { fail(err, ADAPT_ERR_NOMEM, source, NULL, "out of memory"); return NULL; }
  snprintf(g->source, sizeof g->source, "%s", source);
  g->skeleton = model->skeleton;
  g->model = model;
  const cJSON *name = cJSON_GetObjectItemCaseSensitive(doc, "name");
  snprintf(g->name, sizeof g->name, "%s", cJSON_IsString(name) ? name->valuestring : "graph");
  const cJSON *nodes = cJSON_GetObjectItemCaseSensitive(doc, "nodes");
  if (!cJSON_IsArray(nodes) || cJSON_GetArraySize(nodes) == 0) { fail(err, ADAPT_ERR_INVALID, source, NULL, "'nodes' must be a non-empty list"); goto bad; }
  if (cJSON_GetArraySize(nodes) > ADAPT_MAX_NODES) { fail(err, ADAPT_ERR_INVALID, source, NULL, "more than %d nodes", ADAPT_MAX_NODES); goto bad; }
  /* pass 1: names and kinds */
  const cJSON *e;
  cJSON_ArrayForEach(e, nodes) {
    adapt_graph_node *n = &g->nodes[g->node_count];
    const cJSON *nm = cJSON_GetObjectItemCaseSensitive(e, "name");
    if (!cJSON_IsObject(e) || !cJSON_IsString(nm) || !nm->valuestring[0]) {
      fail(err, ADAPT_ERR_INVALID, source, NULL, "node %d needs a 'name'", g->node_count + 1);
      goto bad;
    }
    if (strlen(nm->valuestring) >= ADAPT_NAME_MAX) { fail(err, ADAPT_ERR_INVALID, source, nm->valuestring, "the name is too long"); goto bad; }
    if (find_node(g, nm->valuestring) >= 0) { fail(err, ADAPT_ERR_INVALID, source, nm->valuestring, "two nodes have this name"); goto bad; }
    if (!only_fields(e, node_fields, source, nm->valuestring, "a node", err)) goto bad;
    snprintf(n->name, sizeof n->name, "%s", nm->valuestring);
    n->input = -1;
    n->slot = -1;
    g->node_count++;
  }
  /* pass 2: types, inputs, shadows */
  int idx = 0;
  cJSON_ArrayForEach(e, nodes) {
    adapt_graph_node *n = &g->nodes[idx++];
    const cJSON *chor = cJSON_GetObjectItemCaseSensitive(e, "choreographer"), *filt = cJSON_GetObjectItemCaseSensitive(e, "filter");
    const cJSON *blend = cJSON_GetObjectItemCaseSensitive(e, "blend"), *input = cJSON_GetObjectItemCaseSensitive(e, "input");
    const cJSON *shadow = cJSON_GetObjectItemCaseSensitive(e, "shadow"), *params = cJSON_GetObjectItemCaseSensitive(e, "params");
    int kinds = (chor != NULL) + (filt != NULL) + (blend != NULL);
    if (kinds != 1) { fail(err, ADAPT_ERR_INVALID, source, n->name, "give exactly one of 'choreographer', 'filter' or 'blend'"); goto bad; }
    if (params && !cJSON_IsObject(params)) { fail(err, ADAPT_ERR_INVALID, source, n->name, "'params' must be an object"); goto bad; }
    if (blend) {
      n->kind = ADAPT_NODE_BLEND;
      if (input || shadow || params) { fail(err, ADAPT_ERR_INVALID, source, n->name, "a blend takes only 'blend' (its inputs)"); goto bad; }
      if (!cJSON_IsArray(blend) || cJSON_GetArraySize(blend) < 2 || cJSON_GetArraySize(blend) > ADAPT_MAX_BLEND_INPUTS) {
        fail(err, ADAPT_ERR_INVALID, source, n->name, "'blend' must list 2 to %d inputs", ADAPT_MAX_BLEND_INPUTS);
        goto bad;
      }
      const cJSON *in;
      cJSON_ArrayForEach(in, blend) {
        if (!read_blend_input(g, n, in, n->input_count, err)) goto bad;
        n->input_count++;
      }
      /* the (1 - w, w) case */
      if (n->input_count == 2 && n->inputs[0].weight < 0 && n->inputs[1].weight >= 0 &&
          !cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(blend, 0), "weight")) {
        n->inputs[0].weight = n->inputs[1].weight;
        n->inputs[0].complement = true;
      }
      continue;
    }
    const cJSON *tn = chor ? chor : filt;
    if (!cJSON_IsString(tn)) { fail(err, ADAPT_ERR_INVALID, source, n->name, "the type must be a string"); goto bad; }
    n->kind = ADAPT_NODE_CHOREO;
    n->type = adapt_registry_find(reg, tn->valuestring);
    if (!n->type) {
      char list[300] = "";
      size_t len = 0;
      for (int i = 0; i < reg->count && len < sizeof list - 1; i++)
        if ((reg->types[i].kind == ADAPT_FILTER) == (filt != NULL))
          len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", len ? ", " : "", reg->types[i].name);
      fail(err, ADAPT_ERR_NOT_FOUND, source, n->name, "unknown %s type '%s' (known: %s)", chor ? "choreographer" : "filter", tn->valuestring, list);
      goto bad;
    }
    if (chor && n->type->kind == ADAPT_FILTER) { fail(err, ADAPT_ERR_INVALID, source, n->name, "'%s' is a filter: use \"filter\"", n->type->name); goto bad; }
    if (filt && n->type->kind != ADAPT_FILTER) { fail(err, ADAPT_ERR_INVALID, source, n->name, "'%s' is a choreographer: use \"choreographer\"", n->type->name); goto bad; }
    if (n->type->kind == ADAPT_GENERATOR && input) { fail(err, ADAPT_ERR_INVALID, source, n->name, "'%s' is a generator and takes no input", n->type->name); goto bad; }
    if (n->type->kind != ADAPT_GENERATOR) {
      if (!cJSON_IsString(input)) { fail(err, ADAPT_ERR_INVALID, source, n->name, "a %s needs an 'input' node", n->type->kind == ADAPT_FILTER ? "filter" : "transformer"); goto bad; }
      n->input = find_node(g, input->valuestring);
      if (n->input < 0) { fail(err, ADAPT_ERR_NOT_FOUND, source, n->name, "input '%s' is not a node", input->valuestring); goto bad; }
    }
    if (n->type->kind == ADAPT_FILTER && shadow) { fail(err, ADAPT_ERR_INVALID, source, n->name, "a filter covers what its input covers and takes no shadow"); goto bad; }
    if (shadow) {
      if (!adapt_graph_parse_shadow(shadow, g->skeleton, source, n->name, &n->mask, err)) goto bad;
    } else if (n->type->coverage) {
      adapt_mask_clear(&n->mask, g->skeleton);
      n->type->coverage(g->skeleton, params, &n->mask);
      adapt_mask_finish(&n->mask);
    } else {
      adapt_mask_all(&n->mask, g->skeleton);
    }
    if (params) n->params = cJSON_Duplicate(params, true);
    if (n->type->validate) {
      adapt_choreo_setup setup = {g->skeleton, model, &n->mask, n->params, n->name, n->type->user};
      adapt_error e2;
      if (!n->type->validate(&setup, &e2)) { fail(err, e2.status, source, NULL, "%s", e2.message); goto bad; }
    }
  }
  /* the output and the weights */
  const cJSON *out = cJSON_GetObjectItemCaseSensitive(doc, "output");
  if (!cJSON_IsString(out)) { fail(err, ADAPT_ERR_INVALID, source, NULL, "'output' must name the final node"); goto bad; }
  g->output = find_node(g, out->valuestring);
  if (g->output < 0) { fail(err, ADAPT_ERR_NOT_FOUND, source, NULL, "output '%s' is not a node", out->valuestring); goto bad; }
  const cJSON *weights = cJSON_GetObjectItemCaseSensitive(doc, "weights");
  if (weights && !cJSON_IsObject(weights)) { fail(err, ADAPT_ERR_INVALID, source, NULL, "'weights' must map names to numbers"); goto bad; }
  cJSON_ArrayForEach(e, weights) {
    int k = adapt_graph_find_weight(g, e->string);
    if (k < 0) { fail(err, ADAPT_ERR_INVALID, source, NULL, "weight '%s' is given a value but no blend input uses it", e->string); goto bad; }
    if (!cJSON_IsNumber(e) || !(e->valuedouble >= 0) || !isfinite(e->valuedouble)) { fail(err, ADAPT_ERR_INVALID, source, NULL, "weight '%s' must be a number >= 0", e->string); goto bad; }
    g->weight_initial[k] = (float)e->valuedouble;
  }
  if (!finish(g, reg, err)) goto bad;
  return g;
bad:
  adapt_graph_destroy(g);
  return NULL;
}

adapt_graph *adapt_graph_load(const char *path, const adapt_model *model, const adapt_registry *reg, adapt_error *err) {
  FILE *f = fopen(path, "rb");
  if (!f) { adapt_error_set(err, ADAPT_ERR_IO, "%s: cannot open: %s", path, strerror(errno)); return NULL; }
  char *text = NULL;
  size_t len = 0, cap = 0;
  for (;;) {
    if (len + 4096 + 1 > cap) {
      cap = cap ? cap * 2 : 8192;
      char *nt = realloc(text, cap);
      if (!nt) { free(text); fclose(f); adapt_error_set(err, ADAPT_ERR_NOMEM, "%s: out of memory", path); return NULL; }
      text = nt;
    }
    size_t got = fread(text + len, 1, 4096, f);
    len += got;
    if (got < 4096) break;
  }
  fclose(f);
  text[len] = '\0';
  const char *end = NULL;
  cJSON *doc = cJSON_ParseWithOpts(text, &end, false);
  if (!doc) {
    int line = 1;
    for (const char *p = text; end && p < end; p++) line += *p == '\n';
    adapt_error_set(err, ADAPT_ERR_FORMAT, "%s:%d: not valid JSON", path, line);
    free(text);
    return NULL;
  }
  free(text);
  adapt_graph *g = adapt_graph_build(doc, path, model, reg, err);
  cJSON_Delete(doc);
  return g;
}

enum { LAYER_SITTING, LAYER_JUMP, LAYER_FEET, LAYER_GESTURE, LAYER_GAZE, LAYER_REACH, LAYER_REACH_L, LAYER_COUNT };

/* The default graph's document with the optional layers in use[]:
** sitting and jumping beside locomotion (all joints, blended by weight
** into the body), then foot IK, gestures, a gaze and each arm's reach. */
static cJSON *default_doc(bool walks, const bool *use) {
  cJSON *doc = cJSON_CreateObject(), *nodes = cJSON_AddArrayToObject(doc, "nodes"), *weights = cJSON_AddObjectToObject(doc, "weights");
  cJSON_AddStringToObject(doc, "name", "default");
  char text[512], out[64] = "locomotion";
#define NODE(...) (snprintf(text, sizeof text, __VA_ARGS__), cJSON_AddItemToArray(nodes, cJSON_Parse(text)))
  NODE(walks ? "{\"name\": \"locomotion\", \"choreographer\": \"locomotion\", \"shadow\": {\"all\": true}}"
             : "{\"name\": \"locomotion\", \"choreographer\": \"clip_player\"}");
  if (use[LAYER_SITTING]) { /* the humanoid's body: sitting and locomotion by their weights */
    NODE("{\"name\": \"sitting\", \"choreographer\": \"sitting\", \"shadow\": {\"all\": true}}");
    NODE("{\"name\": \"body\", \"blend\": [{\"from\": \"sitting\", \"weight\": \"sitting\"}, {\"from\": \"locomotion\", \"weight\": \"locomotion\"}]}");
    cJSON_AddNumberToObject(weights, "sitting", 0);
    cJSON_AddNumberToObject(weights, "locomotion", 1);
    snprintf(out, sizeof out, "body");
  }
  if (use[LAYER_JUMP]) {
    NODE("{\"name\": \"jump\", \"choreographer\": \"jump\", \"shadow\": {\"all\": true}}");
    NODE("{\"name\": \"jump_blend\", \"blend\": [{\"from\": \"%s\"}, {\"from\": \"jump\", \"weight\": \"jump\"}]}", out);
    cJSON_AddNumberToObject(weights, "jump", 0);
    snprintf(out, sizeof out, "jump_blend");
  }
  if (use[LAYER_FEET]) {
    NODE("{\"name\": \"feet\", \"filter\": \"foot_ik\", \"input\": \"%s\"}", out);
    snprintf(out, sizeof out, "feet");
  }
  static const char *const layer[4][4] = { /* name, choreographer, shadow, params */
    {"gesture", "gesture", NULL, "{\"weight\": \"gesture\"}"},
    {"gaze", "gaze", "\"parts\": [\"spine\", \"head\"]", NULL},
    {"reach", "reach", "\"parts\": [\"arm.r\", \"hand.r\"]", NULL},
    {"reach_l", "reach", "\"parts\": [\"arm.l\", \"hand.l\"]", "{\"weight\": \"reach_l\", \"suffix\": \"_l\"}"},
  };
  for (int k = 0; k < 4; k++) {
    if (!use[LAYER_GESTURE + k]) continue;
    const char *const *l = layer[k];
    char input[96] = ""; /* a generator (gesture) takes none */
    if (k > 0) snprintf(input, sizeof input, ", \"input\": \"%s\"", out);
    NODE("{\"name\": \"%s\", \"choreographer\": \"%s\"%s%s%s%s%s%s}", l[0], l[1], input, l[2] ? ", \"shadow\": {" : "", l[2] ? l[2] : "",
         l[2] ? "}" : "", l[3] ? ", \"params\": " : "", l[3] ? l[3] : "");
    NODE("{\"name\": \"%s_blend\", \"blend\": [{\"from\": \"%s\"}, {\"from\": \"%s\", \"weight\": \"%s\"}]}", l[0], out, l[0], l[0]);
    cJSON_AddNumberToObject(weights, l[0], 0);
    snprintf(out, sizeof out, "%s_blend", l[0]);
  }
#undef NODE
  cJSON_AddStringToObject(doc, "output", out);
  return doc;
}

adapt_graph *adapt_graph_default(const adapt_model *model, const adapt_registry *reg, adapt_error *err) {
  /* what the rig has: tags for feet, a head, hands; clips that walk, sit, jump, gesture */
  bool has[ADAPT_PART_COUNT] = {false}, walks = false;
  const adapt_skeleton *s = model ? model->skeleton : NULL;
  for (int j = 0; s && j < s->joint_count; j++) has[s->parts[j]] = true;
  for (int k = 0; model && model->analysis && k < model->clip_count; k++)
    walks = walks || (model->analysis[k].speed >= 0.2f && model->analysis[k].has_contact[0] && model->analysis[k].has_contact[1]);
  walks = walks || (model && model->role[0] > 0);
  bool clip[3] = {false, false, false};
  if (model) {
    clip[0] = adapt_model_find_clip_index(model, "sit_down") >= 0 && adapt_model_find_clip_index(model, "sit_idle") >= 0 &&
              adapt_model_find_clip_index(model, "stand_up") >= 0;
    clip[1] = adapt_model_find_clip_index(model, "jump") >= 0;
    static const char *const gestures[] = {"wave", "point", "beat", "shrug", NULL};
    for (int g = 0; gestures[g]; g++) clip[2] = clip[2] || adapt_model_find_clip_index(model, gestures[g]) >= 0;
  }
  bool want[LAYER_COUNT] = {walks && clip[0], walks && clip[1], walks && has[ADAPT_PART_FOOT_L] && has[ADAPT_PART_FOOT_R], clip[2],
                            has[ADAPT_PART_HEAD], has[ADAPT_PART_HAND_R], has[ADAPT_PART_HAND_L]};
  bool use[LAYER_COUNT] = {false};
  /* each layer kept only when the graph still builds and starts with it (a
     hand with no joint below it cannot reach: that rig gets no reach, not no graph) */
  for (int k = 0; k < LAYER_COUNT; k++) {
    if (!want[k]) continue;
    use[k] = true;
    cJSON *doc = default_doc(walks, use);
    adapt_error why;
    adapt_graph *g = adapt_graph_build(doc, "default graph", model, reg, &why);
    cJSON_Delete(doc);
    adapt_coord *c = g ? adapt_coord_make(g, &why) : NULL; /* choreographers check their joints when they start */
    if (!c && getenv("ADAPT_GRAPH_DEBUG")) fprintf(stderr, "default graph: layer %d left out: %s\n", k, why.message);
    if (!c) use[k] = false;
    adapt_coord_destroy(c);
    adapt_graph_destroy(g);
  }
  cJSON *doc = default_doc(walks, use);
  adapt_graph *g = adapt_graph_build(doc, "default graph", model, reg, err);
  cJSON_Delete(doc);
  return g;
}

/* ---- rearranging ----------------------------------------------------------- */

bool adapt_graph_swap(adapt_graph *g, const char *an, const char *bn, adapt_error *err) {
  int a = find_node(g, an), b = find_node(g, bn);
  if (a < 0 || b < 0) return fail(err, ADAPT_ERR_NOT_FOUND, g->source, NULL, "swap: no node named '%s'", a < 0 ? an : bn);
  adapt_graph_node *na = &g->nodes[a], *nb = &g->nodes[b];
  if (a == b) return true;
  if (na->kind != ADAPT_NODE_CHOREO || nb->kind != ADAPT_NODE_CHOREO || (na->type->kind == ADAPT_FILTER) != (nb->type->kind == ADAPT_FILTER))
    return fail(err, ADAPT_ERR_INVALID, g->source, NULL, "swap: '%s' and '%s' must both be choreographers or both filters", an, bn);
  adapt_graph_node saved[ADAPT_MAX_NODES];
  memcpy(saved, g->nodes, sizeof(adapt_graph_node) * (size_t)g->node_count);
  int saved_order[ADAPT_MAX_NODES];
  memcpy(saved_order, g->order, sizeof saved_order);
#define SWAPPED(x) ((x) == a ? b : (x) == b ? a : (x))
  /* consumers: single inputs follow the swap; blend inputs trade whole
     records (from + weight) so each node keeps the weight that controls it */
  adapt_graph_input *slot_a = NULL, *slot_b = NULL;
  for (int i = 0; i < g->node_count; i++) {
    adapt_graph_node *n = &g->nodes[i];
    if (i != a && i != b && n->input >= 0) n->input = SWAPPED(n->input);
    for (int k = 0; k < n->input_count; k++) {
      if (n->inputs[k].from == a && !slot_a) slot_a = &n->inputs[k];
      else if (n->inputs[k].from == b && !slot_b) slot_b = &n->inputs[k];
      else n->inputs[k].from = SWAPPED(n->inputs[k].from);
    }
  }
  if (slot_a && slot_b) { adapt_graph_input t = *slot_a; *slot_a = *slot_b; *slot_b = t; }
  else if (slot_a) slot_a->from = b;
  else if (slot_b) slot_b->from = a;
  int ia = na->input, ib = nb->input;
  na->input = ib; /* a takes b's input, b takes a's; when one fed the other, */
  nb->input = ia; /* the feeding runs the other way round */
  if (na->input == a) na->input = b;
  if (nb->input == b) nb->input = a;
  if (g->output == a || g->output == b) g->output = SWAPPED(g->output);
#undef SWAPPED
  /* complements follow their sibling's weight */
  for (int i = 0; i < g->node_count; i++) {
    adapt_graph_node *n = &g->nodes[i];
    if (n->kind == ADAPT_NODE_BLEND && n->input_count == 2 && n->inputs[0].complement) n->inputs[0].weight = n->inputs[1].weight;
  }
  adapt_error e2;
  if (!compute_order(g, &e2)) {
    memcpy(g->nodes, saved, sizeof(adapt_graph_node) * (size_t)g->node_count);
    memcpy(g->order, saved_order, sizeof saved_order);
    return fail(err, ADAPT_ERR_INVALID, g->source, NULL, "swap '%s' and '%s' would make a cycle; the graph is unchanged", an, bn);
  }
  compute_coverage(g);
  g->version++;
  return true;
}

/* ---- DOT -------------------------------------------------------------------- */

char *adapt_graph_dot(const adapt_graph *g) {
  size_t cap = 4096 + (size_t)g->node_count * 256, len = 0;
  char *s = malloc(cap);
  if (!s) return NULL;
#define OUT(...) len += (size_t)snprintf(s + len, len < cap ? cap - len : 0, __VA_ARGS__)
  OUT("digraph \"%s\" {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n", g->name);
  for (int i = 0; i < g->node_count; i++) {
    const adapt_graph_node *n = &g->nodes[i];
    if (n->kind == ADAPT_NODE_BLEND) OUT("  \"%s\" [shape=circle, label=\"%s\\nblend\"];\n", n->name, n->name);
    else
      OUT("  \"%s\" [shape=%s, label=\"%s\\n%s (%d joints)\"];\n", n->name, n->type->kind == ADAPT_FILTER ? "diamond" : "box", n->name,
          n->type->name, n->mask.covered_count);
  }
  OUT("  \"(display)\" [shape=doublecircle];\n");
  for (int i = 0; i < g->node_count; i++) {
    const adapt_graph_node *n = &g->nodes[i];
    if (n->input >= 0) OUT("  \"%s\" -> \"%s\";\n", g->nodes[n->input].name, n->name);
    for (int k = 0; k < n->input_count; k++) {
      const adapt_graph_input *in = &n->inputs[k];
      if (in->weight >= 0) OUT("  \"%s\" -> \"%s\" [label=\"%s%s\"];\n", g->nodes[in->from].name, n->name, in->complement ? "1 - " : "", g->weight_names[in->weight]);
      else OUT("  \"%s\" -> \"%s\" [label=\"%g\"];\n", g->nodes[in->from].name, n->name, (double)in->constant);
    }
  }
  OUT("  \"%s\" -> \"(display)\";\n}\n", g->nodes[g->output].name);
#undef OUT
  if (len >= cap) { free(s); return NULL; }
  return s;
}

/* ---- derivation ----------------------------------------------------------- */

void adapt_graph_specificity(const adapt_skeleton *s, const adapt_joint_mask *m, adapt_specificity *out) {
  int depth = 0;
  for (int k = 0; k < m->covered_count; k++) {
    int d = adapt_skeleton_depth(s, m->joints[k]) + 1;
    if (d > depth) depth = d;
  }
  out->depth = depth;
  out->coverage = m->covered_count;
  out->specificity = m->covered_count ? (float)depth / (float)m->covered_count : INFINITY;
}

void adapt_graph_derive_order(const adapt_skeleton *s, const adapt_joint_mask *masks, int n, int *order) {
  float spec[ADAPT_MAX_NODES];
  for (int i = 0; i < n; i++) {
    adapt_specificity sp;
    adapt_graph_specificity(s, &masks[i], &sp);
    spec[i] = sp.specificity;
    order[i] = i;
  }
  for (int i = 1; i < n; i++) { /* stable insertion sort */
    int v = order[i], k = i;
    while (k > 0 && spec[order[k - 1]] > spec[v]) { order[k] = order[k - 1]; k--; }
    order[k] = v;
  }
}

cJSON *adapt_graph_derive(const cJSON *nodes, const char *name, const char *source, const adapt_model *model,
                          const adapt_registry *reg, adapt_error *err) {
  if (!source) source = "derive";
  if (!model || !model->skeleton) { fail(err, ADAPT_ERR_INVALID, source, NULL, "the model has no skeleton"); return NULL; }
  int n = cJSON_GetArraySize(nodes);
  if (!cJSON_IsArray(nodes) || n < 1 || n > ADAPT_MAX_NODES / 2) { fail(err, ADAPT_ERR_INVALID, source, NULL, "derive needs 1 to %d choreographer nodes", ADAPT_MAX_NODES / 2); return NULL; }
  adapt_joint_mask masks[ADAPT_MAX_NODES];
  const cJSON *items[ADAPT_MAX_NODES];
  bool transformer[ADAPT_MAX_NODES];
  int i = 0;
  const cJSON *e;
  cJSON_ArrayForEach(e, nodes) {
    const cJSON *nm = cJSON_GetObjectItemCaseSensitive(e, "name"), *chor = cJSON_GetObjectItemCaseSensitive(e, "choreographer");
    const char *node = cJSON_IsString(nm) ? nm->valuestring : "?";
    if (!cJSON_IsString(nm) || !cJSON_IsString(chor)) { fail(err, ADAPT_ERR_INVALID, source, NULL, "derive: node %d needs 'name' and 'choreographer'", i + 1); return NULL; }
    const adapt_choreo_type *t = adapt_registry_find(reg, chor->valuestring);
    if (!t || t->kind == ADAPT_FILTER) { fail(err, ADAPT_ERR_NOT_FOUND, source, node, "unknown choreographer type '%s'", chor->valuestring); return NULL; }
    const cJSON *shadow = cJSON_GetObjectItemCaseSensitive(e, "shadow");
    if (shadow) {
      if (!adapt_graph_parse_shadow(shadow, model->skeleton, source, node, &masks[i], err)) return NULL;
    } else if (t->coverage) {
      adapt_mask_clear(&masks[i], model->skeleton);
      t->coverage(model->skeleton, cJSON_GetObjectItemCaseSensitive(e, "params"), &masks[i]);
      adapt_mask_finish(&masks[i]);
    } else {
      adapt_mask_all(&masks[i], model->skeleton);
    }
    transformer[i] = t->kind == ADAPT_TRANSFORMER;
    items[i++] = e;
  }
  int order[ADAPT_MAX_NODES];
  adapt_graph_derive_order(model->skeleton, masks, n, order);
  if (transformer[order[0]]) { fail(err, ADAPT_ERR_INVALID, source, cJSON_GetObjectItemCaseSensitive(items[order[0]], "name")->valuestring, "the broadest choreographer must be a generator: a transformer needs an input"); return NULL; }
  cJSON *doc = cJSON_CreateObject(), *list = cJSON_AddArrayToObject(doc, "nodes"), *weights = cJSON_AddObjectToObject(doc, "weights");
  cJSON_AddStringToObject(doc, "name", name ? name : "derived");
  char prev[ADAPT_NAME_MAX + 8];
  for (int k = 0; k < n; k++) {
    cJSON *node = cJSON_Duplicate(items[order[k]], true);
    const char *nm = cJSON_GetObjectItemCaseSensitive(node, "name")->valuestring;
    if (k > 0 && transformer[order[k]]) {
      cJSON_DeleteItemFromObjectCaseSensitive(node, "input");
      cJSON_AddStringToObject(node, "input", prev);
    }
    cJSON_AddItemToArray(list, node);
    if (k == 0) { snprintf(prev, sizeof prev, "%s", nm); continue; }
    char bname[ADAPT_NAME_MAX + 8];
    snprintf(bname, sizeof bname, "blend_%s", nm);
    cJSON *b = cJSON_CreateObject(), *ins = cJSON_AddArrayToObject(b, "blend"), *second = cJSON_CreateObject();
    cJSON_AddStringToObject(b, "name", bname);
    cJSON_AddItemToArray(ins, cJSON_CreateString(prev));
    cJSON_AddStringToObject(second, "from", nm);
    cJSON_AddStringToObject(second, "weight", nm);
    cJSON_AddItemToArray(ins, second);
    cJSON_AddItemToArray(list, b);
    cJSON_AddNumberToObject(weights, nm, 1);
    snprintf(prev, sizeof prev, "%s", bname);
  }
  cJSON_AddStringToObject(doc, "output", prev);
  return doc;
}
