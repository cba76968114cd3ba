/*
** bench_behavior.c -- `adapt bench behavior`: runs tools/adapt/bench_behavior.lua
** in a fresh Lua state with the adapt module (built in) on its path.
*/
#include <stdio.h>

#include <lauxlib.h>
#include <lualib.h>

#include "adapt_lua.h"
#include "bench.h"

#ifndef ADAPT_LUA_DIR
#define ADAPT_LUA_DIR "lua"
#endif
#ifndef ADAPT_SOURCE_DIR
#define ADAPT_SOURCE_DIR "."
#endif

int bench_behavior(int argc, char **argv) {
  (void)argc; (void)argv;
  lua_State *L = luaL_newstate();
  luaL_openlibs(L);
  lua_getglobal(L, "package");
  lua_pushfstring(L, "%s/?.lua;%s/?/init.lua;%s/?.lua", ADAPT_LUA_DIR, ADAPT_LUA_DIR, ADAPT_SOURCE_DIR);
  lua_setfield(L, -2, "path");
  lua_pop(L, 1);
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
  lua_pushcfunction(L, luaopen_adapt_core);
  lua_setfield(L, -2, "adapt.core");
  lua_pop(L, 1);
  int status = luaL_dofile(L, ADAPT_SOURCE_DIR "/tools/adapt/bench_behavior.lua");
  if (status != LUA_OK) fprintf(stderr, "bench behavior: %s\n", lua_tostring(L, -1));
  lua_close(L);
  return status == LUA_OK ? 0 : 1;
}
