/*
** lua_common.h -- helpers shared by the binding files (private).
*/
#ifndef ADAPT_LUA_COMMON_H
#define ADAPT_LUA_COMMON_H

#include <lauxlib.h>
#include <lua.h>

#include "adapt_lua.h"

#define ADAPT_WORLD_MT "adapt.World"
#define ADAPT_CHARACTER_MT "adapt.Character"

typedef struct lua_character {
  adapt_character_id id;
} lua_character;

/* Reads a vec3 at idx: a table {x, y, z} (missing entries are 0) or, when
** allow_numbers, three numbers starting at idx (*consumed says how many). */
adapt_vec3 adapt_lua_checkvec3(lua_State *L, int idx, const char *what);
void adapt_lua_pushvec3(lua_State *L, adapt_vec3 v); /* three numbers */

adapt_lua_world *adapt_lua_checkworld(lua_State *L, int idx);
/* Checks a Character and returns its world; raises for a removed one. */
adapt_character *adapt_lua_checkcharacter(lua_State *L, int idx, adapt_lua_world **world, adapt_character_id *id);
/* Pushes the Character userdata for id (the same object every time). */
void adapt_lua_pushcharacter(lua_State *L, int world_idx, adapt_character_id id);

void adapt_lua_open_character(lua_State *L);

/* World uservalues: 1 id -> Character, 2 on_step callbacks, 3 event
** handlers (id -> {event -> {fn...}}), 4 Lua filter types (kept alive). */
#define ADAPT_WORLD_UV_CHARACTERS 1
#define ADAPT_WORLD_UV_ON_STEP 2
#define ADAPT_WORLD_UV_HANDLERS 3
#define ADAPT_WORLD_UV_FILTERS 4
#define ADAPT_WORLD_UV_COUNT 4

/* Delivers queued choreographer events to handlers registered with c:on. */
void adapt_lua_dispatch_events(lua_State *L, int world_idx);
/* Adds the navigation methods to World and Character. */
void adapt_lua_open_nav(lua_State *L);
void adapt_lua_open_body(lua_State *L); /* the Body layer: reach_for, gaze_at, walk_to, gesture, ... */
/* world:register_filter(name, fn), world:register_choreographer(name, {kind=}, fn) */
int adapt_lua_register_filter(lua_State *L);
int adapt_lua_register_choreographer(lua_State *L);

#endif
