/*
** adapt_lua.h -- the Lua side of the runtime: the C module `adapt.core` and
** the hooks a host program (the `adapt` CLI) uses to drive it.
**
** Lua sees worlds and characters as userdata: a World owns its adapt_world; a
** Character is a handle (adapt_character_id with a generation counter) plus a
** reference to its World, so no raw pointer crosses the boundary and a handle
** to a removed character is rejected with a clear error. Props and obstacles
** are integer handles with generation counters.
**
** One error rule (lua_common.h, README "Errors"): misuse raises; an expected
** failure returns nil, message.
*/
#ifndef ADAPT_LUA_H
#define ADAPT_LUA_H

#include <lua.h>
#include <stdbool.h>

#include "world/adapt_camera.h"
#include "world/adapt_world.h"

int luaopen_adapt_core(lua_State *L);

/* Registry field set to true when a call returned nil, message for a missing
** or malformed asset (so the CLI can exit with status 2 rather than 1 when
** the script then stops on that failure). */
#define ADAPT_LUA_ASSET_ERROR_KEY "adapt.asset_error"

/* State the binding keeps per World that a host may read. */
typedef struct adapt_lua_world {
  adapt_world *world;        /* NULL once closed */
  bool has_camera;           /* set by world:camera{} */
  adapt_camera camera;
  bool skeletons;            /* world:show{skeletons=true} */
  bool contributions;        /* world:show{contributions=true}: joint colours by choreographer */
  bool navigation;           /* world:show{navigation=true}: navmesh, agents, velocities */
  lua_State *running;        /* the thread stepping the world (for Lua filters) */
} adapt_lua_world;

/*
** The host. after_step runs after every step that world:run takes (and after
** world:step); returning false stops the current run (window closed, frame
** budget reached). seed_override >= 0 replaces the seed of new worlds.
*/
typedef struct adapt_lua_host {
  bool (*after_step)(void *ud, lua_State *L, adapt_lua_world *world);
  void *ud;
  long long seed_override;
  int threads_override;      /* > 0: the thread count of new worlds */
  bool stopped;              /* set by the host: later runs return at once */
} adapt_lua_host;

/* Installs host (not owned; must outlive L's use of it). */
void adapt_lua_set_host(lua_State *L, adapt_lua_host *host);
/* Pushes the most recently created World that is still open and returns it;
** pushes nothing and returns NULL when there is none. */
adapt_lua_world *adapt_lua_push_current_world(lua_State *L);
/* Steps the World at world_index once, running its on_step callbacks and the
** host hook. Returns false when the host asked to stop. Raises on a callback
** error. */
bool adapt_lua_world_step(lua_State *L, int world_index);

/*
** Protected call with a traceback message handler (lua.c's docall): calls
** the function below nargs arguments; on error leaves the message with
** traceback on the stack and returns the status.
*/
int adapt_lua_pcall(lua_State *L, int nargs, int nresults);
/* A call into Lua from the runtime (an on_step callback, an event handler, a
** Lua choreographer or filter, a console line), under the instruction
** budget (an instruction-count hook, as Redis bounds its scripts): past it,
** "budget exceeded in WHAT" is raised in that call. Nested guarded calls
** share the outer one's budget. Returns the lua_pcall status (the message,
** with its traceback, on the stack). */
#define ADAPT_LUA_DEFAULT_BUDGET 50000000LL
int adapt_lua_guarded(lua_State *L, int nargs, int nresults, const char *what);
/* Instructions each guarded call may take (<= 0: no budget). */
void adapt_lua_set_budget(lua_State *L, long long instructions);
long long adapt_lua_budget(lua_State *L);
/* After a guarded call: true when it succeeded; else the error on the stack
** is contained -- printed in full the first time WHAT fails, then counted --
** and popped, and false is returned. */
bool adapt_lua_contain(lua_State *L, int status, const char *what);
/* Pushes the last contained errors: { {what =, message =}, ... }, oldest first. */
int adapt_lua_push_contained(lua_State *L);

#endif
