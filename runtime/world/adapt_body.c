/*
** adapt_body.c -- the Body layer: commands as messages to the character's
** pose graph and calls on its navigation agent (see adapt_body.h).
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "world/adapt_body.h"
#include "anim/adapt_coord.h"
#include "core/adapt_clip.h"
#include "core/adapt_skeleton.h"

static adapt_character *body_of(adapt_world *w, adapt_character_id id, const char *what, adapt_error *err) {
  adapt_character *c = adapt_world_character(w, id);
  if (!c) adapt_error_set(err, ADAPT_ERR_INVALID, "%s: no such character (despawned?)", what);
  return c;
}

static bool send(adapt_character *c, const char *node, const char *command, int argc, const adapt_value *argv, adapt_error *err) {
  adapt_message m = {command, argc, argv};
  if (adapt_graph_find_node(adapt_coord_graph(c->coord), node) < 0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "%s: '%s' has no '%s' node in its graph", command, c->name, node);
    return false;
  }
  adapt_error e2;
  if (adapt_coord_send(c->coord, node, &m, &e2) > 0) return true;
  adapt_error_set(err, e2.status, "'%s': %s", c->name, e2.message);
  return false;
}

static bool target_value(adapt_world *w, adapt_target t, adapt_value *v, const char *what, adapt_error *err) {
  if (t.kind == ADAPT_TARGET_POINT) {
    if (!isfinite(t.point.x + t.point.y + t.point.z)) { adapt_error_set(err, ADAPT_ERR_INVALID, "%s: the point must be finite", what); return false; }
    *v = (adapt_value){ADAPT_VALUE_VEC3, {.vec3 = t.point}};
  } else {
    if (!adapt_world_character(w, t.character)) { adapt_error_set(err, ADAPT_ERR_INVALID, "%s: the target character is gone", what); return false; }
    *v = (adapt_value){ADAPT_VALUE_CHARACTER, {.character = t.character}};
  }
  return true;
}

/* The reach nodes: the right hand's "reach", the left hand's "reach_l". */
static const char *const REACH_NODE[2] = {"reach", "reach_l"};

static bool has_node(const adapt_character *c, const char *node) { return adapt_graph_find_node(adapt_coord_graph(c->coord), node) >= 0; }

/* The hand for a point: the side it is on, when the graph has both arms. */
static int hand_for(const adapt_character *c, adapt_vec3 p, adapt_hand hand) {
  if (hand == ADAPT_HAND_RIGHT) return 0;
  if (hand == ADAPT_HAND_LEFT) return 1;
  if (!has_node(c, REACH_NODE[1])) return 0;
  adapt_vec3 left = adapt_v3(cosf(c->heading), 0, -sinf(c->heading)); /* +X when facing +Z */
  return adapt_v3_dot(adapt_v3_sub(p, c->position), left) > 0 ? 1 : 0;
}

bool adapt_body_reach_for(adapt_world *w, adapt_character_id id, adapt_target t, adapt_error *err) {
  return adapt_body_reach_with(w, id, t, ADAPT_HAND_AUTO, err);
}

bool adapt_body_reach_with(adapt_world *w, adapt_character_id id, adapt_target t, adapt_hand hand, adapt_error *err) {
  adapt_character *c = body_of(w, id, "reach_for", err);
  if (!c) return false;
  if (t.kind == ADAPT_TARGET_NONE) { /* let go: the named hand, or both */
    bool ok = true;
    for (int k = 0; k < 2; k++)
      if ((hand == ADAPT_HAND_AUTO && has_node(c, REACH_NODE[k])) || (int)hand == k + 1) ok = send(c, REACH_NODE[k], "set_target", 0, NULL, err) && ok;
    return ok;
  }
  if (t.kind == ADAPT_TARGET_CHARACTER) { /* the reach solver takes points: the other's head, now */
    const adapt_character *o = adapt_world_character(w, t.character);
    if (!o) { adapt_error_set(err, ADAPT_ERR_INVALID, "reach_for: the target character is gone"); return false; }
    int head = adapt_skeleton_find(o->model->skeleton, "head");
    if (head < 0 || !adapt_character_joint_world(w, t.character, head, &t.point)) t.point = adapt_v3(o->position.x, o->position.y + 1.2f, o->position.z);
  }
  adapt_value v = {ADAPT_VALUE_VEC3, {.vec3 = t.point}};
  if (!isfinite(t.point.x + t.point.y + t.point.z)) { adapt_error_set(err, ADAPT_ERR_INVALID, "reach_for: the point must be finite"); return false; }
  return send(c, REACH_NODE[hand_for(c, t.point, hand)], "set_target", 1, &v, err);
}

bool adapt_body_gaze_at(adapt_world *w, adapt_character_id id, adapt_target t, adapt_error *err) {
  adapt_character *c = body_of(w, id, "gaze_at", err);
  if (!c) return false;
  if (t.kind == ADAPT_TARGET_NONE) return send(c, "gaze", "set_target", 0, NULL, err);
  adapt_value v;
  return target_value(w, t, &v, "gaze_at", err) && send(c, "gaze", "set_target", 1, &v, err);
}

static bool seated(const adapt_character *c) { return adapt_coord_flag(c->coord, "is_sitting") > 0.5f; }

bool adapt_body_go_to(adapt_world *w, adapt_character_id id, adapt_target t, float distance, bool snap, adapt_error *err) {
  adapt_character *c = body_of(w, id, "go_to", err);
  if (!c) return false;
  if (t.kind == ADAPT_TARGET_NONE) { adapt_character_stop_moving(w, id); return true; }
  if (seated(c)) { adapt_error_set(err, ADAPT_ERR_INVALID, "sitting; stand up first"); return false; }
  if (c->driven) adapt_character_drive(w, id, NULL); /* walking ends a script's drive (or a hold) */
  if (c->stepping) { /* and footsteps: navigation moves it again */
    if (adapt_coord_flag(c->coord, "footsteps") > 0.5f) send(c, "locomotion", "footsteps_stop", 0, NULL, NULL);
    adapt_character_set_stepping(w, id, false);
    if (c->facing == ADAPT_FACE_ANIMATION) adapt_character_face(w, id, ADAPT_FACE_MOVEMENT, adapt_v3(0, 0, 0), 0, 0);
  }
  if (t.kind == ADAPT_TARGET_CHARACTER) return adapt_character_follow(w, id, t.character, distance, err);
  return adapt_character_go_to(w, id, t.point, snap, err);
}

bool adapt_body_face(adapt_world *w, adapt_character_id id, adapt_target t, adapt_error *err) {
  adapt_character *c = body_of(w, id, "face", err);
  if (!c) return false;
  if (t.kind == ADAPT_TARGET_NONE) adapt_character_face(w, id, ADAPT_FACE_MOVEMENT, adapt_v3(0, 0, 0), 0, 0);
  else if (t.kind == ADAPT_TARGET_POINT) adapt_character_face(w, id, ADAPT_FACE_POINT, t.point, 0, 0);
  else {
    if (!adapt_world_character(w, t.character)) { adapt_error_set(err, ADAPT_ERR_INVALID, "face: the target character is gone"); return false; }
    adapt_character_face(w, id, ADAPT_FACE_CHARACTER, adapt_v3(0, 0, 0), t.character, 0);
  }
  return true;
}

bool adapt_body_face_heading(adapt_world *w, adapt_character_id id, float heading, adapt_error *err) {
  if (!body_of(w, id, "face", err)) return false;
  if (!isfinite(heading)) { adapt_error_set(err, ADAPT_ERR_INVALID, "face: the heading must be finite"); return false; }
  adapt_character_face(w, id, ADAPT_FACE_FIXED, adapt_v3(0, 0, 0), 0, heading);
  return true;
}

bool adapt_body_gesture(adapt_world *w, adapt_character_id id, const char *name, adapt_error *err) {
  adapt_character *c = body_of(w, id, "gesture", err);
  if (!c) return false;
  if (!name) return send(c, "gesture", "stop", 0, NULL, err);
  adapt_value v[2] = {{ADAPT_VALUE_STRING, {.string = name}}, {ADAPT_VALUE_BOOL, {.boolean = false}}};
  return send(c, "gesture", "play", 2, v, err);
}

bool adapt_body_gesture_at(adapt_world *w, adapt_character_id id, const char *name, float speed, float from, bool loop, adapt_error *err) {
  adapt_character *c = body_of(w, id, "gesture", err);
  if (!c) return false;
  adapt_value v[4] = {{ADAPT_VALUE_STRING, {.string = name}}, {ADAPT_VALUE_BOOL, {.boolean = loop}},
                      {ADAPT_VALUE_NUMBER, {.number = speed}}, {ADAPT_VALUE_NUMBER, {.number = from}}};
  return send(c, "gesture", "play", 4, v, err);
}

bool adapt_body_gaze_influence(adapt_world *w, adapt_character_id id, const char *level, adapt_error *err) {
  adapt_character *c = body_of(w, id, "gaze influence", err);
  adapt_value v = {ADAPT_VALUE_STRING, {.string = level}};
  return c && send(c, "gaze", "influence", 1, &v, err);
}

bool adapt_body_head(adapt_world *w, adapt_character_id id, const char *move, float amount, int repeats, float duration, adapt_error *err) {
  adapt_character *c = body_of(w, id, "head", err);
  if (!c) return false;
  if (!move) return send(c, "head", "stop", 0, NULL, err);
  adapt_value v[4] = {{ADAPT_VALUE_STRING, {.string = move}}, {ADAPT_VALUE_NUMBER, {.number = amount}},
                      {ADAPT_VALUE_NUMBER, {.number = repeats}}, {ADAPT_VALUE_NUMBER, {.number = duration}}};
  return send(c, "head", "move", duration < 0 ? 3 : 4, v, err); /* < 0: the node's usual length */
}

bool adapt_body_sit_down(adapt_world *w, adapt_character_id id, adapt_error *err) {
  adapt_character *c = body_of(w, id, "sit_down", err);
  if (!c) return false;
  if (adapt_character_nav_status(w, id, NULL) == ADAPT_NAV_MOVING) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "sit_down: '%s' is walking; stop moving first", c->name);
    return false;
  }
  return send(c, "sitting", "sit_down", 0, NULL, err);
}

bool adapt_body_stand_up(adapt_world *w, adapt_character_id id, adapt_error *err) {
  adapt_character *c = body_of(w, id, "stand_up", err);
  return c && send(c, "sitting", "stand_up", 0, NULL, err);
}

bool adapt_body_play(adapt_world *w, adapt_character_id id, const char *name, bool loop, float speed, adapt_error *err) {
  adapt_character *c = body_of(w, id, name ? "play" : "stop", err);
  if (!c) return false;
  adapt_value args[3] = {{ADAPT_VALUE_STRING, {.string = name}}, {ADAPT_VALUE_BOOL, {.boolean = loop}},
                         {ADAPT_VALUE_NUMBER, {.number = speed}}};
  return send(c, "locomotion", name ? "play" : "stop", name ? 3 : 0, args, err);
}

static float weight_of(const adapt_character *c, const char *name) {
  float now = 0;
  return adapt_coord_weight(c->coord, name, &now, NULL) ? now : 0;
}

bool adapt_body_query(const adapt_world *w, adapt_character_id id, adapt_body_state *s) {
  const adapt_character *c = adapt_world_character_const(w, id);
  memset(s, 0, sizeof *s);
  if (!c) return false;
  adapt_nav_status n = adapt_character_nav_status(w, id, NULL);
  s->moving = n == ADAPT_NAV_MOVING;
  s->has_arrived = n == ADAPT_NAV_ARRIVED;
  s->nav_failed = n == ADAPT_NAV_FAILED;
  s->is_sitting = seated(c);
  s->is_gesturing = adapt_coord_flag(c->coord, "is_gesturing") > 0.5f;
  s->stepping = adapt_coord_flag(c->coord, "footsteps") > 0.5f;
  s->footsteps_landed = (int)adapt_coord_flag(c->coord, "footstep");
  s->reach_weight = weight_of(c, "reach");
  s->reach_l_weight = weight_of(c, "reach_l");
  s->gaze_weight = weight_of(c, "gaze");
  s->gesture_weight = weight_of(c, "gesture");
  s->sitting_weight = weight_of(c, "sitting");
  s->reaching = s->reach_weight > 0 || s->reach_l_weight > 0;
  s->gazing = s->gaze_weight > 0;
  bool left = s->reach_l_weight > s->reach_weight; /* the hand reaching most */
  s->reach_hand = s->reaching ? (left ? ADAPT_HAND_LEFT : ADAPT_HAND_RIGHT) : ADAPT_HAND_AUTO;
  /* reached: the solver is there and its arm is fully faded in, so the hand
     one sees is there too (at a partial weight the blend holds it short) */
  float w_hand = left ? s->reach_l_weight : s->reach_weight;
  s->reached = s->reaching && w_hand >= 0.99f && adapt_coord_flag(c->coord, left ? "reached_l" : "reached") > 0.5f;
  s->reach_error = s->reaching ? adapt_coord_flag(c->coord, left ? "reach_error_l" : "reach_error") : 0;
  s->gaze_error = s->gazing ? adapt_coord_flag(c->coord, "gaze_error") : 0;
  return true;
}

bool adapt_body_seat_offset(const adapt_world *w, adapt_character_id id, float *back, float *height) {
  const adapt_character *c = adapt_world_character_const(w, id);
  if (!c) return false;
  const adapt_graph *g = adapt_coord_graph(c->coord);
  int node = adapt_graph_find_node(g, "sitting");
  const char *idle = node >= 0 ? adapt_param_string(g->nodes[node].params, "idle") : NULL;
  const adapt_clip *clip = adapt_model_find_clip(c->model, idle ? idle : "sit_idle");
  const adapt_skeleton *s = c->model->skeleton;
  if (!clip) return false;
  int hips = clip->root_joint;
  for (int j = 0; hips < 0 && j < s->joint_count; j++)
    if (s->parts[j] == ADAPT_PART_ROOT) hips = j;
  if (hips < 0) hips = 0;
  adapt_xform local[ADAPT_MAX_JOINTS], model[ADAPT_MAX_JOINTS];
  adapt_sample_job job = {clip, s, 0.0f, true, false, local};
  adapt_sample_run(&job);
  adapt_l2m_job l2m = {s, local, model, NULL};
  adapt_l2m_run(&l2m);
  /* model space: +Z forward, +Y up (the skeleton's root matrix is in the model pose) */
  *back = -model[hips].t.z;
  *height = model[hips].t.y;
  return true;
}

bool adapt_body_can_reach(const adapt_world *w, adapt_character_id id, adapt_vec3 point) {
  return adapt_body_reach_gap(w, id, point, NULL) <= 0;
}

float adapt_body_reach_gap(const adapt_world *w, adapt_character_id id, adapt_vec3 point, adapt_hand *best_hand) {
  const adapt_character *c = adapt_world_character_const(w, id);
  float best = INFINITY;
  if (best_hand) *best_hand = ADAPT_HAND_AUTO;
  if (!c) return best;
  const adapt_skeleton *s = c->model->skeleton;
  /* each arm by its tags, whatever its joints are called: the hand (the
     shallowest joint tagged hand), the forearm and upper arm above it */
  static const adapt_part hands[2] = {ADAPT_PART_HAND_L, ADAPT_PART_HAND_R};
  for (int k = 0; k < 2; k++) {
    int j[3] = {-1, -1, -1}; /* upper arm, forearm, hand */
    for (int q = 0; q < s->joint_count; q++)
      if (s->parts[q] == hands[k] && (j[2] < 0 || adapt_skeleton_depth(s, q) < adapt_skeleton_depth(s, j[2]))) j[2] = q;
    if (j[2] < 0 || (j[1] = s->parents[j[2]]) < 0 || (j[0] = s->parents[j[1]]) < 0) continue;
    float span = s->bone_length[j[1]] + s->bone_length[j[2]];
    for (int m = j[2] + 1; m < s->joint_count; m++)
      if (s->parents[m] == j[2]) { span += s->bone_length[m]; break; } /* the palm */
    adapt_vec3 shoulder;
    if (!adapt_character_joint_world(w, id, j[0], &shoulder)) continue;
    float gap = adapt_v3_length(adapt_v3_sub(point, shoulder)) - span;
    if (gap < best) {
      best = gap;
      if (best_hand) *best_hand = k == 0 ? ADAPT_HAND_LEFT : ADAPT_HAND_RIGHT;
    }
  }
  return best;
}

adapt_prop_id adapt_body_held(const adapt_world *w, adapt_character_id id) { return adapt_world_prop_held_by(w, id); }

bool adapt_body_attach(adapt_world *w, adapt_character_id id, adapt_prop_id prop, const char *joint, adapt_error *err) {
  adapt_character *c = body_of(w, id, "attach", err);
  if (!c) return false;
  if (!adapt_world_prop(w, prop)) { adapt_error_set(err, ADAPT_ERR_INVALID, "attach: that prop no longer exists"); return false; }
  const char *name = joint ? joint : "hand_r";
  int j = adapt_skeleton_find(c->model->skeleton, name);
  if (j < 0) { adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "attach: '%s' has no joint '%s'", c->name, name); return false; }
  adapt_prop_id held = adapt_body_held(w, id);
  if (held && held != prop) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "attach: '%s' already holds a prop; drop it first", c->name);
    return false;
  }
  return adapt_world_prop_attach(w, prop, id, j);
}

bool adapt_body_hand_to(adapt_world *w, adapt_character_id id, adapt_character_id other, adapt_error *err) {
  adapt_character *c = body_of(w, id, "hand_to", err);
  if (!c) return false;
  adapt_character *o = adapt_world_character(w, other);
  if (!o) { adapt_error_set(err, ADAPT_ERR_INVALID, "hand_to: the other character is gone"); return false; }
  adapt_prop_id prop = adapt_body_held(w, id);
  if (!prop) { adapt_error_set(err, ADAPT_ERR_INVALID, "hand_to: '%s' holds nothing", c->name); return false; }
  if (adapt_body_held(w, other)) { adapt_error_set(err, ADAPT_ERR_INVALID, "hand_to: '%s' already holds something", o->name); return false; }
  const char *joint = c->model->skeleton->names[adapt_world_prop(w, prop)->joint];
  char name[ADAPT_NAME_MAX];
  snprintf(name, sizeof name, "%s", joint);
  if (adapt_skeleton_find(o->model->skeleton, name) < 0) snprintf(name, sizeof name, "hand_r");
  return adapt_body_attach(w, other, prop, name, err);
}

bool adapt_body_drop(adapt_world *w, adapt_character_id id, adapt_error *err) {
  adapt_character *c = body_of(w, id, "drop", err);
  if (!c) return false;
  adapt_prop_id prop = adapt_body_held(w, id);
  if (!prop) { adapt_error_set(err, ADAPT_ERR_INVALID, "drop: '%s' holds nothing", c->name); return false; }
  return adapt_world_prop_release(w, prop);
}

/* ---- footsteps ----------------------------------------------------------------- */

bool adapt_body_gait_limits(const adapt_world *w, adapt_character_id id, adapt_gait_limits *out) {
  const adapt_character *c = adapt_world_character_const(w, id);
  return c && adapt_gait_limits_of(c->model->skeleton, out);
}

bool adapt_body_feet(const adapt_world *w, adapt_character_id id, adapt_footprint feet[2]) {
  const adapt_character *c = adapt_world_character_const(w, id);
  if (!c) return false;
  const adapt_skeleton *s = c->model->skeleton;
  adapt_legs legs;
  if (!adapt_legs_of(s, &legs)) return false;
  const int *foot = legs.foot;
  adapt_xform rest[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {s, s->rest, rest, NULL};
  adapt_l2m_run(&l2m);
  adapt_xform root = adapt_character_root(c);
  const adapt_xform *model = adapt_character_model_pose(c);
  for (int k = 0; k < 2; k++) {
    adapt_vec3 p = adapt_xform_point(root, model[foot[k]].t);
    /* the foot's way: its rest forward (+Z) carried by how it turned since rest */
    adapt_vec3 fw = adapt_q_rotate(adapt_q_mul(root.r, adapt_q_mul(model[foot[k]].r, adapt_q_conj(rest[foot[k]].r))), adapt_v3(0, 0, 1));
    float g = c->position.y;
    if (!adapt_world_ground_height(w, p.x, p.z, p.y, &g)) g = c->position.y;
    feet[k] = (adapt_footprint){p.x, g, p.z, atan2f(fw.x, fw.z), (adapt_foot)k, 0};
  }
  return true;
}

bool adapt_body_follow_footsteps(adapt_world *w, adapt_character_id id, const adapt_footprint *steps, int n, adapt_error *err) {
  adapt_character *c = body_of(w, id, "follow_footsteps", err);
  if (!c) return false;
  if (n == 0) return send(c, "locomotion", "footsteps_stop", 0, NULL, err);
  if (n < 0 || n > 128) { adapt_error_set(err, ADAPT_ERR_INVALID, "follow_footsteps: 1 to 128 footprints at a time, not %d", n); return false; }
  if (seated(c)) { adapt_error_set(err, ADAPT_ERR_INVALID, "sitting; stand up first"); return false; }
  adapt_gait_limits g;
  adapt_footprint feet[2];
  if (!adapt_gait_limits_of(c->model->skeleton, &g) || !adapt_body_feet(w, id, feet)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "follow_footsteps: '%s' has no legs tagged foot.l and foot.r", c->name);
    return false;
  }
  adapt_footprint prints[128];
  const adapt_footprint *before = &feet[steps[0].foot == ADAPT_FOOT_LEFT ? 1 : 0];
  for (int i = 0; i < n; i++) {
    adapt_footprint p = steps[i];
    if (!isfinite(p.x) || !isfinite(p.z) || !isfinite(p.heading) || !(isfinite(p.duration) || isnan(p.duration)) || (p.foot != ADAPT_FOOT_LEFT && p.foot != ADAPT_FOOT_RIGHT)) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "footstep %d: x, z and heading must be finite numbers and the foot \"l\" or \"r\"", i + 1);
      return false;
    }
    if (isnan(p.y) && !adapt_world_ground_height(w, p.x, p.z, before->y + g.max_rise, &p.y)) p.y = before->y;
    if (!isfinite(p.y)) { adapt_error_set(err, ADAPT_ERR_INVALID, "footstep %d: y must be a finite number (or absent)", i + 1); return false; }
    char why[160];
    if (!adapt_footstep_reachable(&g, before, &p, why, (int)sizeof why)) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "footstep %d: %s", i + 1, why);
      return false;
    }
    prints[i] = p;
    before = &prints[i];
  }
  adapt_value v[8];
  for (int k = 0; k < 2; k++) {
    const float f[4] = {feet[k].x, feet[k].y, feet[k].z, feet[k].heading};
    for (int q = 0; q < 4; q++) v[4 * k + q] = (adapt_value){ADAPT_VALUE_NUMBER, {.number = f[q]}};
  }
  if (c->driven) adapt_character_drive(w, id, NULL);
  if (!send(c, "locomotion", "footsteps_begin", 8, v, err)) return false;
  for (int i = 0; i < n; i++) {
    const adapt_footprint *p = &prints[i];
    adapt_value a[6] = {{ADAPT_VALUE_NUMBER, {.number = p->x}}, {ADAPT_VALUE_NUMBER, {.number = p->y}}, {ADAPT_VALUE_NUMBER, {.number = p->z}},
                        {ADAPT_VALUE_NUMBER, {.number = p->heading}}, {ADAPT_VALUE_STRING, {.string = p->foot == ADAPT_FOOT_LEFT ? "l" : "r"}},
                        {ADAPT_VALUE_NUMBER, {.number = isnan(p->duration) ? 0 : p->duration}}};
    if (!send(c, "locomotion", "footstep", 6, a, err)) return false;
  }
  adapt_character_stop_moving(w, id);
  adapt_character_set_stepping(w, id, true);
  adapt_character_face(w, id, ADAPT_FACE_ANIMATION, adapt_v3(0, 0, 0), 0, 0);
  return true;
}

/* Surfaces for the planner: the navmesh (a point on it, the ground's height
** there) and the ground (anywhere; the environment's height, or flat). */
typedef struct plan_surface { adapt_world *w; float flat; } plan_surface;

static bool on_ground(const void *ud, float x, float z, float near, float *y) {
  const plan_surface *p = ud;
  if (!adapt_world_ground_height(p->w, x, z, near, y)) *y = p->flat;
  return true;
}

static bool on_navmesh(const void *ud, float x, float z, float near, float *y) {
  const plan_surface *p = ud;
  adapt_vec3 at;
  if (!adapt_nav_nearest(adapt_world_nav(p->w), adapt_v3(x, near, z), &at)) return false;
  if ((at.x - x) * (at.x - x) + (at.z - z) * (at.z - z) > 0.01f * 0.01f) return false;
  return on_ground(ud, x, z, near, y);
}

bool adapt_body_plan_footsteps(adapt_world *w, adapt_character_id id, adapt_vec3 goal, float radius, const adapt_footstep_surface *surface,
                               adapt_footprint *out, int cap, adapt_footplan_result *res, adapt_error *err) {
  memset(res, 0, sizeof *res);
  adapt_character *c = body_of(w, id, "plan_footsteps", err);
  if (!c) return false;
  if (!isfinite(goal.x + goal.y + goal.z) || !isfinite(radius)) { adapt_error_set(err, ADAPT_ERR_INVALID, "plan_footsteps: the goal must be finite"); return false; }
  adapt_gait_limits g;
  adapt_footprint feet[2];
  if (!adapt_gait_limits_of(c->model->skeleton, &g) || !adapt_body_feet(w, id, feet)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "plan_footsteps: '%s' has no legs tagged foot.l and foot.r", c->name);
    return false;
  }
  plan_surface ps = {w, c->position.y};
  adapt_foot_patches patches = {surface->patches, surface->patch_count};
  adapt_footplan_request r = {{feet[0], feet[1]}, goal.x, goal.z, radius, &g, on_ground, &ps, 0};
  adapt_surface_kind kind = surface->kind;
  const adapt_nav *nav = adapt_world_nav_const(w);
  if (kind == ADAPT_SURFACE_AUTO) kind = nav && !strcmp(adapt_nav_backend(nav), "detour") ? ADAPT_SURFACE_NAVMESH : ADAPT_SURFACE_GROUND;
  if (kind == ADAPT_SURFACE_NAVMESH) {
    if (!nav) { adapt_error_set(err, ADAPT_ERR_INVALID, "plan_footsteps: the world has no navigation mesh (build_navmesh first)"); return false; }
    r.walkable = on_navmesh;
  } else if (kind == ADAPT_SURFACE_PATCHES) {
    if (patches.count <= 0) { adapt_error_set(err, ADAPT_ERR_INVALID, "plan_footsteps: the surface has no patches"); return false; }
    r.walkable = adapt_foot_patches_walkable;
    r.ud = &patches;
    /* the feet stand where they are, whatever is under them */
  }
  if (!adapt_footplan(&r, out, cap, res)) { adapt_error_set(err, ADAPT_ERR_INVALID, "'%s': %s", c->name, res->why); return false; }
  return true;
}

/* ---- sight -------------------------------------------------------------------- */

static int head_of(const adapt_skeleton *s) {
  int head = -1;
  for (int j = 0; j < s->joint_count; j++)
    if (s->parts[j] == ADAPT_PART_HEAD) head = j;
  return head;
}

/* Eyes (world) and the way they face (unit, world). */
static void eyes_of(const adapt_character *c, adapt_vec3 *eye, adapt_vec3 *forward) {
  adapt_xform root = adapt_character_root(c);
  const adapt_skeleton *s = c->model->skeleton;
  int head = head_of(s);
  *forward = adapt_v3(sinf(c->heading), 0, cosf(c->heading));
  if (head < 0) { *eye = adapt_v3(c->position.x, c->position.y + 1.6f, c->position.z); return; }
  /* the head's rest forward is the character's +Z; carry it by how the head turned since rest */
  adapt_xform rest[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {s, s->rest, rest, NULL};
  adapt_l2m_run(&l2m);
  const adapt_xform *model = adapt_character_model_pose(c);
  adapt_quat turn = adapt_q_mul(model[head].r, adapt_q_conj(rest[head].r));
  *forward = adapt_v3_normalize(adapt_q_rotate(root.r, adapt_q_rotate(turn, adapt_v3(0, 0, 1))));
  *eye = adapt_v3_add(adapt_xform_point(root, model[head].t), adapt_v3(0, 0.06f, 0));
}

bool adapt_body_can_see(const adapt_world *w, adapt_character_id id, adapt_target t, float fov, float range, const char **why) {
  const char *none;
  if (!why) why = &none;
  const adapt_character *c = adapt_world_character_const(w, id);
  if (!c) { *why = "gone"; return false; }
  adapt_vec3 p = t.point;
  if (t.kind == ADAPT_TARGET_CHARACTER) {
    const adapt_character *o = adapt_world_character_const(w, t.character);
    if (!o || o == c) { *why = "gone"; return false; }
    adapt_vec3 f;
    eyes_of(o, &p, &f);
  } else if (t.kind != ADAPT_TARGET_POINT) {
    *why = "gone";
    return false;
  }
  adapt_vec3 eye, forward;
  eyes_of(c, &eye, &forward);
  adapt_vec3 d = adapt_v3_sub(p, eye);
  float dist = adapt_v3_length(d);
  if (dist > range) { *why = "too far"; return false; }
  if (dist > 1e-4f && adapt_v3_dot(d, forward) < dist * cosf(0.5f * fov * ADAPT_PI / 180.0f)) { *why = "behind"; return false; }
  if (adapt_world_segment_blocked(w, eye, p, NULL)) { *why = "blocked"; return false; }
  return true;
}
