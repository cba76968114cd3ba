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
**
** The coordinator (the character's graph instance):
**   c:send([node,] command, args...)   relay a command; without a node (nil,
**                                      "*", or a first string that names no
**                                      node), to every node accepting it
**   c:set_weight(name, target [, rate])   fade toward target (per second)
**   c:set_weight_now(name, value)
**   c:weight(name) -> current, target
**   c:flag(name) -> number         broadcast flags (is_running, ...)
**   c:events() -> {{name=, node=}, ...}   events raised since the last call
**   c:on(event, fn)                fn(c, event, node) after the step raising it
**   c:stats() -> updated, skipped  choreographers in the last step
**   c:graph() -> {name=, order={...}, weights={...}, nodes={...}}
**   c:swap_nodes(a, b)             rearrange (every character of the type)
**   c:contributions() -> {joint = {node = weight}}   with world:show{contributions=true}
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
  lua_getiuservalue(L, world_idx, ADAPT_WORLD_UV_CHARACTERS);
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
  adapt_lua_world *w;
  adapt_character *c = adapt_lua_checkcharacter(L, 1, &w, NULL);
  c->position = adapt_lua_checkvec3(L, 2, "set_position: position");
  if (c->agent >= 0 && adapt_world_nav(w->world)) adapt_nav_teleport(adapt_world_nav(w->world), c->agent, c->position);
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

static int l_send(lua_State *L) {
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
  if (n < 0) return luaL_error(L, "'%s': %s", c->name, err.message);
  lua_pushinteger(L, n);
  return 1;
}

static int l_set_weight(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  adapt_error err;
  if (!adapt_coord_set_weight(c->coord, luaL_checkstring(L, 2), (float)luaL_checknumber(L, 3), (float)luaL_optnumber(L, 4, 0), &err))
    return luaL_error(L, "set_weight: %s", err.message);
  return 0;
}

static int l_set_weight_now(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  adapt_error err;
  if (!adapt_coord_set_weight_now(c->coord, luaL_checkstring(L, 2), (float)luaL_checknumber(L, 3), &err))
    return luaL_error(L, "set_weight_now: %s", err.message);
  return 0;
}

static int l_weight(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const char *name = luaL_checkstring(L, 2);
  float cur, target;
  if (!adapt_coord_weight(c->coord, name, &cur, &target)) return luaL_error(L, "weight: '%s' has no weight named '%s'", c->name, name);
  lua_pushnumber(L, cur);
  lua_pushnumber(L, target);
  return 2;
}

static int l_flag(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  lua_pushnumber(L, adapt_coord_flag(c->coord, luaL_checkstring(L, 2)));
  return 1;
}

static int l_events(lua_State *L) {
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

static int l_on(lua_State *L) {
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

static int l_stats(lua_State *L) {
  adapt_coord_stats st = adapt_coord_last_stats(adapt_lua_checkcharacter(L, 1, NULL, NULL)->coord);
  lua_pushinteger(L, st.updated);
  lua_pushinteger(L, st.skipped);
  return 2;
}

static int l_graph(lua_State *L) {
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

static int l_swap_nodes(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_graph *g = adapt_world_graph_of(w->world, id);
  adapt_error err;
  if (!g || !adapt_graph_swap(g, luaL_checkstring(L, 2), luaL_checkstring(L, 3), &err)) return luaL_error(L, "swap_nodes: %s", g ? err.message : "no graph");
  return 0;
}

static int l_contributions(lua_State *L) {
  adapt_character *c = adapt_lua_checkcharacter(L, 1, NULL, NULL);
  const adapt_graph *g = adapt_coord_graph(c->coord);
  int J = g->skeleton->joint_count, S = g->slot_count;
  float *buf = lua_newuserdatauv(L, sizeof(float) * (size_t)(J * S + 1), 0);
  if (!adapt_coord_contributions(c->coord, buf, J * S)) return luaL_error(L, "contributions: turn them on with world:show{contributions = true}");
  lua_createtable(L, 0, J);
  for (int j = 0; j < J; j++) {
    lua_newtable(L);
    for (int s = 0; s < S; s++)
      if (buf[j * S + s] > 0) { lua_pushnumber(L, buf[j * S + s]); lua_setfield(L, -2, g->nodes[g->slot_node[s]].name); }
    lua_setfield(L, -2, g->skeleton->names[j]);
  }
  return 1;
}

static const luaL_Reg methods[] = {
  {"send", l_send}, {"set_weight", l_set_weight}, {"set_weight_now", l_set_weight_now}, {"weight", l_weight},
  {"flag", l_flag}, {"events", l_events}, {"on", l_on}, {"stats", l_stats}, {"graph", l_graph},
  {"swap_nodes", l_swap_nodes}, {"contributions", l_contributions},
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
