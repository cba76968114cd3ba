/*
** adapt_character.c -- a character's movement and orientation, and its step
** (see adapt_character.h). The only writer of the fields that header gives
** to "the step" and to "the functions below".
*/
#include "world/world_state.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void world_character_init(adapt_character *c) {
  c->root_motion = true;
  c->agent = -1;
  c->facing = ADAPT_FACE_MOVEMENT;
  c->turn_rate = 120.0f * ADAPT_PI / 180.0f;
}

adapt_xform adapt_character_root(const adapt_character *c) {
  adapt_xform x;
  x.t = c->position;
  x.r = adapt_q_axis_angle(adapt_v3(0, 1, 0), c->heading);
  return x;
}

bool adapt_character_joint_world(const adapt_world *w, adapt_character_id id, int joint, adapt_vec3 *out) {
  const adapt_character *c = adapt_world_character_const(w, id);
  if (!c || joint < 0 || joint >= c->model->skeleton->joint_count) return false;
  *out = adapt_xform_point(adapt_character_root(c), adapt_character_model_pose(c)[joint].t);
  return true;
}

const adapt_xform *adapt_character_model_pose(const adapt_character *c) {
  if (c->model_stale) { /* the cache behind a const character */
    adapt_character *m = (adapt_character *)c;
    adapt_l2m_job l2m = {c->model->skeleton, c->local, m->model_pose, NULL};
    adapt_l2m_run(&l2m);
    m->model_stale = false;
  }
  return c->model_pose;
}

bool adapt_character_place(adapt_world *w, adapt_character_id id, adapt_vec3 p) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c || !isfinite(p.x + p.y + p.z)) return false;
  c->position = p;
  if (c->agent >= 0 && w->nav) adapt_nav_teleport(w->nav, c->agent, p);
  return true;
}

bool adapt_character_set_heading(adapt_world *w, adapt_character_id id, float heading) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c || !isfinite(heading)) return false;
  c->heading = heading;
  return true;
}

void adapt_character_set_root_motion(adapt_world *w, adapt_character_id id, bool on) {
  adapt_character *c = adapt_world_character(w, id);
  if (c) c->root_motion = on;
}

/* ---- the step ---------------------------------------------------------------- */

static bool ground_query(const void *ud, float x, float z, float y, float *h) {
  return adapt_world_ground_height(ud, x, z, y, h);
}

/* Another character's joint by name (NULL: its head, the last joint tagged
** head, or its root when it has none), as the others see it during a step:
** from the pose and root it had when the step began. */
static bool character_point(const void *ud, uint32_t id, const char *joint, adapt_vec3 *out) {
  const adapt_world *w = ud;
  const adapt_character *c = adapt_world_character_const(w, id);
  if (!c) return false;
  const adapt_skeleton *s = c->model->skeleton;
  int j = joint ? adapt_skeleton_find(s, joint) : -1;
  if (j < 0 && !joint)
    for (int k = 0; k < s->joint_count; k++)
      if (s->parts[k] == ADAPT_PART_HEAD) j = k;
  if (j < 0) { *out = c->seen_position; return joint == NULL; }
  adapt_vec3 p;
  if (s->has_scale) { /* rest scales: the whole local-to-model job */
    adapt_xform model[ADAPT_MAX_JOINTS];
    adapt_l2m_job l2m = {s, c->seen_local, model, NULL};
    adapt_l2m_run(&l2m);
    p = model[j].t;
  } else { /* along the joint's ancestors only */
    adapt_xform x = c->seen_local[j];
    for (int a = s->parents[j]; a >= 0; a = s->parents[a]) x = adapt_xform_mul(c->seen_local[a], x);
    p = adapt_xform_point(s->root_xform, x.t);
  }
  adapt_xform root = {c->seen_position, adapt_q_axis_angle(adapt_v3(0, 1, 0), c->seen_heading)};
  *out = adapt_xform_point(root, p);
  return true;
}

void world_character_pose(adapt_world *w, adapt_character *c, float dt, adapt_coord_scratch *scratch, adapt_root_motion *root_motion) {
  adapt_coord_frame frame = {c->position, c->velocity, c->heading, dt, ground_query, w, character_point};
  adapt_coord_update(c->coord, &frame, scratch, c->local, root_motion);
  c->model_stale = true;
}

void world_character_seen(adapt_character *c) {
  memcpy(c->seen_local, c->local, sizeof(adapt_xform) * (size_t)c->model->skeleton->joint_count);
  c->seen_position = c->position;
  c->seen_heading = c->heading;
}


/* The orientation rule: turn toward the wanted heading at a bounded rate. */
static void orient(adapt_world *w, adapt_character *c, float dt) {
  float want = c->heading;
  switch (c->facing) {
    case ADAPT_FACE_MOVEMENT: {
      float sp = sqrtf(c->velocity.x * c->velocity.x + c->velocity.z * c->velocity.z);
      if (sp <= 0.1f) return;
      want = atan2f(c->velocity.x, c->velocity.z);
      break;
    }
    case ADAPT_FACE_POINT: want = atan2f(c->face_point.x - c->position.x, c->face_point.z - c->position.z); break;
    case ADAPT_FACE_CHARACTER: {
      const adapt_character *t = adapt_world_character_const(w, c->face_character);
      if (!t) return;
      want = atan2f(t->seen_position.x - c->position.x, t->seen_position.z - c->position.z);
      break;
    }
    case ADAPT_FACE_FIXED: want = c->face_heading; break;
    case ADAPT_FACE_ANIMATION: return; /* the graph's root turn, in world_character_animate */
  }
  float d = adapt_wrap_angle(want - c->heading), step = c->turn_rate * dt;
  c->heading = adapt_wrap_angle(fabsf(d) <= step ? want : c->heading + (d > 0 ? step : -step));
}

/* Whether something other than the graph's root travel moves it. */
static bool moved_from_outside(const adapt_world *w, const adapt_character *c) {
  return c->driven || (!c->stepping && c->agent >= 0 && w->nav);
}

/* A character whose agent starts across a jump link jumps it: its graph's
** jump node flies it to the link's far end (the root moved by the node, as
** for footsteps) while the agent, carried across by the backend, waits
** there; when the jump's weight falls back (it landed) the agent goes on. */
static void cross_links(adapt_world *w, adapt_character *c) {
  if (c->agent < 0 || !w->nav || c->driven) return;
  if (c->on_link) {
    float cur, target;
    if (adapt_coord_weight(c->coord, "jump", &cur, &target) && target > 0) return; /* in the air */
    c->on_link = false;
    c->stepping = false;
    adapt_vec3 a = adapt_nav_position(w->nav, c->agent);
    if ((a.x - c->position.x) * (a.x - c->position.x) + (a.z - c->position.z) * (a.z - c->position.z) > 0.3f * 0.3f)
      adapt_nav_place(w->nav, c->agent, c->position);
    adapt_nav_hold(w->nav, c->agent, false);
    return;
  }
  adapt_vec3 from, to;
  int kind;
  if (adapt_nav_link_of(w->nav, c->agent, &from, &to, &kind) < 0 || kind != ADAPT_NAV_LINK_JUMP) return;
  if (adapt_graph_find_node(adapt_coord_graph(c->coord), "jump") < 0) return; /* no jump: the backend carries it */
  adapt_value v = {ADAPT_VALUE_VEC3, {.vec3 = to}};
  adapt_message m = {"jump", 1, &v};
  if (adapt_coord_send(c->coord, "jump", &m, NULL) <= 0) return;
  c->on_link = true;
  c->stepping = true;
  c->heading = atan2f(to.x - c->position.x, to.z - c->position.z); /* it faces the way it jumps */
  adapt_nav_hold(w->nav, c->agent, true);
}

void world_character_move(adapt_world *w, adapt_character *c, float dt) {
  cross_links(w, c);
  if (c->driven) { /* a script's direct control wins over the agent, which is carried along */
    c->position = adapt_v3_add(c->position, adapt_v3_scale(c->drive_velocity, dt));
    c->velocity = c->drive_velocity;
    if (c->agent >= 0 && w->nav && adapt_v3_length(c->drive_velocity) > 0) adapt_nav_teleport(w->nav, c->agent, c->position);
  } else if (moved_from_outside(w, c)) { /* the agent moved the root already */
    c->position = adapt_nav_position(w->nav, c->agent);
    c->velocity = adapt_nav_velocity(w->nav, c->agent);
  } else if (c->stepping && !c->on_link && c->agent >= 0 && w->nav) { /* the feet moved it: the agent comes along */
    adapt_vec3 a = adapt_nav_position(w->nav, c->agent);
    float dx = a.x - c->position.x, dz = a.z - c->position.z;
    if (dx * dx + dz * dz > 0.05f * 0.05f) adapt_nav_teleport(w->nav, c->agent, c->position);
  }
  if (c->agent < 0) { /* off the navmesh the root keeps to the ground */
    float g;
    if (adapt_world_ground_height(w, c->position.x, c->position.z, c->position.y, &g)) c->position.y = g;
  }
  orient(w, c, dt);
}

void world_character_animate(adapt_world *w, adapt_character *c, float dt, adapt_coord_scratch *scratch) {
  adapt_root_motion m;
  world_character_pose(w, c, dt, scratch, &m);
  if (moved_from_outside(w, c)) return;
  adapt_vec3 d = m.travel;
  if (c->root_motion && (d.x != 0 || d.z != 0)) {
    /* the travel is in the skeleton's root space: into model space (the
       root matrix's rotation and scale), then the character's heading
       (before this step's turn) */
    d = adapt_skeleton_root_to_model(c->model->skeleton, d);
    d.y = 0.0f;
    d = adapt_q_rotate(adapt_q_axis_angle(adapt_v3(0, 1, 0), c->heading), d);
    c->position = adapt_v3_add(c->position, d);
  }
  if (c->root_motion && c->facing == ADAPT_FACE_ANIMATION && m.turn != 0) c->heading = adapt_wrap_angle(c->heading + m.turn);
  c->velocity = adapt_v3_scale(adapt_v3_sub(c->position, c->seen_position), 1.0f / dt);
}

/* ---- navigation ---------------------------------------------------------------- */

/* to's fields overridden by from's nonzero ones (and its separation, if set). */
static void merge_nav(adapt_nav_agent_desc *to, const adapt_nav_agent_desc *from) {
  if (from->radius > 0) to->radius = from->radius;
  if (from->height > 0) to->height = from->height;
  if (from->max_speed > 0) to->max_speed = from->max_speed;
  if (from->max_accel > 0) to->max_accel = from->max_accel;
  if (from->quality > 0) to->quality = from->quality;
  if (from->on_arrival > 0) to->on_arrival = from->on_arrival;
  if (from->filter > 0) to->filter = from->filter;
  if (from->separation_set) { to->separation_set = true; to->separation = from->separation; }
}

static bool ensure_agent(adapt_world *w, adapt_character *c, adapt_error *err) {
  if (!w->nav) { adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: the world has no navigation (build_navmesh or use_local_navigation first)"); return false; }
  if (c->agent >= 0) return true;
  adapt_nav_agent_desc d = {0};
  d.position = c->position;
  /* a character walks at its own walk's pace and is as wide and tall as it
     is (a child at 0.6 its parent's size: 0.84 m/s, 0.18 m, 1.1 m) */
  int walk = adapt_model_find_clip_index(c->model, "walk");
  if (walk >= 0 && c->model->analysis && c->model->analysis[walk].speed > 0.1f) d.max_speed = c->model->analysis[walk].speed;
  float height = c->model->bounds_max.y - c->model->bounds_min.y;
  if (height > 0.3f && height < 1.6f) { d.height = height; d.radius = 0.3f * height / 1.8f; }
  merge_nav(&d, &c->nav);
  c->agent = adapt_nav_add_agent(w->nav, &d, err);
  if (c->agent < 0) {
    char msg[ADAPT_ERROR_MAX];
    snprintf(msg, sizeof msg, "%s", err ? err->message : "");
    adapt_error_set(err, ADAPT_ERR_INVALID, "'%s': %s", c->name, msg);
    return false;
  }
  return true;
}

bool adapt_character_go_to(adapt_world *w, adapt_character_id id, adapt_vec3 goal, bool snap, adapt_error *err) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) { adapt_error_set(err, ADAPT_ERR_INVALID, "go_to: the character no longer exists"); return false; }
  if (!ensure_agent(w, c, err)) return false;
  return adapt_nav_set_goal(w->nav, c->agent, goal, snap, err);
}

bool adapt_character_follow(adapt_world *w, adapt_character_id id, adapt_character_id target, float distance, adapt_error *err) {
  adapt_character *c = adapt_world_character(w, id), *t = adapt_world_character(w, target);
  if (!c || !t || c == t) { adapt_error_set(err, ADAPT_ERR_INVALID, "follow: needs two different, existing characters"); return false; }
  if (!ensure_agent(w, c, err) || !ensure_agent(w, t, err)) return false;
  return adapt_nav_follow(w->nav, c->agent, t->agent, distance, err);
}

void adapt_character_stop_moving(adapt_world *w, adapt_character_id id) {
  adapt_character *c = adapt_world_character(w, id);
  if (c && c->agent >= 0 && w->nav) adapt_nav_stop(w->nav, c->agent);
}

bool adapt_character_set_speed(adapt_world *w, adapt_character_id id, float speed, adapt_error *err) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) { adapt_error_set(err, ADAPT_ERR_INVALID, "set_speed: the character no longer exists"); return false; }
  if (!(speed > 0) || !isfinite(speed)) { adapt_error_set(err, ADAPT_ERR_INVALID, "set_speed: speed must be a positive number (m/s)"); return false; }
  if (!ensure_agent(w, c, err)) return false;
  adapt_nav_set_speed(w->nav, c->agent, speed);
  return true;
}

bool adapt_character_set_nav(adapt_world *w, adapt_character_id id, const adapt_nav_agent_desc *settings, adapt_error *err) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) { adapt_error_set(err, ADAPT_ERR_INVALID, "set_nav: the character no longer exists"); return false; }
  adapt_nav_agent_desc want = c->nav;
  merge_nav(&want, settings);
  if (c->agent >= 0 && w->nav) {
    adapt_nav_agent_desc now;
    adapt_nav_agent_settings(w->nav, c->agent, &now);
    merge_nav(&now, &want);
    if (!adapt_nav_set_agent(w->nav, c->agent, &now, err)) return false;
  }
  c->nav = want;
  return true;
}

bool adapt_character_nav_settings(const adapt_world *w, adapt_character_id id, adapt_nav_agent_desc *out) {
  const adapt_character *c = adapt_world_character_const(w, id);
  if (!c) return false;
  if (c->agent >= 0 && w->nav && adapt_nav_agent_settings(w->nav, c->agent, out)) return true;
  *out = c->nav;
  return true;
}

adapt_nav_status adapt_character_nav_status(const adapt_world *w, adapt_character_id id, const char **reason) {
  const adapt_character *c = adapt_world_character_const(w, id);
  if (reason) *reason = NULL;
  if (!c || c->agent < 0 || !w->nav) return ADAPT_NAV_IDLE;
  return adapt_nav_status_of(w->nav, c->agent, reason);
}

void adapt_character_drive(adapt_world *w, adapt_character_id id, const adapt_vec3 *velocity) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) return;
  bool was = c->driven;
  c->driven = velocity != NULL;
  c->drive_velocity = velocity ? *velocity : adapt_v3(0, 0, 0);
  if (!velocity) c->velocity = adapt_v3(0, 0, 0);
  /* the agent stops where the drive takes over, and resumes from where it ends */
  if (c->agent >= 0 && w->nav && (was != c->driven)) adapt_nav_teleport(w->nav, c->agent, c->position);
}

void adapt_character_set_stepping(adapt_world *w, adapt_character_id id, bool on) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) return;
  if (c->stepping && !on && c->agent >= 0 && w->nav) adapt_nav_teleport(w->nav, c->agent, c->position);
  c->stepping = on;
}

void adapt_character_face(adapt_world *w, adapt_character_id id, adapt_facing mode, adapt_vec3 point, adapt_character_id target, float heading) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) return;
  c->facing = mode;
  c->face_point = point;
  c->face_character = target;
  c->face_heading = heading;
}
