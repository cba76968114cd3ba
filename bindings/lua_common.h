/*
** lua_common.h -- what the binding files share (private to bindings/): the
** two metatables, argument helpers, and the one error rule.
**
** The error rule at the Lua boundary (README "Errors"):
**   - misuse raises: a wrong type, a missing required argument, a number
**     that is not finite or out of its range, a despawned character, a
**     closed world. The helpers below (adapt_lua_check*) raise.
**   - an expected failure returns nil, message: whatever the runtime
**     refuses with an adapt_error (an unknown clip, joint, node or weight, a
**     missing asset, no path, a seat taken, nothing held). Return
**     adapt_lua_fail(L, &err) for those; never luaL_error.
*/
#ifndef ADAPT_LUA_COMMON_H
#define ADAPT_LUA_COMMON_H

#include <lauxlib.h>
#include <lua.h>

#include "adapt_lua.h"
#include "world/adapt_body.h"

#define ADAPT_WORLD_MT "adapt.World"
#define ADAPT_CHARACTER_MT "adapt.Character"

typedef struct lua_character {
  adapt_character_id id;
} lua_character;

/* World uservalues: 1 id -> Character, 2 on_step callbacks, 3 event
** handlers (id -> {event -> {fn...}}), 4 Lua node types (kept alive). */
#define ADAPT_WORLD_UV_CHARACTERS 1
#define ADAPT_WORLD_UV_ON_STEP 2
#define ADAPT_WORLD_UV_HANDLERS 3
#define ADAPT_WORLD_UV_FILTERS 4
#define ADAPT_WORLD_UV_COUNT 4

/* ---- the error rule ---- */
/* Pushes nil and err's message (prefixed by what, when not NULL) and returns
** 2; a missing or malformed asset also marks ADAPT_LUA_ASSET_ERROR_KEY so a
** host can exit with status 2 if the script then stops on it. */
int adapt_lua_fail(lua_State *L, const adapt_error *err, const char *what);
/* The same for a message of the binding's own. */
int adapt_lua_failf(lua_State *L, const char *fmt, ...);
/* Pushes true and returns 1 (what commands return on success). */
int adapt_lua_ok(lua_State *L);

/* ---- arguments (all raise on misuse) ---- */
/* A vector at idx: a table {x, y, z} of finite numbers (missing entries are 0). */
adapt_vec3 adapt_lua_checkvec3(lua_State *L, int idx, const char *what);
void adapt_lua_pushvec3(lua_State *L, adapt_vec3 v);   /* three numbers */
void adapt_lua_pushpoint(lua_State *L, adapt_vec3 v);  /* one table {x, y, z} */
/* A finite number at idx (or fallback when none or nil). */
float adapt_lua_optfinite(lua_State *L, int idx, float fallback);
/* t[k] as a finite number, or fallback when absent. */
float adapt_lua_field_number(lua_State *L, int t, const char *k, float fallback);
/* nil/none: no target; a Character; else a point. */
adapt_target adapt_lua_checktarget(lua_State *L, int idx, const char *what);

adapt_lua_world *adapt_lua_checkworld(lua_State *L, int idx);
/* Checks a Character and returns it; raises for a removed one or a closed world. */
adapt_character *adapt_lua_checkcharacter(lua_State *L, int idx, adapt_lua_world **world, adapt_character_id *id);
/* Pushes the Character userdata for id (the same object every time). */
void adapt_lua_pushcharacter(lua_State *L, int world_idx, adapt_character_id id);

/* The host (adapt_lua_set_host), or NULL. */
adapt_lua_host *adapt_lua_get_host(lua_State *L);
/* Delivers queued choreographer events to handlers registered with c:on. */
void adapt_lua_dispatch_events(lua_State *L, int world_idx);

#endif
