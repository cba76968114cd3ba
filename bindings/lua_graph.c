/*
** lua_graph.c -- pose graphs (anim/adapt_graph.h) as Lua data: derivation of
** a blend order by specificity, and validation without spawning.
*/
#include <stdlib.h>

#include "lua_api.h"
#include "lua_json.h"

/* world:derive_graph(nodes [, {model=, name=}]) -> graph table ordered by
** specificity, and a list of {name, depth, coverage, specificity} */
int l_graph_derive(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  const char *model_name = "humanoid", *name = "derived";
  if (lua_istable(L, 3)) {
    lua_getfield(L, 3, "model");
    model_name = luaL_optstring(L, -1, model_name);
    lua_getfield(L, 3, "name");
    name = luaL_optstring(L, -1, name);
    lua_pop(L, 2);
  }
  adapt_error err;
  const adapt_model *m = adapt_world_load_model(w->world, model_name, &err);
  if (!m) return adapt_lua_fail(L, &err, "derive_graph");
  char msg[256];
  cJSON *nodes = adapt_lua_to_json(L, 2, msg, sizeof msg);
  if (!nodes) return luaL_error(L, "derive_graph: %s", msg); /* not JSON-able: misuse */
  luaL_where(L, 1);
  cJSON *doc = adapt_graph_derive(nodes, name, lua_tostring(L, -1), m, adapt_world_registry(w->world), &err);
  lua_pop(L, 1);
  cJSON_Delete(nodes);
  if (!doc) return adapt_lua_fail(L, &err, "derive_graph");
  adapt_lua_push_json(L, doc);
  cJSON_Delete(doc);
  return 1;
}

/* world:check_graph(graph [, model]) -> true | nil, message */
int l_graph_check(lua_State *L) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  const char *model_name = luaL_optstring(L, 3, "humanoid");
  adapt_error err;
  const adapt_model *m = adapt_world_load_model(w->world, model_name, &err);
  if (!m) return adapt_lua_fail(L, &err, "check_graph");
  adapt_graph *g;
  if (lua_istable(L, 2)) {
    char msg[256];
    cJSON *doc = adapt_lua_to_json(L, 2, msg, sizeof msg);
    if (!doc) return adapt_lua_failf(L, "%s", msg); /* checking is its job: a bad value is a finding */
    luaL_where(L, 1);
    g = adapt_graph_build(doc, lua_tostring(L, -1), m, adapt_world_registry(w->world), &err);
    cJSON_Delete(doc);
  } else {
    char path[512];
    if (!adapt_world_resolve_asset(w->world, luaL_checkstring(L, 2), path, sizeof path, &err)) g = NULL;
    else g = adapt_graph_load(path, m, adapt_world_registry(w->world), &err);
  }
  if (!g) return adapt_lua_fail(L, &err, NULL);
  adapt_graph_destroy(g);
  lua_pushboolean(L, 1);
  return 1;
}

