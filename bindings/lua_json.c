/*
** lua_json.c -- Lua tables <-> cJSON, so a graph authored as a Lua table and
** one read from a JSON file go through the same builder (one schema).
**
** Tables with keys 1..n (and no others) become arrays; other tables become
** objects with string keys. Functions, userdata and cycles are errors that
** name the path of the bad value ("nodes[3].params.fn").
*/
#include <lauxlib.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lua_json.h"
#include "lua_api.h"

static bool is_array(lua_State *L, int idx, int *n) {
  lua_Integer count = 0, max = 0;
  lua_pushnil(L);
  while (lua_next(L, idx)) {
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TNUMBER || !lua_isinteger(L, -1)) { lua_pop(L, 1); return false; }
    lua_Integer k = lua_tointeger(L, -1);
    if (k < 1) { lua_pop(L, 1); return false; }
    if (k > max) max = k;
    count++;
  }
  *n = (int)count;
  return count == max;
}

static int by_name(const void *a, const void *b) {
  return strcmp((*(cJSON *const *)a)->string, (*(cJSON *const *)b)->string);
}

/* Object members in name order: Lua's table order changes from run to run
   (string hashes are seeded), and traces must be byte-identical. */
static void sort_members(cJSON *o) {
  int n = 0;
  for (cJSON *c = o->child; c; c = c->next) n++;
  if (n < 2) return;
  cJSON **v = malloc(sizeof *v * (size_t)n);
  if (!v) return; /* unsorted but complete */
  n = 0;
  for (cJSON *c = o->child; c; c = c->next) v[n++] = c;
  qsort(v, (size_t)n, sizeof *v, by_name);
  for (int i = 0; i < n; i++) {
    v[i]->prev = i > 0 ? v[i - 1] : v[n - 1]; /* cJSON: the first child's prev is the last */
    v[i]->next = i + 1 < n ? v[i + 1] : NULL;
  }
  o->child = v[0];
  free(v);
}

static cJSON *convert(lua_State *L, int idx, int depth, char *path, size_t cap, char *err, size_t errcap) {
  idx = lua_absindex(L, idx);
  switch (lua_type(L, idx)) {
    case LUA_TNIL: return cJSON_CreateNull();
    case LUA_TBOOLEAN: return cJSON_CreateBool(lua_toboolean(L, idx));
    case LUA_TNUMBER: {
      double v = lua_tonumber(L, idx);
      if (!isfinite(v)) { snprintf(err, errcap, "%s: numbers must be finite", path[0] ? path : "value"); return NULL; }
      return cJSON_CreateNumber(v);
    }
    case LUA_TSTRING: return cJSON_CreateString(lua_tostring(L, idx));
    case LUA_TTABLE: break;
    default:
      snprintf(err, errcap, "%s: a %s has no JSON form", path[0] ? path : "value", luaL_typename(L, idx));
      return NULL;
  }
  if (depth > 32) { snprintf(err, errcap, "%s: nested too deeply (a cycle?)", path); return NULL; }
  if (!lua_checkstack(L, 4)) { snprintf(err, errcap, "%s: no room on the Lua stack", path); return NULL; }
  size_t base = strlen(path);
  int n;
  cJSON *out;
  if (is_array(L, idx, &n) && n > 0) {
    out = cJSON_CreateArray();
    for (int i = 1; i <= n; i++) {
      snprintf(path + base, cap - base, "[%d]", i);
      lua_rawgeti(L, idx, i);
      cJSON *v = convert(L, -1, depth + 1, path, cap, err, errcap);
      lua_pop(L, 1);
      if (!v) { cJSON_Delete(out); return NULL; }
      cJSON_AddItemToArray(out, v);
    }
  } else {
    out = cJSON_CreateObject();
    lua_pushnil(L);
    while (lua_next(L, idx)) {
      if (lua_type(L, -2) != LUA_TSTRING) {
        lua_pop(L, 2);
        snprintf(err, errcap, "%s: mixes list entries and named fields", path[0] ? path : "table");
        cJSON_Delete(out);
        return NULL;
      }
      snprintf(path + base, cap - base, "%s%s", base ? "." : "", lua_tostring(L, -2));
      cJSON *v = convert(L, -1, depth + 1, path, cap, err, errcap);
      if (!v) { lua_pop(L, 2); cJSON_Delete(out); return NULL; }
      cJSON_AddItemToObject(out, lua_tostring(L, -2), v);
      lua_pop(L, 1);
    }
    sort_members(out);
  }
  path[base] = '\0';
  return out;
}

cJSON *adapt_lua_to_json(lua_State *L, int idx, char *err, size_t errcap) {
  char path[256] = "";
  return convert(L, idx, 0, path, sizeof path, err, errcap);
}

void adapt_lua_push_json(lua_State *L, const cJSON *v) {
  luaL_checkstack(L, 3, "json: nested too deeply"); /* cJSON stops at 1000 levels */
  if (cJSON_IsArray(v)) {
    lua_createtable(L, cJSON_GetArraySize(v), 0);
    int i = 1;
    const cJSON *e;
    cJSON_ArrayForEach(e, v) { adapt_lua_push_json(L, e); lua_rawseti(L, -2, i++); }
  } else if (cJSON_IsObject(v)) {
    lua_newtable(L);
    const cJSON *e;
    cJSON_ArrayForEach(e, v) { adapt_lua_push_json(L, e); lua_setfield(L, -2, e->string); }
  } else if (cJSON_IsString(v)) lua_pushstring(L, v->valuestring);
  else if (cJSON_IsNumber(v)) {
    double d = v->valuedouble;
    if (d == floor(d) && fabs(d) < 9e15) lua_pushinteger(L, (lua_Integer)d);
    else lua_pushnumber(L, d);
  } else if (cJSON_IsBool(v)) lua_pushboolean(L, cJSON_IsTrue(v));
  else lua_pushnil(L);
}

/* core.json(value [, pretty]) -> the value as JSON text (keys in order) */
int l_json_encode(lua_State *L) {
  luaL_checkany(L, 1);
  char err[256];
  cJSON *v = adapt_lua_to_json(L, 1, err, sizeof err);
  if (!v) return luaL_error(L, "json: %s", err);
  char *text = lua_toboolean(L, 2) ? cJSON_Print(v) : cJSON_PrintUnformatted(v);
  cJSON_Delete(v);
  if (!text) return luaL_error(L, "json: out of memory");
  lua_pushstring(L, text);
  free(text);
  return 1;
}

