/*
** lua_choreo.c -- node types written in Lua (anim/adapt_choreo.h):
** filters and choreographers registered per World.
**
**   world:register_filter("lean", function(pose, joints, node) ... end)
**
** registers a filter type usable in graphs ({ filter = "lean", input = ... }).
** Each step, fn gets the pose as a list of joint_count entries
** {px, py, pz, qx, qy, qz, qw} (local to the parent, in skeleton order),
** `joints` mapping names to indices (and indices to names), and the node
** name; it edits the pose in place. This is the slow path, meant for
** prototyping. An error in fn is reported once on stderr (with its
** traceback) and the filter then passes the pose through unchanged.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lua_api.h"

typedef struct lua_filter {
  adapt_lua_world *world;
  int fn_ref;
  char name[ADAPT_NAME_MAX];
  bool failed;
} lua_filter;

static void lua_filter_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)state; (void)in;
  lua_filter *f = ctx->type_user;
  lua_State *L = f->world->running;
  if (f->failed || !L) return;
  int top = lua_gettop(L);
  lua_rawgeti(L, LUA_REGISTRYINDEX, f->fn_ref);
  int J = ctx->skeleton->joint_count;
  lua_createtable(L, J, 0);
  for (int j = 0; j < J; j++) {
    const float *x = &out[j].t.x;
    lua_createtable(L, 7, 0);
    for (int k = 0; k < 7; k++) { lua_pushnumber(L, x[k]); lua_rawseti(L, -2, k + 1); }
    lua_rawseti(L, -2, j + 1);
  }
  lua_createtable(L, J, J);
  for (int j = 0; j < J; j++) {
    lua_pushstring(L, ctx->skeleton->names[j]);
    lua_pushvalue(L, -1);
    lua_rawseti(L, -3, j + 1);
    lua_pushinteger(L, j + 1);
    lua_rawset(L, -3);
  }
  lua_pushstring(L, ctx->node);
  lua_pushvalue(L, -3); /* keep the pose table after the call */
  lua_insert(L, top + 1);
  char what[ADAPT_NAME_MAX * 2 + 32];
  snprintf(what, sizeof what, "filter '%s' (node '%s')", f->name, ctx->node);
  if (!adapt_lua_contain(L, adapt_lua_guarded(L, 3, 0, what), what)) {
    fprintf(stderr, "adapt: filter '%s' (node '%s') now passes the pose through\n", f->name, ctx->node);
    f->failed = true;
    lua_settop(L, top);
    return;
  }
  /* read every joint first: a bad one (not 7 numbers, or not finite: a NaN
     would poison everything blended after it) leaves the pose as it came */
  adapt_xform got[ADAPT_MAX_JOINTS];
  for (int j = 0; j < J; j++) {
    float v[7];
    lua_rawgeti(L, top + 1, j + 1);
    bool ok = lua_istable(L, -1);
    for (int k = 0; ok && k < 7; k++) {
      lua_rawgeti(L, -1, k + 1);
      int isnum;
      v[k] = (float)lua_tonumberx(L, -1, &isnum);
      ok = isnum && isfinite(v[k]);
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
    if (!ok) {
      fprintf(stderr, "adapt: filter '%s' (node '%s') left joint %d not 7 finite numbers; the pose passes through\n", f->name, ctx->node, j + 1);
      f->failed = true;
      lua_settop(L, top);
      return;
    }
    got[j].t = adapt_v3(v[0], v[1], v[2]);
    got[j].r = adapt_q_normalize(adapt_q(v[3], v[4], v[5], v[6]));
  }
  memcpy(out, got, sizeof(adapt_xform) * (size_t)J);
  lua_settop(L, top);
}

/*
** Choreographers written in Lua:
**
**   world:register_choreographer("sway", { kind = "transformer" }, function(pose, info) ... end)
**
** pose is one flat list of 7 numbers per covered joint (px, py, pz, qx, qy,
** qz, qw, in the shadow's order: info.joints names them, info.index maps a
** name to its position 1..n): a generator finds its own last pose there, a
** transformer the pose the graph handed it. fn edits it in place; one call a
** step, no per-joint calls. info also has dt, node, velocity {x, y, z} and
** heading. Errors are reported once and the node then holds its pose.
*/
static void lua_choreo_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)state;
  lua_filter *f = ctx->type_user;
  lua_State *L = f->world->running;
  if (f->failed || !L) { if (in) for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = in[ctx->shadow->joints[k]]; return; }
  int top = lua_gettop(L), n = ctx->shadow->covered_count;
  lua_rawgeti(L, LUA_REGISTRYINDEX, f->fn_ref);
  lua_createtable(L, n * 7, 0);
  for (int k = 0; k < n; k++) {
    const float *x = in ? &in[ctx->shadow->joints[k]].t.x : &out[k].t.x;
    for (int c = 0; c < 7; c++) { lua_pushnumber(L, x[c]); lua_rawseti(L, -2, k * 7 + c + 1); }
  }
  int pose_idx = lua_gettop(L);
  lua_createtable(L, 0, 8);
  lua_pushnumber(L, ctx->dt); lua_setfield(L, -2, "dt");
  lua_pushstring(L, ctx->node); lua_setfield(L, -2, "node");
  lua_pushnumber(L, ctx->heading); lua_setfield(L, -2, "heading");
  lua_createtable(L, 3, 0);
  lua_pushnumber(L, ctx->root_velocity.x); lua_rawseti(L, -2, 1);
  lua_pushnumber(L, ctx->root_velocity.y); lua_rawseti(L, -2, 2);
  lua_pushnumber(L, ctx->root_velocity.z); lua_rawseti(L, -2, 3);
  lua_setfield(L, -2, "velocity");
  lua_createtable(L, n, 0);
  lua_createtable(L, 0, n);
  for (int k = 0; k < n; k++) {
    lua_pushstring(L, ctx->skeleton->names[ctx->shadow->joints[k]]);
    lua_pushvalue(L, -1);
    lua_rawseti(L, -4, k + 1);
    lua_pushinteger(L, k + 1);
    lua_rawset(L, -3);
  }
  lua_setfield(L, -3, "index");
  lua_setfield(L, -2, "joints");
  lua_pushvalue(L, pose_idx);
  lua_insert(L, top + 1); /* keep the pose after the call */
  char what[ADAPT_NAME_MAX * 2 + 32];
  snprintf(what, sizeof what, "choreographer '%s' (node '%s')", f->name, ctx->node);
  if (!adapt_lua_contain(L, adapt_lua_guarded(L, 2, 0, what), what)) {
    fprintf(stderr, "adapt: choreographer '%s' (node '%s') now holds its pose\n", f->name, ctx->node);
    f->failed = true;
    lua_settop(L, top);
    return;
  }
  for (int k = 0; k < n; k++) {
    float v[7];
    bool ok = true;
    for (int c = 0; c < 7 && ok; c++) {
      lua_rawgeti(L, top + 1, k * 7 + c + 1);
      int isnum;
      v[c] = (float)lua_tonumberx(L, -1, &isnum);
      ok = isnum && isfinite(v[c]);
      lua_pop(L, 1);
    }
    if (!ok) {
      fprintf(stderr, "adapt: choreographer '%s' (node '%s') left joint %d's numbers broken; it now holds its pose\n", f->name, ctx->node, k + 1);
      f->failed = true;
      break;
    }
    out[k].t = adapt_v3(v[0], v[1], v[2]);
    out[k].r = adapt_q_normalize(adapt_q(v[3], v[4], v[5], v[6]));
  }
  lua_settop(L, top);
}

static int register_lua_type(lua_State *L, const char *name, adapt_choreo_kind kind, int fn_index,
                             void (*update)(void *, adapt_choreo_context *, const adapt_xform *, adapt_xform *)) {
  adapt_lua_world *w = adapt_lua_checkworld(L, 1);
  luaL_argcheck(L, strlen(name) > 0 && strlen(name) < ADAPT_NAME_MAX, 2, "a name of 1 to 63 bytes");
  const adapt_choreo_type *existing = adapt_registry_find(adapt_world_registry(w->world), name);
  if (existing && existing->update != lua_filter_update && existing->update != lua_choreo_update)
    return adapt_lua_failf(L, "'%s' is a built-in type", name);
  lua_getiuservalue(L, 1, ADAPT_WORLD_UV_FILTERS);
  lua_filter *f = lua_newuserdatauv(L, sizeof *f, 0);
  memset(f, 0, sizeof *f);
  f->world = w;
  snprintf(f->name, sizeof f->name, "%s", name);
  lua_pushvalue(L, fn_index);
  f->fn_ref = luaL_ref(L, LUA_REGISTRYINDEX);
  lua_setfield(L, -2, name);
  adapt_choreo_type t;
  memset(&t, 0, sizeof t);
  t.name = f->name;
  t.kind = kind;
  t.update = update;
  t.user = f;
  t.main_thread = true; /* it calls into Lua */
  adapt_error err;
  if (!adapt_registry_add(adapt_world_registry(w->world), &t, &err)) return adapt_lua_fail(L, &err, NULL);
  return adapt_lua_ok(L);
}

int l_choreo_register_choreographer(lua_State *L) {
  adapt_lua_checkworld(L, 1);
  const char *name = luaL_checkstring(L, 2);
  luaL_checktype(L, 3, LUA_TTABLE);
  luaL_checktype(L, 4, LUA_TFUNCTION);
  lua_getfield(L, 3, "kind");
  const char *kind = luaL_optstring(L, -1, "generator");
  lua_pop(L, 1);
  adapt_choreo_kind k;
  if (!strcmp(kind, "generator")) k = ADAPT_GENERATOR;
  else if (!strcmp(kind, "transformer")) k = ADAPT_TRANSFORMER;
  else return luaL_error(L, "register_choreographer: kind must be \"generator\" or \"transformer\", not '%s'", kind);
  return register_lua_type(L, name, k, 4, lua_choreo_update);
}

int l_choreo_register_filter(lua_State *L) {
  adapt_lua_checkworld(L, 1);
  luaL_checkstring(L, 2);
  luaL_checktype(L, 3, LUA_TFUNCTION);
  return register_lua_type(L, lua_tostring(L, 2), ADAPT_FILTER, 3, lua_filter_update);
}
