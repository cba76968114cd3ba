/*
** lua_world.c -- the `adapt.core` module and the World type.
**
**   adapt.world{ dt=, seed=, scene=, assets={folders...} } -> World
**   World:spawn{ name=, model=, at={x,y,z}, heading= } -> Character
**   World:find(name), World:characters(), World:despawn(c)
**   World:step([n]), World:run{ seconds= | frames= }, World:on_step(fn)
**   World:time(), World:frame(), World:dt(), World:random([m [, n]])
**   World:load_environment(name [, {at=, heading=}]) -> true | nil, message
**   World:camera{ eye=, target=, fov= }, World:show{ skeletons=, contributions= }
**   World:derive_graph(nodes [, {model=, name=}]) -> graph table
**   World:check_graph(graph table or file [, model]) -> true | nil, message
**   World:register_filter(name, fn) -- a filter node type written in Lua
**   World:register_choreographer(name, {kind=}, fn) -- a choreographer written in Lua
**   World:stats() -> choreographers updated, skipped (last step)
**   World:close()  (also __close and __gc)
**
** Misuse (wrong types, a stale handle, an unknown clip) raises. A model or
** scene that is missing or malformed also raises from spawn and adapt.world
** (the scene cannot go on), marking the error as an asset error; the optional
** load_environment returns nil, message instead.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/inotify.h>
#include <unistd.h>
#include <errno.h>
#include <time.h>

#include "lua_common.h"
#include "lua_json.h"

#ifndef ADAPT_ASSET_DIRS
#define ADAPT_ASSET_DIRS ""
#endif

static const char *const HOST_KEY = "adapt.host";
static const char *const WORLDS_KEY = "adapt.worlds";

/* ---- protected calls ---------------------------------------------------- */

static int msghandler(lua_State *L) {
  const char *msg = lua_tostring(L, 1);
  if (msg == NULL) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

int adapt_lua_pcall(lua_State *L, int nargs, int nresults) {
  int base = lua_gettop(L) - nargs;
  lua_pushcfunction(L, msghandler);
  lua_insert(L, base);
  int status = lua_pcall(L, nargs, nresults, base);
  lua_remove(L, base);
  return status;
}

/* ---- helpers ------------------------------------------------------------ */

adapt_vec3 adapt_lua_checkvec3(lua_State *L, int idx, const char *what) {
  if (!lua_istable(L, idx)) luaL_error(L, "%s must be a table {x, y, z}", what);
  float v[3];
  for (int i = 0; i < 3; i++) {
    lua_rawgeti(L, idx, i + 1);
    int ok;
    v[i] = (float)lua_tonumberx(L, -1, &ok);
    if (!ok && !lua_isnil(L, -1)) luaL_error(L, "%s[%d] must be a number", what, i + 1);
    if (!ok) v[i] = 0;
    if (!isfinite(v[i])) luaL_error(L, "%s[%d] must be finite", what, i + 1);
    lua_pop(L, 1);
  }
  return adapt_v3(v[0], v[1], v[2]);
}

void adapt_lua_pushvec3(lua_State *L, adapt_vec3 v) {
  lua_pushnumber(L, v.x);
  lua_pushnumber(L, v.y);
  lua_pushnumber(L, v.z);
}

/* Raises err's message; for a missing or malformed asset it first marks the
** registry so a host can tell asset errors (exit status 2) from script errors. */
static int raise_error(lua_State *L, const adapt_error *err, const char *prefix) {
  if (err->status == ADAPT_ERR_NOT_FOUND || err->status == ADAPT_ERR_IO || err->status == ADAPT_ERR_FORMAT ||
      err->status == ADAPT_ERR_UNSUPPORTED) {
    lua_pushboolean(L, 1);
    lua_setfield(L, LUA_REGISTRYINDEX, ADAPT_LUA_ASSET_ERROR_KEY);
  }
  return luaL_error(L, "%s%s", prefix, err->message);
}

static adapt_lua_host *get_host(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, HOST_KEY);
  adapt_lua_host *h = lua_touserdata(L, -1);
  lua_pop(L, 1);
  return h;
}

void adapt_lua_set_host(lua_State *L, adapt_lua_host *host) {
  lua_pushlightuserdata(L, host);
  lua_setfield(L, LUA_REGISTRYINDEX, HOST_KEY);
}

adapt_lua_world *adapt_lua_checkworld(lua_State *L, int idx) {
  adapt_lua_world *w = luaL_checkudata(L, idx, ADAPT_WORLD_MT);
  if (!w->world) luaL_error(L, "the world has been closed");
  return w;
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

/* ---- module functions -------------------------------------------------- */

static void add_asset_dir(adapt_world_desc *d, int *n, const char *dir, char store[][512]) {
  if (*n >= ADAPT_MAX_ASSET_PATHS || !dir || !*dir) return;
  snprintf(store[*n], 512, "%s", dir);
  d->asset_paths[*n] = store[*n];
  (*n)++;
}

static void add_dir_list(adapt_world_desc *d, int *n, const char *list, char store[][512]) {
  while (list && *list) {
    const char *colon = strchr(list, ':');
    size_t len = colon ? (size_t)(colon - list) : strlen(list);
    char dir[512];
    if (len && len < sizeof dir) {
      memcpy(dir, list, len);
      dir[len] = '\0';
      add_asset_dir(d, n, dir, store);
    }
    list = colon ? colon + 1 : NULL;
  }
}

static int l_world_new(lua_State *L) {
  lua_settop(L, 1);
  if (lua_isnil(L, 1)) { lua_newtable(L); lua_replace(L, 1); }
  luaL_checktype(L, 1, LUA_TTABLE);
  adapt_world_desc d;
  memset(&d, 0, sizeof d);
  char dirs[ADAPT_MAX_ASSET_PATHS][512];
  int ndirs = 0;
  lua_getfield(L, 1, "dt");
  if (!lua_isnil(L, -1)) d.dt = luaL_checknumber(L, -1);
  lua_getfield(L, 1, "seed");
  if (!lua_isnil(L, -1)) d.seed = (uint64_t)luaL_checkinteger(L, -1);
  lua_pop(L, 2);
  adapt_lua_host *host = get_host(L);
  if (host && host->seed_override >= 0) d.seed = (uint64_t)host->seed_override;
  if (lua_getfield(L, 1, "assets") == LUA_TTABLE) {
    for (int i = 1; i <= (int)luaL_len(L, -1); i++) {
      lua_rawgeti(L, -1, i);
      add_asset_dir(&d, &ndirs, luaL_checkstring(L, -1), dirs);
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  add_dir_list(&d, &ndirs, getenv("ADAPT_ASSET_PATH"), dirs);
  add_dir_list(&d, &ndirs, ADAPT_ASSET_DIRS, dirs);

  adapt_lua_world *w = lua_newuserdatauv(L, sizeof *w, ADAPT_WORLD_UV_COUNT);
  memset(w, 0, sizeof *w);
  luaL_setmetatable(L, ADAPT_WORLD_MT);
  for (int uv = 1; uv <= ADAPT_WORLD_UV_COUNT; uv++) { lua_newtable(L); lua_setiuservalue(L, -2, uv); }
  adapt_error err;
  w->world = adapt_world_make(&d, &err);
  if (!w->world) return luaL_error(L, "adapt.world: %s", err.message);
  /* remember as the current world (weakly) */
  lua_getfield(L, LUA_REGISTRYINDEX, WORLDS_KEY);
  lua_pushvalue(L, -2);
  lua_rawseti(L, -2, 1);
  lua_pop(L, 1);
  if (lua_getfield(L, 1, "scene") != LUA_TNIL) {
    const char *scene = luaL_checkstring(L, -1);
    if (!adapt_world_add_environment(w->world, scene, adapt_xform_identity(), &err))
      return raise_error(L, &err, "adapt.world: scene: ");
  }
  lua_pop(L, 1);
  return 1;
}

static int l_world_gc(lua_State *L) {
  adapt_lua_world *w = luaL_checkudata(L, 1, ADAPT_WORLD_MT);
  adapt_world_destroy(w->world); /* idempotent: NULL after the first call */
  w->world = NULL;
  return 0;
}

static int l_world_spawn(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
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
  d.heading = (float)luaL_optnumber(L, -1, 0);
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
  if (!id) return raise_error(L, &err, "");
  adapt_lua_pushcharacter(L, 1, id);
  return 1;
}

static int l_world_find(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_character_id id = adapt_world_find(w->world, luaL_checkstring(L, 2));
  if (!id) { lua_pushnil(L); return 1; }
  adapt_lua_pushcharacter(L, 1, id);
  return 1;
}

static int l_world_characters(lua_State *L) {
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

static int l_world_despawn(lua_State *L) {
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
  lua_State *outer = w->running;
  w->running = L;
  adapt_world_step(w->world);
  w->running = outer;
  adapt_lua_dispatch_events(L, wi);
  /* on_step callbacks: fn(world, time) */
  lua_getiuservalue(L, wi, ADAPT_WORLD_UV_ON_STEP);
  int n = (int)luaL_len(L, -1);
  for (int i = 1; i <= n; i++) {
    lua_rawgeti(L, -1, i);
    lua_pushvalue(L, wi);
    lua_pushnumber(L, adapt_world_time(w->world));
    lua_call(L, 2, 0);
    if (!w->world) luaL_error(L, "the world was closed by an on_step callback");
  }
  lua_pop(L, 1);
  adapt_lua_host *host = get_host(L);
  if (host && host->after_step && !host->after_step(host->ud, L, w)) {
    host->stopped = true;
    return false;
  }
  return true;
}

static int l_world_step(lua_State *L) {
  adapt_lua_checkworld(L, 1);
  lua_Integer n = luaL_optinteger(L, 2, 1);
  luaL_argcheck(L, n >= 0, 2, "step count must be >= 0");
  adapt_lua_host *host = get_host(L);
  if (host && host->stopped) { lua_pushboolean(L, 0); return 1; }
  for (lua_Integer i = 0; i < n; i++)
    if (!adapt_lua_world_step(L, 1)) { lua_pushboolean(L, 0); return 1; }
  lua_pushboolean(L, 1);
  return 1;
}

static int l_world_run(lua_State *L) {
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
  adapt_lua_host *host = get_host(L);
  if (host && host->stopped) { lua_pushboolean(L, 0); return 1; }
  for (lua_Integer i = 0; i < frames; i++)
    if (!adapt_lua_world_step(L, 1)) { lua_pushboolean(L, 0); return 1; }
  lua_pushboolean(L, 1);
  return 1;
}

static int l_world_on_step(lua_State *L) {
  adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  lua_getiuservalue(L, 1, ADAPT_WORLD_UV_ON_STEP);
  lua_pushvalue(L, 2);
  lua_rawseti(L, -2, (lua_Integer)luaL_len(L, -2) + 1);
  return 0;
}

/* world:trace_note(value): a JSON-able Lua value for this frame's trace line */
static int l_world_trace_note(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checkany(L, 2);
  char err[256];
  cJSON *v = adapt_lua_to_json(L, 2, err, sizeof err);
  if (!v) return luaL_error(L, "trace_note: %s", err);
  adapt_world_trace_note(w->world, v);
  return 0;
}

/* world:draw_line(a, b, {r, g, b} = white): a marker line that stays; world:clear_lines() */
static int l_world_draw_line(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_vec3 a = adapt_lua_checkvec3(L, 2, "draw_line: a"), b = adapt_lua_checkvec3(L, 3, "draw_line: b");
  adapt_vec3 rgb = lua_isnoneornil(L, 4) ? adapt_v3(1, 1, 1) : adapt_lua_checkvec3(L, 4, "draw_line: the colour");
  if (!adapt_world_add_line(w->world, a, b, rgb)) return luaL_error(L, "draw_line: more than %d marker lines", ADAPT_MAX_MARKER_LINES);
  return 0;
}
static int l_world_clear_lines(lua_State *L) { adapt_world_clear_lines(adapt_lua_checkworld(L, 1)->world); return 0; }

static int l_world_time(lua_State *L) { lua_pushnumber(L, adapt_world_time(adapt_lua_checkworld(L, 1)->world)); return 1; }
static int l_world_frame(lua_State *L) { lua_pushinteger(L, (lua_Integer)adapt_world_frame(adapt_lua_checkworld(L, 1)->world)); return 1; }
static int l_world_dt(lua_State *L) { lua_pushnumber(L, adapt_world_dt(adapt_lua_checkworld(L, 1)->world)); return 1; }

/* random() in [0,1); random(m) in [1,m]; random(m, n) in [m,n] -- like math.random */
static int l_world_random(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  double r = adapt_world_random(w->world);
  if (lua_isnoneornil(L, 2)) { lua_pushnumber(L, r); return 1; }
  lua_Integer lo = 1, hi = luaL_checkinteger(L, 2);
  if (!lua_isnoneornil(L, 3)) { lo = hi; hi = luaL_checkinteger(L, 3); }
  luaL_argcheck(L, lo <= hi, 2, "interval is empty");
  lua_pushinteger(L, lo + (lua_Integer)(r * (double)(hi - lo + 1)));
  return 1;
}

static int l_world_load_environment(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  const char *name = luaL_checkstring(L, 2);
  adapt_xform at = adapt_xform_identity();
  if (lua_istable(L, 3)) {
    lua_getfield(L, 3, "at");
    if (!lua_isnil(L, -1)) at.t = adapt_lua_checkvec3(L, lua_gettop(L), "load_environment: 'at'");
    lua_getfield(L, 3, "heading");
    at.r = adapt_q_axis_angle(adapt_v3(0, 1, 0), (float)luaL_optnumber(L, -1, 0));
    lua_pop(L, 2);
  }
  adapt_error err;
  if (!adapt_world_add_environment(w->world, name, at, &err)) {
    luaL_pushfail(L);
    lua_pushstring(L, err.message);
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

static int l_world_camera(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "eye");
  lua_getfield(L, 2, "target");
  w->camera.eye = adapt_lua_checkvec3(L, -2, "camera: 'eye'");
  w->camera.target = adapt_lua_checkvec3(L, -1, "camera: 'target'");
  lua_getfield(L, 2, "fov");
  w->camera.fovy = (float)(luaL_optnumber(L, -1, 50.0) * ADAPT_PI / 180.0);
  w->has_camera = true;
  return 0;
}

static int l_world_show(lua_State *L) {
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

/* world:derive_graph(nodes [, {model=, name=}]) -> graph table ordered by
** specificity, and a list of {name, depth, coverage, specificity} */
static int l_world_derive_graph(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  const char *model_name = "humanoid", *name = "derived";
  if (lua_istable(L, 3)) {
    lua_getfield(L, 3, "model");
    model_name = luaL_optstring(L, -1, model_name);
    lua_getfield(L, 3, "name");
    name = luaL_optstring(L, -1, name);
    lua_pop(L, 2);
  }
  adapt_error err;
  const adapt_model *m = adapt_world_load_model(w->world, model_name, &err);
  if (!m) return raise_error(L, &err, "derive_graph: ");
  char msg[256];
  cJSON *nodes = adapt_lua_to_json(L, 2, msg, sizeof msg);
  if (!nodes) return luaL_error(L, "derive_graph: %s", msg);
  luaL_where(L, 1);
  cJSON *doc = adapt_graph_derive(nodes, name, lua_tostring(L, -1), m, adapt_world_registry(w->world), &err);
  lua_pop(L, 1);
  cJSON_Delete(nodes);
  if (!doc) return luaL_error(L, "derive_graph: %s", err.message);
  adapt_lua_push_json(L, doc);
  cJSON_Delete(doc);
  return 1;
}

/* world:check_graph(graph [, model]) -> true | nil, message */
static int l_world_check_graph(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  const char *model_name = luaL_optstring(L, 3, "humanoid");
  adapt_error err;
  const adapt_model *m = adapt_world_load_model(w->world, model_name, &err);
  if (!m) return raise_error(L, &err, "check_graph: ");
  adapt_graph *g;
  if (lua_istable(L, 2)) {
    char msg[256];
    cJSON *doc = adapt_lua_to_json(L, 2, msg, sizeof msg);
    if (!doc) { luaL_pushfail(L); lua_pushstring(L, msg); return 2; }
    luaL_where(L, 1);
    g = adapt_graph_build(doc, lua_tostring(L, -1), m, adapt_world_registry(w->world), &err);
    cJSON_Delete(doc);
  } else {
    char path[512];
    if (!adapt_world_resolve_asset(w->world, luaL_checkstring(L, 2), path, sizeof path, &err)) g = NULL;
    else g = adapt_graph_load(path, m, adapt_world_registry(w->world), &err);
  }
  if (!g) { luaL_pushfail(L); lua_pushstring(L, err.message); return 2; }
  adapt_graph_destroy(g);
  lua_pushboolean(L, 1);
  return 1;
}

/* world:stats() -> choreographers updated, skipped in the last step */
static int l_world_stats(lua_State *L) {
  adapt_coord_stats st = adapt_world_last_stats(adapt_lua_checkworld(L, 1)->world);
  lua_pushinteger(L, st.updated);
  lua_pushinteger(L, st.skipped);
  return 2;
}

static int l_world_close(lua_State *L) { return l_world_gc(L); }

static int l_world_tostring(lua_State *L) {
  adapt_lua_world *w = luaL_checkudata(L, 1, ADAPT_WORLD_MT);
  if (!w->world) lua_pushliteral(L, "World (closed)");
  else lua_pushfstring(L, "World (t=%f, %d characters)", adapt_world_time(w->world), adapt_world_characters(w->world, NULL, 0));
  return 1;
}

static const luaL_Reg world_methods[] = {
  {"spawn", l_world_spawn}, {"find", l_world_find}, {"characters", l_world_characters},
  {"despawn", l_world_despawn}, {"step", l_world_step}, {"run", l_world_run}, {"on_step", l_world_on_step},
  {"time", l_world_time}, {"trace_note", l_world_trace_note}, {"draw_line", l_world_draw_line}, {"clear_lines", l_world_clear_lines}, {"frame", l_world_frame}, {"dt", l_world_dt}, {"random", l_world_random},
  {"load_environment", l_world_load_environment}, {"camera", l_world_camera}, {"show", l_world_show},
  {"derive_graph", l_world_derive_graph}, {"check_graph", l_world_check_graph}, {"stats", l_world_stats},
  {"register_filter", adapt_lua_register_filter}, {"register_choreographer", adapt_lua_register_choreographer},
  {"close", l_world_close}, {NULL, NULL},
};

static const luaL_Reg world_meta[] = {
  {"__gc", l_world_gc}, {"__close", l_world_gc}, {"__tostring", l_world_tostring}, {"__index", NULL}, {NULL, NULL},
};

/* core.file_stamp(path) -> a string that changes when the file does
   (modification time in ns and size), or nil when it cannot be read */
static int l_file_stamp(lua_State *L) {
  struct stat st;
  if (stat(luaL_checkstring(L, 1), &st) != 0) { lua_pushnil(L); return 1; }
  lua_pushfstring(L, "%I.%I:%I", (lua_Integer)st.st_mtim.tv_sec, (lua_Integer)st.st_mtim.tv_nsec, (lua_Integer)st.st_size);
  return 1;
}

/* ---- file watching (inotify) -------------------------------------------------
** core.watcher() -> a Watcher, or nil when inotify is unavailable (the caller
** polls instead). w:add(dir) watches a folder for files written, created or
** moved in (editors often save by renaming); w:changed() -> the paths of the
** files that changed since the last call, or nil for none (never blocks). */
#define ADAPT_WATCHER_MT "adapt.Watcher"
#define WATCH_MAX 64
typedef struct watcher { int fd; int count; int wd[WATCH_MAX]; char dir[WATCH_MAX][512]; } watcher;

static int l_watcher(lua_State *L) {
  int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd < 0) { lua_pushnil(L); return 1; }
  watcher *w = lua_newuserdatauv(L, sizeof *w, 0);
  memset(w, 0, sizeof *w);
  w->fd = fd;
  luaL_setmetatable(L, ADAPT_WATCHER_MT);
  return 1;
}

static int l_watcher_add(lua_State *L) {
  watcher *w = luaL_checkudata(L, 1, ADAPT_WATCHER_MT);
  const char *dir = luaL_checkstring(L, 2);
  for (int i = 0; i < w->count; i++) if (strcmp(w->dir[i], dir) == 0) { lua_pushboolean(L, 1); return 1; }
  if (w->fd < 0 || w->count >= WATCH_MAX) { lua_pushboolean(L, 0); return 1; }
  int wd = inotify_add_watch(w->fd, dir, IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE);
  if (wd < 0) { lua_pushboolean(L, 0); return 1; }
  w->wd[w->count] = wd;
  snprintf(w->dir[w->count], sizeof w->dir[0], "%s", dir);
  w->count++;
  lua_pushboolean(L, 1);
  return 1;
}

static int l_watcher_changed(lua_State *L) {
  watcher *w = luaL_checkudata(L, 1, ADAPT_WATCHER_MT);
  int n = 0;
  lua_pushnil(L); /* the table is made only when something changed: this runs every step */
  char buf[8192] __attribute__((aligned(__alignof__(struct inotify_event))));
  for (;;) {
    ssize_t len = w->fd >= 0 ? read(w->fd, buf, sizeof buf) : -1;
    if (len <= 0) break; /* EAGAIN: nothing more */
    for (char *p = buf; p < buf + len;) {
      struct inotify_event *e = (struct inotify_event *)p;
      for (int i = 0; i < w->count; i++)
        if (w->wd[i] == e->wd && e->len > 0) {
          if (n == 0) { lua_pop(L, 1); lua_newtable(L); }
          lua_pushfstring(L, "%s/%s", w->dir[i], e->name);
          lua_rawseti(L, -2, ++n);
        }
      p += sizeof *e + e->len;
    }
  }
  return 1;
}

static int l_watcher_gc(lua_State *L) {
  watcher *w = luaL_checkudata(L, 1, ADAPT_WATCHER_MT);
  if (w->fd >= 0) close(w->fd);
  w->fd = -1;
  return 0;
}

/* core.json(value [, pretty]) -> the value as JSON text (keys in order) */
static int l_json(lua_State *L) {
  luaL_checkany(L, 1);
  char err[256];
  cJSON *v = adapt_lua_to_json(L, 1, err, sizeof err);
  if (!v) return luaL_error(L, "json: %s", err);
  char *text = lua_toboolean(L, 2) ? cJSON_Print(v) : cJSON_PrintUnformatted(v);
  cJSON_Delete(v);
  if (!text) return luaL_error(L, "json: out of memory");
  lua_pushstring(L, text);
  free(text);
  return 1;
}

/* core.wall_clock() -> seconds (monotonic) */
static int l_wall_clock(lua_State *L) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  lua_pushnumber(L, (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9);
  return 1;
}

static int l_asset_dirs(lua_State *L) {
  lua_newtable(L);
  adapt_world_desc d;
  memset(&d, 0, sizeof d);
  char dirs[ADAPT_MAX_ASSET_PATHS][512];
  int n = 0;
  add_dir_list(&d, &n, getenv("ADAPT_ASSET_PATH"), dirs);
  add_dir_list(&d, &n, ADAPT_ASSET_DIRS, dirs);
  for (int i = 0; i < n; i++) { lua_pushstring(L, dirs[i]); lua_rawseti(L, -2, i + 1); }
  return 1;
}

static const luaL_Reg module_functions[] = {
  {"world", l_world_new}, {"asset_dirs", l_asset_dirs}, {"file_stamp", l_file_stamp}, {"wall_clock", l_wall_clock}, {"json", l_json}, {"watcher", l_watcher}, {NULL, NULL},
};

int luaopen_adapt_core(lua_State *L) {
  if (luaL_newmetatable(L, ADAPT_WORLD_MT)) {
    luaL_setfuncs(L, world_meta, 0);
    luaL_newlib(L, world_methods);
    lua_setfield(L, -2, "__index");
  }
  lua_pop(L, 1);
  adapt_lua_open_character(L);
  adapt_lua_open_nav(L);
  adapt_lua_open_body(L);
  if (luaL_newmetatable(L, ADAPT_WATCHER_MT)) {
    static const luaL_Reg watcher_methods[] = {{"add", l_watcher_add}, {"changed", l_watcher_changed}, {NULL, NULL}};
    lua_pushcfunction(L, l_watcher_gc);
    lua_setfield(L, -2, "__gc");
    luaL_newlib(L, watcher_methods);
    lua_setfield(L, -2, "__index");
  }
  lua_pop(L, 1);
  if (lua_getfield(L, LUA_REGISTRYINDEX, WORLDS_KEY) != LUA_TTABLE) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_newtable(L);
    lua_pushliteral(L, "v");
    lua_setfield(L, -2, "__mode");
    lua_setmetatable(L, -2);
    lua_setfield(L, LUA_REGISTRYINDEX, WORLDS_KEY);
  } else {
    lua_pop(L, 1);
  }
  luaL_newlib(L, module_functions);
  lua_pushliteral(L, ADAPT_VERSION);
  lua_setfield(L, -2, "version");
  return 1;
}
