/*
** lua_props.c -- props (world/adapt_props.h) from Lua. A prop is an integer
** handle with a generation counter: once removed (or expired) it stays
** invalid even when its slot is reused.
**
**   world:throw{ from = {x,y,z}, velocity = {x,y,z}, radius = 0.11, mass = 0.45, by = character } -> prop | nil, message
**   world:throw_at{ from =, target = character | point, speed = 8, by = } -> prop, velocity | nil, message
**   world:hits([since]) -> { {prop, character, thrower, time}, ... }, total
**   world:place{ at = {x,y,z}, radius = 0.1, mass = 0.5 } -> prop | nil, message   (stays until removed)
**   world:prop(prop) -> x, y, z, holder name (or nil) | nil when there is no such prop
**   world:remove_prop(prop) -> true | nil, message
** (holding: c:attach, c:hand_to, c:drop, c:held in lua_body.c)
*/
#include <math.h>
#include <stdint.h>

#include "lua_api.h"

static float check_positive(lua_State *L, const char *k, float fallback) {
  float v = adapt_lua_field_number(L, 2, k, fallback);
  if (!(v > 0)) luaL_error(L, "'%s' must be > 0", k);
  return v;
}

static int push_prop(lua_State *L, adapt_prop_id id, const adapt_error *err) {
  if (!id) return adapt_lua_fail(L, err, NULL);
  lua_pushinteger(L, (lua_Integer)id);
  return 1;
}

/* The thrower at spec.by: a Character, or nil. */
static adapt_character_id thrower_of(lua_State *L) {
  adapt_character_id id = 0;
  if (lua_getfield(L, 2, "by") != LUA_TNIL) adapt_lua_checkcharacter(L, lua_gettop(L), NULL, &id);
  lua_pop(L, 1);
  return id;
}

int l_props_throw(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "from");
  lua_getfield(L, 2, "velocity");
  adapt_vec3 from = adapt_lua_checkvec3(L, -2, "throw: from"), vel = adapt_lua_checkvec3(L, -1, "throw: velocity");
  float radius = check_positive(L, "radius", 0.11f), mass = check_positive(L, "mass", 0.45f);
  adapt_error err;
  return push_prop(L, adapt_world_throw_by(w->world, from, vel, radius, mass, thrower_of(L), &err), &err);
}

/* world:throw_at{ from =, target = character | point, speed = 8, by =, radius =, mass = }
** -> prop, velocity {x, y, z} | nil, message: the lower arc through the
** target (a character's chest, led by its velocity) */
int l_props_throw_at(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "from");
  adapt_vec3 from = adapt_lua_checkvec3(L, lua_gettop(L), "throw_at: from");
  lua_getfield(L, 2, "target");
  adapt_target t = adapt_lua_checktarget(L, lua_gettop(L), "throw_at: the target");
  lua_pop(L, 2);
  adapt_vec3 at = t.point, tv = adapt_v3(0, 0, 0);
  if (t.kind == ADAPT_TARGET_CHARACTER) {
    const adapt_character *c = adapt_world_character_const(w->world, t.character);
    if (!c) return adapt_lua_failf(L, "throw_at: the target character is gone");
    at = adapt_v3(c->position.x, c->position.y + 1.2f, c->position.z); /* the chest */
    tv = c->velocity;
  } else if (t.kind != ADAPT_TARGET_POINT) {
    return luaL_error(L, "throw_at: give a target");
  }
  float speed = check_positive(L, "speed", 8.0f), radius = check_positive(L, "radius", 0.11f), mass = check_positive(L, "mass", 0.45f);
  adapt_error err;
  adapt_vec3 v;
  adapt_prop_id id = adapt_world_throw_at(w->world, from, at, tv, speed, radius, mass, thrower_of(L), &v, &err);
  if (!id) return adapt_lua_fail(L, &err, NULL);
  lua_pushinteger(L, (lua_Integer)id);
  adapt_lua_pushpoint(L, v);
  return 2;
}

/* world:hits([since = 0]) -> { {prop =, character =, thrower =, time =}, ... }, total:
** the props that met characters after the first `since` (a total an earlier
** call gave), oldest first (the last 64 are kept) */
int l_props_hits(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  lua_Integer since = luaL_optinteger(L, 2, 0);
  adapt_hit hits[ADAPT_MAX_HITS];
  int n;
  int total = adapt_world_hits(w->world, since < 0 ? 0 : since > INT32_MAX ? INT32_MAX : (int)since, hits, ADAPT_MAX_HITS, &n);
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    lua_createtable(L, 0, 4);
    lua_pushinteger(L, (lua_Integer)hits[i].prop); lua_setfield(L, -2, "prop");
    adapt_lua_pushcharacter(L, 1, hits[i].character); lua_setfield(L, -2, "character");
    if (hits[i].thrower && adapt_world_character_const(w->world, hits[i].thrower)) {
      adapt_lua_pushcharacter(L, 1, hits[i].thrower);
      lua_setfield(L, -2, "thrower");
    }
    lua_pushnumber(L, hits[i].time); lua_setfield(L, -2, "time");
    lua_rawseti(L, -2, i + 1);
  }
  lua_pushinteger(L, total);
  return 2;
}

int l_props_place(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "at");
  adapt_vec3 at = adapt_lua_checkvec3(L, -1, "place: at");
  float radius = check_positive(L, "radius", 0.1f), mass = check_positive(L, "mass", 0.5f);
  adapt_error err;
  return push_prop(L, adapt_world_place(w->world, at, radius, mass, &err), &err);
}

static adapt_prop_id check_prop_id(lua_State *L, int idx) {
  lua_Integer id = luaL_checkinteger(L, idx);
  return id > 0 && id <= UINT32_MAX ? (adapt_prop_id)id : 0;
}

int l_props_prop(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  const adapt_prop *p = adapt_world_prop(w->world, check_prop_id(L, 2));
  if (!p) { lua_pushnil(L); return 1; }
  adapt_lua_pushvec3(L, p->position);
  const adapt_character *h = p->holder ? adapt_world_character_const(w->world, p->holder) : NULL;
  if (h) lua_pushstring(L, h->name); else lua_pushnil(L);
  return 4;
}

int l_props_remove(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  if (!adapt_world_remove_prop(w->world, check_prop_id(L, 2)))
    return adapt_lua_failf(L, "remove_prop: no prop %I (removed already?)", luaL_checkinteger(L, 2));
  return adapt_lua_ok(L);
}
