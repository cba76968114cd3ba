/*
** lua_character.c -- the Character type: a handle into a World.
**
**   c.name, c.world
**   c:play(clip [, {loop = true, speed = 1}]), c:stop()
**   c:position() -> x, y, z        c:set_position({x, y, z})
**   c:heading() -> radians         c:set_heading(radians)
**   c:velocity() -> x, y, z
**   c:joint_position(name) -> x, y, z   (world space, current frame)
**   c:joints() -> {names}          c:clips() -> {names}
**   c:clip_duration(name) -> seconds
**   c:exists() -> boolean          (false once despawned)
*/
#include <math.h>
#include <string.h>

#include "lua_common.h"

adapt_character *adapt_lua_checkcharacter(lua_State *L, int idx, adapt_lua_world **world, adapt_character_id *id) {
  lua_character *h = luaL_checkudata(L, idx, ADAPT_CHARACTER_MT);
  lua_getiuservalue(L, idx, 1);
  adapt_lua_world *w = luaL_testudata(L, -1, ADAPT_WORLD_MT);
  lua_pop(L, 1);
  if (!w || !w->world) luaL_error(L, "the character's world has been closed");
  adapt_character *c = adapt_world_character(w->world, h->id);
  if (!c) luaL_error(L, "this character no longer exists (it was despawned)");
  if (world) *world = w;
  if (id) *id = h->id;
  return c;
}

void adapt_lua_pushcharacter(lua_State *L, int world_idx, adapt_character_id id) {
  world_idx = lua_absindex(L, world_idx);
  lua_getiuservalue(L, world_idx, 1);
  if (lua_rawgeti(L, -1, (lua_Integer)id) != LUA_TNIL) { lua_remove(L, -2); return; }
  lua_pop(L, 1);
  lua_character *h = lua_newuserdatauv(L, sizeof *h, 1);
  h->id = id;
  luaL_setmetatable(L, ADAPT_CHARACTER_MT);
  lua_pushvalue(L, world_idx);
  lua_setiuservalue(L, -2, 1);
  lua_pushvalue(L, -1);
  lua_rawseti(L, -3, (lua_Integer)id);
  lua_remove(L, -2);
}

static int l_play(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  const char *clip = luaL_checkstring(L, 2);
  bool loop = true;
  float speed = 1.0f;
  if (lua_istable(L, 3)) {
    lua_getfield(L, 3, "loop");
    if (!lua_isnil(L, -1)) loop = lua_toboolean(L, -1);
    lua_getfield(L, 3, "speed");
    speed = (float)luaL_optnumber(L, -1, 1.0);
    lua_pop(L, 2);
  } else if (!lua_isnoneornil(L, 3)) {
    return luaL_argerror(L, 3, "expected a table {loop=, speed=}");
  }
  adapt_error err;
  if (!adapt_character_play(w->world, id, clip, loop, speed, &err)) return luaL_error(L, "%s", err.message);
  return 0;
}

static int l_stop(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_character_play(w->world, id, NULL, false, 1.0f, NULL);
  return 0;
}

static int l_position(lua_State *L) {
  adapt_lua_pushvec3(L, adapt_lua_checkcharacter(L, 1, NULL, NULL)->position);
  return 3;
}

static int l_set_position(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  c->position = adapt_lua_checkvec3(L, 2, "set_position: position");
  return 0;
}

static int l_heading(lua_State *L) {
  lua_pushnumber(L, adapt_lua_checkcharacter(L, 1, NULL, NULL)->heading);
  return 1;
}

static int l_set_heading(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  double h = luaL_checknumber(L, 2);
  luaL_argcheck(L, isfinite(h), 2, "heading must be finite");
  c->heading = (float)h;
  return 0;
}

static int l_velocity(lua_State *L) {
  adapt_lua_pushvec3(L, adapt_lua_checkcharacter(L, 1, NULL, NULL)->velocity);
  return 3;
}

static int l_joint_position(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_character *c = adapt_lua_checkcharacter(L, 1, &w, &id);
  const char *name = luaL_checkstring(L, 2);
  int j = adapt_skeleton_find(c->model->skeleton, name);
  if (j < 0) return luaL_error(L, "joint_position: '%s' has no joint named '%s'", c->name, name);
  adapt_vec3 p;
  adapt_character_joint_world(w->world, id, j, &p);
  adapt_lua_pushvec3(L, p);
  return 3;
}

static int l_joints(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const adapt_skeleton *s = c->model->skeleton;
  lua_createtable(L, s->joint_count, 0);
  for (int j = 0; j < s->joint_count; j++) { lua_pushstring(L, s->names[j]); lua_rawseti(L, -2, j + 1); }
  return 1;
}

static int l_clips(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  lua_createtable(L, c->model->clip_count, 0);
  for (int i = 0; i < c->model->clip_count; i++) { lua_pushstring(L, c->model->clips[i]->name); lua_rawseti(L, -2, i + 1); }
  return 1;
}

static int l_clip_duration(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const char *name = luaL_checkstring(L, 2);
  const adapt_clip *clip = adapt_model_find_clip(c->model, name);
  if (!clip) return luaL_error(L, "clip_duration: '%s' has no clip named '%s'", c->name, name);
  lua_pushnumber(L, clip->duration);
  return 1;
}

static int l_exists(lua_State *L) {
  lua_character *h = luaL_checkudata(L, 1, ADAPT_CHARACTER_MT);
  lua_getiuservalue(L, 1, 1);
  adapt_lua_world *w = luaL_testudata(L, -1, ADAPT_WORLD_MT);
  lua_pushboolean(L, w && w->world && adapt_world_character(w->world, h->id) != NULL);
  return 1;
}

static const luaL_Reg methods[] = {
  {"play", l_play}, {"stop", l_stop}, {"position", l_position}, {"set_position", l_set_position},
  {"heading", l_heading}, {"set_heading", l_set_heading}, {"velocity", l_velocity},
  {"joint_position", l_joint_position}, {"joints", l_joints}, {"clips", l_clips},
  {"clip_duration", l_clip_duration}, {"exists", l_exists}, {NULL, NULL},
};

/* __index(c, key): fields first, then methods (upvalue 1). */
static int l_index(lua_State *L) {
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
  lua_rawget(L, lua_upvalueindex(1));
  return 1;
}

static int l_tostring(lua_State *L) {
  lua_character *h = luaL_checkudata(L, 1, ADAPT_CHARACTER_MT);
  lua_getiuservalue(L, 1, 1);
  adapt_lua_world *w = luaL_testudata(L, -1, ADAPT_WORLD_MT);
  adapt_character *c = w && w->world ? adapt_world_character(w->world, h->id) : NULL;
  if (c) lua_pushfstring(L, "Character '%s'", c->name);
  else lua_pushliteral(L, "Character (despawned)");
  return 1;
}

void adapt_lua_open_character(lua_State *L) {
  if (luaL_newmetatable(L, ADAPT_CHARACTER_MT)) {
    luaL_newlib(L, methods);
    lua_pushcclosure(L, l_index, 1);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, l_tostring);
    lua_setfield(L, -2, "__tostring");
  }
  lua_pop(L, 1);
}
