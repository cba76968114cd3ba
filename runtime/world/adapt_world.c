/*
** adapt_world.c -- world state and the fixed step.
*/
#include "world/adapt_world.h"

#include "io/adapt_gltf.h"
#include "io/adapt_obj.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define MAX_MODELS 64
#define MAX_GRAPHS 64
#define SLOT_BITS 16
#define SLOT_MASK ((1u << SLOT_BITS) - 1)

typedef struct model_entry {
  char path[512];
  adapt_model *model;
} model_entry;

typedef struct slot {
  uint16_t generation;
  bool alive;
  uint32_t order;               /* spawn counter, for stable iteration */
  adapt_character c;
} slot;

typedef struct graph_entry {
  char key[600];
  const adapt_model *model;
  adapt_graph *graph;
} graph_entry;

struct adapt_world {
  double dt;
  adapt_registry registry;
  adapt_coord_scratch *scratch;
  graph_entry graphs[MAX_GRAPHS];
  int graph_count;
  bool track_contributions;
  adapt_coord_stats stats;
  adapt_nav *nav;
  adapt_prop props[ADAPT_MAX_PROPS];
  cJSON *trace_notes;      /* this frame's notes for the trace (an array), or NULL */
  adapt_marker_line *lines; /* marker lines, ADAPT_MAX_MARKER_LINES once allocated */
  int line_count;
  float *ground_tris;      /* environment triangles, world space, 9 floats each */
  int ground_count, ground_env; /* triangles, and the environment count they were made from */
  double time;
  int64_t frame;
  uint64_t rng[4];
  char asset_paths[ADAPT_MAX_ASSET_PATHS][512];
  int asset_path_count;
  model_entry models[MAX_MODELS];
  int model_count;
  adapt_environment_item environment[ADAPT_MAX_ENVIRONMENT];
  int environment_count;
  slot *slots;
  int slot_count, slot_cap;
  uint32_t spawn_counter;
};

static bool environment_triangles(const adapt_world *w, float **verts, int *nv, int **tris, int *nt, adapt_error *err);

static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

adapt_world *adapt_world_make(const adapt_world_desc *desc, adapt_error *err) {
  adapt_world *w = calloc(1, sizeof *w);
  if (!w) { adapt_error_set(err, ADAPT_ERR_NOMEM, "world: out of memory"); return NULL; }
  adapt_world_desc d = desc ? *desc : (adapt_world_desc){0};
  if (d.dt < 0 || !isfinite(d.dt) || d.dt > 1.0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "world: dt %g is outside (0, 1] seconds", d.dt);
    free(w);
    return NULL;
  }
  w->dt = d.dt > 0 ? d.dt : 1.0 / 60.0;
  adapt_registry_init(&w->registry);
  w->scratch = adapt_coord_scratch_make();
  if (!w->scratch) { free(w); adapt_error_set(err, ADAPT_ERR_NOMEM, "world: out of memory"); return NULL; }
  uint64_t s = d.seed;
  for (int i = 0; i < 4; i++) w->rng[i] = splitmix64(&s);
  for (int i = 0; i < ADAPT_MAX_ASSET_PATHS; i++)
    if (d.asset_paths[i] && d.asset_paths[i][0])
      snprintf(w->asset_paths[w->asset_path_count++], sizeof w->asset_paths[0], "%s", d.asset_paths[i]);
  return w;
}

void adapt_world_destroy(adapt_world *w) {
  if (!w) return;
  cJSON_Delete(w->trace_notes);
  free(w->lines);
  for (int i = 0; i < w->slot_count; i++)
    if (w->slots[i].alive) { adapt_coord_destroy(w->slots[i].c.coord); free(w->slots[i].c.local); free(w->slots[i].c.model_pose); }
  free(w->slots);
  adapt_nav_destroy(w->nav);
  free(w->ground_tris);
  for (int i = 0; i < w->graph_count; i++) adapt_graph_destroy(w->graphs[i].graph);
  adapt_coord_scratch_destroy(w->scratch);
  for (int i = 0; i < w->model_count; i++) adapt_model_destroy(w->models[i].model);
  free(w);
}

static bool readable(const char *path) { return access(path, R_OK) == 0; }

static bool has_model_ext(const char *name) {
  size_t n = strlen(name);
  return (n > 4 && strcmp(name + n - 4, ".glb") == 0) || (n > 5 && strcmp(name + n - 5, ".gltf") == 0);
}

/*
** Search order: a name with a '/' or a .glb/.gltf ending is first tried as a
** path (relative to the working directory); then, in each asset folder in
** order, NAME, NAME.glb and NAME.gltf.
*/
bool adapt_world_resolve_asset(const adapt_world *w, const char *name, char *out, size_t cap, adapt_error *err) {
  if (!name || !*name) { adapt_error_set(err, ADAPT_ERR_INVALID, "asset: empty name"); return false; }
  if ((strchr(name, '/') || has_model_ext(name)) && readable(name)) {
    snprintf(out, cap, "%s", name);
    return true;
  }
  if (name[0] != '/') {
    static const char *const ext[] = {"", ".glb", ".gltf"};
    for (int i = 0; i < w->asset_path_count; i++)
      for (int e = 0; e < 3; e++) {
        if (e > 0 && has_model_ext(name)) break;
        snprintf(out, cap, "%s/%s%s", w->asset_paths[i], name, ext[e]);
        if (readable(out)) return true;
      }
  }
  char tried[ADAPT_ERROR_MAX - 96] = "";
  size_t len = 0;
  for (int i = 0; i < w->asset_path_count && len < sizeof tried - 2; i++)
    len += (size_t)snprintf(tried + len, sizeof tried - len, "%s%s", i ? ", " : "", w->asset_paths[i]);
  adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "asset '%s' not found (looked in: %s)", name,
                  w->asset_path_count ? tried : "the working directory only");
  return false;
}

const adapt_model *adapt_world_load_model(adapt_world *w, const char *name, adapt_error *err) {
  char path[512];
  if (!adapt_world_resolve_asset(w, name, path, sizeof path, err)) return NULL;
  for (int i = 0; i < w->model_count; i++)
    if (strcmp(w->models[i].path, path) == 0) return w->models[i].model;
  if (w->model_count == MAX_MODELS) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "world: more than %d distinct models", MAX_MODELS);
    return NULL;
  }
  adapt_model *m = adapt_model_load(path, err);
  if (!m) return NULL;
  snprintf(w->models[w->model_count].path, sizeof w->models[0].path, "%s", path);
  w->models[w->model_count++].model = m;
  return m;
}

bool adapt_world_add_environment(adapt_world *w, const char *name, adapt_xform at, adapt_error *err) {
  if (w->environment_count == ADAPT_MAX_ENVIRONMENT) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "world: more than %d environment pieces", ADAPT_MAX_ENVIRONMENT);
    return false;
  }
  const adapt_model *m = adapt_world_load_model(w, name, err);
  if (!m) return false;
  w->environment[w->environment_count].model = m;
  w->environment[w->environment_count++].transform = at;
  return true;
}

int adapt_world_environment_count(const adapt_world *w) { return w->environment_count; }
const adapt_environment_item *adapt_world_environment(const adapt_world *w, int i) {
  return i >= 0 && i < w->environment_count ? &w->environment[i] : NULL;
}

static slot *slot_of(const adapt_world *w, adapt_character_id id) {
  uint32_t index = (id & SLOT_MASK);
  if (index == 0 || (int)index > w->slot_count) return NULL;
  slot *s = &w->slots[index - 1];
  if (!s->alive || s->generation != (uint16_t)(id >> SLOT_BITS)) return NULL;
  return s;
}

adapt_character *adapt_world_character(adapt_world *w, adapt_character_id id) {
  slot *s = slot_of(w, id);
  return s ? &s->c : NULL;
}

const adapt_character *adapt_world_character_const(const adapt_world *w, adapt_character_id id) {
  slot *s = slot_of(w, id);
  return s ? &s->c : NULL;
}

static adapt_character_id id_of(const adapt_world *w, const slot *s) {
  return ((uint32_t)s->generation << SLOT_BITS) | (uint32_t)(s - w->slots + 1);
}

adapt_character_id adapt_world_find(const adapt_world *w, const char *name) {
  for (int i = 0; name && i < w->slot_count; i++)
    if (w->slots[i].alive && strcmp(w->slots[i].c.name, name) == 0) return id_of(w, &w->slots[i]);
  return 0;
}

static void update_pose(adapt_world *w, adapt_character *c, float dt, adapt_vec3 *root_delta);

adapt_registry *adapt_world_registry(adapt_world *w) { return &w->registry; }

adapt_graph *adapt_world_load_graph(adapt_world *w, const adapt_model *m, const char *graph, const cJSON *doc,
                                    const char *source, const char *doc_key, adapt_error *err) {
  char key[600], path[512];
  if (doc) snprintf(key, sizeof key, "doc:%s", doc_key ? doc_key : source ? source : "?");
  else if (graph) {
    if (!adapt_world_resolve_asset(w, graph, path, sizeof path, err)) return NULL;
    snprintf(key, sizeof key, "file:%s", path);
  } else snprintf(key, sizeof key, "default");
  for (int i = 0; i < w->graph_count; i++)
    if (w->graphs[i].model == m && strcmp(w->graphs[i].key, key) == 0) return w->graphs[i].graph;
  if (w->graph_count == MAX_GRAPHS) { adapt_error_set(err, ADAPT_ERR_INVALID, "world: more than %d graphs", MAX_GRAPHS); return NULL; }
  adapt_graph *g = doc ? adapt_graph_build(doc, source, m, &w->registry, err)
                 : graph ? adapt_graph_load(path, m, &w->registry, err)
                 : adapt_graph_default(m, &w->registry, err);
  if (!g) return NULL;
  snprintf(w->graphs[w->graph_count].key, sizeof w->graphs[0].key, "%s", key);
  w->graphs[w->graph_count].model = m;
  w->graphs[w->graph_count++].graph = g;
  return g;
}

/* The model's own graph file: "<name>.graph.json" among the assets for a
** named model, "<path without .glb/.gltf>.graph.json" for a path. */
static bool model_graph_file(const adapt_world *w, const char *model_name, char *out, size_t cap) {
  char base[512];
  snprintf(base, sizeof base, "%s", model_name);
  size_t n = strlen(base);
  if (n > 4 && strcmp(base + n - 4, ".glb") == 0) base[n - 4] = '\0';
  else if (n > 5 && strcmp(base + n - 5, ".gltf") == 0) base[n - 5] = '\0';
  char name[560];
  snprintf(name, sizeof name, "%s.graph.json", base);
  return adapt_world_resolve_asset(w, name, out, cap, NULL);
}

adapt_character_id adapt_world_spawn(adapt_world *w, const adapt_character_desc *d, adapt_error *err) {
  if (!d || !d->name || !d->name[0]) { adapt_error_set(err, ADAPT_ERR_INVALID, "spawn: a character needs a name"); return 0; }
  if (strlen(d->name) >= ADAPT_NAME_MAX) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "spawn: name '%s' is longer than %d bytes", d->name, ADAPT_NAME_MAX - 1);
    return 0;
  }
  if (adapt_world_find(w, d->name)) { adapt_error_set(err, ADAPT_ERR_INVALID, "spawn: a character named '%s' already exists", d->name); return 0; }
  if (!isfinite(d->position.x) || !isfinite(d->position.y) || !isfinite(d->position.z) || !isfinite(d->heading)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "spawn '%s': position and heading must be finite numbers", d->name);
    return 0;
  }
  const adapt_model *m = adapt_world_load_model(w, d->model ? d->model : "humanoid", err);
  if (!m) return 0;
  if (!m->skeleton) { adapt_error_set(err, ADAPT_ERR_INVALID, "spawn '%s': model %s has no skeleton", d->name, m->path); return 0; }
  slot *s = NULL;
  for (int i = 0; i < w->slot_count && !s; i++)
    if (!w->slots[i].alive) s = &w->slots[i];
  if (!s) {
    if (w->slot_count == (int)SLOT_MASK) { adapt_error_set(err, ADAPT_ERR_INVALID, "spawn: too many characters"); return 0; }
    if (w->slot_count == w->slot_cap) {
      int cap = w->slot_cap ? w->slot_cap * 2 : 16;
      slot *ns = realloc(w->slots, sizeof(slot) * (size_t)cap);
      if (!ns) { adapt_error_set(err, ADAPT_ERR_NOMEM, "spawn: out of memory"); return 0; }
      w->slots = ns;
      w->slot_cap = cap;
    }
    s = &w->slots[w->slot_count++];
    memset(s, 0, sizeof *s);
  }
  adapt_graph *graph;
  if (d->graph_doc || d->graph) graph = adapt_world_load_graph(w, m, d->graph, d->graph_doc, d->graph_source, d->graph_key, err);
  else {
    char gpath[512];
    bool own = model_graph_file(w, d->model ? d->model : "humanoid", gpath, sizeof gpath);
    graph = adapt_world_load_graph(w, m, own ? gpath : NULL, NULL, NULL, NULL, err);
  }
  if (!graph) return 0;
  adapt_coord *coord = adapt_coord_make(graph, err);
  if (!coord) return 0;
  if (w->track_contributions) adapt_coord_track_contributions(coord, true);
  int n = m->skeleton->joint_count;
  adapt_character *c = &s->c;
  uint16_t gen = s->generation;
  memset(c, 0, sizeof *c);
  c->local = calloc((size_t)n, sizeof(adapt_xform));
  c->model_pose = calloc((size_t)n, sizeof(adapt_xform));
  if (!c->local || !c->model_pose) {
    free(c->local); free(c->model_pose);
    adapt_coord_destroy(coord);
    adapt_error_set(err, ADAPT_ERR_NOMEM, "spawn: out of memory");
    return 0;
  }
  snprintf(c->name, sizeof c->name, "%s", d->name);
  c->model = m;
  c->position = d->position;
  c->heading = d->heading;
  c->coord = coord;
  c->root_motion = true;
  c->agent = -1;
  c->facing = ADAPT_FACE_MOVEMENT;
  c->turn_rate = 120.0f * ADAPT_PI / 180.0f;
  s->generation = (uint16_t)(gen + 1 == 0 ? 1 : gen + 1);
  s->alive = true;
  s->order = w->spawn_counter++;
  update_pose(w, c, 0.0f, NULL);
  return id_of(w, s);
}

bool adapt_world_despawn(adapt_world *w, adapt_character_id id) {
  slot *s = slot_of(w, id);
  if (!s) return false;
  adapt_coord_destroy(s->c.coord);
  if (s->c.agent >= 0 && w->nav) adapt_nav_remove_agent(w->nav, s->c.agent);
  free(s->c.local); free(s->c.model_pose);
  s->c.local = s->c.model_pose = NULL;
  s->c.coord = NULL;
  s->alive = false;
  return true;
}

int adapt_world_characters(const adapt_world *w, adapt_character_id *ids, int cap) {
  /* slots are reused, so order by spawn counter (insertion sort: small n) */
  int n = 0;
  for (int i = 0; i < w->slot_count; i++) {
    if (!w->slots[i].alive) continue;
    if (n < cap) {
      int k = n;
      while (k > 0 && slot_of(w, ids[k - 1])->order > w->slots[i].order) { ids[k] = ids[k - 1]; k--; }
      ids[k] = id_of(w, &w->slots[i]);
    }
    n++;
  }
  return n;
}

bool adapt_character_play(adapt_world *w, adapt_character_id id, const char *name, bool loop, float speed, adapt_error *err) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) { adapt_error_set(err, ADAPT_ERR_INVALID, "play: the character no longer exists"); return false; }
  adapt_value args[3] = {{ADAPT_VALUE_STRING, {.string = name}}, {ADAPT_VALUE_BOOL, {.boolean = loop}},
                         {ADAPT_VALUE_NUMBER, {.number = speed}}};
  adapt_message msg = {name ? "play" : "stop", name ? 3 : 0, args};
  adapt_error e2;
  if (adapt_coord_send(c->coord, "locomotion", &msg, &e2) < 0) {
    adapt_error_set(err, e2.status, "%s: '%s': %s", name ? "play" : "stop", c->name, e2.message);
    return false;
  }
  return true;
}

adapt_graph *adapt_world_graph_of(adapt_world *w, adapt_character_id id) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) return NULL;
  const adapt_graph *g = adapt_coord_graph(c->coord);
  for (int i = 0; i < w->graph_count; i++)
    if (w->graphs[i].graph == g) return w->graphs[i].graph;
  return NULL;
}

void adapt_world_track_contributions(adapt_world *w, bool on) {
  w->track_contributions = on;
  for (int i = 0; i < w->slot_count; i++)
    if (w->slots[i].alive) adapt_coord_track_contributions(w->slots[i].c.coord, on);
}

bool adapt_world_tracking_contributions(const adapt_world *w) { return w->track_contributions; }
adapt_coord_stats adapt_world_last_stats(const adapt_world *w) { return w->stats; }

adapt_xform adapt_character_root(const adapt_character *c) {
  adapt_xform x;
  x.t = c->position;
  x.r = adapt_q_axis_angle(adapt_v3(0, 1, 0), c->heading);
  return x;
}

bool adapt_character_joint_world(const adapt_world *w, adapt_character_id id, int joint, adapt_vec3 *out) {
  const adapt_character *c = adapt_world_character_const(w, id);
  if (!c || joint < 0 || joint >= c->model->skeleton->joint_count) return false;
  *out = adapt_xform_point(adapt_character_root(c), c->model_pose[joint].t);
  return true;
}

static bool ground_query(const void *ud, float x, float z, float y, float *h) {
  const adapt_world *w = ud;
  return w->environment_count && adapt_world_ground_height(w, x, z, y, h);
}

static bool character_point(const void *ud, uint32_t id, const char *joint, adapt_vec3 *out) {
  const adapt_world *w = ud;
  const adapt_character *c = adapt_world_character_const(w, id);
  if (!c) return false;
  int j = joint ? adapt_skeleton_find(c->model->skeleton, joint) : -1;
  if (j < 0 && !joint) /* its head: the first joint tagged head that has no head-tagged child... the last one */
    for (int k = 0; k < c->model->skeleton->joint_count; k++)
      if (c->model->skeleton->parts[k] == ADAPT_PART_HEAD) j = k;
  if (j < 0) { *out = c->position; return joint == NULL; }
  return adapt_character_joint_world(w, id, j, out);
}

/* Evaluates the character's graph into local, then model space. */
static void update_pose(adapt_world *w, adapt_character *c, float dt, adapt_vec3 *root_delta) {
  adapt_coord_frame frame = {c->position, c->velocity, c->heading, dt, ground_query, w, character_point};
  adapt_coord_update(c->coord, &frame, w->scratch, c->local, root_delta);
  adapt_l2m_job l2m = {c->model->skeleton, c->local, c->model_pose, NULL};
  adapt_l2m_run(&l2m);
}

static float wrap_angle(float a) {
  while (a > ADAPT_PI) a -= 2 * ADAPT_PI;
  while (a < -ADAPT_PI) a += 2 * ADAPT_PI;
  return a;
}

/* The orientation rule: turn toward the wanted heading at a bounded rate. */
static void orient(adapt_world *w, adapt_character *c, float dt) {
  float want = c->heading;
  bool has = true;
  switch (c->facing) {
    case ADAPT_FACE_MOVEMENT: {
      float sp = sqrtf(c->velocity.x * c->velocity.x + c->velocity.z * c->velocity.z);
      if (sp > 0.1f) want = atan2f(c->velocity.x, c->velocity.z);
      else has = false;
      break;
    }
    case ADAPT_FACE_POINT: want = atan2f(c->face_point.x - c->position.x, c->face_point.z - c->position.z); break;
    case ADAPT_FACE_CHARACTER: {
      const adapt_character *t = adapt_world_character_const(w, c->face_character);
      if (t) want = atan2f(t->position.x - c->position.x, t->position.z - c->position.z);
      else has = false;
      break;
    }
    case ADAPT_FACE_FIXED: want = c->face_heading; break;
  }
  if (!has) return;
  float d = wrap_angle(want - c->heading), step = c->turn_rate * dt;
  c->heading = wrap_angle(fabsf(d) <= step ? want : c->heading + (d > 0 ? step : -step));
}

static void step_character(adapt_world *w, adapt_character *c, float dt) {
  adapt_vec3 before = c->position, d;
  bool driven = c->agent >= 0 && w->nav;
  if (driven) { /* the agent moved the root already */
    c->position = adapt_nav_position(w->nav, c->agent);
    c->velocity = adapt_nav_velocity(w->nav, c->agent);
  } else if (c->driven) {
    c->position = adapt_v3_add(c->position, adapt_v3_scale(c->drive_velocity, dt));
    c->velocity = c->drive_velocity;
    driven = true;
  }
  if (c->agent < 0 && w->environment_count) { /* off the navmesh the root keeps to the ground */
    float g;
    if (adapt_world_ground_height(w, c->position.x, c->position.z, c->position.y, &g)) c->position.y = g;
  }
  orient(w, c, dt);
  update_pose(w, c, dt, &d);
  if (driven) {
    adapt_coord_stats st = adapt_coord_last_stats(c->coord);
    w->stats.updated += st.updated;
    w->stats.skipped += st.skipped;
    return;
  }
  if (c->root_motion && (d.x != 0 || d.z != 0)) {
    /* the travel is in the skeleton's root space: into model space (the
       root matrix's rotation and scale), then the character's heading */
    d = adapt_skeleton_root_to_model(c->model->skeleton, d);
    d.y = 0.0f;
    d = adapt_q_rotate(adapt_q_axis_angle(adapt_v3(0, 1, 0), c->heading), d);
    c->position = adapt_v3_add(c->position, d);
  }
  adapt_coord_stats st = adapt_coord_last_stats(c->coord);
  w->stats.updated += st.updated;
  w->stats.skipped += st.skipped;
  c->velocity = adapt_v3_scale(adapt_v3_sub(c->position, before), 1.0f / dt);
}

static void step_props(adapt_world *w);
static void follow_holders(adapt_world *w);

void adapt_world_step(adapt_world *w) {
  w->stats.updated = w->stats.skipped = 0;
  cJSON_Delete(w->trace_notes); /* notes belong to the frame they were made in */
  w->trace_notes = NULL;
  step_props(w);
  if (w->nav) adapt_nav_step(w->nav, (float)w->dt);
  for (int i = 0; i < w->slot_count; i++)
    if (w->slots[i].alive) step_character(w, &w->slots[i].c, (float)w->dt);
  follow_holders(w);
  w->frame++;
  w->time = (double)w->frame * w->dt;
}

void adapt_world_trace_note(adapt_world *w, cJSON *note) {
  if (!note) return;
  if (!w->trace_notes) w->trace_notes = cJSON_CreateArray();
  cJSON_AddItemToArray(w->trace_notes, note);
}

const cJSON *adapt_world_trace_notes(const adapt_world *w) { return w->trace_notes; }

bool adapt_world_add_line(adapt_world *w, adapt_vec3 a, adapt_vec3 b, adapt_vec3 rgb) {
  if (!w->lines && !(w->lines = malloc(sizeof *w->lines * ADAPT_MAX_MARKER_LINES))) return false;
  if (w->line_count >= ADAPT_MAX_MARKER_LINES) return false;
  w->lines[w->line_count++] = (adapt_marker_line){a, b, rgb};
  return true;
}

void adapt_world_clear_lines(adapt_world *w) { w->line_count = 0; }

int adapt_world_lines(const adapt_world *w, const adapt_marker_line **lines) {
  *lines = w->lines;
  return w->line_count;
}

double adapt_world_time(const adapt_world *w) { return w->time; }
int64_t adapt_world_frame(const adapt_world *w) { return w->frame; }
double adapt_world_dt(const adapt_world *w) { return w->dt; }

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

uint64_t adapt_world_random_u64(adapt_world *w) {
  uint64_t *s = w->rng;
  uint64_t result = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
  s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3];
  s[2] ^= t; s[3] = rotl(s[3], 45);
  return result;
}

double adapt_world_random(adapt_world *w) { return (double)(adapt_world_random_u64(w) >> 11) * 0x1.0p-53; }

/* ---- navigation ---------------------------------------------------------- */

adapt_nav *adapt_world_nav(adapt_world *w) { return w->nav; }
const adapt_nav *adapt_world_nav_const(const adapt_world *w) { return w->nav; }

/* Every environment triangle in world space. */
static bool environment_triangles(const adapt_world *w, float **verts, int *nv, int **tris, int *nt, adapt_error *err) {
  int vc = 0, tc = 0;
  for (int i = 0; i < w->environment_count; i++) {
    const adapt_model *m = w->environment[i].model;
    for (int k = 0; k < m->mesh_count; k++)
      if (m->meshes[k].skin < 0) { vc += m->meshes[k].vertex_count; tc += m->meshes[k].index_count / 3; }
  }
  if (tc == 0) { adapt_error_set(err, ADAPT_ERR_INVALID, "navmesh: the world has no environment triangles (load a scene first, or give an OBJ file)"); return false; }
  *verts = malloc(sizeof(float) * 3 * (size_t)vc);
  *tris = malloc(sizeof(int) * 3 * (size_t)tc);
  if (!*verts || !*tris) { free(*verts); free(*tris); adapt_error_set(err, ADAPT_ERR_NOMEM, "navmesh: out of memory"); return false; }
  int v = 0, t = 0;
  for (int i = 0; i < w->environment_count; i++) {
    const adapt_model *m = w->environment[i].model;
    adapt_xform x = w->environment[i].transform;
    for (int k = 0; k < m->mesh_count; k++) {
      const adapt_mesh *mesh = &m->meshes[k];
      if (mesh->skin >= 0) continue;
      int base = v;
      for (int q = 0; q < mesh->vertex_count; q++, v++) {
        adapt_vec3 p = adapt_xform_point(x, adapt_v3(mesh->vertices[q].pos[0], mesh->vertices[q].pos[1], mesh->vertices[q].pos[2]));
        (*verts)[v * 3] = p.x; (*verts)[v * 3 + 1] = p.y; (*verts)[v * 3 + 2] = p.z;
      }
      for (int q = 0; q + 2 < mesh->index_count; q += 3, t++) {
        (*tris)[t * 3] = base + (int)mesh->indices[q];
        (*tris)[t * 3 + 1] = base + (int)mesh->indices[q + 1];
        (*tris)[t * 3 + 2] = base + (int)mesh->indices[q + 2];
      }
    }
  }
  *nv = v;
  *nt = t;
  return true;
}

/* Replaces the navigation backend; characters keep their place, losing goals. */
static void install_nav(adapt_world *w, adapt_nav *nav) {
  for (int i = 0; i < w->slot_count; i++)
    if (w->slots[i].alive) w->slots[i].c.agent = -1;
  adapt_nav_destroy(w->nav);
  w->nav = nav;
}

bool adapt_world_build_navmesh(adapt_world *w, const adapt_nav_build_desc *params, const char *obj_path,
                               adapt_nav_build_report *report, adapt_error *err) {
  adapt_nav_build_desc d = params ? *params : (adapt_nav_build_desc){0};
  adapt_triangles obj = {0};
  float *verts = NULL;
  int *tris = NULL;
  int nv = 0, nt = 0;
  if (obj_path) {
    char path[512];
    if (!adapt_world_resolve_asset(w, obj_path, path, sizeof path, NULL)) snprintf(path, sizeof path, "%s", obj_path);
    if (!adapt_obj_load(path, &obj, err)) return false;
    d.vertices = obj.vertices; d.vertex_count = obj.vertex_count; d.triangles = obj.indices; d.triangle_count = obj.triangle_count;
  } else {
    if (!environment_triangles(w, &verts, &nv, &tris, &nt, err)) return false;
    d.vertices = verts; d.vertex_count = nv; d.triangles = tris; d.triangle_count = nt;
  }
  adapt_nav *nav = adapt_nav_make_detour(&d, report, err);
  adapt_triangles_free(&obj);
  free(verts);
  free(tris);
  if (!nav) return false;
  install_nav(w, nav);
  return true;
}

bool adapt_world_use_local_navigation(adapt_world *w, const adapt_nav_local_desc *desc, adapt_error *err) {
  adapt_nav *nav = adapt_nav_make_local(desc, err);
  if (!nav) return false;
  install_nav(w, nav);
  return true;
}

static bool ensure_agent(adapt_world *w, adapt_character *c, adapt_error *err) {
  if (!w->nav) { adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: the world has no navigation (build_navmesh or use_local_navigation first)"); return false; }
  if (c->agent >= 0) return true;
  adapt_nav_agent_desc d = {0};
  d.position = c->position;
  c->agent = adapt_nav_add_agent(w->nav, &d, err);
  if (c->agent < 0) {
    char msg[ADAPT_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err ? err->message : "");
    adapt_error_set(err, ADAPT_ERR_INVALID, "'%s': %s", c->name, msg);
    return false;
  }
  return true;
}

bool adapt_character_go_to(adapt_world *w, adapt_character_id id, adapt_vec3 goal, bool snap, adapt_error *err) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) { adapt_error_set(err, ADAPT_ERR_INVALID, "go_to: the character no longer exists"); return false; }
  if (!ensure_agent(w, c, err)) return false;
  return adapt_nav_set_goal(w->nav, c->agent, goal, snap, err);
}

bool adapt_character_follow(adapt_world *w, adapt_character_id id, adapt_character_id target, float distance, adapt_error *err) {
  adapt_character *c = adapt_world_character(w, id), *t = adapt_world_character(w, target);
  if (!c || !t || c == t) { adapt_error_set(err, ADAPT_ERR_INVALID, "follow: needs two different, existing characters"); return false; }
  if (!ensure_agent(w, c, err) || !ensure_agent(w, t, err)) return false;
  return adapt_nav_follow(w->nav, c->agent, t->agent, distance, err);
}

void adapt_character_stop_moving(adapt_world *w, adapt_character_id id) {
  adapt_character *c = adapt_world_character(w, id);
  if (c && c->agent >= 0 && w->nav) adapt_nav_stop(w->nav, c->agent);
}

bool adapt_character_set_speed(adapt_world *w, adapt_character_id id, float speed, adapt_error *err) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) { adapt_error_set(err, ADAPT_ERR_INVALID, "set_speed: the character no longer exists"); return false; }
  if (!(speed > 0) || !isfinite(speed)) { adapt_error_set(err, ADAPT_ERR_INVALID, "set_speed: speed must be a positive number (m/s)"); return false; }
  if (!ensure_agent(w, c, err)) return false;
  adapt_nav_set_speed(w->nav, c->agent, speed);
  return true;
}

adapt_nav_status adapt_character_nav_status(const adapt_world *w, adapt_character_id id, const char **reason) {
  const adapt_character *c = adapt_world_character_const(w, id);
  if (reason) *reason = NULL;
  if (!c || c->agent < 0 || !w->nav) return ADAPT_NAV_IDLE;
  return adapt_nav_status_of(w->nav, c->agent, reason);
}

void adapt_character_drive(adapt_world *w, adapt_character_id id, const adapt_vec3 *velocity) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) return;
  c->driven = velocity != NULL;
  c->drive_velocity = velocity ? *velocity : adapt_v3(0, 0, 0);
  if (!velocity) c->velocity = adapt_v3(0, 0, 0);
}

void adapt_character_face(adapt_world *w, adapt_character_id id, adapt_facing mode, adapt_vec3 point, adapt_character_id target, float heading) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) return;
  c->facing = mode;
  c->face_point = point;
  c->face_character = target;
  c->face_heading = heading;
}

/* ---- ground ------------------------------------------------------------- */

static void build_ground(adapt_world *w) {
  free(w->ground_tris);
  w->ground_tris = NULL;
  w->ground_count = 0;
  w->ground_env = w->environment_count;
  float *verts;
  int *tris, nv, nt;
  if (!environment_triangles(w, &verts, &nv, &tris, &nt, NULL)) return;
  w->ground_tris = malloc(sizeof(float) * 9 * (size_t)nt);
  if (w->ground_tris) {
    for (int t = 0; t < nt; t++)
      for (int k = 0; k < 3; k++) memcpy(&w->ground_tris[t * 9 + k * 3], &verts[tris[t * 3 + k] * 3], sizeof(float) * 3);
    w->ground_count = nt;
  }
  free(verts);
  free(tris);
}

bool adapt_world_ground_height(const adapt_world *cw, float x, float z, float y, float *height) {
  adapt_world *w = (adapt_world *)cw; /* the cache is not part of the world's observable state */
  if (w->ground_env != w->environment_count || (!w->ground_tris && w->environment_count)) build_ground(w);
  bool found = false;
  float best = -INFINITY, top = y + 0.5f;
  for (int t = 0; t < w->ground_count; t++) {
    const float *a = &w->ground_tris[t * 9], *b = a + 3, *c = a + 6;
    /* barycentric in the xz plane */
    float d = (b[2] - c[2]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[2] - c[2]);
    if (fabsf(d) < 1e-9f) continue;
    float l1 = ((b[2] - c[2]) * (x - c[0]) + (c[0] - b[0]) * (z - c[2])) / d;
    float l2 = ((c[2] - a[2]) * (x - c[0]) + (a[0] - c[0]) * (z - c[2])) / d;
    float l3 = 1 - l1 - l2;
    if (l1 < -1e-5f || l2 < -1e-5f || l3 < -1e-5f) continue;
    float h = l1 * a[1] + l2 * b[1] + l3 * c[1];
    if (h <= top && h > best) { best = h; found = true; }
  }
  if (found) *height = best;
  return found;
}

/* ---- props ------------------------------------------------------------------ */

int adapt_world_throw(adapt_world *w, adapt_vec3 from, adapt_vec3 velocity, float radius, float mass, adapt_error *err) {
  if (!isfinite(from.x + from.y + from.z + velocity.x + velocity.y + velocity.z) || !(radius > 0) || !(mass > 0)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "throw: position and velocity must be finite, radius and mass positive");
    return -1;
  }
  for (int i = 0; i < ADAPT_MAX_PROPS; i++)
    if (!w->props[i].alive) {
      w->props[i] = (adapt_prop){true, from, velocity, radius, mass, 5.0f, 0, -1};
      return i;
    }
  adapt_error_set(err, ADAPT_ERR_INVALID, "throw: more than %d props in flight", ADAPT_MAX_PROPS);
  return -1;
}

int adapt_world_place(adapt_world *w, adapt_vec3 at, float radius, float mass, adapt_error *err) {
  int i = adapt_world_throw(w, at, adapt_v3(0, 0, 0), radius, mass, err);
  if (i >= 0) w->props[i].life = INFINITY;
  return i;
}

bool adapt_world_remove_prop(adapt_world *w, int i) {
  if (i < 0 || i >= ADAPT_MAX_PROPS || !w->props[i].alive) return false;
  w->props[i].alive = false;
  return true;
}

adapt_prop *adapt_world_prop_mut(adapt_world *w, int i) {
  return i >= 0 && i < ADAPT_MAX_PROPS && w->props[i].alive ? &w->props[i] : NULL;
}

/* Held props follow their holder's joint (after the poses of this step). */
static void follow_holders(adapt_world *w) {
  for (int i = 0; i < ADAPT_MAX_PROPS; i++) {
    adapt_prop *p = &w->props[i];
    if (!p->alive || !p->holder) continue;
    adapt_vec3 at;
    if (adapt_character_joint_world(w, p->holder, p->joint, &at)) {
      p->velocity = adapt_v3_scale(adapt_v3_sub(at, p->position), 1.0f / (float)w->dt);
      p->position = at;
    } else {
      p->holder = 0; /* its holder is gone: it falls */
    }
  }
}

const adapt_prop *adapt_world_prop(const adapt_world *w, int i) {
  return i >= 0 && i < ADAPT_MAX_PROPS && w->props[i].alive ? &w->props[i] : NULL;
}

static void step_props(adapt_world *w) {
  const float dt = (float)w->dt;
  for (int i = 0; i < ADAPT_MAX_PROPS; i++) {
    adapt_prop *p = &w->props[i];
    if (!p->alive || p->holder) continue;
    if ((p->life -= dt) <= 0) { p->alive = false; continue; }
    p->velocity.y -= 9.81f * dt;
    p->position = adapt_v3_add(p->position, adapt_v3_scale(p->velocity, dt));
    float g = 0;
    if (!ground_query(w, p->position.x, p->position.z, p->position.y, &g)) g = 0;
    if (p->position.y - p->radius < g) { p->position.y = g + p->radius; if (p->velocity.y < 0) p->velocity.y *= -0.5f; p->velocity.x *= 0.8f; p->velocity.z *= 0.8f; }
    if (adapt_v3_length(p->velocity) < 2.0f) continue; /* a prop at rest or rolling does not strike anyone */
    for (int k = 0; k < w->slot_count; k++) {
      adapt_character *c = &w->slots[k].c;
      if (!w->slots[k].alive) continue;
      /* the capsule's axis: a vertical segment over the root */
      float y = fminf(fmaxf(p->position.y, c->position.y + 0.3f), c->position.y + 1.6f);
      adapt_vec3 axis = adapt_v3(c->position.x, y, c->position.z), d = adapt_v3_sub(p->position, axis);
      float dist = adapt_v3_length(d), reach = 0.25f + p->radius;
      adapt_vec3 rel = adapt_v3_sub(p->velocity, c->velocity);
      if (dist >= reach || dist < 1e-6f || adapt_v3_dot(rel, d) >= 0) continue; /* apart, or already leaving */
      adapt_vec3 n = adapt_v3_scale(d, 1.0f / dist);
      adapt_vec3 point = adapt_v3_sub(p->position, adapt_v3_scale(n, p->radius));
      adapt_vec3 impulse = adapt_v3_scale(rel, p->mass);
      adapt_value args[2] = {{ADAPT_VALUE_VEC3, {.vec3 = point}}, {ADAPT_VALUE_VEC3, {.vec3 = impulse}}};
      adapt_message m = {"hit", 2, args};
      adapt_coord_send(c->coord, "reaction", &m, NULL); /* characters without a reaction node just stop the ball */
      adapt_coord_raise_event(c->coord, "prop_hit", NULL);
      /* bounce off: reflect the approach, lose half */
      float vn = adapt_v3_dot(rel, n);
      p->velocity = adapt_v3_add(p->velocity, adapt_v3_scale(n, -1.5f * vn));
      p->position = adapt_v3_add(axis, adapt_v3_scale(n, reach + 1e-3f));
    }
  }
}
