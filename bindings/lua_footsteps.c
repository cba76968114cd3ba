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
