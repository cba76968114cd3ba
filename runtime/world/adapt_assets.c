/*
** adapt_assets.c -- asset lookup and the model and graph caches of a world
** (see adapt_assets.h).
*/
#include "world/world_state.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/adapt_gltf.h"
#include "io/adapt_rig.h"
#include "core/adapt_retarget.h"

void world_assets_init(adapt_world *w, const adapt_world_desc *d) {
  world_assets *a = &w->assets;
  adapt_registry_init(&a->registry);
  for (int i = 0; i < ADAPT_MAX_ASSET_PATHS; i++)
    if (d->asset_paths[i] && d->asset_paths[i][0])
      snprintf(a->paths[a->path_count++], sizeof a->paths[0], "%s", d->asset_paths[i]);
}

void world_assets_free(adapt_world *w) {
  world_assets *a = &w->assets;
  for (int i = 0; i < a->graph_count; i++) adapt_graph_destroy(a->graphs[i].graph);
  for (int i = 0; i < a->model_count; i++) adapt_model_destroy(a->models[i].model);
  a->graph_count = a->model_count = 0;
}

/* A file that can be read: not a folder (assets/humanoid/ is the source of
** humanoid.glb, not the model). */
static bool readable(const char *path) {
  struct stat st;
  return access(path, R_OK) == 0 && stat(path, &st) == 0 && !S_ISDIR(st.st_mode);
}

static bool has_model_ext(const char *name) {
  size_t n = strlen(name);
  return (n > 4 && strcmp(name + n - 4, ".glb") == 0) || (n > 5 && strcmp(name + n - 5, ".gltf") == 0);
}

bool adapt_world_resolve_asset(const adapt_world *w, const char *name, char *out, size_t cap, adapt_error *err) {
  const world_assets *a = &w->assets;
  if (!name || !*name) { adapt_error_set(err, ADAPT_ERR_INVALID, "asset: empty name"); return false; }
  if ((strchr(name, '/') || has_model_ext(name)) && readable(name)) {
    snprintf(out, cap, "%s", name);
    return true;
  }
  if (name[0] != '/') {
    static const char *const ext[] = {"", ".glb", ".gltf"};
    for (int i = 0; i < a->path_count; i++)
      for (int e = 0; e < 3; e++) {
        if (e > 0 && has_model_ext(name)) break;
        snprintf(out, cap, "%s/%s%s", a->paths[i], name, ext[e]);
        if (readable(out)) return true;
      }
  }
  char tried[ADAPT_ERROR_MAX - 96] = "";
  size_t len = 0;
  for (int i = 0; i < a->path_count && len < sizeof tried - 2; i++)
    len += (size_t)snprintf(tried + len, sizeof tried - len, "%s%s", i ? ", " : "", a->paths[i]);
  adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "asset '%s' not found (looked in: %s)", name,
                  a->path_count ? tried : "the working directory only");
  return false;
}

/* A skinned model made to stand as every character does (io/adapt_rig.h):
** the profile named (rig), else NAME.rig.json beside the model when there
** is one, else what the file itself implies. m is consumed. */
static adapt_model *stand(adapt_model *m, const char *path, const char *rig, adapt_error *err) {
  char own[600];
  if (!rig) {
    size_t n = strlen(path);
    size_t stem = n > 4 && !strcmp(path + n - 4, ".glb") ? n - 4 : n > 5 && !strcmp(path + n - 5, ".gltf") ? n - 5 : n;
    snprintf(own, sizeof own, "%.*s.rig.json", (int)stem, path);
    if (readable(own)) rig = own;
  }
  adapt_rig_profile profile;
  if (rig && !adapt_rig_profile_load(rig, &profile, err)) { adapt_model_destroy(m); return NULL; }
  adapt_rig_report report;
  if (!adapt_rig_infer(m, rig ? &profile : NULL, &report, err)) {
    char why[ADAPT_ERROR_MAX];
    snprintf(why, sizeof why, "%s", err ? err->message : "");
    adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: %s", rig ? rig : path, why);
    adapt_model_destroy(m);
    return NULL;
  }
  if (!adapt_rig_changes(m, rig ? &profile : NULL, &report)) return m;
  adapt_model *n = adapt_rig_normalized(m, rig ? &profile : NULL, &report, err);
  adapt_model_destroy(m);
  return n;
}

/* The world's model cache: a model by its key (path and what was done to
** it), or NULL; room for one more (false with err when full); keeping one. */
static const adapt_model *cached(const world_assets *a, const char *key) {
  for (int i = 0; i < a->model_count; i++)
    if (strcmp(a->models[i].path, key) == 0) return a->models[i].model;
  return NULL;
}

static bool room(const world_assets *a, adapt_error *err) {
  if (a->model_count < WORLD_MAX_MODELS) return true;
  adapt_error_set(err, ADAPT_ERR_INVALID, "world: more than %d distinct models", WORLD_MAX_MODELS);
  return false;
}

static const adapt_model *keep(world_assets *a, const char *key, adapt_model *m) {
  if (!m) return NULL;
  snprintf(a->models[a->model_count].path, sizeof a->models[0].path, "%s", key);
  a->models[a->model_count++].model = m;
  return m;
}

const adapt_model *adapt_world_load_model_rig(adapt_world *w, const char *name, const char *rig, adapt_error *err) {
  world_assets *a = &w->assets;
  char path[512], key[sizeof a->models[0].path];
  if (!adapt_world_resolve_asset(w, name, path, sizeof path, err)) return NULL;
  snprintf(key, sizeof key, "%.300s%s%.200s", path, rig ? "|rig:" : "", rig ? rig : "");
  const adapt_model *have = cached(a, key);
  if (have || !room(a, err)) return have;
  const char *roots[ADAPT_MAX_ASSET_PATHS];
  for (int i = 0; i < a->path_count; i++) roots[i] = a->paths[i];
  adapt_model *m = adapt_model_load_within(path, roots, a->path_count, err);
  if (!m) return NULL;
  if (m->warning[0]) fprintf(stderr, "adapt: %s: %s\n", path, m->warning); /* loaded, but not all of it: said once, when it loads */
  if (m->skeleton && !(m = stand(m, path, rig, err))) return NULL;
  return keep(a, key, m);
}

const adapt_model *adapt_world_load_model(adapt_world *w, const char *name, adapt_error *err) { return adapt_world_load_model_rig(w, name, NULL, err); }

/* The rig with library's clips retargeted onto it (core/adapt_retarget.h), once per world. */
static const adapt_model *with_clips(adapt_world *w, const adapt_model *base, const char *rig, const char *library, adapt_error *err) {
  world_assets *a = &w->assets;
  char key[sizeof a->models[0].path];
  snprintf(key, sizeof key, "%.300s|rig:%.100s|clips:%.80s", base->path, rig ? rig : "", library);
  const adapt_model *have = cached(a, key), *lib = have ? NULL : adapt_world_load_model(w, library, err);
  if (have || !lib || !room(a, err)) return have;
  return keep(a, key, adapt_retarget_model(base, lib, err));
}

const adapt_model *adapt_world_load_model_scaled(adapt_world *w, const char *name, const char *rig, const char *clips, float scale, adapt_error *err) {
  const adapt_model *base = adapt_world_load_model_rig(w, name, rig, err);
  if (base && clips) base = with_clips(w, base, rig, clips, err);
  if (!base || scale == 1.0f) return base;
  if (!(scale >= 0.05f && scale <= 20.0f)) { adapt_error_set(err, ADAPT_ERR_INVALID, "scale: %g is outside 0.05..20", (double)scale); return NULL; }
  world_assets *a = &w->assets;
  char key[sizeof a->models[0].path];
  snprintf(key, sizeof key, "%.300s|rig:%.100s|clips:%.40s@%g", base->path, rig ? rig : "", clips ? clips : "", (double)scale);
  const adapt_model *have = cached(a, key);
  if (have || !room(a, err)) return have;
  return keep(a, key, adapt_model_scaled(base, scale, err));
}

adapt_registry *adapt_world_registry(adapt_world *w) { return &w->assets.registry; }

adapt_graph *adapt_world_load_graph(adapt_world *w, const adapt_model *m, const char *graph, const cJSON *doc,
                                    const char *source, const char *doc_key, adapt_error *err) {
  world_assets *a = &w->assets;
  char key[600], path[512];
  if (doc) snprintf(key, sizeof key, "doc:%s", doc_key ? doc_key : source ? source : "?");
  else if (graph) {
    if (!adapt_world_resolve_asset(w, graph, path, sizeof path, err)) return NULL;
    snprintf(key, sizeof key, "file:%s", path);
  } else snprintf(key, sizeof key, "default");
  for (int i = 0; i < a->graph_count; i++)
    if (a->graphs[i].model == m && strcmp(a->graphs[i].key, key) == 0) return a->graphs[i].graph;
  if (a->graph_count == WORLD_MAX_GRAPHS) { adapt_error_set(err, ADAPT_ERR_INVALID, "world: more than %d graphs", WORLD_MAX_GRAPHS); return NULL; }
  adapt_graph *g = doc ? adapt_graph_build(doc, source, m, &a->registry, err)
                 : graph ? adapt_graph_load(path, m, &a->registry, err)
                 : adapt_graph_default(m, &a->registry, err);
  if (!g) return NULL;
  snprintf(a->graphs[a->graph_count].key, sizeof a->graphs[0].key, "%s", key);
  a->graphs[a->graph_count].model = m;
  a->graphs[a->graph_count++].graph = g;
  return g;
}

bool adapt_world_model_graph_file(const adapt_world *w, const char *model_name, char *out, size_t cap) {
  char base[512];
  snprintf(base, sizeof base, "%s", model_name);
  size_t n = strlen(base);
  if (n > 4 && strcmp(base + n - 4, ".glb") == 0) base[n - 4] = '\0';
  else if (n > 5 && strcmp(base + n - 5, ".gltf") == 0) base[n - 5] = '\0';
  char name[560];
  snprintf(name, sizeof name, "%s.graph.json", base);
  return adapt_world_resolve_asset(w, name, out, cap, NULL);
}

adapt_graph *adapt_world_graph_of(adapt_world *w, adapt_character_id id) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) return NULL;
  const adapt_graph *g = adapt_coord_graph(c->coord);
  for (int i = 0; i < w->assets.graph_count; i++)
    if (w->assets.graphs[i].graph == g) return w->assets.graphs[i].graph;
  return NULL;
}
