/*
** lua_character.c -- the Character type (world/adapt_character.h): a handle
** into a World (adapt_character_id with a generation counter, and the World
** as its uservalue), so no pointer crosses the boundary and a handle to a
** despawned character raises. Fields c.name and c.world; the root, joints
** and clips. The method table is in lua_adapt.c.
*/
#include <math.h>
#include <string.h>

#include "core/adapt_analysis.h"
#include "lua_api.h"

/* __index(c, key): the fields, then the methods (upvalue 1). */
int l_char_index(lua_State *L) {
  const char *key = lua_tostring(L, 2);
  if (key && strcmp(key, "name") == 0) {
    lua_pushstring(L, adapt_lua_checkcharacter(L, 1, NULL, NULL)->name);
    return 1;
  }
  if (key && strcmp(key, "world") == 0) {
    lua_getiuservalue(L, 1, 1);
    return 1;
  }
  lua_pushvalue(L, 2);
  if (lua_rawget(L, lua_upvalueindex(1)) == LUA_TNIL) /* a misspelt method is misuse, not a nil to trip over later */
    return luaL_error(L, "a Character has no field or method '%s' (fields: name, world)", key ? key : luaL_typename(L, 2));
  return 1;
}

int l_char_tostring(lua_State *L) {
  lua_character *h = luaL_checkudata(L, 1, ADAPT_CHARACTER_MT);
  lua_getiuservalue(L, 1, 1);
  adapt_lua_world *w = luaL_testudata(L, -1, ADAPT_WORLD_MT);
  adapt_character *c = w && w->world ? adapt_world_character(w->world, h->id) : NULL;
  if (c) lua_pushfstring(L, "Character '%s'", c->name);
  else lua_pushliteral(L, "Character (despawned)");
  return 1;
}

int l_char_position(lua_State *L) {
  adapt_lua_pushvec3(L, adapt_lua_checkcharacter(L, 1, NULL, NULL)->position);
  return 3;
}

int l_char_set_position(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_character_place(w->world, id, adapt_lua_checkvec3(L, 2, "set_position: position"));
  return 0;
}

int l_char_heading(lua_State *L) {
  lua_pushnumber(L, adapt_lua_checkcharacter(L, 1, NULL, NULL)->heading);
  return 1;
}

int l_char_set_heading(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  double h = luaL_checknumber(L, 2);
  luaL_argcheck(L, isfinite(h), 2, "heading must be finite");
  adapt_character_set_heading(w->world, id, (float)h);
  return 0;
}

int l_char_velocity(lua_State *L) {
  adapt_lua_pushvec3(L, adapt_lua_checkcharacter(L, 1, NULL, NULL)->velocity);
  return 3;
}

/* c:set_velocity({x, y, z} | nil): drive the root directly (no navigation) */
int l_char_set_velocity(lua_State *L) {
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

/* c:joint_position(name) -> x, y, z (world, this frame) | nil, message */
int l_char_joint_position(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_character *c = adapt_lua_checkcharacter(L, 1, &w, &id);
  const char *name = luaL_checkstring(L, 2);
  int j = adapt_skeleton_find(c->model->skeleton, name);
  if (j < 0) return adapt_lua_failf(L, "joint_position: '%s' has no joint named '%s'", c->name, name);
  adapt_vec3 p;
  adapt_character_joint_world(w->world, id, j, &p);
  adapt_lua_pushvec3(L, p);
  return 3;
}

int l_char_joints(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const adapt_skeleton *s = c->model->skeleton;
  lua_createtable(L, s->joint_count, 0);
  for (int j = 0; j < s->joint_count; j++) { lua_pushstring(L, s->names[j]); lua_rawseti(L, -2, j + 1); }
  return 1;
}

int l_char_clips(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  lua_createtable(L, c->model->clip_count, 0);
  for (int i = 0; i < c->model->clip_count; i++) { lua_pushstring(L, c->model->clips[i]->name); lua_rawseti(L, -2, i + 1); }
  return 1;
}

/* c:clip_duration(name) -> seconds | nil, message */
int l_char_clip_duration(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const char *name = luaL_checkstring(L, 2);
  const adapt_clip *clip = adapt_model_find_clip(c->model, name);
  if (!clip) return adapt_lua_failf(L, "clip_duration: '%s' has no clip named '%s'", c->name, name);
  lua_pushnumber(L, clip->duration);
  return 1;
}

/* c:clip_speed(name) -> metres per second its analysis gives the clip's
** travel (a gait's speed: "walk", "jog", "run"), or nil and a message */
int l_char_clip_speed(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const char *name = luaL_checkstring(L, 2);
  int k = adapt_model_find_clip_index(c->model, name);
  if (k < 0 || !c->model->analysis) return adapt_lua_failf(L, "clip_speed: '%s' has no clip named '%s'", c->name, name);
  lua_pushnumber(L, c->model->analysis[k].speed);
  return 1;
}

/* c:clip_syncs(name) -> { start =, ready =, strokeStart =, stroke =, strokeEnd =,
** relax =, end = } seconds into the clip (core/adapt_analysis.h: the gesture
** phases), or nil and a message for an unknown clip */
int l_char_clip_syncs(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const char *name = luaL_checkstring(L, 2);
  const adapt_clip *clip = adapt_model_find_clip(c->model, name);
  if (!clip) return adapt_lua_failf(L, "clip_syncs: '%s' has no clip named '%s'", c->name, name);
  static const char *const NAMES[7] = {"start", "ready", "strokeStart", "stroke", "strokeEnd", "relax", "end"};
  float t[7];
  adapt_clip_gesture_syncs(clip, c->model->skeleton, t);
  lua_createtable(L, 0, 7);
  for (int i = 0; i < 7; i++) { lua_pushnumber(L, t[i]); lua_setfield(L, -2, NAMES[i]); }
  return 1;
}

/* c:exists() -> false once despawned (never raises) */
int l_char_exists(lua_State *L) {
  lua_character *h = luaL_checkudata(L, 1, ADAPT_CHARACTER_MT);
  lua_getiuservalue(L, 1, 1);
  adapt_lua_world *w = luaL_testudata(L, -1, ADAPT_WORLD_MT);
  lua_pushboolean(L, w && w->world && adapt_world_character(w->world, h->id) != NULL);
  return 1;
}

/* c:clock(): its world's simulation time (seconds), for leaves that time out */
int l_char_clock(lua_State *L) {
  adapt_lua_world *w;
  adapt_lua_checkcharacter(L, 1, &w, NULL);
  lua_pushnumber(L, adapt_world_time(w->world));
  return 1;
}
