/*
** lua_coord.c -- a character's coordinator (anim/adapt_coord.h) from Lua:
** messages relayed to its nodes, weights, broadcast flags, events and the
** handlers registered for them, its graph as data, and the debug views.
**
** c:send([node,] command, args...): with a node (or nil or "*": every node
** that accepts the command) when the first string names one; arguments are
** numbers, booleans, strings, {x,y,z} vectors and characters.
*/
#include <string.h>

#include <stdio.h>

#include "lua_api.h"

/* Reads Lua values at [from, to] into message arguments. */
static int read_args(lua_State *L, int from, int to, adapt_value *argv) {
  int n = 0;
  for (int i = from; i <= to; i++, n++) {
    if (n == ADAPT_MAX_MESSAGE_ARGS) luaL_error(L, "send: at most %d arguments", ADAPT_MAX_MESSAGE_ARGS);
    adapt_value *v = &argv[n];
    switch (lua_type(L, i)) {
      case LUA_TNIL: v->type = ADAPT_VALUE_NIL; break;
      case LUA_TBOOLEAN: v->type = ADAPT_VALUE_BOOL; v->as.boolean = lua_toboolean(L, i); break;
      case LUA_TNUMBER: v->type = ADAPT_VALUE_NUMBER; v->as.number = lua_tonumber(L, i); break;
      case LUA_TSTRING: v->type = ADAPT_VALUE_STRING; v->as.string = lua_tostring(L, i); break;
      case LUA_TTABLE: v->type = ADAPT_VALUE_VEC3; v->as.vec3 = adapt_lua_checkvec3(L, i, "send: a vector argument"); break;
      case LUA_TUSERDATA: {
        adapt_character_id id;
        adapt_lua_checkcharacter(L, i, NULL, &id);
        v->type = ADAPT_VALUE_CHARACTER;
        v->as.character = id;
        break;
      }
      default: luaL_argerror(L, i, "numbers, booleans, strings, {x,y,z} vectors and characters only");
    }
  }
  return n;
}

int l_coord_send(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  int top = lua_gettop(L);
  const char *node = NULL, *command;
  int first;
  /* send(node, command, ...) when the first string names a node (or is "*"
     or nil: every node); otherwise send(command, ...) */
  bool names_node = lua_isnil(L, 2) ||
                    (top >= 3 && lua_type(L, 2) == LUA_TSTRING &&
                     (strcmp(lua_tostring(L, 2), "*") == 0 || adapt_graph_find_node(adapt_coord_graph(c->coord), lua_tostring(L, 2)) >= 0));
  if (names_node) {
    node = lua_isnil(L, 2) ? NULL : lua_tostring(L, 2);
    if (node && strcmp(node, "*") == 0) node = NULL;
    command = luaL_checkstring(L, 3);
    first = 4;
  } else {
    command = luaL_checkstring(L, 2);
    first = 3;
  }
  adapt_value argv[ADAPT_MAX_MESSAGE_ARGS];
  int argc = read_args(L, first, top, argv);
  adapt_message msg = {command, argc, argv};
  adapt_error err;
  int n = adapt_coord_send(c->coord, node, &msg, &err);
  if (n < 0) return adapt_lua_failf(L, "'%s': %s", c->name, err.message);
  lua_pushinteger(L, n);
  return 1;
}

int l_coord_set_weight(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  adapt_error err;
  if (!adapt_coord_set_weight(c->coord, luaL_checkstring(L, 2), (float)luaL_checknumber(L, 3), (float)luaL_optnumber(L, 4, 0), &err))
    return adapt_lua_fail(L, &err, "set_weight");
  return adapt_lua_ok(L);
}

int l_coord_set_weight_now(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  adapt_error err;
  if (!adapt_coord_set_weight_now(c->coord, luaL_checkstring(L, 2), (float)luaL_checknumber(L, 3), &err))
    return adapt_lua_fail(L, &err, "set_weight_now");
  return adapt_lua_ok(L);
}

int l_coord_weight(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const char *name = luaL_checkstring(L, 2);
  float cur, target;
  if (!adapt_coord_weight(c->coord, name, &cur, &target)) return adapt_lua_failf(L, "weight: '%s' has no weight named '%s'", c->name, name);
  lua_pushnumber(L, cur);
  lua_pushnumber(L, target);
  return 2;
}

int l_coord_flag(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  lua_pushnumber(L, adapt_coord_flag(c->coord, luaL_checkstring(L, 2)));
  return 1;
}

int l_coord_events(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  lua_newtable(L);
  adapt_coord_event e;
  int i = 1;
  while (adapt_coord_pop_event(c->coord, &e)) {
    lua_createtable(L, 0, 2);
    lua_pushstring(L, e.name); lua_setfield(L, -2, "name");
    lua_pushstring(L, e.node); lua_setfield(L, -2, "node");
    lua_rawseti(L, -2, i++);
  }
  return 1;
}

int l_coord_on(lua_State *L) {
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, NULL, &id);
  const char *event = luaL_checkstring(L, 2);
  luaL_checktype(L, 3, LUA_TFUNCTION);
  lua_getiuservalue(L, 1, 1); /* the world */
  lua_getiuservalue(L, -1, ADAPT_WORLD_UV_HANDLERS);
  if (lua_rawgeti(L, -1, (lua_Integer)id) != LUA_TTABLE) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_rawseti(L, -3, (lua_Integer)id);
  }
  if (lua_getfield(L, -1, event) != LUA_TTABLE) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_setfield(L, -3, event);
  }
  lua_pushvalue(L, 3);
  lua_rawseti(L, -2, (lua_Integer)luaL_len(L, -2) + 1);
  return 0;
}

int l_coord_stats(lua_State *L) {
  adapt_coord_stats st = adapt_coord_last_stats(adapt_lua_checkcharacter(L, 1, NULL, NULL)->coord);
  lua_pushinteger(L, st.updated);
  lua_pushinteger(L, st.skipped);
  return 2;
}

int l_coord_graph(lua_State *L) {
  const adapt_graph *g = adapt_coord_graph(adapt_lua_checkcharacter(L, 1, NULL, NULL)->coord);
  lua_createtable(L, 0, 5);
  lua_pushstring(L, g->name); lua_setfield(L, -2, "name");
  lua_pushstring(L, g->source); lua_setfield(L, -2, "source");
  lua_pushstring(L, g->nodes[g->output].name); lua_setfield(L, -2, "output");
  lua_createtable(L, g->node_count, 0);
  for (int k = 0; k < g->node_count; k++) { lua_pushstring(L, g->nodes[g->order[k]].name); lua_rawseti(L, -2, k + 1); }
  lua_setfield(L, -2, "order");
  lua_createtable(L, g->weight_count, 0);
  for (int k = 0; k < g->weight_count; k++) { lua_pushstring(L, g->weight_names[k]); lua_rawseti(L, -2, k + 1); }
  lua_setfield(L, -2, "weights");
  lua_createtable(L, 0, g->node_count);
  for (int i = 0; i < g->node_count; i++) {
    const adapt_graph_node *n = &g->nodes[i];
    lua_createtable(L, 0, 4);
    lua_pushstring(L, n->kind == ADAPT_NODE_BLEND ? "blend" : n->type->kind == ADAPT_GENERATOR ? "generator"
                      : n->type->kind == ADAPT_TRANSFORMER ? "transformer" : "filter");
    lua_setfield(L, -2, "kind");
    if (n->type) { lua_pushstring(L, n->type->name); lua_setfield(L, -2, "type"); }
    if (n->input >= 0) { lua_pushstring(L, g->nodes[n->input].name); lua_setfield(L, -2, "input"); }
    lua_pushinteger(L, n->mask.covered_count); lua_setfield(L, -2, "joints");
    lua_setfield(L, -2, n->name);
  }
  lua_setfield(L, -2, "nodes");
  return 1;
}

int l_coord_swap_nodes(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_graph *g = adapt_world_graph_of(w->world, id);
  adapt_error err;
  const char *a = luaL_checkstring(L, 2), *b = luaL_checkstring(L, 3);
  if (!g) return adapt_lua_failf(L, "swap_nodes: '%s' has no shared graph", adapt_world_character(w->world, id)->name);
  if (!adapt_graph_swap(g, a, b, &err)) return adapt_lua_fail(L, &err, "swap_nodes");
  return adapt_lua_ok(L);
}

int l_coord_contributions(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const adapt_graph *g = adapt_coord_graph(c->coord);
  int J = g->skeleton->joint_count, S = g->slot_count;
  float *buf = lua_newuserdatauv(L, sizeof(float) * (size_t)(J * S + 1), 0);
  if (!adapt_coord_contributions(c->coord, buf, J * S)) return adapt_lua_failf(L, "contributions: turn them on with world:show{contributions = true}");
  lua_createtable(L, 0, J);
  for (int j = 0; j < J; j++) {
    lua_newtable(L);
    for (int s = 0; s < S; s++)
      if (buf[j * S + s] > 0) { lua_pushnumber(L, buf[j * S + s]); lua_setfield(L, -2, g->nodes[g->slot_node[s]].name); }
    lua_setfield(L, -2, g->skeleton->names[j]);
  }
  return 1;
}

/* c:graph_state() -> { weights = {name = value}, updated = {nodes}, bypassed = {nodes} } */
int l_coord_graph_state(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const adapt_graph *g = adapt_coord_graph(c->coord);
  lua_createtable(L, 0, 3);
  lua_createtable(L, 0, g->weight_count);
  for (int k = 0; k < g->weight_count; k++) {
    float now = 0;
    adapt_coord_weight(c->coord, g->weight_names[k], &now, NULL);
    lua_pushnumber(L, now);
    lua_setfield(L, -2, g->weight_names[k]);
  }
  lua_setfield(L, -2, "weights");
  lua_newtable(L);
  lua_newtable(L);
  int nu = 0, nb = 0;
  for (int k = 0; k < g->node_count; k++) {
    const adapt_graph_node *n = &g->nodes[g->order[k]];
    if (n->kind != ADAPT_NODE_CHOREO) continue;
    bool ran = adapt_coord_node_ran(c->coord, g->order[k]);
    lua_pushstring(L, n->name);
    lua_rawseti(L, ran ? -3 : -2, ran ? ++nu : ++nb);
  }
  lua_setfield(L, -3, "bypassed");
  lua_setfield(L, -2, "updated");
  return 1;
}

/* Handlers may do anything a scene may do between steps: despawn the
** character, spawn others (which can move the character array), register
** more handlers, close the world. So no pointer into the world is held
** across a handler call: the characters with handlers are listed first, each
** character is looked up again after every call, and a closed world ends the
** dispatch. */
void adapt_lua_dispatch_events(lua_State *L, int wi) {
  adapt_lua_world *w = adapt_lua_checkworld(L, wi);
  lua_getiuservalue(L, wi, ADAPT_WORLD_UV_HANDLERS);
  int handlers = lua_gettop(L);
  lua_pushnil(L);
  if (!lua_next(L, handlers)) { lua_pop(L, 1); return; } /* nobody listens: no table made this step */
  lua_pop(L, 2);
  lua_newtable(L); /* the ids, before any handler can add to the table */
  int ids = lua_gettop(L), count = 0;
  lua_pushnil(L);
  while (lua_next(L, handlers)) {
    lua_pop(L, 1);
    lua_pushvalue(L, -1);
    lua_rawseti(L, ids, ++count);
  }
  for (int k = 1; k <= count && w->world; k++) {
    lua_rawgeti(L, ids, k);
    adapt_character_id id = (adapt_character_id)lua_tointeger(L, -1);
    lua_gettable(L, handlers); /* its handlers: name -> {fn...} */
    adapt_character *c = adapt_world_character(w->world, id);
    adapt_coord_event e;
    while (c && lua_istable(L, -1) && adapt_coord_pop_event(c->coord, &e)) {
      char what[ADAPT_NAME_MAX * 2 + 32];
      snprintf(what, sizeof what, "the '%s' handler of '%s'", e.name, c->name);
      const char *keys[2] = {e.name, "*"};
      for (int j = 0; j < 2 && w->world; j++) {
        if (lua_getfield(L, -1, keys[j]) == LUA_TTABLE) {
          int n = (int)luaL_len(L, -1);
          for (int i = 1; i <= n && w->world; i++) {
            lua_rawgeti(L, -1, i);
            adapt_lua_pushcharacter(L, wi, id);
            lua_pushstring(L, e.name);
            lua_pushstring(L, e.node);
            adapt_lua_contain(L, adapt_lua_guarded(L, 3, 0, what), what);
          }
        }
        lua_pop(L, 1);
      }
      c = w->world ? adapt_world_character(w->world, id) : NULL; /* a handler may despawn it, or close the world */
    }
    lua_pop(L, 1);
  }
  lua_pop(L, 2);
}
