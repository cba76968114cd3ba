/*
** lua_assets.c -- where assets are found (world/adapt_assets.h) and the
** environment (world/adapt_ground.h).
**
** The asset folders of a World, in order: its own `assets = {...}` list,
** then ADAPT_ASSET_PATH (colon-separated), then the built-in folders the
** build compiled in (build/assets, assets/). adapt.asset_dirs() lists the
** last two.
*/
#include <stdlib.h>
#include <string.h>

#include "lua_api.h"

#ifndef ADAPT_ASSET_DIRS
#define ADAPT_ASSET_DIRS ""
#endif

static void add_dir(adapt_world_desc *d, int *n, const char *dir, char store[][512]) {
  if (*n >= ADAPT_MAX_ASSET_PATHS || !dir || !*dir) return;
  snprintf(store[*n], 512, "%s", dir);
  d->asset_paths[*n] = store[*n];
  (*n)++;
}

static void add_dir_list(adapt_world_desc *d, int *n, const char *list, char store[][512]) {
  while (list && *list) {
    const char *colon = strchr(list, ':');
    size_t len = colon ? (size_t)(colon - list) : strlen(list);
    char dir[512];
    if (len && len < sizeof dir) {
      memcpy(dir, list, len);
      dir[len] = '\0';
      add_dir(d, n, dir, store);
    }
    list = colon ? colon + 1 : NULL;
  }
}

void adapt_lua_asset_dirs(lua_State *L, int world_table, adapt_world_desc *d, char store[][512]) {
  int n = 0;
  if (world_table && lua_getfield(L, world_table, "assets") == LUA_TTABLE) {
    for (int i = 1; i <= (int)luaL_len(L, -1); i++) {
      lua_rawgeti(L, -1, i);
      add_dir(d, &n, luaL_checkstring(L, -1), store);
      lua_pop(L, 1);
    }
  }
  if (world_table) lua_pop(L, 1);
  add_dir_list(d, &n, getenv("ADAPT_ASSET_PATH"), store);
  add_dir_list(d, &n, ADAPT_ASSET_DIRS, store);
}

/* adapt.asset_dirs() -> {folders}: ADAPT_ASSET_PATH's, then the built-in ones */
int l_assets_dirs(lua_State *L) {
  adapt_world_desc d;
  memset(&d, 0, sizeof d);
  char dirs[ADAPT_MAX_ASSET_PATHS][512];
  adapt_lua_asset_dirs(L, 0, &d, dirs);
  lua_newtable(L);
  for (int i = 0; i < ADAPT_MAX_ASSET_PATHS && d.asset_paths[i]; i++) { lua_pushstring(L, d.asset_paths[i]); lua_rawseti(L, -2, i + 1); }
  return 1;
}

/* world:load_environment(name [, {at=, heading=}]) -> true | nil, message */
int l_assets_load_environment(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  const char *name = luaL_checkstring(L, 2);
  adapt_xform at = adapt_xform_identity();
  if (lua_istable(L, 3)) {
    lua_getfield(L, 3, "at");
    if (!lua_isnil(L, -1)) at.t = adapt_lua_checkvec3(L, lua_gettop(L), "load_environment: 'at'");
    lua_pop(L, 1);
    at.r = adapt_q_axis_angle(adapt_v3(0, 1, 0), adapt_lua_field_number(L, 3, "heading", 0));
  } else if (!lua_isnoneornil(L, 3)) {
    return luaL_argerror(L, 3, "expected a table {at=, heading=}");
  }
  adapt_error err;
  if (!adapt_world_add_environment(w->world, name, at, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

/* world:add_block{at = {x, y, z}, size = {x, y, z}, heading = 0, color = {r, g, b}}
** -> true | nil, message: a box standing on `at` (its base's centre) */
int l_assets_add_block(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_getfield(L, 2, "at");
  adapt_vec3 at = adapt_lua_checkvec3(L, lua_gettop(L), "add_block: 'at'");
  lua_getfield(L, 2, "size");
  adapt_vec3 size = adapt_lua_checkvec3(L, lua_gettop(L), "add_block: 'size'");
  lua_pop(L, 2);
  float color[3] = {0.62f, 0.60f, 0.56f};
  if (lua_getfield(L, 2, "color") == LUA_TTABLE) {
    adapt_vec3 c = adapt_lua_checkvec3(L, lua_gettop(L), "add_block: 'color'");
    color[0] = c.x; color[1] = c.y; color[2] = c.z;
  } else if (!lua_isnil(L, -1)) {
    return luaL_error(L, "add_block: 'color' must be a table {r, g, b}");
  }
  lua_pop(L, 1);
  adapt_error err;
  if (!adapt_world_add_block(w->world, at, size, adapt_lua_field_number(L, 2, "heading", 0), color, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}
