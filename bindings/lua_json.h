/*
** lua_json.h -- Lua values <-> cJSON (the bindings', and the adapt host's run
** summaries).
*/
#ifndef ADAPT_LUA_JSON_H
#define ADAPT_LUA_JSON_H

#include <cjson/cJSON.h>
#include <lua.h>
#include <stdbool.h>
#include <stddef.h>

/* NULL with a message naming the bad value's path in err. */
cJSON *adapt_lua_to_json(lua_State *L, int idx, char *err, size_t errcap);
void adapt_lua_push_json(lua_State *L, const cJSON *value);

#endif
