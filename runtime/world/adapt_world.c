/*
** adapt_world.c -- the world: slots, the fixed step, time, the RNG, the
** navigation backend, trace notes and marker lines. The other parts of the
** state belong to the modules named in world_state.h.
*/
#include "world/world_state.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/adapt_obj.h"

static uint64_t splitmix64(uint64_t *x) {
  uint64_t z = (*x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

adapt_world *adapt_world_make(const adapt_world_desc *desc, adapt_error *err) {
  adapt_world_desc d = desc ? *desc : (adapt_world_desc){0};
  if (d.dt < 0 || !isfinite(d.dt) || d.dt > 1.0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "world: dt %g is outside (0, 1] seconds", d.dt);
    return NULL;
  }
  if (d.threads < 0 || d.threads > ADAPT_MAX_THREADS) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "world: threads %d is outside 0..%d", d.threads, ADAPT_MAX_THREADS);
    return NULL;
  }
  int threads = d.threads > 0 ? d.threads : 1;
  adapt_world *w = calloc(1, sizeof *w);
  bool ok = w != NULL;
  for (int t = 0; ok && t < threads; t++) ok = (w->scratch[t] = adapt_coord_scratch_make()) != NULL;
  if (!ok) {
    for (int t = 0; w && t < threads; t++) adapt_coord_scratch_destroy(w->scratch[t]);
    free(w);
    adapt_error_set(err, ADAPT_ERR_NOMEM, "world: out of memory");
    return NULL;
  }
  if (threads > 1 && !(w->pool = adapt_pool_make(threads, err))) {
    for (int t = 0; t < threads; t++) adapt_coord_scratch_destroy(w->scratch[t]);
    free(w);
    return NULL;
  }
  w->dt = d.dt > 0 ? d.dt : 1.0 / 60.0;
  uint64_t s = d.seed;
  for (int i = 0; i < 4; i++) w->rng[i] = splitmix64(&s);
  world_assets_init(w, &d);
  return w;
}

static void free_slot(adapt_world *w, world_slot *s) {
  if (w->reports_changes) { /* its name, for adapt_world_changes */
    if (w->gone_count == w->gone_cap) {
      int cap = w->gone_cap ? 2 * w->gone_cap : 16;
      char (*g)[ADAPT_NAME_MAX] = realloc(w->gone, sizeof *g * (size_t)cap);
      if (g) { w->gone = g; w->gone_cap = cap; }
    }
    if (w->gone_count < w->gone_cap) memcpy(w->gone[w->gone_count++], s->c.name, ADAPT_NAME_MAX);
  }
  adapt_coord_destroy(s->c.coord);
  if (s->c.agent >= 0 && w->nav) adapt_nav_remove_agent(w->nav, s->c.agent);
  free(s->c.local);
  free(s->c.model_pose);
  free(s->c.seen_local);
  s->c.local = s->c.model_pose = s->c.seen_local = NULL;
  s->c.coord = NULL;
  s->alive = false;
}

void adapt_world_destroy(adapt_world *w) {
  if (!w) return;
  w->reports_changes = false; /* nobody asks what left a world that is going */
  for (int i = 0; i < w->slot_count; i++)
    if (w->slots[i].alive) free_slot(w, &w->slots[i]);
  free(w->slots);
  free(w->gone);
  cJSON_Delete(w->trace_notes);
  free(w->lines);
  adapt_nav_destroy(w->nav);
  world_ground_destroy(w);
  adapt_pool_destroy(w->pool);
  for (int t = 0; t < ADAPT_MAX_THREADS; t++) adapt_coord_scratch_destroy(w->scratch[t]);
  free(w->animate);
  world_assets_free(w);
  free(w);
}

/* ---- slots --------------------------------------------------------------- */

world_slot *world_slot_of(const adapt_world *w, adapt_character_id id) {
  int index = adapt_handle_index(id);
  if (index < 0 || index >= w->slot_count) return NULL;
  world_slot *s = &w->slots[index];
  return s->alive && s->generation == adapt_handle_generation(id) ? s : NULL;
}

adapt_character_id world_id_of(const adapt_world *w, const world_slot *s) {
  return adapt_handle_make((int)(s - w->slots), s->generation);
}

adapt_character *adapt_world_character(adapt_world *w, adapt_character_id id) {
  world_slot *s = world_slot_of(w, id);
  return s ? &s->c : NULL;
}

const adapt_character *adapt_world_character_const(const adapt_world *w, adapt_character_id id) {
  world_slot *s = world_slot_of(w, id);
  return s ? &s->c : NULL;
}

adapt_character_id adapt_world_find(const adapt_world *w, const char *name) {
  for (int i = 0; name && i < w->slot_count; i++)
    if (w->slots[i].alive && strcmp(w->slots[i].c.name, name) == 0) return world_id_of(w, &w->slots[i]);
  return 0;
}

/* A free slot (reused or new), or NULL with err. */
static world_slot *take_slot(adapt_world *w, adapt_error *err) {
  for (int i = 0; i < w->slot_count; i++)
    if (!w->slots[i].alive && adapt_handle_slot_reusable(w->slots[i].generation)) return &w->slots[i];
  if (w->slot_count == ADAPT_HANDLE_MAX_INDEX) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "spawn: too many characters (%d slots, each usable 65535 times)", ADAPT_HANDLE_MAX_INDEX);
    return NULL;
  }
  if (w->slot_count == w->slot_cap) {
    int cap = w->slot_cap ? w->slot_cap * 2 : 16;
    world_slot *ns = realloc(w->slots, sizeof(world_slot) * (size_t)cap);
    if (!ns) { adapt_error_set(err, ADAPT_ERR_NOMEM, "spawn: out of memory"); return NULL; }
    w->slots = ns;
    w->slot_cap = cap;
  }
  world_slot *s = &w->slots[w->slot_count++];
  memset(s, 0, sizeof *s);
  return s;
}

static adapt_graph *graph_for(adapt_world *w, const adapt_character_desc *d, const adapt_model *m, adapt_error *err) {
  if (d->graph_doc || d->graph) return adapt_world_load_graph(w, m, d->graph, d->graph_doc, d->graph_source, d->graph_key, err);
  char own[512];
  bool has = adapt_world_model_graph_file(w, d->model ? d->model : "humanoid", own, sizeof own);
  return adapt_world_load_graph(w, m, has ? own : NULL, NULL, NULL, NULL, err);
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
  const adapt_model *m = adapt_world_load_model_scaled(w, d->model ? d->model : "humanoid", d->rig, d->clips, d->scale > 0 ? d->scale : 1.0f, err);
  if (!m) return 0;
  if (!m->skeleton) { adapt_error_set(err, ADAPT_ERR_INVALID, "spawn '%s': model %s has no skeleton", d->name, m->path); return 0; }
  adapt_graph *graph = graph_for(w, d, m, err);
  if (!graph) return 0;
  world_slot *s = take_slot(w, err);
  if (!s) return 0;
  adapt_coord *coord = adapt_coord_make(graph, err);
  if (!coord) return 0;
  if (w->track_contributions) adapt_coord_track_contributions(coord, true);
  int n = m->skeleton->joint_count;
  adapt_character *c = &s->c;
  memset(c, 0, sizeof *c);
  c->local = calloc((size_t)n, sizeof(adapt_xform));
  c->model_pose = calloc((size_t)n, sizeof(adapt_xform));
  c->seen_local = calloc((size_t)n, sizeof(adapt_xform));
  if (!c->local || !c->model_pose || !c->seen_local) {
    free(c->local); free(c->model_pose); free(c->seen_local);
    adapt_coord_destroy(coord);
    adapt_error_set(err, ADAPT_ERR_NOMEM, "spawn: out of memory");
    return 0;
  }
  snprintf(c->name, sizeof c->name, "%s", d->name);
  c->model = m;
  c->position = d->position;
  c->heading = d->heading;
  c->coord = coord;
  world_character_init(c);
  s->generation = adapt_handle_next_generation(s->generation);
  s->alive = true;
  s->order = w->spawn_counter++;
  world_character_pose(w, c, 0.0f, w->scratch[0], NULL);
  world_character_seen(c);
  return world_id_of(w, s);
}

bool adapt_world_despawn(adapt_world *w, adapt_character_id id) {
  world_slot *s = world_slot_of(w, id);
  if (!s) return false;
  free_slot(w, s);
  return true;
}

int adapt_world_characters(const adapt_world *w, adapt_character_id *ids, int cap) {
  /* slots are reused, so order by spawn counter (insertion sort: small n) */
  int n = 0;
  for (int i = 0; i < w->slot_count; i++) {
    if (!w->slots[i].alive) continue;
    if (n < cap) {
      int k = n;
      while (k > 0 && world_slot_of(w, ids[k - 1])->order > w->slots[i].order) { ids[k] = ids[k - 1]; k--; }
      ids[k] = world_id_of(w, &w->slots[i]);
    }
    n++;
  }
  return n;
}

int adapt_world_changes(adapt_world *w, void (*changed)(const char *name, void *ud), void *ud) {
  w->reports_changes = true;
  int n = 0;
  for (int i = 0; i < w->slot_count; i++) {
    adapt_character *c = &w->slots[i].c;
    if (!w->slots[i].alive) continue;
    adapt_nav_status st = w->nav && c->agent >= 0 ? adapt_nav_status_of(w->nav, c->agent, NULL) : ADAPT_NAV_IDLE;
    uint8_t code = (uint8_t)(st + 1);
    uint32_t raised = adapt_coord_events_raised(c->coord);
    if (c->nav_reported == code && c->events_reported == raised) continue;
    c->nav_reported = code;
    c->events_reported = raised;
    changed(c->name, ud);
    n++;
  }
  for (int k = 0; k < w->gone_count; k++) changed(w->gone[k], ud);
  n += w->gone_count;
  w->gone_count = 0;
  return n;
}

void adapt_world_track_contributions(adapt_world *w, bool on) {
  w->track_contributions = on;
  for (int i = 0; i < w->slot_count; i++)
    if (w->slots[i].alive) adapt_coord_track_contributions(w->slots[i].c.coord, on);
}

bool adapt_world_tracking_contributions(const adapt_world *w) { return w->track_contributions; }
adapt_coord_stats adapt_world_last_stats(const adapt_world *w) { return w->stats; }

/* ---- the step -------------------------------------------------------------- */

void adapt_world_set_profiler(adapt_world *w, double (*clock)(void)) {
  w->clock = clock;
  memset(&w->profile, 0, sizeof w->profile);
}

adapt_world_profile adapt_world_profile_totals(const adapt_world *w) { return w->profile; }

static void animate_one(void *ud, int index, int thread) {
  adapt_world *w = ud;
  world_character_animate(w, &w->slots[w->animate[index]].c, (float)w->dt, w->scratch[thread]);
}

/*
** The characters, in three passes: what each looks like as the step begins
** (what the others see of it all step); each root moved (navigation, drives,
** the ground, turning: this thread, it may touch navigation); then each one
** animated -- on the pool's threads when there is one, except characters
** whose graph must run on this thread (Lua nodes). Animating reads only the
** character itself, the snapshots and the ground, so the order and the
** thread count change nothing.
*/
static void step_characters(adapt_world *w) {
  const float dt = (float)w->dt;
  int n = 0;
  for (int i = 0; i < w->slot_count; i++)
    if (w->slots[i].alive) { world_character_seen(&w->slots[i].c); n++; }
  for (int i = 0; i < w->slot_count; i++)
    if (w->slots[i].alive) world_character_move(w, &w->slots[i].c, dt);
  world_ground_prepare(w);
  if (n > w->animate_cap) {
    int *a = realloc(w->animate, sizeof(int) * (size_t)n);
    if (a) { w->animate = a; w->animate_cap = n; }
  }
  int parallel = 0;
  for (int i = 0; i < w->slot_count; i++) {
    if (!w->slots[i].alive) continue;
    bool here = !w->pool || parallel >= w->animate_cap || adapt_coord_graph(w->slots[i].c.coord)->main_thread;
    if (here) world_character_animate(w, &w->slots[i].c, dt, w->scratch[0]);
    else w->animate[parallel++] = i;
  }
  adapt_pool_run(w->pool, parallel, animate_one, w);
  for (int i = 0; i < w->slot_count; i++) {
    if (!w->slots[i].alive) continue;
    adapt_coord_stats st = adapt_coord_last_stats(w->slots[i].c.coord);
    w->stats.updated += st.updated;
    w->stats.skipped += st.skipped;
  }
}

void adapt_world_step(adapt_world *w) {
  double t0 = w->clock ? w->clock() : 0, t1 = 0, t2 = 0;
  w->stats.updated = w->stats.skipped = 0;
  cJSON_Delete(w->trace_notes); /* notes belong to the frame they were made in */
  w->trace_notes = NULL;
  for (int i = 0; i < w->slot_count; i++) { /* those who arrived to leave, left (unless sent on since) */
    adapt_character *c = &w->slots[i].c;
    if (!w->slots[i].alive || !c->leaving) continue;
    c->leaving = false;
    if (w->nav && c->agent >= 0 && adapt_nav_status_of(w->nav, c->agent, NULL) == ADAPT_NAV_ARRIVED && c->nav.on_arrival == ADAPT_NAV_REMOVE) free_slot(w, &w->slots[i]);
  }
  world_props_fly(w);
  if (w->clock) t1 = w->clock();
  if (w->nav) adapt_nav_step(w->nav, (float)w->dt);
  if (w->clock) t2 = w->clock();
  step_characters(w);
  world_props_follow(w);
  for (int i = 0; w->nav && i < w->slot_count; i++) {
    adapt_character *c = &w->slots[i].c;
    if (w->slots[i].alive && c->agent >= 0 && c->nav.on_arrival == ADAPT_NAV_REMOVE && adapt_nav_status_of(w->nav, c->agent, NULL) == ADAPT_NAV_ARRIVED)
      c->leaving = true;
  }
  if (w->clock) {
    double t3 = w->clock();
    w->profile.props += t1 - t0;
    w->profile.navigation += t2 - t1;
    w->profile.animation += t3 - t2;
    w->profile.steps++;
  }
  w->frame++;
  w->time = (double)w->frame * w->dt;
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

/* ---- notes and marker lines ------------------------------------------------ */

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

/* ---- navigation ------------------------------------------------------------ */

adapt_nav *adapt_world_nav(adapt_world *w) { return w->nav; }
const adapt_nav *adapt_world_nav_const(const adapt_world *w) { return w->nav; }

/* Replaces the navigation backend; characters keep their place, losing goals. */
static void install_nav(adapt_world *w, adapt_nav *nav) {
  for (int i = 0; i < w->slot_count; i++)
    if (w->slots[i].alive) w->slots[i].c.agent = -1;
  adapt_nav_destroy(w->nav);
  w->nav = nav;
  /* the cost tables, onto a backend that has areas */
  for (int f = 0; f < w->areas.filter_count; f++)
    for (int k = 0; k < w->areas.kind_count; k++)
      if (w->areas.costs[f][k] > 0) adapt_nav_set_area_cost(nav, f, k + 1, w->areas.costs[f][k], NULL);
}

bool adapt_world_add_link(adapt_world *w, const adapt_nav_link *l, adapt_error *err) {
  world_areas *a = &w->areas;
  if (w->nav) { adapt_error_set(err, ADAPT_ERR_INVALID, "add_link: links are part of the navmesh: add them before build_navmesh"); return false; }
  if (a->link_count == ADAPT_NAV_MAX_LINKS) { adapt_error_set(err, ADAPT_ERR_INVALID, "add_link: more than %d links", ADAPT_NAV_MAX_LINKS); return false; }
  if (!isfinite(l->from.x + l->from.y + l->from.z + l->to.x + l->to.y + l->to.z) || !(l->radius >= 0 && l->radius <= 5)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "add_link: from and to must be finite points, the radius 0..5 m");
    return false;
  }
  float dx = l->to.x - l->from.x, dz = l->to.z - l->from.z;
  if (dx * dx + dz * dz < 0.01f) { adapt_error_set(err, ADAPT_ERR_INVALID, "add_link: from and to are the same place"); return false; }
  a->links[a->link_count++] = *l;
  return true;
}

int adapt_world_area_kind(const adapt_world *w, const char *name) {
  for (int k = 0; name && k < w->areas.kind_count; k++)
    if (!strcmp(w->areas.names[k], name)) return k + 1;
  return 0;
}

bool adapt_world_mark_area(adapt_world *w, const char *name, adapt_vec3 min, adapt_vec3 max, float cost, adapt_error *err) {
  world_areas *a = &w->areas;
  if (w->nav) { adapt_error_set(err, ADAPT_ERR_INVALID, "mark_area: areas are part of the navmesh: mark them before build_navmesh"); return false; }
  if (!name || !name[0] || strlen(name) >= sizeof a->names[0]) { adapt_error_set(err, ADAPT_ERR_INVALID, "mark_area: an area needs a name of 1..31 bytes"); return false; }
  if (!(cost > 0) || !isfinite(cost) || cost > 1000) { adapt_error_set(err, ADAPT_ERR_INVALID, "mark_area: the cost must be a number above 0 (1 is plain ground) and at most 1000"); return false; }
  if (!isfinite(min.x + min.y + min.z + max.x + max.y + max.z)) { adapt_error_set(err, ADAPT_ERR_INVALID, "mark_area: the box must be finite"); return false; }
  if (a->box_count == WORLD_MAX_AREA_BOXES) { adapt_error_set(err, ADAPT_ERR_INVALID, "mark_area: more than %d boxes", WORLD_MAX_AREA_BOXES); return false; }
  int kind = adapt_world_area_kind(w, name);
  if (!kind) {
    if (a->kind_count == ADAPT_NAV_MAX_AREAS) { adapt_error_set(err, ADAPT_ERR_INVALID, "mark_area: more than %d kinds of area", ADAPT_NAV_MAX_AREAS); return false; }
    snprintf(a->names[a->kind_count], sizeof a->names[0], "%s", name);
    kind = ++a->kind_count;
  }
  if (a->filter_count == 0) a->filter_count = 1;
  a->costs[0][kind - 1] = cost;
  adapt_nav_area *b = &a->boxes[a->box_count++];
  b->min = adapt_v3(fminf(min.x, max.x), fminf(min.y, max.y), fminf(min.z, max.z));
  b->max = adapt_v3(fmaxf(min.x, max.x), fmaxf(min.y, max.y), fmaxf(min.z, max.z));
  b->kind = kind;
  return true;
}

int adapt_world_cost_table(adapt_world *w, const int *kinds, const float *costs, int n, adapt_error *err) {
  world_areas *a = &w->areas;
  float want[ADAPT_NAV_MAX_AREAS];
  for (int k = 0; k < ADAPT_NAV_MAX_AREAS; k++) want[k] = a->filter_count ? a->costs[0][k] : 0;
  for (int i = 0; i < n; i++) {
    if (kinds[i] < 1 || kinds[i] > a->kind_count) { adapt_error_set(err, ADAPT_ERR_INVALID, "area costs: no area kind %d", kinds[i]); return -1; }
    if (!(costs[i] > 0) || !isfinite(costs[i]) || costs[i] > 1000) { adapt_error_set(err, ADAPT_ERR_INVALID, "area costs: a cost must be above 0 and at most 1000"); return -1; }
    want[kinds[i] - 1] = costs[i];
  }
  if (a->filter_count == 0) a->filter_count = 1;
  for (int f = 1; f < a->filter_count; f++)
    if (!memcmp(a->costs[f], want, sizeof want)) return f;
  if (a->filter_count == ADAPT_NAV_MAX_FILTERS) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "area costs: more than %d different cost tables", ADAPT_NAV_MAX_FILTERS - 1);
    return -1;
  }
  int f = a->filter_count++;
  memcpy(a->costs[f], want, sizeof want);
  for (int k = 0; w->nav && k < a->kind_count; k++)
    if (want[k] > 0) adapt_nav_set_area_cost(w->nav, f, k + 1, want[k], NULL);
  return f;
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
    if (!adapt_world_environment_triangles(w, &verts, &nv, &tris, &nt, err)) {
      if (err) snprintf(err->message, sizeof err->message, "navmesh: the world has no environment triangles (load a scene first, or give an OBJ file)");
      return false;
    }
    d.vertices = verts; d.vertex_count = nv; d.triangles = tris; d.triangle_count = nt;
  }
  d.areas = w->areas.boxes;
  d.area_count = w->areas.box_count;
  d.links = w->areas.links;
  d.link_count = w->areas.link_count;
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
