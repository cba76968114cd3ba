/*
** lua_common.c -- argument helpers, the error rule, protected calls and the
** host hook, shared by every binding file.
*/
#include <math.h>
#include <stdio.h>
#include <stdarg.h>
#include <string.h>

#include "lua_common.h"

static const char *const HOST_KEY = "adapt.host";

int adapt_lua_fail(lua_State *L, const adapt_error *err, const char *what) {
  if (err->status == ADAPT_ERR_NOT_FOUND || err->status == ADAPT_ERR_IO || err->status == ADAPT_ERR_FORMAT ||
      err->status == ADAPT_ERR_UNSUPPORTED) {
    lua_pushboolean(L, 1);
    lua_setfield(L, LUA_REGISTRYINDEX, ADAPT_LUA_ASSET_ERROR_KEY);
  }
  luaL_pushfail(L);
  if (what) lua_pushfstring(L, "%s: %s", what, err->message);
  else lua_pushstring(L, err->message);
  return 2;
}

int adapt_lua_failf(lua_State *L, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  luaL_pushfail(L);
  lua_pushvfstring(L, fmt, ap);
  va_end(ap);
  return 2;
}

int adapt_lua_ok(lua_State *L) {
  lua_pushboolean(L, 1);
  return 1;
}

/* ---- protected calls (lua.c's docall) ---- */

static int msghandler(lua_State *L) {
  const char *msg = lua_tostring(L, 1);
  if (msg == NULL) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

int adapt_lua_pcall(lua_State *L, int nargs, int nresults) {
  int base = lua_gettop(L) - nargs;
  lua_pushcfunction(L, msghandler);
  lua_insert(L, base);
  int status = lua_pcall(L, nargs, nresults, base);
  lua_remove(L, base);
  return status;
}

/* ---- budgets and contained errors ---- */

typedef struct budget {
  long long per_call, left;  /* instructions each call may take; left in this one */
  const char *what;          /* the call under way, for the message */
  int depth;                 /* guarded calls under way (nested ones share the first's budget) */
  int errors;                /* contained errors so far */
} budget;

static const char *const BUDGET_KEY = "adapt.budget";
#define BUDGET_STRIDE 1000   /* the hook runs every this many instructions */

static budget *budget_of(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, BUDGET_KEY);
  budget *b = lua_touserdata(L, -1);
  lua_pop(L, 1);
  if (!b) {
    b = lua_newuserdatauv(L, sizeof *b, 0);
    memset(b, 0, sizeof *b);
    b->per_call = ADAPT_LUA_DEFAULT_BUDGET;
    lua_setfield(L, LUA_REGISTRYINDEX, BUDGET_KEY);
  }
  return b;
}

static void budget_hook(lua_State *L, lua_Debug *ar) {
  (void)ar;
  budget *b = budget_of(L);
  if (b->depth == 0 || b->per_call <= 0) return; /* a coroutine made under a budget, running outside one */
  if ((b->left -= BUDGET_STRIDE) > 0) return;
  b->left = b->per_call; /* the caller may finish what it was doing */
  luaL_error(L, "budget exceeded in %s (%I instructions; adapt run --lua-budget)", b->what ? b->what : "a call into Lua", (LUA_INTEGER)b->per_call);
}

void adapt_lua_set_budget(lua_State *L, long long instructions) { budget_of(L)->per_call = instructions; }
long long adapt_lua_budget(lua_State *L) { return budget_of(L)->per_call; }

int adapt_lua_guarded(lua_State *L, int nargs, int nresults, const char *what) {
  budget *b = budget_of(L);
  bool outer = b->depth == 0;
  const char *was = b->what;
  if (outer) {
    b->left = b->per_call;
    b->what = what;
    if (b->per_call > 0) lua_sethook(L, budget_hook, LUA_MASKCOUNT, BUDGET_STRIDE);
  }
  b->depth++;
  int status = adapt_lua_pcall(L, nargs, nresults);
  b->depth--;
  if (outer) {
    lua_sethook(L, NULL, 0, 0);
    b->what = was;
  }
  return status;
}

bool adapt_lua_contain(lua_State *L, int status, const char *what) {
  if (status == LUA_OK) return true;
  budget *b = budget_of(L);
  b->errors++;
  /* the first time in full (with its traceback), then a count every hundred */
  lua_getfield(L, LUA_REGISTRYINDEX, "adapt.reported");
  if (!lua_istable(L, -1)) { lua_pop(L, 1); lua_newtable(L); lua_pushvalue(L, -1); lua_setfield(L, LUA_REGISTRYINDEX, "adapt.reported"); }
  lua_Integer seen = (lua_getfield(L, -1, what), lua_tointeger(L, -1));
  lua_pop(L, 1);
  lua_pushinteger(L, seen + 1);
  lua_setfield(L, -2, what);
  lua_pop(L, 1);
  const char *msg = lua_tostring(L, -1) ? lua_tostring(L, -1) : "?";
  if (seen == 0) fprintf(stderr, "adapt: %s failed (the scene goes on): %s\n", what, msg);
  else if ((seen + 1) % 100 == 0) fprintf(stderr, "adapt: %s has failed %lld times\n", what, (long long)(seen + 1));
  /* the last 32, for adapt.contained() (tests, the inspector) */
  lua_getfield(L, LUA_REGISTRYINDEX, "adapt.contained");
  if (!lua_istable(L, -1)) { lua_pop(L, 1); lua_newtable(L); lua_pushvalue(L, -1); lua_setfield(L, LUA_REGISTRYINDEX, "adapt.contained"); }
  lua_Integer n = (lua_Integer)lua_rawlen(L, -1);
  if (n >= 32) { /* drop the oldest */
    for (lua_Integer i = 1; i < n; i++) { lua_rawgeti(L, -1, i + 1); lua_rawseti(L, -2, i); }
    lua_pushnil(L); lua_rawseti(L, -2, n); n--;
  }
  lua_createtable(L, 0, 2);
  lua_pushstring(L, what); lua_setfield(L, -2, "what");
  lua_pushvalue(L, -3); lua_setfield(L, -2, "message");
  lua_rawseti(L, -2, n + 1);
  lua_pop(L, 2); /* the list, the message */
  return false;
}

int adapt_lua_push_contained(lua_State *L) {
  if (lua_getfield(L, LUA_REGISTRYINDEX, "adapt.contained") != LUA_TTABLE) { lua_pop(L, 1); lua_newtable(L); }
  return 1;
}

adapt_lua_host *adapt_lua_get_host(lua_State *L) {
  lua_getfield(L, LUA_REGISTRYINDEX, HOST_KEY);
  adapt_lua_host *h = lua_touserdata(L, -1);
  lua_pop(L, 1);
  return h;
}

void adapt_lua_set_host(lua_State *L, adapt_lua_host *host) {
  lua_pushlightuserdata(L, host);
  lua_setfield(L, LUA_REGISTRYINDEX, HOST_KEY);
}

/* ---- arguments ---- */

adapt_vec3 adapt_lua_checkvec3(lua_State *L, int idx, const char *what) {
  if (!lua_istable(L, idx)) luaL_error(L, "%s must be a table {x, y, z}", what);
  float v[3];
  for (int i = 0; i < 3; i++) {
    lua_rawgeti(L, idx, i + 1);
    int ok;
    v[i] = (float)lua_tonumberx(L, -1, &ok);
    if (!ok && !lua_isnil(L, -1)) luaL_error(L, "%s[%d] must be a number", what, i + 1);
    if (!ok) v[i] = 0;
    if (!isfinite(v[i])) luaL_error(L, "%s[%d] must be finite", what, i + 1);
    lua_pop(L, 1);
  }
  return adapt_v3(v[0], v[1], v[2]);
}

void adapt_lua_pushvec3(lua_State *L, adapt_vec3 v) {
  lua_pushnumber(L, v.x);
  lua_pushnumber(L, v.y);
  lua_pushnumber(L, v.z);
}

void adapt_lua_pushpoint(lua_State *L, adapt_vec3 p) {
  lua_createtable(L, 3, 0);
  lua_pushnumber(L, p.x); lua_rawseti(L, -2, 1);
  lua_pushnumber(L, p.y); lua_rawseti(L, -2, 2);
  lua_pushnumber(L, p.z); lua_rawseti(L, -2, 3);
}

float adapt_lua_optfinite(lua_State *L, int idx, float fallback) {
  if (lua_isnoneornil(L, idx)) return fallback;
  double v = luaL_checknumber(L, idx);
  luaL_argcheck(L, isfinite(v), idx, "must be a finite number");
  return (float)v;
}

float adapt_lua_field_number(lua_State *L, int t, const char *k, float fallback) {
  lua_getfield(L, t, k);
  float v = fallback;
  if (!lua_isnil(L, -1)) {
    int ok;
    double d = lua_tonumberx(L, -1, &ok);
    if (!ok || !isfinite(d)) luaL_error(L, "'%s' must be a finite number", k);
    v = (float)d;
  }
  lua_pop(L, 1);
  return v;
}

adapt_target adapt_lua_checktarget(lua_State *L, int idx, const char *what) {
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

adapt_lua_world *adapt_lua_checkworld(lua_State *L, int idx) {
  adapt_lua_world *w = luaL_checkudata(L, idx, ADAPT_WORLD_MT);
  if (!w->world) luaL_error(L, "the world has been closed");
  return w;
}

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
