/*
** lua_nav.c -- navigation (nav/adapt_nav.h and the world's backend) from Lua.
**
**   world:build_navmesh{ obj = "file.obj", agent_radius=, agent_height=, agent_climb=,
**                        max_slope=, cell_size=, cell_height=, tile_size=, max_agents= }
**       -> {polygons=, tiles=, seconds=} | nil, message   (from the scene when no obj)
**   world:use_local_navigation{ time_horizon=, obstacle_horizon= } -> true | nil, message
**   world:navigation() -> "detour" | "local" | nil
**   world:mark_area{ name =, at = {x,y,z}, size = {w,h,d}, cost = 1 } -> true | nil, message
**   world:add_link{ from =, to =, kind = "jump", both_ways = false, radius = 0.6 } -> true | nil, message
**       (before build_navmesh; a character's own costs: c:set_nav{area_costs = {name = cost}})
**   world:find_path(from, to) -> {{x,y,z}, ...} | nil, message
**   world:random_point(center, radius) -> x, y, z | nil, message
**   world:add_obstacle{ box = {center, half_extents [, yaw]} }     -> id | nil, message
**   world:add_obstacle{ cylinder = {base, radius [, height = 2]} }  -> id | nil, message
**   world:remove_obstacle(id) -> true | nil, message   (ids carry a generation: a
**                                                       removed one stays invalid)
**   c:stop_moving()   c:set_speed(m_per_s) -> true | nil, message
**   c:nav_status() -> "idle" | "moving" | "arrived" | "failed", reason
**   c:has_arrived() -> boolean
**   c:set_nav{ radius=, height=, max_speed=, max_accel=, quality = "low" | "medium"
**              | "good" | "high", separation=, on_arrival = "stay" | "make_room"
**              | "remove" }
**       -> true | nil, message
**       (also world:spawn{ nav = {...} }: kept for the agent made later)
**   c:nav_settings() -> { radius=, height=, max_speed=, max_accel=, quality=, separation= }
** (c:go_to is the Body layer's, lua_body.c.)
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lua_api.h"

/* t[k] as a number in [lo, hi] (absent: 0, the backend's default). */
static float field_in(lua_State *L, int t, const char *k, float lo, float hi) {
  float v = adapt_lua_field_number(L, t, k, 0);
  if (v != 0 && (v < lo || v > hi)) luaL_error(L, "build_navmesh: %s must be between %g and %g (got %g)", k, (double)lo, (double)hi, (double)v);
  return v;
}

int l_nav_build_navmesh(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_nav_build_desc d;
  memset(&d, 0, sizeof d);
  const char *obj = NULL;
  if (lua_istable(L, 2)) {
    /* ranges a person-sized crowd needs; outside them Recast overflows or DetourCrowd asserts */
    d.agent_radius = field_in(L, 2, "agent_radius", 0.05f, 5);
    d.agent_height = field_in(L, 2, "agent_height", 0.1f, 10);
    d.agent_climb = field_in(L, 2, "agent_climb", 0.01f, 5);
    d.max_slope = field_in(L, 2, "max_slope", 1, 89);
    d.cell_size = field_in(L, 2, "cell_size", 0.01f, 5);
    d.cell_height = field_in(L, 2, "cell_height", 0.01f, 5);
    d.tile_size = (int)field_in(L, 2, "tile_size", 8, 240);
    d.max_agents = (int)field_in(L, 2, "max_agents", 1, 65535);
    lua_getfield(L, 2, "obj");
    obj = luaL_optstring(L, -1, NULL);
  } else if (!lua_isnoneornil(L, 2)) {
    return luaL_argerror(L, 2, "expected a table of build settings");
  }
  adapt_nav_build_report rep;
  adapt_error err;
  if (!adapt_world_build_navmesh(w->world, &d, obj, &rep, &err)) return adapt_lua_fail(L, &err, "build_navmesh");
  lua_createtable(L, 0, 4);
  lua_pushinteger(L, rep.polygons); lua_setfield(L, -2, "polygons");
  lua_pushinteger(L, rep.tiles); lua_setfield(L, -2, "tiles");
  lua_pushnumber(L, rep.seconds); lua_setfield(L, -2, "seconds");
  return 1;
}

int l_nav_use_local(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_nav_local_desc d;
  memset(&d, 0, sizeof d);
  if (lua_istable(L, 2)) {
    d.time_horizon = adapt_lua_field_number(L, 2, "time_horizon", 0);
    d.obstacle_horizon = adapt_lua_field_number(L, 2, "obstacle_horizon", 0);
  }
  adapt_error err;
  if (!adapt_world_use_local_navigation(w->world, &d, &err)) return adapt_lua_fail(L, &err, "use_local_navigation");
  return adapt_lua_ok(L);
}

static const char NO_NAV[] = "the world has no navigation (world:build_navmesh{} or world:use_local_navigation{} first)";

int l_nav_navigation(lua_State *L) {
  adapt_nav *n = adapt_world_nav(adapt_lua_checkworld(L, 1)->world);
  if (n) lua_pushstring(L, adapt_nav_backend(n));
  else lua_pushnil(L);
  return 1;
}

int l_nav_find_path(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_vec3 a = adapt_lua_checkvec3(L, 2, "find_path: from"), b = adapt_lua_checkvec3(L, 3, "find_path: to");
  adapt_nav *n = adapt_world_nav(w->world);
  if (!n) return adapt_lua_failf(L, "find_path: %s", NO_NAV);
  adapt_vec3 pts[512];
  int count = 0;
  adapt_error err;
  if (!adapt_nav_find_path(n, a, b, pts, 512, &count, &err)) return adapt_lua_fail(L, &err, NULL);
  lua_createtable(L, count, 0);
  for (int i = 0; i < count; i++) { adapt_lua_pushpoint(L, pts[i]); lua_rawseti(L, -2, i + 1); }
  return 1;
}

static double world_u01(void *w) { return adapt_world_random(w); }

int l_nav_random_point(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  adapt_vec3 c = adapt_lua_checkvec3(L, 2, "random_point: center"), p;
  double r = luaL_checknumber(L, 3);
  luaL_argcheck(L, r >= 0 && isfinite(r), 3, "radius must be a finite number >= 0");
  adapt_nav *n = adapt_world_nav(w->world);
  if (!n) return adapt_lua_failf(L, "random_point: %s", NO_NAV);
  if (!adapt_nav_random_point(n, c, (float)r, world_u01, w->world, &p)) return adapt_lua_failf(L, "random_point: no walkable point there");
  adapt_lua_pushvec3(L, p);
  return 3;
}

int l_nav_add_obstacle(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  bool box = lua_getfield(L, 2, "box") == LUA_TTABLE, cyl = !box && lua_getfield(L, 2, "cylinder") == LUA_TTABLE;
  if (!box && !cyl) return luaL_error(L, "add_obstacle: give {box = {center, half_extents, yaw}} or {cylinder = {base, radius, height}}");
  int t = lua_gettop(L);
  lua_rawgeti(L, t, 1);
  lua_rawgeti(L, t, 2);
  lua_rawgeti(L, t, 3);
  adapt_nav *n = adapt_world_nav(w->world);
  adapt_error err;
  adapt_obstacle_id id;
  if (box) {
    adapt_vec3 c = adapt_lua_checkvec3(L, t + 1, "add_obstacle: box center"), h = adapt_lua_checkvec3(L, t + 2, "add_obstacle: box half extents");
    float yaw = adapt_lua_optfinite(L, t + 3, 0);
    if (!n) return adapt_lua_failf(L, "add_obstacle: %s", NO_NAV);
    id = adapt_nav_add_box(n, c, h, yaw, &err);
  } else {
    adapt_vec3 base = adapt_lua_checkvec3(L, t + 1, "add_obstacle: cylinder base");
    double r = luaL_checknumber(L, t + 2);
    luaL_argcheck(L, r > 0 && isfinite(r), 2, "the cylinder's radius must be a finite number > 0");
    float h = adapt_lua_optfinite(L, t + 3, 2.0f);
    if (!n) return adapt_lua_failf(L, "add_obstacle: %s", NO_NAV);
    id = adapt_nav_add_cylinder(n, base, (float)r, h, &err);
  }
  if (!id) return adapt_lua_fail(L, &err, "add_obstacle");
  lua_pushinteger(L, (lua_Integer)id);
  return 1;
}

int l_nav_remove_obstacle(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  lua_Integer id = luaL_checkinteger(L, 2);
  adapt_nav *n = adapt_world_nav(w->world);
  if (!n) return adapt_lua_failf(L, "remove_obstacle: %s", NO_NAV);
  if (id <= 0 || id > UINT32_MAX || !adapt_nav_remove_obstacle(n, (adapt_obstacle_id)id))
    return adapt_lua_failf(L, "remove_obstacle: no obstacle %I (removed already?)", id);
  return adapt_lua_ok(L);
}

int l_nav_stop_moving(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_character_stop_moving(w->world, id);
  return 0;
}

int l_nav_set_speed(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  double v = luaL_checknumber(L, 2);
  luaL_argcheck(L, v > 0 && isfinite(v), 2, "speed must be a finite number > 0 (m/s)");
  adapt_error err;
  if (!adapt_character_set_speed(w->world, id, (float)v, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

static const char *const QUALITY[] = {"low", "medium", "good", "high", NULL};
/* The index of the string on top of the stack in names; misuse raises,
** naming the setting and the choices. */
static int option(lua_State *L, const char *key, const char *const names[]) {
  const char *v = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : NULL;
  for (int i = 0; v && names[i]; i++)
    if (!strcmp(v, names[i])) return i;
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  for (int i = 0; names[i]; i++) {
    luaL_addstring(&b, i == 0 ? "\"" : names[i + 1] ? "\", \"" : "\" or \"");
    luaL_addstring(&b, names[i]);
  }
  luaL_addstring(&b, "\"");
  luaL_pushresult(&b);
  return luaL_error(L, "set_nav: %s must be %s (not %s)", key, lua_tostring(L, -1), v ? v : luaL_typename(L, -2));
}

static const char *const ARRIVAL[] = {"stay", "make_room", "remove", NULL}; /* ADAPT_NAV_STAY, ADAPT_NAV_MAKE_ROOM, ADAPT_NAV_REMOVE */

/* The table at t as settings; misuse (an unknown key, a value out of range) raises. */
void adapt_lua_check_nav_settings(lua_State *L, int t, adapt_world *w, adapt_nav_agent_desc *d) {
  t = lua_absindex(L, t);
  luaL_checktype(L, t, LUA_TTABLE);
  memset(d, 0, sizeof *d);
  static const char *const keys[] = {"radius", "height", "max_speed", "max_accel", "quality", "separation", "on_arrival", "area_costs", NULL};
  lua_pushnil(L);
  while (lua_next(L, t)) {
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TSTRING) luaL_error(L, "set_nav: keys are names (radius, height, max_speed, max_accel, quality, separation)");
    bool known = false;
    for (int i = 0; keys[i]; i++) known = known || !strcmp(lua_tostring(L, -1), keys[i]);
    if (!known) luaL_error(L, "set_nav: no setting '%s' (radius, height, max_speed, max_accel, quality, separation, on_arrival, area_costs)", lua_tostring(L, -1));
  }
  const struct { const char *k; float *v, lo, hi; } f[] = {
    {"radius", &d->radius, 0.05f, 5}, {"height", &d->height, 0.2f, 10}, {"max_speed", &d->max_speed, 0.01f, 50}, {"max_accel", &d->max_accel, 0.1f, 200}};
  for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
    if (lua_getfield(L, t, f[i].k) != LUA_TNIL) {
      double v = lua_tonumber(L, -1);
      if (!lua_isnumber(L, -1) || !(v >= f[i].lo && v <= f[i].hi)) {
        char msg[96]; /* lua_pushfstring has no %g */
        snprintf(msg, sizeof msg, "set_nav: %s must be a number from %g to %g", f[i].k, (double)f[i].lo, (double)f[i].hi);
        luaL_error(L, "%s", msg);
      }
      *f[i].v = (float)v;
    }
    lua_pop(L, 1);
  }
  if (lua_getfield(L, t, "quality") != LUA_TNIL) d->quality = option(L, "quality", QUALITY) + 1;
  lua_pop(L, 1);
  if (lua_getfield(L, t, "on_arrival") != LUA_TNIL) d->on_arrival = option(L, "on_arrival", ARRIVAL) + 1;
  lua_pop(L, 1);
  if (lua_getfield(L, t, "area_costs") != LUA_TNIL) { /* { grass = 3, road = 0.5 }: this character's own costs */
    luaL_checktype(L, -1, LUA_TTABLE);
    int kinds[ADAPT_NAV_MAX_AREAS];
    float costs[ADAPT_NAV_MAX_AREAS];
    int n = 0;
    lua_pushnil(L);
    while (lua_next(L, -2)) {
      const char *name = lua_type(L, -2) == LUA_TSTRING ? lua_tostring(L, -2) : NULL;
      int kind = name ? adapt_world_area_kind(w, name) : 0;
      if (!kind) luaL_error(L, "set_nav: area_costs: no area named '%s' (world:mark_area{name = ...} first)", name ? name : "?");
      if (!lua_isnumber(L, -1)) luaL_error(L, "set_nav: area_costs.%s must be a number", name);
      if (n < ADAPT_NAV_MAX_AREAS) { kinds[n] = kind; costs[n++] = (float)lua_tonumber(L, -1); }
      lua_pop(L, 1);
    }
    adapt_error err;
    int f = adapt_world_cost_table(w, kinds, costs, n, &err);
    if (f < 0) luaL_error(L, "set_nav: %s", err.message);
    d->filter = f;
  }
  lua_pop(L, 1);
  if (lua_getfield(L, t, "separation") != LUA_TNIL) {
    double v = lua_tonumber(L, -1);
    if (!lua_isnumber(L, -1) || !(v >= 0 && v <= 20)) luaL_error(L, "set_nav: separation must be a number from 0 to 20");
    d->separation = (float)v;
    d->separation_set = true;
  }
  lua_pop(L, 1);
}

int l_nav_set_nav(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_nav_agent_desc d;
  adapt_lua_check_nav_settings(L, 2, w->world, &d);
  adapt_error err;
  if (!adapt_character_set_nav(w->world, id, &d, &err)) return adapt_lua_fail(L, &err, "set_nav");
  return adapt_lua_ok(L);
}

/* world:mark_area{ name =, at = {x, y, z}, size = {w, h, d}, cost = } -> true | nil, message */
int l_nav_mark_area(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "name");
  const char *name = luaL_checkstring(L, -1);
  lua_getfield(L, 2, "at");
  adapt_vec3 at = adapt_lua_checkvec3(L, lua_gettop(L), "mark_area: 'at'");
  lua_getfield(L, 2, "size");
  adapt_vec3 size = adapt_lua_checkvec3(L, lua_gettop(L), "mark_area: 'size'");
  float cost = adapt_lua_field_number(L, 2, "cost", 1);
  adapt_vec3 min = adapt_v3(at.x - size.x / 2, at.y - 1, at.z - size.z / 2);
  adapt_vec3 max = adapt_v3(at.x + size.x / 2, at.y + (size.y > 0 ? size.y : 2), at.z + size.z / 2);
  adapt_error err;
  if (!adapt_world_mark_area(w->world, name, min, max, cost, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

/* world:add_link{ from = {x,y,z}, to = {x,y,z}, kind = "jump", both_ways = false, radius = 0.6 } -> true | nil, message */
int l_nav_add_link(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  adapt_nav_link l;
  memset(&l, 0, sizeof l);
  lua_getfield(L, 2, "from");
  l.from = adapt_lua_checkvec3(L, lua_gettop(L), "add_link: 'from'");
  lua_getfield(L, 2, "to");
  l.to = adapt_lua_checkvec3(L, lua_gettop(L), "add_link: 'to'");
  static const char *const kinds[] = {"jump", NULL};
  lua_getfield(L, 2, "kind");
  l.kind = luaL_checkoption(L, -1, "jump", kinds) + 1; /* ADAPT_NAV_LINK_JUMP */
  lua_getfield(L, 2, "both_ways");
  l.both_ways = lua_toboolean(L, -1);
  l.radius = adapt_lua_field_number(L, 2, "radius", 0);
  adapt_error err;
  if (!adapt_world_add_link(w->world, &l, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

/* The settings nav_settings reads back, by name: push_setting pushes the
** k-th one and says true, or pushes nothing when it is unset. */
static const char *const SETTING_NAMES[] = {"radius", "height", "max_speed", "max_accel", "quality", "separation", "on_arrival"};
enum { SETTING_COUNT = (int)(sizeof SETTING_NAMES / sizeof SETTING_NAMES[0]) };
static bool push_setting(lua_State *L, const adapt_nav_agent_desc *d, int k) {
  const float sizes[4] = {d->radius, d->height, d->max_speed, d->max_accel};
  if (k < 4) { if (!(sizes[k] > 0)) return false; lua_pushnumber(L, sizes[k]); return true; }
  if (k == 4) { if (d->quality < 1 || d->quality > 4) return false; lua_pushstring(L, QUALITY[d->quality - 1]); return true; }
  if (k == 5) { if (!d->separation_set) return false; lua_pushnumber(L, d->separation); return true; }
  if (d->on_arrival < 1 || d->on_arrival > 3) return false;
  lua_pushstring(L, ARRIVAL[d->on_arrival - 1]);
  return true;
}

/* nav_settings() -> the table; nav_settings(key) -> that one setting or nil
** (no table: the Actor's go_to asks for on_arrival at every start). */
int l_nav_settings(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_nav_agent_desc d;
  adapt_character_nav_settings(w->world, id, &d);
  if (!lua_isnoneornil(L, 2)) {
    const char *key = luaL_checkstring(L, 2);
    for (int k = 0; k < SETTING_COUNT; k++)
      if (!strcmp(key, SETTING_NAMES[k])) {
        if (!push_setting(L, &d, k)) lua_pushnil(L);
        return 1;
      }
    return luaL_argerror(L, 2, "no such setting (radius, height, max_speed, max_accel, quality, separation, on_arrival)");
  }
  lua_createtable(L, 0, SETTING_COUNT);
  for (int k = 0; k < SETTING_COUNT; k++)
    if (push_setting(L, &d, k)) lua_setfield(L, -2, SETTING_NAMES[k]);
  return 1;
}

int l_nav_status(lua_State *L) {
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

int l_nav_has_arrived(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  lua_pushboolean(L, adapt_character_nav_status(w->world, id, NULL) == ADAPT_NAV_ARRIVED);
  return 1;
}
