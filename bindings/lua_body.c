/*
** lua_body.c -- the Body layer on Character objects (adapt_body.h):
**
**   c:reach_for(point | character | nil)   c:gaze_at(point | character | nil)
**   c:gesture(name | nil)   c:sit_down()   c:stand_up()
**   c:body() -> { moving, has_arrived, nav_failed, is_sitting, is_gesturing,
**                 reaching, reached, gazing, reach_error, gaze_error,
**                 weights = { reach, gaze, gesture, sitting } }
**   c:can_reach(point) -> boolean     c:clock() -> its world's time (s)
**   c:attach(prop, joint)  c:hand_to(other)  c:drop()  c:held() -> prop or nil
**
** c:go_to (lua_nav.c) keeps the Body layer's rule: a seated character
** does not walk off (nil and a message). Commands return true, or raise an error naming the problem (a seated
** character told to walk, an unknown gesture, a despawned target).
*/
#include <string.h>

#include "world/adapt_body.h"
#include "anim/adapt_coord.h"
#include "anim/adapt_graph.h"
#include "lua_common.h"

static adapt_target check_target(lua_State *L, int idx, const char *what) {
  adapt_target t = {ADAPT_TARGET_NONE, {0, 0, 0}, 0};
  if (lua_isnoneornil(L, idx)) return t;
  if (lua_isuserdata(L, idx)) {
    t.kind = ADAPT_TARGET_CHARACTER;
    adapt_lua_checkcharacter(L, idx, NULL, &t.character);
  } else {
    t.kind = ADAPT_TARGET_POINT;
    t.point = adapt_lua_checkvec3(L, idx, what);
  }
  return t;
}

typedef bool (*target_command)(adapt_world *, adapt_character_id, adapt_target, adapt_error *);

static int run_target(lua_State *L, target_command fn, const char *what) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_target t = check_target(L, 2, what);
  adapt_error err;
  if (!fn(w->world, id, t, &err)) return luaL_error(L, "%s", err.message);
  lua_pushboolean(L, 1);
  return 1;
}

static int l_reach_for(lua_State *L) { return run_target(L, adapt_body_reach_for, "reach_for: the target"); }
static int l_gaze_at(lua_State *L) { return run_target(L, adapt_body_gaze_at, "gaze_at: the target"); }

static int l_gesture(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  const char *name = lua_isnoneornil(L, 2) ? NULL : luaL_checkstring(L, 2);
  adapt_error err;
  if (!adapt_body_gesture(w->world, id, name, &err)) return luaL_error(L, "%s", err.message);
  lua_pushboolean(L, 1);
  return 1;
}

static int sit_or_stand(lua_State *L, bool sit) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_error err;
  if (!(sit ? adapt_body_sit_down : adapt_body_stand_up)(w->world, id, &err)) return luaL_error(L, "%s", err.message);
  lua_pushboolean(L, 1);
  return 1;
}
static int l_sit_down(lua_State *L) { return sit_or_stand(L, true); }
static int l_stand_up(lua_State *L) { return sit_or_stand(L, false); }

static void set_bool(lua_State *L, const char *k, bool v) { lua_pushboolean(L, v); lua_setfield(L, -2, k); }
static void set_num(lua_State *L, const char *k, float v) { lua_pushnumber(L, v); lua_setfield(L, -2, k); }

static int l_body(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_body_state s;
  adapt_body_query(w->world, id, &s);
  lua_createtable(L, 0, 12);
  set_bool(L, "moving", s.moving);
  set_bool(L, "has_arrived", s.has_arrived);
  set_bool(L, "nav_failed", s.nav_failed);
  set_bool(L, "is_sitting", s.is_sitting);
  set_bool(L, "is_gesturing", s.is_gesturing);
  set_bool(L, "reaching", s.reaching);
  set_bool(L, "reached", s.reached);
  set_bool(L, "gazing", s.gazing);
  set_num(L, "reach_error", s.reach_error);
  set_num(L, "gaze_error", s.gaze_error);
  lua_createtable(L, 0, 4);
  set_num(L, "reach", s.reach_weight);
  set_num(L, "gaze", s.gaze_weight);
  set_num(L, "gesture", s.gesture_weight);
  set_num(L, "sitting", s.sitting_weight);
  lua_setfield(L, -2, "weights");
  return 1;
}

static int l_can_reach(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  lua_pushboolean(L, adapt_body_can_reach(w->world, id, adapt_lua_checkvec3(L, 2, "can_reach: the point")));
  return 1;
}

/* c:attach(prop, joint = "hand_r"), c:hand_to(other), c:drop(), c:held() -> prop or nil */
static int l_attach(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  int prop = (int)luaL_checkinteger(L, 2);
  adapt_error err;
  if (!adapt_body_attach(w->world, id, prop, luaL_optstring(L, 3, "hand_r"), &err)) return luaL_error(L, "%s", err.message);
  lua_pushboolean(L, 1);
  return 1;
}

static int l_hand_to(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id, other;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_lua_checkcharacter(L, 2, NULL, &other);
  adapt_error err;
  if (!adapt_body_hand_to(w->world, id, other, &err)) return luaL_error(L, "%s", err.message);
  lua_pushboolean(L, 1);
  return 1;
}

static int l_drop(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_error err;
  if (!adapt_body_drop(w->world, id, &err)) return luaL_error(L, "%s", err.message);
  lua_pushboolean(L, 1);
  return 1;
}

static int l_held(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  int prop = adapt_body_held(w->world, id);
  if (prop < 0) lua_pushnil(L); else lua_pushinteger(L, prop);
  return 1;
}

/* c:graph_state() -> { weights = {name = value}, updated = {nodes}, bypassed = {nodes} } */
static int l_graph_state(lua_State *L) {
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

/* c:clock(): its world's simulation time (seconds), for leaves that time out */
static int l_clock(lua_State *L) {
  adapt_lua_world *w;
  adapt_lua_checkcharacter(L, 1, &w, NULL);
  lua_pushnumber(L, adapt_world_time(w->world));
  return 1;
}

static const luaL_Reg character_body[] = {
  {"reach_for", l_reach_for}, {"gaze_at", l_gaze_at}, {"gesture", l_gesture},
  {"sit_down", l_sit_down}, {"stand_up", l_stand_up}, {"body", l_body}, {"can_reach", l_can_reach}, {"clock", l_clock}, {"graph_state", l_graph_state},
  {"attach", l_attach}, {"hand_to", l_hand_to}, {"drop", l_drop}, {"held", l_held}, {NULL, NULL},
};

void adapt_lua_open_body(lua_State *L) {
  luaL_getmetatable(L, ADAPT_CHARACTER_MT);
  lua_getfield(L, -1, "__index");
  lua_getupvalue(L, -1, 1);
  luaL_setfuncs(L, character_body, 0);
  lua_pop(L, 3);
}
