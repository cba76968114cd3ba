/*
** lua_world.c -- the World type (world/adapt_world.h): a World userdata owns
** its adapt_world; characters, the step and its callbacks, time, randomness,
** trace notes, marker lines, how the host shows it. The method table is in
** lua_adapt.c.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lua_api.h"
#include "lua_json.h"
#include "core/adapt_pool.h"

static const char *const WORLDS_KEY = "adapt.worlds";

void adapt_lua_init_worlds(lua_State *L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, WORLDS_KEY) == LUA_TTABLE) { lua_pop(L, 1); return; }
  lua_pop(L, 1);
  lua_newtable(L); /* [1] = the newest World, held weakly */
  lua_newtable(L);
  lua_pushliteral(L, "v");
  lua_setfield(L, -2, "__mode");
  lua_setmetatable(L, -2);
  lua_setfield(L, LUA_REGISTRYINDEX, WORLDS_KEY);
}

adapt_lua_world *adapt_lua_push_current_world(lua_State *L) {
  adapt_lua_world *w = NULL;
  if (lua_getfield(L, LUA_REGISTRYINDEX, WORLDS_KEY) == LUA_TTABLE) {
    lua_rawgeti(L, -1, 1);
    w = luaL_testudata(L, -1, ADAPT_WORLD_MT);
    if (w && !w->world) w = NULL;
    if (w) { lua_remove(L, -2); return w; }
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  return NULL;
}

/* adapt.world{ dt=, seed=, threads=, scene=, assets={folders...} } -> World | nil, message */
int l_world_new(lua_State *L) {
  lua_settop(L, 1);
  if (lua_isnil(L, 1)) { lua_newtable(L); lua_replace(L, 1); }
  luaL_checktype(L, 1, LUA_TTABLE);
  adapt_world_desc d;
  memset(&d, 0, sizeof d);
  lua_getfield(L, 1, "dt");
  if (!lua_isnil(L, -1)) d.dt = luaL_checknumber(L, -1);
  lua_getfield(L, 1, "seed");
  if (!lua_isnil(L, -1)) d.seed = (uint64_t)luaL_checkinteger(L, -1);
  lua_pop(L, 2);
  luaL_argcheck(L, d.dt >= 0 && d.dt <= 1 && isfinite(d.dt), 1, "dt must be in (0, 1] seconds");
  adapt_lua_host *host = adapt_lua_get_host(L);
  lua_getfield(L, 1, "threads");
  if (!lua_isnil(L, -1)) {
    lua_Integer t = luaL_checkinteger(L, -1);
    luaL_argcheck(L, t >= 1 && t <= ADAPT_MAX_THREADS, 1, "threads must be 1..16");
    d.threads = (int)t;
  }
  lua_pop(L, 1);
  if (host && host->seed_override >= 0) d.seed = (uint64_t)host->seed_override;
  if (host && host->threads_override > 0) d.threads = host->threads_override;
  char dirs[ADAPT_MAX_ASSET_PATHS][512];
  adapt_lua_asset_dirs(L, 1, &d, dirs);
  const char *scene = NULL;
  if (lua_getfield(L, 1, "scene") != LUA_TNIL) scene = luaL_checkstring(L, -1);
  lua_pop(L, 1);

  adapt_lua_world *w = lua_newuserdatauv(L, sizeof *w, ADAPT_WORLD_UV_COUNT);
  memset(w, 0, sizeof *w);
  luaL_setmetatable(L, ADAPT_WORLD_MT);
  for (int uv = 1; uv <= ADAPT_WORLD_UV_COUNT; uv++) { lua_newtable(L); lua_setiuservalue(L, -2, uv); }
  adapt_error err;
  w->world = adapt_world_make(&d, &err);
  if (!w->world) return luaL_error(L, "adapt.world: %s", err.message); /* out of memory */
  if (scene && !adapt_world_add_environment(w->world, scene, adapt_xform_identity(), &err)) {
    adapt_world_destroy(w->world);
    w->world = NULL;
    return adapt_lua_fail(L, &err, "adapt.world: scene");
  }
  lua_getfield(L, LUA_REGISTRYINDEX, WORLDS_KEY); /* the current world (weakly) */
  lua_pushvalue(L, -2);
  lua_rawseti(L, -2, 1);
  lua_pop(L, 1);
  return 1;
}

/* __gc, __close and close(): idempotent */
/* Structural changes (close, spawn, despawn, a nested step) while the world
** is stepping -- from a Lua choreographer or filter, which run inside the
** step -- are refused: the step holds pointers into the characters. They are
** fine between steps: in on_step callbacks, handlers, trees, the console. */
static void not_while_stepping(lua_State *L, const adapt_lua_world *w, const char *what) {
  if (w->running)
    luaL_error(L, "%s: not during a step (a Lua choreographer or filter is running); do it between steps, in an on_step callback", what);
}

int l_world_gc(lua_State *L) {
  adapt_lua_world *w = luaL_checkudata(L, 1, ADAPT_WORLD_MT);
  not_while_stepping(L, w, "world:close()");
  adapt_world_destroy(w->world);
  w->world = NULL;
  return 0;
}

int l_world_tostring(lua_State *L) {
  adapt_lua_world *w = luaL_checkudata(L, 1, ADAPT_WORLD_MT);
  if (!w->world) lua_pushliteral(L, "World (closed)");
  else lua_pushfstring(L, "World (t=%f, %d characters)", adapt_world_time(w->world), adapt_world_characters(w->world, NULL, 0));
  return 1;
}

/* world:spawn{ name=, model=, at=, heading=, scale = 1, rig = profile.json, clips = "humanoid", graph= table | file, nav = {settings} } -> Character | nil, message */
int l_world_spawn(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  not_while_stepping(L, w, "world:spawn");
  luaL_checktype(L, 2, LUA_TTABLE);
  adapt_character_desc d;
  memset(&d, 0, sizeof d);
  lua_getfield(L, 2, "name");
  d.name = luaL_optstring(L, -1, NULL);
  if (!d.name) return luaL_error(L, "spawn: 'name' is required");
  lua_getfield(L, 2, "model");
  d.model = luaL_optstring(L, -1, "humanoid");
  lua_getfield(L, 2, "at");
  if (!lua_isnil(L, -1)) d.position = adapt_lua_checkvec3(L, lua_gettop(L), "spawn: 'at'");
  lua_getfield(L, 2, "heading");
  d.heading = adapt_lua_optfinite(L, -1, 0);
  lua_getfield(L, 2, "scale");
  d.scale = adapt_lua_optfinite(L, -1, 1);
  if (!(d.scale >= 0.05f && d.scale <= 20.0f)) return luaL_error(L, "spawn: 'scale' must be between 0.05 and 20 (a child: 0.6)");
  lua_getfield(L, 2, "rig");
  d.rig = luaL_optstring(L, -1, NULL); /* a rig profile's path (a missing or malformed one: nil, message) */
  lua_getfield(L, 2, "clips");
  d.clips = luaL_optstring(L, -1, NULL); /* a model whose clips are retargeted onto this one: "humanoid" */
  adapt_nav_agent_desc nav;
  bool has_nav = lua_getfield(L, 2, "nav") != LUA_TNIL;
  if (has_nav) adapt_lua_check_nav_settings(L, -1, w->world, &nav); /* misuse raises here, before anything is made */
  cJSON *doc = NULL;
  char source[300], key[64];
  if (lua_getfield(L, 2, "graph") == LUA_TTABLE) {
    /* a table authored in Lua: the same schema as a JSON file. Its identity
       names the character type, so spawns sharing the table share the graph. */
    char msg[256];
    doc = adapt_lua_to_json(L, -1, msg, sizeof msg);
    if (!doc) return luaL_error(L, "spawn: graph: %s", msg);
    luaL_where(L, 1);
    snprintf(source, sizeof source, "%sgraph table", lua_tostring(L, -1));
    snprintf(key, sizeof key, "lua table %p", lua_topointer(L, -2));
    lua_pop(L, 1);
    d.graph_doc = doc;
    d.graph_source = source;
    d.graph_key = key;
  } else if (!lua_isnil(L, -1)) {
    d.graph = luaL_checkstring(L, -1);
  }
  adapt_error err;
  adapt_character_id id = adapt_world_spawn(w->world, &d, &err);
  cJSON_Delete(doc);
  if (!id) return adapt_lua_fail(L, &err, NULL);
  if (has_nav && !adapt_character_set_nav(w->world, id, &nav, &err)) {
    adapt_world_despawn(w->world, id);
    return adapt_lua_fail(L, &err, NULL);
  }
  adapt_lua_pushcharacter(L, 1, id);
  return 1;
}

int l_world_find(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_character_id id = adapt_world_find(w->world, luaL_checkstring(L, 2));
  if (!id) { lua_pushnil(L); return 1; }
  adapt_lua_pushcharacter(L, 1, id);
  return 1;
}

int l_world_characters(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  int n = adapt_world_characters(w->world, NULL, 0);
  adapt_character_id *ids = lua_newuserdatauv(L, sizeof(adapt_character_id) * (size_t)(n + 1), 0);
  adapt_world_characters(w->world, ids, n);
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    adapt_lua_pushcharacter(L, 1, ids[i]);
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

/* changes(): the names adapt_world_changes reports, in a table made
** only when there are any (nil otherwise: most steps, nothing changed). */
typedef struct changes_ud { lua_State *L; int n; } changes_ud;
static void push_changed(const char *name, void *ud) {
  changes_ud *c = ud;
  if (c->n == 0) lua_newtable(c->L);
  lua_pushstring(c->L, name);
  lua_rawseti(c->L, -2, ++c->n);
}

int l_world_changes(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  changes_ud c = {L, 0};
  adapt_world_changes(w->world, push_changed, &c);
  if (c.n == 0) lua_pushnil(L);
  return 1;
}

int l_world_despawn(lua_State *L) {
  not_while_stepping(L, adapt_lua_checkworld(L, 1), "world:despawn");
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 2, &w, &id);
  adapt_world_despawn(w->world, id);
  for (int uv = ADAPT_WORLD_UV_CHARACTERS; uv <= ADAPT_WORLD_UV_HANDLERS; uv += ADAPT_WORLD_UV_HANDLERS - 1) {
    lua_getiuservalue(L, 1, uv);
    lua_pushnil(L);
    lua_rawseti(L, -2, (lua_Integer)id);
    lua_pop(L, 1);
  }
  return 0;
}

bool adapt_lua_world_step(lua_State *L, int world_index) {
  int wi = lua_absindex(L, world_index);
  adapt_lua_world *w = adapt_lua_checkworld(L, wi);
  not_while_stepping(L, w, "world:step");
  lua_State *outer = w->running;
  w->running = L;
  adapt_world_step(w->world);
  w->running = outer;
  adapt_lua_dispatch_events(L, wi);
  if (!w->world) luaL_error(L, "the world was closed by an event handler");
  /* on_step callbacks: fn(world, time) */
  lua_getiuservalue(L, wi, ADAPT_WORLD_UV_ON_STEP);
  int n = (int)luaL_len(L, -1);
  for (int i = 1; i <= n; i++) {
    lua_rawgeti(L, -1, i);
    lua_pushvalue(L, wi);
    lua_pushnumber(L, adapt_world_time(w->world));
    lua_Debug ar; /* named by where it was written: "on_step callback (scene.lua:12)" */
    char what[LUA_IDSIZE + 48];
    lua_pushvalue(L, -3);
    if (lua_getinfo(L, ">S", &ar)) snprintf(what, sizeof what, "on_step callback (%s:%d)", ar.short_src, ar.linedefined);
    else snprintf(what, sizeof what, "on_step callback %d", i);
    adapt_lua_contain(L, adapt_lua_guarded(L, 2, 0, what), what); /* an error is reported, and the scene goes on */
    if (!w->world) luaL_error(L, "the world was closed by an on_step callback");
  }
  lua_pop(L, 1);
  adapt_lua_host *host = adapt_lua_get_host(L);
  if (host && host->after_step && !host->after_step(host->ud, L, w)) {
    host->stopped = true;
    return false;
  }
  return true;
}

/* Steps frames times; pushes whether the host let it run to the end. */
static int run_frames(lua_State *L, lua_Integer frames) {
  adapt_lua_host *host = adapt_lua_get_host(L);
  bool running = !(host && host->stopped);
  for (lua_Integer i = 0; running && i < frames; i++) running = adapt_lua_world_step(L, 1);
  lua_pushboolean(L, running);
  return 1;
}

int l_world_step(lua_State *L) {
  adapt_lua_checkworld(L, 1);
  lua_Integer n = luaL_optinteger(L, 2, 1);
  luaL_argcheck(L, n >= 0, 2, "step count must be >= 0");
  return run_frames(L, n);
}

int l_world_run(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  lua_Integer frames = -1;
  if (lua_istable(L, 2)) {
    lua_getfield(L, 2, "frames");
    lua_getfield(L, 2, "seconds");
    if (!lua_isnil(L, -2)) frames = luaL_checkinteger(L, -2);
    else if (!lua_isnil(L, -1)) {
      double s = luaL_checknumber(L, -1);
      luaL_argcheck(L, s >= 0 && isfinite(s), 2, "seconds must be >= 0");
      frames = (lua_Integer)llround(s / adapt_world_dt(w->world));
    }
    lua_pop(L, 2);
  } else if (!lua_isnoneornil(L, 2)) {
    return luaL_argerror(L, 2, "expected a table {seconds=...} or {frames=...}");
  }
  if (frames < 0) return luaL_error(L, "run: give {seconds = S} or {frames = N}");
  return run_frames(L, frames);
}

int l_world_on_step(lua_State *L) {
  adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_getiuservalue(L, 1, ADAPT_WORLD_UV_ON_STEP);
  lua_pushvalue(L, 2);
  lua_rawseti(L, -2, (lua_Integer)luaL_len(L, -2) + 1);
  return 0;
}

int l_world_time(lua_State *L) { lua_pushnumber(L, adapt_world_time(adapt_lua_checkworld(L, 1)->world)); return 1; }
int l_world_frame(lua_State *L) { lua_pushinteger(L, (lua_Integer)adapt_world_frame(adapt_lua_checkworld(L, 1)->world)); return 1; }
int l_world_dt(lua_State *L) { lua_pushnumber(L, adapt_world_dt(adapt_lua_checkworld(L, 1)->world)); return 1; }

/* random() in [0,1); random(m) in [1,m]; random(m, n) in [m,n] -- like math.random */
int l_world_random(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  if (lua_isnoneornil(L, 2)) { lua_pushnumber(L, adapt_world_random(w->world)); return 1; }
  lua_Integer lo = 1, hi = luaL_checkinteger(L, 2);
  if (!lua_isnoneornil(L, 3)) { lo = hi; hi = luaL_checkinteger(L, 3); }
  luaL_argcheck(L, lo <= hi, 2, "interval is empty");
  /* in unsigned arithmetic, so any interval works (0, math.maxinteger included) */
  lua_Unsigned span = (lua_Unsigned)hi - (lua_Unsigned)lo, r = (lua_Unsigned)adapt_world_random_u64(w->world);
  if (span != (lua_Unsigned)-1) r %= span + 1;
  lua_pushinteger(L, (lua_Integer)((lua_Unsigned)lo + r));
  return 1;
}

static double monotonic(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* world:profile(true) starts timing the parts of each step (from zero),
** world:profile(false) stops; world:profile() -> { props, navigation,
** animation = seconds, steps } since it started. For benchmarks. */
int l_world_profile(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  if (!lua_isnoneornil(L, 2)) {
    luaL_checktype(L, 2, LUA_TBOOLEAN);
    adapt_world_set_profiler(w->world, lua_toboolean(L, 2) ? monotonic : NULL);
    return 0;
  }
  adapt_world_profile p = adapt_world_profile_totals(w->world);
  lua_createtable(L, 0, 4);
  lua_pushnumber(L, p.props); lua_setfield(L, -2, "props");
  lua_pushnumber(L, p.navigation); lua_setfield(L, -2, "navigation");
  lua_pushnumber(L, p.animation); lua_setfield(L, -2, "animation");
  lua_pushinteger(L, (lua_Integer)p.steps); lua_setfield(L, -2, "steps");
  return 1;
}

/* world:stats() -> choreographers updated, skipped in the last step */
int l_world_stats(lua_State *L) {
  adapt_coord_stats st = adapt_world_last_stats(adapt_lua_checkworld(L, 1)->world);
  lua_pushinteger(L, st.updated);
  lua_pushinteger(L, st.skipped);
  return 2;
}

/* world:trace_note(value): a JSON-able Lua value for this frame's trace line */
int l_world_trace_note(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checkany(L, 2);
  char err[256];
  cJSON *v = adapt_lua_to_json(L, 2, err, sizeof err);
  if (!v) return luaL_error(L, "trace_note: %s", err);
  adapt_world_trace_note(w->world, v);
  return 0;
}

/* world:draw_line(a, b, {r, g, b} = white): a marker line that stays; world:clear_lines() */
int l_world_draw_line(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_vec3 a = adapt_lua_checkvec3(L, 2, "draw_line: a"), b = adapt_lua_checkvec3(L, 3, "draw_line: b");
  adapt_vec3 rgb = lua_isnoneornil(L, 4) ? adapt_v3(1, 1, 1) : adapt_lua_checkvec3(L, 4, "draw_line: the colour");
  if (!adapt_world_add_line(w->world, a, b, rgb)) return adapt_lua_failf(L, "draw_line: more than %d marker lines", ADAPT_MAX_MARKER_LINES);
  return adapt_lua_ok(L);
}

int l_world_clear_lines(lua_State *L) {
  adapt_world_clear_lines(adapt_lua_checkworld(L, 1)->world);
  return 0;
}

/* world:camera{ eye=, target=, fov = degrees } */
int l_world_camera(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "eye");
  lua_getfield(L, 2, "target");
  w->camera.eye = adapt_lua_checkvec3(L, -2, "camera: 'eye'");
  w->camera.target = adapt_lua_checkvec3(L, -1, "camera: 'target'");
  w->camera.fovy = adapt_lua_field_number(L, 2, "fov", 50.0f) * ADAPT_PI / 180.0f;
  w->has_camera = true;
  return 0;
}

/* world:show{ skeletons=, navigation=, contributions= } */
int l_world_show(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "skeletons");
  if (!lua_isnil(L, -1)) w->skeletons = lua_toboolean(L, -1);
  lua_getfield(L, 2, "navigation");
  if (!lua_isnil(L, -1)) w->navigation = lua_toboolean(L, -1);
  lua_getfield(L, 2, "contributions");
  if (!lua_isnil(L, -1)) {
    w->contributions = lua_toboolean(L, -1);
    adapt_world_track_contributions(w->world, w->contributions);
  }
  return 0;
}
