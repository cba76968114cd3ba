/*
** bench_lua.c -- benchmarks written in Lua (tools/adapt/bench_NAME.lua): each
** runs in a fresh Lua state with the adapt module (built in) on its path and
** the benchmark's own arguments in the global `arg` (arg[1], ...).
**   adapt bench behavior   behavior ticks of the wander tree
**   adapt bench fidelity   the full-fidelity sweep (every choreographer,
**                          navigation and behavior) against agent count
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

static int bench_lua(const char *name, int argc, char **argv) {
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
  lua_createtable(L, argc, 0);
  for (int i = 0; i < argc; i++) { lua_pushstring(L, argv[i]); lua_rawseti(L, -2, i + 1); }
  lua_setglobal(L, "arg");
  char path[512];
  snprintf(path, sizeof path, "%s/tools/adapt/bench_%s.lua", ADAPT_SOURCE_DIR, name);
  int status = luaL_dofile(L, path);
  if (status != LUA_OK) fprintf(stderr, "bench %s: %s\n", name, lua_tostring(L, -1));
  lua_close(L);
  return status == LUA_OK ? 0 : 1;
}

int bench_behavior(int argc, char **argv) { return bench_lua("behavior", argc, argv); }
int bench_fidelity(int argc, char **argv) { return bench_lua("fidelity", argc, argv); }
