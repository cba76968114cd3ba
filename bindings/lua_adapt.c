/*
** lua_adapt.c -- the `adapt.core` module: the World and Character method
** tables (each the whole of its type's API, in one place) and the module
** functions. The functions live in the binding file of the runtime module
** they expose (lua_api.h). The error rule is in lua_common.h.
*/
#include <string.h>

#include "lua_api.h"

/* World:
**   spawn{ name=, model=, at={x,y,z}, heading=, graph= } -> Character | nil, message
**   find(name) -> Character | nil     characters() -> {Character...}   despawn(c)
**   step([n]) -> running    run{ seconds= | frames= } -> running    on_step(fn(world, t))
**   time()  frame()  dt()  random([m [, n]])  stats() -> updated, skipped  profile([on]) -> seconds per part
**   trace_note(value)  draw_line(a, b [, rgb]) -> true | nil, message  clear_lines()
**   camera{ eye=, target=, fov= }  show{ skeletons=, navigation=, contributions= }
**   load_environment(name [, {at=, heading=}]) -> true | nil, message
**   build_navmesh{...} -> report | nil, message   use_local_navigation{...} -> true | nil, message
**   navigation() -> "detour" | "local" | nil     find_path(a, b) -> {points} | nil, message
**   random_point(center, radius) -> x, y, z | nil, message
**   add_obstacle{ box = {...} | cylinder = {...} } -> id | nil, message   remove_obstacle(id) -> true | nil, message
**   throw{ from=, velocity=, radius=, mass= } -> prop | nil, message   place{ at=, radius=, mass= } -> prop | nil, message
**   prop(id) -> x, y, z, holder | nil    remove_prop(id) -> true | nil, message
**   derive_graph(nodes [, {model=, name=}]) -> graph, table | nil, message
**   check_graph(graph | file [, model]) -> true | nil, message
**   register_filter(name, fn) / register_choreographer(name, {kind=}, fn) -> true | nil, message
**   changes() -> { name, ... } | nil   characters whose navigation status changed, whose graph
**                   raised an event (done_animation, ...), or who left, since the last call
**                   (a scheduler wakes what waits on them)
**   close()
*/
static const luaL_Reg world_methods[] = {
  {"spawn", l_world_spawn}, {"find", l_world_find}, {"characters", l_world_characters}, {"despawn", l_world_despawn},
  {"changes", l_world_changes},
  {"step", l_world_step}, {"run", l_world_run}, {"on_step", l_world_on_step},
  {"time", l_world_time}, {"frame", l_world_frame}, {"dt", l_world_dt}, {"random", l_world_random}, {"stats", l_world_stats},
  {"profile", l_world_profile},
  {"trace_note", l_world_trace_note}, {"draw_line", l_world_draw_line}, {"clear_lines", l_world_clear_lines},
  {"camera", l_world_camera}, {"show", l_world_show},
  {"load_environment", l_assets_load_environment}, {"add_block", l_assets_add_block},
  {"build_navmesh", l_nav_build_navmesh}, {"use_local_navigation", l_nav_use_local}, {"navigation", l_nav_navigation},
  {"find_path", l_nav_find_path}, {"random_point", l_nav_random_point}, {"mark_area", l_nav_mark_area}, {"add_link", l_nav_add_link},
  {"add_obstacle", l_nav_add_obstacle}, {"remove_obstacle", l_nav_remove_obstacle},
  {"throw", l_props_throw}, {"throw_at", l_props_throw_at}, {"hits", l_props_hits}, {"place", l_props_place}, {"prop", l_props_prop}, {"remove_prop", l_props_remove},
  {"derive_graph", l_graph_derive}, {"check_graph", l_graph_check},
  {"register_filter", l_choreo_register_filter}, {"register_choreographer", l_choreo_register_choreographer},
  {"close", l_world_gc}, {NULL, NULL},
};

/* Character (fields: c.name, c.world):
**   position() -> x, y, z   set_position{x,y,z}   heading()   set_heading(r)   velocity() -> x, y, z
**   set_velocity({x,y,z} | nil)   joint_position(name) -> x, y, z | nil, message
**   joints()  clips()  clip_duration(name) -> s | nil, message   exists()   clock()
**   Body layer: reach_for, gaze_at, go_to, face, gesture, head, gaze_influence, play, stop, sit_down, stand_up
**               -> true | nil, message (go_to(nil) stops);  body() -> state;  can_reach(point) -> boolean
**               seat_offset() -> back, height | nil, message
**   props: attach(prop [, joint]), hand_to(other), drop() -> true | nil, message;  held() -> prop | nil
**   navigation: stop_moving()  set_speed(m/s) -> true | nil, message  nav_status() -> status, reason  has_arrived()
**               set_nav{radius, height, max_speed, max_accel, quality, separation} -> true | nil, message  nav_settings()
**   coordinator: send([node,] command, ...) -> n | nil, message   set_weight(name, target [, rate]),
**               set_weight_now(name, v) -> true | nil, message   weight(name) -> now, target | nil, message
**               flag(name)  events()  on(event, fn)  stats()  graph()  graph_state()
**               swap_nodes(a, b) -> true | nil, message   contributions() -> table | nil, message
*/
static const luaL_Reg character_methods[] = {
  {"position", l_char_position}, {"set_position", l_char_set_position}, {"heading", l_char_heading},
  {"set_heading", l_char_set_heading}, {"velocity", l_char_velocity}, {"set_velocity", l_char_set_velocity},
  {"joint_position", l_char_joint_position}, {"joints", l_char_joints}, {"clips", l_char_clips},
  {"clip_duration", l_char_clip_duration}, {"clip_syncs", l_char_clip_syncs}, {"clip_speed", l_char_clip_speed}, {"exists", l_char_exists}, {"clock", l_char_clock},
  {"reach_for", l_body_reach_for}, {"gaze_at", l_body_gaze_at}, {"go_to", l_body_go_to}, {"face", l_body_face},
  {"gesture", l_body_gesture}, {"head", l_body_head}, {"gaze_influence", l_body_gaze_influence}, {"play", l_body_play}, {"stop", l_body_stop},
  {"sit_down", l_body_sit_down}, {"stand_up", l_body_stand_up}, {"body", l_body_state}, {"can_reach", l_body_can_reach}, {"can_see", l_body_can_see},
  {"seat_offset", l_body_seat_offset},
  {"follow_footsteps", l_steps_follow}, {"feet", l_steps_feet}, {"gait_limits", l_steps_limits}, {"plan_footsteps", l_steps_plan},
  {"attach", l_body_attach}, {"hand_to", l_body_hand_to}, {"drop", l_body_drop}, {"held", l_body_held},
  {"stop_moving", l_nav_stop_moving}, {"set_speed", l_nav_set_speed}, {"nav_status", l_nav_status},
  {"set_nav", l_nav_set_nav}, {"nav_settings", l_nav_settings},
  {"has_arrived", l_nav_has_arrived},
  {"send", l_coord_send}, {"set_weight", l_coord_set_weight}, {"set_weight_now", l_coord_set_weight_now},
  {"weight", l_coord_weight}, {"flag", l_coord_flag}, {"events", l_coord_events}, {"on", l_coord_on},
  {"stats", l_coord_stats}, {"graph", l_coord_graph}, {"graph_state", l_coord_graph_state},
  {"swap_nodes", l_coord_swap_nodes}, {"contributions", l_coord_contributions},
  {NULL, NULL},
};

static int l_add_character_method(lua_State *L);

/* core.lua_budget([instructions]) -> the budget of each call into Lua from
** the runtime (sets it when given; <= 0: none) */
static int l_lua_budget(lua_State *L) {
  if (!lua_isnoneornil(L, 1)) adapt_lua_set_budget(L, (long long)luaL_checkinteger(L, 1));
  lua_pushinteger(L, (lua_Integer)adapt_lua_budget(L));
  return 1;
}

static int l_contained(lua_State *L) { return adapt_lua_push_contained(L); }

static const luaL_Reg module_functions[] = {
  {"lua_budget", l_lua_budget}, {"contained", l_contained},
  {"world", l_world_new}, {"bml_parse", l_bml_parse}, {"bml_head_syncs", l_bml_head_syncs}, {"add_character_method", l_add_character_method}, {"asset_dirs", l_assets_dirs}, {"json", l_json_encode},
  {"file_stamp", l_watch_file_stamp}, {"wall_clock", l_watch_wall_clock}, {"watcher", l_watch_watcher},
  {NULL, NULL},
};

/* add_character_method(name, fn): a Character method written in Lua (the
** BML realizer's c:bml). Replacing a method is misuse and raises; adding the
** same name again (a module reloaded) replaces the Lua one. */
static int l_add_character_method(lua_State *L) {
  const char *name = luaL_checkstring(L, 1);
  luaL_checktype(L, 2, LUA_TFUNCTION);
  for (const luaL_Reg *r = character_methods; r->name; r++)
    if (!strcmp(r->name, name)) return luaL_error(L, "add_character_method: '%s' is a built-in method", name);
  lua_getfield(L, LUA_REGISTRYINDEX, "adapt.character_methods");
  lua_pushvalue(L, 2);
  lua_setfield(L, -2, name);
  return 0;
}

/* api() -> {World = {names}, Character = {names}}: for specs and tools. */
static int l_api(lua_State *L) {
  lua_createtable(L, 0, 2);
  const luaL_Reg *lists[2] = {world_methods, character_methods};
  const char *names[2] = {"World", "Character"};
  for (int k = 0; k < 2; k++) {
    lua_newtable(L);
    int i = 0;
    for (const luaL_Reg *r = lists[k]; r->name; r++) { lua_pushstring(L, r->name); lua_rawseti(L, -2, ++i); }
    lua_setfield(L, -2, names[k]);
  }
  return 1;
}

int luaopen_adapt_core(lua_State *L) {
  if (luaL_newmetatable(L, ADAPT_WORLD_MT)) {
    static const luaL_Reg meta[] = {{"__gc", l_world_gc}, {"__close", l_world_gc}, {"__tostring", l_world_tostring}, {NULL, NULL}};
    luaL_setfuncs(L, meta, 0);
    luaL_newlib(L, world_methods);
    lua_setfield(L, -2, "__index");
  }
  lua_pop(L, 1);
  if (luaL_newmetatable(L, ADAPT_CHARACTER_MT)) {
    luaL_newlib(L, character_methods);
    lua_pushvalue(L, -1);
    lua_setfield(L, LUA_REGISTRYINDEX, "adapt.character_methods"); /* for add_character_method */
    lua_pushcclosure(L, l_char_index, 1); /* fields first, then the methods (upvalue 1) */
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, l_char_tostring);
    lua_setfield(L, -2, "__tostring");
  }
  lua_pop(L, 1);
  adapt_lua_open_watcher(L);
  adapt_lua_init_worlds(L);
  luaL_newlib(L, module_functions);
  lua_pushcfunction(L, l_api);
  lua_setfield(L, -2, "api");
  lua_pushliteral(L, ADAPT_VERSION);
  lua_setfield(L, -2, "version");
  return 1;
}
