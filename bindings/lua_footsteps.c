/*
** lua_footsteps.c -- footsteps on Character objects (world/adapt_body.h's
** follow_footsteps, core/adapt_footstep.h's limits, nav/adapt_footplan.h's
** planner).
**
** A footprint is a table {x, z, heading, foot = "l" | "r"} (positional x, z,
** heading, or the fields x =, z =, heading =; heading in radians, 0 along
** +Z), with optional y = (else the ground there) and duration = (seconds the
** step onto it takes; else the gait's own). Footprints handed back carry
** both forms, so a plan can be edited and given back.
**
**   c:follow_footsteps{ fp, fp, ... } -> true | nil, "footstep 3: ..."
**   c:follow_footsteps(nil)            ends the walk after the step under way
**   c:feet() -> { left footprint, right footprint }: where they stand now
**   c:plan_footsteps(goal [, {surface = patches | "navmesh" | "ground", radius = 0.15}])
**       -> { footprints, expanded = placements searched } | nil, message   (patches: tables {at =, size =, heading =}
**       as world:add_block takes; their tops are where feet may stand)
**   c:gait_limits() -> { leg, hip_width, max_length, max_back, min_width,
**                        max_width, max_reach, max_turn_out, max_turn_in,
**                        max_rise, foot_front, foot_back, foot_half_width }
*/
#include <math.h>
#include <string.h>

#include "lua_api.h"

/* The number at t[key], else t[index], else fallback; a non-number raises. */
static float field_or_index(lua_State *L, int t, const char *key, int index, float fallback, int step) {
  lua_getfield(L, t, key);
  if (lua_isnil(L, -1)) { lua_pop(L, 1); lua_rawgeti(L, t, index); }
  float v = fallback;
  if (!lua_isnil(L, -1)) {
    if (!lua_isnumber(L, -1)) luaL_error(L, "footstep %d: '%s' must be a number", step, key);
    v = (float)lua_tonumber(L, -1);
  }
  lua_pop(L, 1);
  return v;
}

/* A footprint table at idx (footstep number `step`, for messages) into *p. */
void adapt_lua_checkfootprint(lua_State *L, int idx, int step, adapt_footprint *p) {
  idx = lua_absindex(L, idx);
  if (!lua_istable(L, idx)) luaL_error(L, "footstep %d: expected a table {x, z, heading, foot = \"l\" | \"r\"}", step);
  p->x = field_or_index(L, idx, "x", 1, NAN, step);
  p->z = field_or_index(L, idx, "z", 2, NAN, step);
  p->heading = field_or_index(L, idx, "heading", 3, NAN, step);
  p->y = field_or_index(L, idx, "y", 0, NAN, step);
  p->duration = field_or_index(L, idx, "duration", 0, NAN, step);
  if (!isfinite(p->x) || !isfinite(p->z) || !isfinite(p->heading))
    luaL_error(L, "footstep %d: x, z and heading must be finite numbers", step);
  lua_getfield(L, idx, "foot");
  const char *foot = lua_tostring(L, -1);
  if (!foot || (strcmp(foot, "l") && strcmp(foot, "r") && strcmp(foot, "left") && strcmp(foot, "right")))
    luaL_error(L, "footstep %d: foot must be \"l\" or \"r\"", step);
  p->foot = foot[0] == 'l' ? ADAPT_FOOT_LEFT : ADAPT_FOOT_RIGHT;
  lua_pop(L, 1);
}

void adapt_lua_pushfootprint(lua_State *L, const adapt_footprint *p) {
  lua_createtable(L, 3, 5);
  const float v[3] = {p->x, p->z, p->heading};
  for (int i = 0; i < 3; i++) { lua_pushnumber(L, v[i]); lua_rawseti(L, -2, i + 1); }
  lua_pushnumber(L, p->x); lua_setfield(L, -2, "x");
  lua_pushnumber(L, p->y); lua_setfield(L, -2, "y");
  lua_pushnumber(L, p->z); lua_setfield(L, -2, "z");
  lua_pushnumber(L, p->heading); lua_setfield(L, -2, "heading");
  lua_pushstring(L, p->foot == ADAPT_FOOT_LEFT ? "l" : "r"); lua_setfield(L, -2, "foot");
  if (p->duration > 0) { lua_pushnumber(L, p->duration); lua_setfield(L, -2, "duration"); }
}

int l_steps_follow(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_error err;
  if (lua_isnoneornil(L, 2)) {
    if (!adapt_body_follow_footsteps(w->world, id, NULL, 0, &err)) return adapt_lua_fail(L, &err, NULL);
    return adapt_lua_ok(L);
  }
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_Integer n = luaL_len(L, 2);
  if (n < 1 || n > 128) return luaL_argerror(L, 2, "give 1 to 128 footprints");
  adapt_footprint steps[128];
  for (int i = 0; i < (int)n; i++) {
    lua_rawgeti(L, 2, i + 1);
    adapt_lua_checkfootprint(L, -1, i + 1, &steps[i]);
    lua_pop(L, 1);
  }
  if (!adapt_body_follow_footsteps(w->world, id, steps, (int)n, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

int l_steps_feet(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_character *c = adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_footprint feet[2];
  if (!adapt_body_feet(w->world, id, feet)) return adapt_lua_failf(L, "feet: '%s' has no legs tagged foot.l and foot.r", c->name);
  lua_createtable(L, 2, 0);
  for (int k = 0; k < 2; k++) { adapt_lua_pushfootprint(L, &feet[k]); lua_rawseti(L, -2, k + 1); }
  return 1;
}

int l_steps_limits(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_character *c = adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_gait_limits g;
  if (!adapt_body_gait_limits(w->world, id, &g)) return adapt_lua_failf(L, "gait_limits: '%s' has no legs tagged foot.l and foot.r", c->name);
  const struct { const char *k; float v; } f[] = {
    {"leg", g.leg}, {"hip_width", g.hip_width}, {"max_length", g.max_length}, {"max_back", g.max_back}, {"min_width", g.min_width},
    {"max_width", g.max_width}, {"max_reach", g.max_reach}, {"max_turn_out", g.max_turn_out}, {"max_turn_in", g.max_turn_in},
    {"max_rise", g.max_rise}, {"foot_front", g.foot_front}, {"foot_back", g.foot_back}, {"foot_half_width", g.foot_half_width}};
  lua_createtable(L, 0, (int)(sizeof f / sizeof f[0]));
  for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) { lua_pushnumber(L, f[i].v); lua_setfield(L, -2, f[i].k); }
  return 1;
}

/* The surface option at idx (a table's field `surface`): a list of patches
** (tables {at = {x, y, z}, size = {x, y, z}, heading =}, as world:add_block
** takes: the top of each is walkable), "navmesh", "ground", or absent. The
** patches go to store[cap]. */
static void check_surface(lua_State *L, int idx, adapt_footstep_surface *s, adapt_foot_patch *store, int cap) {
  memset(s, 0, sizeof *s);
  if (lua_isnoneornil(L, idx)) return;
  luaL_checktype(L, idx, LUA_TTABLE);
  int t = lua_getfield(L, idx, "surface");
  int at = lua_gettop(L);
  if (t == LUA_TSTRING) {
    static const char *const KINDS[] = {"auto", "patches", "navmesh", "ground", NULL};
    s->kind = (adapt_surface_kind)luaL_checkoption(L, at, NULL, KINDS);
    if (s->kind == ADAPT_SURFACE_PATCHES) luaL_error(L, "plan_footsteps: give the patches themselves as surface");
  } else if (t == LUA_TTABLE) {
    s->kind = ADAPT_SURFACE_PATCHES;
    int n = (int)luaL_len(L, at);
    if (n > cap) luaL_error(L, "plan_footsteps: at most %d patches", cap);
    for (int i = 0; i < n; i++) {
      lua_rawgeti(L, at, i + 1);
      int p = lua_gettop(L);
      if (!lua_istable(L, p)) luaL_error(L, "plan_footsteps: patch %d must be a table {at =, size =, heading =}", i + 1);
      lua_getfield(L, p, "at");
      adapt_vec3 a = adapt_lua_checkvec3(L, lua_gettop(L), "plan_footsteps: a patch's 'at'");
      lua_getfield(L, p, "size");
      adapt_vec3 z = adapt_lua_checkvec3(L, lua_gettop(L), "plan_footsteps: a patch's 'size'");
      if (!(z.x > 0 && z.z > 0)) luaL_error(L, "plan_footsteps: patch %d needs a positive size", i + 1);
      store[i] = (adapt_foot_patch){a.x, a.z, 0.5f * z.x, 0.5f * z.z, adapt_lua_field_number(L, p, "heading", 0), a.y + z.y};
      lua_pop(L, 3);
    }
    s->patches = store;
    s->patch_count = n;
  } else if (t != LUA_TNIL) {
    luaL_error(L, "plan_footsteps: surface must be a list of patches, \"navmesh\" or \"ground\"");
  }
  lua_pop(L, 1);
}

/* Plans for c:plan_footsteps and c:go_to{footsteps = true}: into out[128]. */
static bool plan(lua_State *L, adapt_lua_world **w, adapt_character_id *id, adapt_footprint *out, adapt_footplan_result *res, adapt_error *err) {
  adapt_lua_checkcharacter(L, 1, w, id);
  adapt_vec3 goal = adapt_lua_checkvec3(L, 2, "plan_footsteps: the goal");
  adapt_foot_patch patches[512];
  adapt_footstep_surface surface;
  check_surface(L, 3, &surface, patches, 512);
  float radius = lua_istable(L, 3) ? adapt_lua_field_number(L, 3, "radius", 0.15f) : 0.15f;
  return adapt_body_plan_footsteps((*w)->world, *id, goal, radius, &surface, out, 128, res, err);
}

int adapt_lua_go_to_footsteps(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_footprint out[128];
  adapt_footplan_result res;
  adapt_error err;
  if (!plan(L, &w, &id, out, &res, &err)) return adapt_lua_fail(L, &err, NULL);
  if (res.count == 0) return adapt_lua_ok(L); /* there already */
  adapt_body_go_to(w->world, id, (adapt_target){ADAPT_TARGET_NONE, {0, 0, 0}, 0}, 0, false, &err); /* navigation stops */
  if (!adapt_body_follow_footsteps(w->world, id, out, res.count, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

/* c:plan_footsteps(goal [, {surface =, radius = 0.15}]) -> { footprints } | nil, message */
int l_steps_plan(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_footprint out[128];
  adapt_footplan_result res;
  adapt_error err;
  if (!plan(L, &w, &id, out, &res, &err)) return adapt_lua_fail(L, &err, NULL);
  lua_createtable(L, res.count, 1);
  for (int i = 0; i < res.count; i++) { adapt_lua_pushfootprint(L, &out[i]); lua_rawseti(L, -2, i + 1); }
  lua_pushinteger(L, res.expanded);
  lua_setfield(L, -2, "expanded");
  return 1;
}
