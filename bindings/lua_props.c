/*
** lua_props.c -- props (world/adapt_props.h) from Lua. A prop is an integer
** handle with a generation counter: once removed (or expired) it stays
** invalid even when its slot is reused.
**
**   world:throw{ from = {x,y,z}, velocity = {x,y,z}, radius = 0.11, mass = 0.45 } -> prop | nil, message
**   world:place{ at = {x,y,z}, radius = 0.1, mass = 0.5 } -> prop | nil, message   (stays until removed)
**   world:prop(prop) -> x, y, z, holder name (or nil) | nil when there is no such prop
**   world:remove_prop(prop) -> true | nil, message
** (holding: c:attach, c:hand_to, c:drop, c:held in lua_body.c)
*/
#include <math.h>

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

int l_props_throw(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "from");
  lua_getfield(L, 2, "velocity");
  adapt_vec3 from = adapt_lua_checkvec3(L, -2, "throw: from"), vel = adapt_lua_checkvec3(L, -1, "throw: velocity");
  float radius = check_positive(L, "radius", 0.11f), mass = check_positive(L, "mass", 0.45f);
  adapt_error err;
  return push_prop(L, adapt_world_throw(w->world, from, vel, radius, mass, &err), &err);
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
