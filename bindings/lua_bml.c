/*
** lua_bml.c -- io/adapt_bml.h for Lua: core.bml_parse(xml) reads one BML
** block into a table, for the realizer in lua/adapt/bml.lua.
**
**   core.bml_parse(xml) -> block | nil, message (naming the line and element)
**   block = { id, character, composition = "merge"|"append"|"replace", priority,
**             warnings = { "line 3: ..." },
**             behaviors = { { kind = "gesture", id, line, target, lexeme, manner,
**                             influence, mode, stance, amount, repetition, duration,
**                             text, words, marks = { { id, word } },
**                             sync = { stroke = { behavior = 2, sync = "end" | nil,
**                                                 mark = "tm1" | nil, offset = 0.2 } } } } }
** A sync constraint without behavior counts from the block's start.
*/
#include <string.h>

#include "core/adapt_analysis.h"
#include "io/adapt_bml.h"
#include "lua_api.h"

static void set_string(lua_State *L, const char *key, const char *value) {
  if (!value[0]) return;
  lua_pushstring(L, value);
  lua_setfield(L, -2, key);
}

static void set_number(lua_State *L, const char *key, float value) {
  if (value < 0) return;
  lua_pushnumber(L, value);
  lua_setfield(L, -2, key);
}

static void push_behavior(lua_State *L, const adapt_bml_block *b, const adapt_bml_behavior *bh) {
  lua_newtable(L);
  lua_pushstring(L, adapt_bml_kind_name(bh->kind));
  lua_setfield(L, -2, "kind");
  set_string(L, "id", bh->id);
  lua_pushinteger(L, bh->line);
  lua_setfield(L, -2, "line");
  set_string(L, "target", bh->target);
  set_string(L, "lexeme", bh->lexeme);
  set_string(L, "manner", bh->manner);
  set_string(L, "influence", bh->influence);
  set_string(L, "mode", bh->mode);
  set_string(L, "stance", bh->stance);
  set_number(L, "amount", bh->amount);
  set_number(L, "repetition", bh->repetition);
  set_number(L, "duration", bh->duration);
  if (bh->kind == ADAPT_BML_SPEECH) {
    lua_pushstring(L, bh->text ? bh->text : "");
    lua_setfield(L, -2, "text");
    lua_pushinteger(L, bh->words);
    lua_setfield(L, -2, "words");
    lua_createtable(L, bh->mark_count, 0);
    for (int m = 0; m < bh->mark_count; m++) {
      lua_createtable(L, 0, 2);
      lua_pushstring(L, bh->marks[m].id);
      lua_setfield(L, -2, "id");
      lua_pushinteger(L, bh->marks[m].word);
      lua_setfield(L, -2, "word");
      lua_rawseti(L, -2, m + 1);
    }
    lua_setfield(L, -2, "marks");
  }
  lua_newtable(L);
  for (int s = 0; s < ADAPT_BML_SYNC_COUNT; s++) {
    const adapt_bml_ref *r = &bh->sync[s];
    if (!r->set) continue;
    lua_createtable(L, 0, 4);
    if (r->behavior >= 0) {
      lua_pushinteger(L, r->behavior + 1);
      lua_setfield(L, -2, "behavior");
      if (r->mark >= 0) lua_pushstring(L, b->behaviors[r->behavior].marks[r->mark].id);
      else lua_pushstring(L, adapt_bml_sync_name(r->sync));
      lua_setfield(L, -2, r->mark >= 0 ? "mark" : "sync");
    }
    lua_pushnumber(L, r->offset);
    lua_setfield(L, -2, "offset");
    lua_setfield(L, -2, adapt_bml_sync_name(s));
  }
  lua_setfield(L, -2, "sync");
}

int l_bml_parse(lua_State *L) {
  size_t n;
  const char *text = luaL_checklstring(L, 1, &n);
  adapt_error err;
  adapt_bml_block *b = adapt_bml_parse(text, n, &err);
  if (!b) return adapt_lua_fail(L, &err, NULL);
  static const char *const COMPOSITION[] = {"merge", "append", "replace"};
  lua_newtable(L);
  set_string(L, "id", b->id);
  set_string(L, "character", b->character);
  lua_pushstring(L, COMPOSITION[b->composition]);
  lua_setfield(L, -2, "composition");
  lua_pushinteger(L, b->priority);
  lua_setfield(L, -2, "priority");
  lua_createtable(L, b->warning_count, 0);
  for (int i = 0; i < b->warning_count; i++) { lua_pushstring(L, b->warnings[i]); lua_rawseti(L, -2, i + 1); }
  lua_setfield(L, -2, "warnings");
  lua_createtable(L, b->count, 0);
  for (int k = 0; k < b->count; k++) { push_behavior(L, b, &b->behaviors[k]); lua_rawseti(L, -2, k + 1); }
  lua_setfield(L, -2, "behaviors");
  adapt_bml_free(b);
  return 1;
}

/* core.head_syncs("nod" | "shake" | "tilt", repeats) -> { seven sync times in
** seconds at the usual length }, duration: the head node's own curves
** (core/adapt_analysis.h), so the realizer plans what the node draws. */
int l_bml_head_syncs(lua_State *L) {
  static const char *const MOVES[] = {"nod", "shake", "tilt", NULL};
  adapt_head_move move = (adapt_head_move)luaL_checkoption(L, 1, NULL, MOVES);
  int repeats = (int)luaL_optinteger(L, 2, 1);
  float u[7], d = adapt_head_duration(move, repeats);
  adapt_head_syncs(move, repeats, u);
  lua_createtable(L, 7, 0);
  for (int i = 0; i < 7; i++) { lua_pushnumber(L, u[i] * d); lua_rawseti(L, -2, i + 1); }
  lua_pushnumber(L, d);
  return 2;
}
