/*
** lua_api.h -- every function the `adapt.core` module exposes, by binding
** file; each file mirrors one runtime module. lua_adapt.c registers them,
** all World methods in one table and all Character methods in another.
*/
#ifndef ADAPT_LUA_API_H
#define ADAPT_LUA_API_H

#include "lua_common.h"

/* lua_world.c -- world/adapt_world.h: the World type, the step */
int l_world_new(lua_State *L);
int l_world_gc(lua_State *L);
int l_world_tostring(lua_State *L);
int l_world_spawn(lua_State *L);
int l_world_find(lua_State *L);
int l_world_characters(lua_State *L);
int l_world_changes(lua_State *L);
int l_world_despawn(lua_State *L);
int l_world_step(lua_State *L);
int l_world_run(lua_State *L);
int l_world_on_step(lua_State *L);
int l_world_time(lua_State *L);
int l_world_frame(lua_State *L);
int l_world_dt(lua_State *L);
int l_world_random(lua_State *L);
int l_world_trace_note(lua_State *L);
int l_world_draw_line(lua_State *L);
int l_world_clear_lines(lua_State *L);
int l_world_camera(lua_State *L);
int l_world_show(lua_State *L);
int l_world_stats(lua_State *L);
int l_world_profile(lua_State *L);
void adapt_lua_init_worlds(lua_State *L);

/* lua_assets.c -- world/adapt_assets.h, world/adapt_ground.h */
int l_assets_dirs(lua_State *L);
int l_assets_load_environment(lua_State *L);
int l_assets_add_block(lua_State *L);
/* Fills desc's asset folders (the World's own list, ADAPT_ASSET_PATH, the
** built-in folders) into store. */
void adapt_lua_asset_dirs(lua_State *L, int world_table, adapt_world_desc *desc, char store[][512]);

/* lua_character.c -- world/adapt_character.h */
int l_char_index(lua_State *L);
int l_char_tostring(lua_State *L);
int l_char_position(lua_State *L);
int l_char_set_position(lua_State *L);
int l_char_heading(lua_State *L);
int l_char_set_heading(lua_State *L);
int l_char_velocity(lua_State *L);
int l_char_set_velocity(lua_State *L);
int l_char_joint_position(lua_State *L);
int l_char_joints(lua_State *L);
int l_char_clips(lua_State *L);
int l_char_clip_duration(lua_State *L);
int l_char_clip_syncs(lua_State *L);
int l_char_clip_speed(lua_State *L);
int l_char_exists(lua_State *L);
int l_char_clock(lua_State *L);

/* lua_coord.c -- anim/adapt_coord.h: messages, weights, flags, events */
int l_coord_send(lua_State *L);
int l_coord_set_weight(lua_State *L);
int l_coord_set_weight_now(lua_State *L);
int l_coord_weight(lua_State *L);
int l_coord_flag(lua_State *L);
int l_coord_events(lua_State *L);
int l_coord_on(lua_State *L);
int l_coord_stats(lua_State *L);
int l_coord_graph(lua_State *L);
int l_coord_graph_state(lua_State *L);
int l_coord_swap_nodes(lua_State *L);
int l_coord_contributions(lua_State *L);

/* lua_body.c -- world/adapt_body.h: the Body layer */
int l_body_reach_for(lua_State *L);
int l_body_gaze_at(lua_State *L);
int l_body_go_to(lua_State *L);
int l_body_face(lua_State *L);
int l_body_gesture(lua_State *L);
int l_body_gaze_influence(lua_State *L);
int l_body_head(lua_State *L);
int l_body_play(lua_State *L);
int l_body_stop(lua_State *L);
int l_body_sit_down(lua_State *L);
int l_body_stand_up(lua_State *L);
int l_body_state(lua_State *L);
int l_body_can_reach(lua_State *L);
int l_body_can_see(lua_State *L);
int l_body_seat_offset(lua_State *L);
int l_body_attach(lua_State *L);
int l_body_hand_to(lua_State *L);
int l_body_drop(lua_State *L);
int l_body_held(lua_State *L);

/* lua_footsteps.c -- footsteps (world/adapt_body.h, core/adapt_footstep.h) */
int l_steps_follow(lua_State *L);
int l_steps_feet(lua_State *L);
int l_steps_limits(lua_State *L);
int l_steps_plan(lua_State *L);
/* c:go_to(point, {footsteps = true, ...}): plans (as plan_footsteps) and follows */
int adapt_lua_go_to_footsteps(lua_State *L);
void adapt_lua_checkfootprint(lua_State *L, int idx, int step, adapt_footprint *p);
void adapt_lua_pushfootprint(lua_State *L, const adapt_footprint *p);
/* lua_nav.c -- nav/adapt_nav.h and the world's navigation */
int l_nav_build_navmesh(lua_State *L);
int l_nav_use_local(lua_State *L);
int l_nav_navigation(lua_State *L);
int l_nav_find_path(lua_State *L);
int l_nav_random_point(lua_State *L);
int l_nav_add_obstacle(lua_State *L);
int l_nav_remove_obstacle(lua_State *L);
int l_nav_stop_moving(lua_State *L);
int l_nav_set_speed(lua_State *L);
int l_nav_status(lua_State *L);
int l_nav_set_nav(lua_State *L);
int l_nav_settings(lua_State *L);
/* The table at t as navigation settings (lua_nav.c); misuse raises. */
void adapt_lua_check_nav_settings(lua_State *L, int t, adapt_world *w, adapt_nav_agent_desc *d);
int l_nav_mark_area(lua_State *L);
int l_nav_add_link(lua_State *L);
int l_nav_has_arrived(lua_State *L);

/* lua_props.c -- world/adapt_props.h */
int l_props_throw(lua_State *L);
int l_props_throw_at(lua_State *L);
int l_props_hits(lua_State *L);
int l_props_place(lua_State *L);
int l_props_prop(lua_State *L);
int l_props_remove(lua_State *L);

/* lua_graph.c -- anim/adapt_graph.h */
int l_graph_derive(lua_State *L);
int l_graph_check(lua_State *L);

/* lua_choreo.c -- anim/adapt_choreo.h: node types written in Lua */
int l_choreo_register_filter(lua_State *L);
int l_choreo_register_choreographer(lua_State *L);

/* lua_json.c -- JSON text from Lua values */
int l_json_encode(lua_State *L);

/* lua_watch.c -- files and clocks for hot reload */
int l_watch_file_stamp(lua_State *L);
int l_watch_watcher(lua_State *L);
int l_watch_wall_clock(lua_State *L);
void adapt_lua_open_watcher(lua_State *L);

/* lua_bml.c -- io/adapt_bml.h: core.bml_parse */
int l_bml_parse(lua_State *L);
int l_bml_head_syncs(lua_State *L);

#endif
