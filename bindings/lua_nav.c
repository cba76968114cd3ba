/*
** lua_nav.c -- navigation from Lua.
**
**   world:build_navmesh{ obj = "file.obj", agent_radius=, agent_height=, agent_climb=,
**                        max_slope=, cell_size=, cell_height=, tile_size= }
**       -> {polygons=, tiles=, seconds=} | nil, message   (from the scene when no obj)
**   world:use_local_navigation{ time_horizon=, obstacle_horizon= }   the mesh-free backend
**   world:navigation() -> "detour" | "local" | nil
**   world:find_path(from, to) -> {{x,y,z}, ...} | nil, message
**   world:random_point(center, radius) -> x, y, z | nil
**   world:add_obstacle{ box = {center, half_extents [, yaw]} }      -> id
**   world:add_obstacle{ cylinder = {base, radius, height} }          -> id
**   world:remove_obstacle(id) -> boolean
**
**   c:go_to(point or character [, {snap = true, distance = 1}]) -> true | nil, message
**       (a character is a moving target: c follows it, stopping `distance` away)
**   c:stop_moving()            c:set_speed(m_per_s)
**   c:nav_status() -> "idle" | "moving" | "arrived" | "failed", reason
**   c:has_arrived() -> boolean
**   c:face(point | character | heading number | nil)   nil: face the movement
**   c:set_velocity({x, y, z} | nil)   move the root directly at this velocity
*/
#include <math.h>
#include <string.h>

#include "world/adapt_body.h"
#include "lua_common.h"

static float field_number(lua_State *L, int t, const char *k, float fallback) {
  lua_getfield(L, t, k);
  float v = lua_isnil(L, -1) ? fallback : (float)luaL_checknumber(L, -1);
  lua_pop(L, 1);
  return v;
}

static int l_build_navmesh(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_nav_build_desc d;
  memset(&d, 0, sizeof d);
  const char *obj = NULL;
  if (lua_istable(L, 2)) {
    d.agent_radius = field_number(L, 2, "agent_radius", 0);
    d.agent_height = field_number(L, 2, "agent_height", 0);
    d.agent_climb = field_number(L, 2, "agent_climb", 0);
    d.max_slope = field_number(L, 2, "max_slope", 0);
    d.cell_size = field_number(L, 2, "cell_size", 0);
    d.cell_height = field_number(L, 2, "cell_height", 0);
    d.tile_size = (int)field_number(L, 2, "tile_size", 0);
    d.max_agents = (int)field_number(L, 2, "max_agents", 0);
    lua_getfield(L, 2, "obj");
    obj = luaL_optstring(L, -1, NULL);
  }
  adapt_nav_build_report rep;
  adapt_error err;
  if (!adapt_world_build_navmesh(w->world, &d, obj, &rep, &err)) {
    if (err.status == ADAPT_ERR_INVALID && !obj) return luaL_error(L, "build_navmesh: %s", err.message);
    luaL_pushfail(L);
    lua_pushstring(L, err.message);
    return 2;
  }
  lua_createtable(L, 0, 4);
  lua_pushinteger(L, rep.polygons); lua_setfield(L, -2, "polygons");
  lua_pushinteger(L, rep.tiles); lua_setfield(L, -2, "tiles");
  lua_pushnumber(L, rep.seconds); lua_setfield(L, -2, "seconds");
  return 1;
}

static int l_use_local(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_nav_local_desc d;
  memset(&d, 0, sizeof d);
  if (lua_istable(L, 2)) {
    d.time_horizon = field_number(L, 2, "time_horizon", 0);
    d.obstacle_horizon = field_number(L, 2, "obstacle_horizon", 0);
  }
  adapt_error err;
  if (!adapt_world_use_local_navigation(w->world, &d, &err)) return luaL_error(L, "use_local_navigation: %s", err.message);
  return 0;
}

static adapt_nav *need_nav(lua_State *L, adapt_lua_world *w) {
  adapt_nav *n = adapt_world_nav(w->world);
  if (!n) luaL_error(L, "the world has no navigation (world:build_navmesh{} or world:use_local_navigation{} first)");
  return n;
}

static int l_navigation(lua_State *L) {
  adapt_nav *n = adapt_world_nav(adapt_lua_checkworld(L, 1)->world);
  if (n) lua_pushstring(L, adapt_nav_backend(n));
  else lua_pushnil(L);
  return 1;
}

static void push_point(lua_State *L, adapt_vec3 p) {
  lua_createtable(L, 3, 0);
  lua_pushnumber(L, p.x); lua_rawseti(L, -2, 1);
  lua_pushnumber(L, p.y); lua_rawseti(L, -2, 2);
  lua_pushnumber(L, p.z); lua_rawseti(L, -2, 3);
}

static int l_find_path(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_nav *n = need_nav(L, w);
  adapt_vec3 a = adapt_lua_checkvec3(L, 2, "find_path: from"), b = adapt_lua_checkvec3(L, 3, "find_path: to");
  adapt_vec3 pts[512];
  int count = 0;
  adapt_error err;
  if (!adapt_nav_find_path(n, a, b, pts, 512, &count, &err)) {
    luaL_pushfail(L);
    lua_pushstring(L, err.message);
    return 2;
  }
  lua_createtable(L, count, 0);
  for (int i = 0; i < count; i++) { push_point(L, pts[i]); lua_rawseti(L, -2, i + 1); }
  return 1;
}

static double world_u01(void *w) { return adapt_world_random(w); }

static int l_random_point(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_nav *n = need_nav(L, w);
  adapt_vec3 c = adapt_lua_checkvec3(L, 2, "random_point: center"), p;
  float r = (float)luaL_checknumber(L, 3);
  if (!adapt_nav_random_point(n, c, r, world_u01, w->world, &p)) { lua_pushnil(L); return 1; }
  adapt_lua_pushvec3(L, p);
  return 3;
}

static int l_add_obstacle(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_nav *n = need_nav(L, w);
  luaL_checktype(L, 2, LUA_TTABLE);
  adapt_error err;
  int id;
  if (lua_getfield(L, 2, "box") == LUA_TTABLE) {
    int t = lua_gettop(L);
    lua_rawgeti(L, t, 1);
    lua_rawgeti(L, t, 2);
    adapt_vec3 c = adapt_lua_checkvec3(L, t + 1, "add_obstacle: box center"), h = adapt_lua_checkvec3(L, t + 2, "add_obstacle: box half extents");
    lua_rawgeti(L, t, 3);
    float yaw = (float)luaL_optnumber(L, -1, 0);
    id = adapt_nav_add_box(n, c, h, yaw, &err);
  } else if (lua_getfield(L, 2, "cylinder") == LUA_TTABLE) {
    int t = lua_gettop(L);
    lua_rawgeti(L, t, 1);
    adapt_vec3 base = adapt_lua_checkvec3(L, t + 1, "add_obstacle: cylinder base");
    lua_rawgeti(L, t, 2);
    lua_rawgeti(L, t, 3);
    id = adapt_nav_add_cylinder(n, base, (float)luaL_checknumber(L, t + 2), (float)luaL_optnumber(L, t + 3, 2.0), &err);
  } else {
    return luaL_error(L, "add_obstacle: give {box = {center, half_extents, yaw}} or {cylinder = {base, radius, height}}");
  }
  if (id < 0) return luaL_error(L, "add_obstacle: %s", err.message);
  lua_pushinteger(L, id);
  return 1;
}

static int l_remove_obstacle(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  lua_pushboolean(L, adapt_nav_remove_obstacle(need_nav(L, w), (int)luaL_checkinteger(L, 2)));
  return 1;
}

/* ---- characters ------------------------------------------------------- */

static int l_go_to(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_character *c = adapt_lua_checkcharacter(L, 1, &w, &id);
  bool snap = true;
  float distance = 1.0f;
  if (lua_istable(L, 3)) {
    lua_getfield(L, 3, "snap");
    if (!lua_isnil(L, -1)) snap = lua_toboolean(L, -1);
    distance = field_number(L, 3, "distance", 1.0f);
    lua_pop(L, 1);
  }
  /* the Body layer's go_to: sitting and walking exclude each other */
  adapt_target target = {ADAPT_TARGET_POINT, {0, 0, 0}, 0};
  if (lua_isuserdata(L, 2)) {
    target.kind = ADAPT_TARGET_CHARACTER;
    adapt_lua_checkcharacter(L, 2, NULL, &target.character);
  } else {
    target.point = adapt_lua_checkvec3(L, 2, "go_to: the goal");
  }
  adapt_error err;
  bool ok = adapt_body_go_to(w->world, id, target, distance, snap, &err);
  if (!ok) {
    if (!adapt_world_nav(w->world)) return luaL_error(L, "go_to: %s", err.message);
    luaL_pushfail(L);
    lua_pushfstring(L, "'%s': %s", c->name, err.message);
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

static int l_stop_moving(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_character_stop_moving(w->world, id);
  return 0;
}

static int l_set_speed(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_error err;
  if (!adapt_character_set_speed(w->world, id, (float)luaL_checknumber(L, 2), &err)) return luaL_error(L, "%s", err.message);
  return 0;
}

static int l_nav_status(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  const char *reason;
  adapt_nav_status st = adapt_character_nav_status(w->world, id, &reason);
  lua_pushstring(L, adapt_nav_status_name(st));
  if (reason) lua_pushstring(L, reason);
  else lua_pushnil(L);
  return 2;
}

static int l_has_arrived(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  lua_pushboolean(L, adapt_character_nav_status(w->world, id, NULL) == ADAPT_NAV_ARRIVED);
  return 1;
}

static int l_face(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  if (lua_isnoneornil(L, 2)) adapt_character_face(w->world, id, ADAPT_FACE_MOVEMENT, adapt_v3(0, 0, 0), 0, 0);
  else if (lua_isnumber(L, 2)) adapt_character_face(w->world, id, ADAPT_FACE_FIXED, adapt_v3(0, 0, 0), 0, (float)lua_tonumber(L, 2));
  else if (lua_isuserdata(L, 2)) {
    adapt_character_id t;
    adapt_lua_checkcharacter(L, 2, NULL, &t);
    adapt_character_face(w->world, id, ADAPT_FACE_CHARACTER, adapt_v3(0, 0, 0), t, 0);
  } else adapt_character_face(w->world, id, ADAPT_FACE_POINT, adapt_lua_checkvec3(L, 2, "face: the point"), 0, 0);
  return 0;
}

/* c:set_velocity({x, y, z} | nil): drive the root directly (no navigation) */
static int l_set_velocity(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  if (lua_isnoneornil(L, 2)) adapt_character_drive(w->world, id, NULL);
  else {
    adapt_vec3 v = adapt_lua_checkvec3(L, 2, "set_velocity: the velocity");
    adapt_character_drive(w->world, id, &v);
  }
  return 0;
}

/* world:throw{ from = {x,y,z}, velocity = {x,y,z}, radius = 0.11, mass = 0.45 } -> id */
static int l_throw(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "from");
  lua_getfield(L, 2, "velocity");
  adapt_vec3 from = adapt_lua_checkvec3(L, -2, "throw: from"), vel = adapt_lua_checkvec3(L, -1, "throw: velocity");
  adapt_error err;
  int id = adapt_world_throw(w->world, from, vel, field_number(L, 2, "radius", 0.11f), field_number(L, 2, "mass", 0.45f), &err);
  if (id < 0) return luaL_error(L, "%s", err.message);
  lua_pushinteger(L, id);
  return 1;
}

/* world:place{ at = {x,y,z}, radius = 0.1, mass = 0.5 } -> prop (stays until removed) */
static int l_place(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "at");
  adapt_vec3 at = adapt_lua_checkvec3(L, -1, "place: at");
  adapt_error err;
  int id = adapt_world_place(w->world, at, field_number(L, 2, "radius", 0.1f), field_number(L, 2, "mass", 0.5f), &err);
  if (id < 0) return luaL_error(L, "%s", err.message);
  lua_pushinteger(L, id);
  return 1;
}

/* world:prop(id) -> x, y, z, holder name (or nil); nil when there is no such prop */
static int l_prop(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  const adapt_prop *p = adapt_world_prop(w->world, (int)luaL_checkinteger(L, 2));
  if (!p) { lua_pushnil(L); return 1; }
  adapt_lua_pushvec3(L, p->position);
  const adapt_character *h = p->holder ? adapt_world_character_const(w->world, p->holder) : NULL;
  if (h) lua_pushstring(L, h->name); else lua_pushnil(L);
  return 4;
}

static const luaL_Reg world_nav[] = {
  {"build_navmesh", l_build_navmesh}, {"use_local_navigation", l_use_local}, {"navigation", l_navigation},
  {"find_path", l_find_path}, {"random_point", l_random_point}, {"add_obstacle", l_add_obstacle},
  {"remove_obstacle", l_remove_obstacle}, {"throw", l_throw}, {"place", l_place}, {"prop", l_prop}, {NULL, NULL},
};

static const luaL_Reg character_nav[] = {
  {"go_to", l_go_to}, {"stop_moving", l_stop_moving}, {"set_speed", l_set_speed}, {"nav_status", l_nav_status},
  {"has_arrived", l_has_arrived}, {"face", l_face}, {"set_velocity", l_set_velocity}, {NULL, NULL},
};

void adapt_lua_open_nav(lua_State *L) {
  /* add to the World methods (__index table) */
  luaL_getmetatable(L, ADAPT_WORLD_MT);
  lua_getfield(L, -1, "__index");
  luaL_setfuncs(L, world_nav, 0);
  lua_pop(L, 2);
  /* and to the Character methods (upvalue 1 of its __index function) */
  luaL_getmetatable(L, ADAPT_CHARACTER_MT);
  lua_getfield(L, -1, "__index");
  lua_getupvalue(L, -1, 1);
  luaL_setfuncs(L, character_nav, 0);
  lua_pop(L, 3);
}
