/*
** lua_body.c -- the Body layer (world/adapt_body.h) on Character objects:
** commands that return at once, true or nil and a message (an unknown clip,
** a graph without the node a command needs, a seated character told to walk,
** a walking one told to sit, no path, nothing held), and the queries.
**
**   c:reach_for(target | nil [, "right" | "left" | "either"])  c:gaze_at(target | nil)  c:face(target | heading | nil)
**   c:go_to(point | character | nil [, {snap = true, distance = 1}])   nil: stop
**   c:go_to(point, {footsteps = true, surface =, radius =})  on planned footprints (lua_footsteps.c)
**       (a character is a moving target: c follows it, stopping `distance` away)
**   c:gesture(name | nil [, {speed = 1, from = 0, loop = false}])  c:head("nod" | "shake" | "tilt" | nil [, {amount, repeats, duration}])
**   c:gaze_influence("eyes" | "neck" | "head" | "shoulder" | "waist" | "whole")  c:play(clip [, {loop = true, speed = 1}])  c:stop()
**   c:sit_down()  c:stand_up()
**   c:body() -> { moving, has_arrived, nav_failed, is_sitting, is_gesturing,
**                 reaching, reached, gazing, reach_error, gaze_error,
**                 reach_hand, weights = { reach, reach_l, gaze, gesture, sitting } }
**   c:can_reach(point) -> now, step (metres to step closer), hand   c:seat_offset() -> back, height
**   c:can_see(target [, {fov = 120, range = 50}]) -> true | false, why
**   c:attach(prop [, joint = "hand_r"])  c:hand_to(other)  c:drop()  c:held() -> prop | nil
** A target is a point {x, y, z} or a Character; nil ends that task.
*/
#include <string.h>

#include "lua_api.h"

/* An options table at idx {flag = boolean, number = finite} (absent or nil:
** the values stay); anything but a table or nil raises. */
static void options(lua_State *L, int idx, const char *flag, bool *b, const char *number, float *n) {
  if (lua_isnoneornil(L, idx)) return;
  if (!lua_istable(L, idx)) luaL_argerror(L, idx, lua_pushfstring(L, "expected a table {%s=, %s=}", flag, number));
  lua_getfield(L, idx, flag);
  if (!lua_isnil(L, -1)) *b = lua_toboolean(L, -1);
  lua_pop(L, 1);
  *n = adapt_lua_field_number(L, idx, number, *n);
}

typedef bool (*target_command)(adapt_world *, adapt_character_id, adapt_target, adapt_error *);

static int run_target(lua_State *L, target_command fn, const char *what) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_target t = adapt_lua_checktarget(L, 2, what);
  adapt_error err;
  if (!fn(w->world, id, t, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

static const char *const HAND_NAMES[] = {"either", "right", "left", NULL};

/* c:reach_for(target | nil [, "right" | "left" | "either"]) */
int l_body_reach_for(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_target t = adapt_lua_checktarget(L, 2, "reach_for: the target");
  adapt_hand hand = (adapt_hand)luaL_checkoption(L, 3, "either", HAND_NAMES);
  adapt_error err;
  if (!adapt_body_reach_with(w->world, id, t, hand, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}
int l_body_gaze_at(lua_State *L) { return run_target(L, adapt_body_gaze_at, "gaze_at: the target"); }

int l_body_face(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_error err;
  bool ok;
  if (lua_type(L, 2) == LUA_TNUMBER) ok = adapt_body_face_heading(w->world, id, adapt_lua_optfinite(L, 2, 0), &err);
  else ok = adapt_body_face(w->world, id, adapt_lua_checktarget(L, 2, "face: the point"), &err);
  if (!ok) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

int l_body_go_to(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_character *c = adapt_lua_checkcharacter(L, 1, &w, &id);
  if (lua_istable(L, 3)) { /* {footsteps = true}: on planned footprints */
    lua_getfield(L, 3, "footsteps");
    bool steps = lua_toboolean(L, -1);
    lua_pop(L, 1);
    if (steps) return adapt_lua_go_to_footsteps(L);
  }
  bool snap = true;
  float distance = 1.0f;
  options(L, 3, "snap", &snap, "distance", &distance);
  adapt_target target = adapt_lua_checktarget(L, 2, "go_to: the goal");
  adapt_error err;
  if (!adapt_body_go_to(w->world, id, target, distance, snap, &err)) return adapt_lua_failf(L, "'%s': %s", c->name, err.message);
  return adapt_lua_ok(L);
}

int l_body_gesture(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  const char *name = lua_isnoneornil(L, 2) ? NULL : luaL_checkstring(L, 2);
  adapt_error err;
  bool ok;
  if (name && !lua_isnoneornil(L, 3)) { /* {speed =, from =, loop =} */
    luaL_checktype(L, 3, LUA_TTABLE);
    float speed = adapt_lua_field_number(L, 3, "speed", 1), from = adapt_lua_field_number(L, 3, "from", 0);
    lua_getfield(L, 3, "loop");
    bool loop = lua_toboolean(L, -1);
    lua_pop(L, 1);
    ok = adapt_body_gesture_at(w->world, id, name, speed, from, loop, &err);
  } else ok = adapt_body_gesture(w->world, id, name, &err);
  if (!ok) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

/* c:gaze_influence("eyes" | "neck" | "head" | "shoulder" | "waist" | "whole") */
int l_body_gaze_influence(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  const char *level = luaL_checkstring(L, 2);
  adapt_error err;
  if (!adapt_body_gaze_influence(w->world, id, level, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

/* c:head("nod" | "shake" | "tilt" [, {amount = 0.5, repeats = 1, duration = 0.6 * repeats}]); c:head(nil) stops */
int l_body_head(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  const char *move = lua_isnoneornil(L, 2) ? NULL : luaL_checkstring(L, 2);
  if (!lua_isnoneornil(L, 3)) luaL_checktype(L, 3, LUA_TTABLE);
  float amount = 0.5f, repeats = 1, duration = -1;
  if (lua_istable(L, 3)) {
    amount = adapt_lua_field_number(L, 3, "amount", amount);
    repeats = adapt_lua_field_number(L, 3, "repeats", repeats);
    duration = adapt_lua_field_number(L, 3, "duration", duration);
  }
  adapt_error err;
  if (!adapt_body_head(w->world, id, move, amount, (int)repeats, duration, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

int l_body_play(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  const char *clip = luaL_checkstring(L, 2);
  bool loop = true;
  float speed = 1.0f;
  options(L, 3, "loop", &loop, "speed", &speed);
  adapt_error err;
  if (!adapt_body_play(w->world, id, clip, loop, speed, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

int l_body_stop(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_error err;
  if (!adapt_body_play(w->world, id, NULL, false, 1.0f, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

static int sit_or_stand(lua_State *L, bool sit) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_error err;
  if (!(sit ? adapt_body_sit_down : adapt_body_stand_up)(w->world, id, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}
int l_body_sit_down(lua_State *L) { return sit_or_stand(L, true); }
int l_body_stand_up(lua_State *L) { return sit_or_stand(L, false); }

static void set_bool(lua_State *L, const char *k, bool v) { lua_pushboolean(L, v); lua_setfield(L, -2, k); }
static void set_num(lua_State *L, const char *k, float v) { lua_pushnumber(L, v); lua_setfield(L, -2, k); }

int l_body_state(lua_State *L) {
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
  set_bool(L, "stepping", s.stepping);
  lua_pushinteger(L, s.footsteps_landed); lua_setfield(L, -2, "footsteps_landed");
  set_bool(L, "reaching", s.reaching);
  set_bool(L, "reached", s.reached);
  set_bool(L, "gazing", s.gazing);
  set_num(L, "reach_error", s.reach_error);
  if (s.reaching) { lua_pushstring(L, HAND_NAMES[s.reach_hand]); lua_setfield(L, -2, "reach_hand"); }
  set_num(L, "gaze_error", s.gaze_error);
  lua_createtable(L, 0, 4);
  set_num(L, "reach", s.reach_weight);
  set_num(L, "reach_l", s.reach_l_weight);
  set_num(L, "gaze", s.gaze_weight);
  set_num(L, "gesture", s.gesture_weight);
  set_num(L, "sitting", s.sitting_weight);
  lua_setfield(L, -2, "weights");
  return 1;
}

/* c:seat_offset() -> back, height: where its hips land when it sits, relative
** to where it stood (metres behind, metres up) | nil, message */
int l_body_seat_offset(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_character *c = adapt_lua_checkcharacter(L, 1, &w, &id);
  float back, height;
  if (!adapt_body_seat_offset(w->world, id, &back, &height)) return adapt_lua_failf(L, "seat_offset: '%s' has no sitting clip", c->name);
  lua_pushnumber(L, back);
  lua_pushnumber(L, height);
  return 2;
}

/* c:can_see(target [, {fov = 120, range = 50}]) -> true | false, why
** ("behind", "too far", "blocked", "gone"): a point or a character's head,
** from its eyes, within fov degrees of the way its head faces, nothing of
** the environment between */
int l_body_can_see(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_target t = adapt_lua_checktarget(L, 2, "can_see: the target");
  float fov = 120, range = 50;
  if (!lua_isnoneornil(L, 3)) {
    luaL_checktype(L, 3, LUA_TTABLE);
    fov = adapt_lua_field_number(L, 3, "fov", fov);
    range = adapt_lua_field_number(L, 3, "range", range);
  }
  if (!(fov > 0 && fov <= 360) || !(range > 0)) return luaL_error(L, "can_see: fov is 0..360 degrees and range positive");
  const char *why = NULL;
  bool seen = t.kind != ADAPT_TARGET_NONE && adapt_body_can_see(w->world, id, t, fov, range, &why);
  lua_pushboolean(L, seen);
  if (seen) return 1;
  lua_pushstring(L, why ? why : "nothing to see");
  return 2;
}

/* c:can_reach(point) -> now, step, hand: within reach now; how far (m) it
** would have to step closer (0 when it need not); with which hand */
int l_body_can_reach(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_hand hand;
  float gap = adapt_body_reach_gap(w->world, id, adapt_lua_checkvec3(L, 2, "can_reach: the point"), &hand);
  lua_pushboolean(L, gap <= 0);
  lua_pushnumber(L, gap > 0 ? gap : 0);
  if (hand == ADAPT_HAND_AUTO) lua_pushnil(L); else lua_pushstring(L, HAND_NAMES[hand]);
  return 3;
}

int l_body_attach(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_prop_id prop = (adapt_prop_id)luaL_checkinteger(L, 2);
  adapt_error err;
  if (!adapt_body_attach(w->world, id, prop, luaL_optstring(L, 3, "hand_r"), &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

int l_body_hand_to(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id, other;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_lua_checkcharacter(L, 2, NULL, &other);
  adapt_error err;
  if (!adapt_body_hand_to(w->world, id, other, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

int l_body_drop(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_error err;
  if (!adapt_body_drop(w->world, id, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

int l_body_held(lua_State *L) {
  adapt_lua_world *w;
  adapt_character_id id;
  adapt_lua_checkcharacter(L, 1, &w, &id);
  adapt_prop_id prop = adapt_body_held(w->world, id);
  if (!prop) lua_pushnil(L); else lua_pushinteger(L, (lua_Integer)prop);
  return 1;
}
