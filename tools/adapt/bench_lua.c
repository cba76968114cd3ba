/*
** bench_lua.c -- benchmarks written in Lua (tools/adapt/bench_NAME.lua): each
** runs in a fresh Lua state with the adapt module (built in) on its path and
** the benchmark's own arguments in the global `arg` (arg[1], ...).
**   adapt bench behavior   behavior ticks of the wander tree
**   adapt bench fidelity   the full-fidelity sweep (every choreographer,
**                          navigation and behavior) against agent count
** Besides adapt, a benchmark can require "adapt.plot" (charts as PNGs).
*/
#include <stdio.h>

#include <lauxlib.h>
#include <lualib.h>

#include "adapt_lua.h"
#include "bench.h"
#include "host.h"
#include "render/adapt_plot.h"

#ifndef ADAPT_SOURCE_DIR
#define ADAPT_SOURCE_DIR "."
#endif

/* Reads spec[field], a list of numbers, into an array left on the stack as a
** userdata (so an error part way leaks nothing); *n is its length. */
static double *numbers(lua_State *L, int spec, const char *field, int *n) {
  if (lua_getfield(L, spec, field) != LUA_TTABLE) luaL_error(L, "plot: series.%s must be a list of numbers", field);
  lua_Integer len = luaL_len(L, -1);
  if (len > 100000) luaL_error(L, "plot: series.%s has %d points (at most 100000)", field, (int)len);
  double *out = lua_newuserdatauv(L, sizeof *out * (size_t)(len ? len : 1), 0);
  for (lua_Integer i = 1; i <= len; i++) {
    lua_geti(L, -2, i);
    int ok;
    out[i - 1] = (double)lua_tonumberx(L, -1, &ok);
    if (!ok) luaL_error(L, "plot: series.%s[%d] is not a number", field, (int)i);
    lua_pop(L, 1);
  }
  lua_remove(L, -2); /* the list; the array stays */
  *n = (int)len;
  return out;
}

static const char *opt_string(lua_State *L, int t, const char *field) {
  lua_getfield(L, t, field);
  const char *s = lua_isnil(L, -1) ? NULL : luaL_checkstring(L, -1);
  lua_pop(L, 1); /* the string stays alive in the spec table */
  return s;
}

/* plot.loglog(path, { title, x_label, y_label, series = { {label, x = {..},
** y = {..}}, .. }, lines = { {y, label}, .. }, width, height }) -> true, or
** nil and a message when the file cannot be written or nothing can be drawn;
** a malformed spec raises. */
static int plot_loglog(lua_State *L) {
  const char *path = luaL_checkstring(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  adapt_plot p = {0};
  p.title = opt_string(L, 2, "title");
  p.x_label = opt_string(L, 2, "x_label");
  p.y_label = opt_string(L, 2, "y_label");
  lua_getfield(L, 2, "width"); p.width = (int)luaL_optinteger(L, -1, 0); lua_pop(L, 1);
  lua_getfield(L, 2, "height"); p.height = (int)luaL_optinteger(L, -1, 0); lua_pop(L, 1);
  if (lua_getfield(L, 2, "series") != LUA_TTABLE) return luaL_error(L, "plot: give series = { {label=, x={...}, y={...}}, ... }");
  int series = lua_gettop(L);
  lua_Integer ns = luaL_len(L, series);
  if (ns > ADAPT_PLOT_MAX_SERIES) return luaL_error(L, "plot: at most %d series", ADAPT_PLOT_MAX_SERIES);
  luaL_checkstack(L, 3 * ADAPT_PLOT_MAX_SERIES + 8, "plot");
  for (lua_Integer i = 1; i <= ns; i++) {
    if (lua_geti(L, series, i) != LUA_TTABLE) return luaL_error(L, "plot: series[%d] is not a table", (int)i);
    int se = lua_gettop(L), nx, ny;
    adapt_plot_series *s = &p.series[p.series_count++];
    s->label = opt_string(L, se, "label");
    s->x = numbers(L, se, "x", &nx);
    s->y = numbers(L, se, "y", &ny);
    if (nx != ny) return luaL_error(L, "plot: series[%d] has %d x and %d y", (int)i, nx, ny);
    s->n = nx;
    /* the series table and its two arrays stay on the stack until the end */
  }
  if (lua_getfield(L, 2, "lines") == LUA_TTABLE) {
    int lines = lua_gettop(L);
    for (lua_Integer i = 1; i <= luaL_len(L, lines) && p.line_count < ADAPT_PLOT_MAX_LINES; i++) {
      lua_geti(L, lines, i);
      lua_getfield(L, -1, "y");
      p.lines[p.line_count].y = lua_tonumber(L, -1);
      lua_pop(L, 1);
      p.lines[p.line_count++].label = opt_string(L, lua_gettop(L), "label");
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
  adapt_error err = {0};
  bool ok = adapt_plot_write_png(&p, path, &err);
  if (!ok) { lua_pushnil(L); lua_pushstring(L, err.message); return 2; }
  lua_pushboolean(L, 1);
  return 1;
}

static int open_plot(lua_State *L) {
  lua_newtable(L);
  lua_pushcfunction(L, plot_loglog);
  lua_setfield(L, -2, "loglog");
  return 1;
}

static int bench_lua(const char *name, int argc, char **argv) {
  lua_State *L = luaL_newstate();
  luaL_openlibs(L);
  char path[512];
  snprintf(path, sizeof path, "%s/tools/adapt/bench_%s.lua", ADAPT_SOURCE_DIR, name);
  host_lua_paths(L, path);
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
  lua_pushcfunction(L, open_plot);
  lua_setfield(L, -2, "adapt.plot");
  lua_pop(L, 1);
  lua_createtable(L, argc, 0);
  for (int i = 0; i < argc; i++) { lua_pushstring(L, argv[i]); lua_rawseti(L, -2, i + 1); }
  lua_setglobal(L, "arg");
  int status = luaL_dofile(L, path);
  if (status != LUA_OK) fprintf(stderr, "bench %s: %s\n", name, lua_tostring(L, -1));
  lua_close(L);
  return status == LUA_OK ? 0 : 1;
}

int bench_behavior(int argc, char **argv) { return bench_lua("behavior", argc, argv); }
int bench_fidelity(int argc, char **argv) { return bench_lua("fidelity", argc, argv); }
