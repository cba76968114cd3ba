/*
** adapt_body.h -- the Body layer (DESIGN section 4): a character's
** capabilities as commands that return at once, and the queries that report
** their progress.
**
** Commands act through the character's pose graph and its navigation
** agent. This layer is the one place below Lua that knows node names: the
** commands address the nodes named locomotion (play), gaze, reach, gesture,
** head and sitting, as in the humanoid's graph; a graph without the node a
** command needs fails that command with a message naming it. A target of kind ADAPT_TARGET_NONE ends that task. Sitting and
** navigating exclude each other, and both refuse rather than guess: go_to on
** a seated character fails ("stand up first"), sit_down while it is moving
** fails ("stop moving first"). Everything else runs together.
*/
#ifndef ADAPT_BODY_H
#define ADAPT_BODY_H

#include "core/adapt_footstep.h"
#include "nav/adapt_footplan.h"
#include "world/adapt_world.h"

typedef enum adapt_target_kind { ADAPT_TARGET_NONE = 0, ADAPT_TARGET_POINT, ADAPT_TARGET_CHARACTER } adapt_target_kind;

typedef struct adapt_target {
  adapt_target_kind kind;
  adapt_vec3 point;              /* world, metres */
  adapt_character_id character;  /* its head for gaze and reach; its root for go_to and face */
} adapt_target;

/* Which hand reaches: AUTO takes the hand on the target's side when the
** graph has both arms' nodes ("reach" for the right, "reach_l" for the
** left), else the right. A NONE target lets go with the named hand, or
** (AUTO) with both. reach_for is reach_with(AUTO). */
typedef enum adapt_hand { ADAPT_HAND_AUTO = 0, ADAPT_HAND_RIGHT, ADAPT_HAND_LEFT } adapt_hand;
bool adapt_body_reach_for(adapt_world *w, adapt_character_id id, adapt_target target, adapt_error *err);
bool adapt_body_reach_with(adapt_world *w, adapt_character_id id, adapt_target target, adapt_hand hand, adapt_error *err);
bool adapt_body_gaze_at(adapt_world *w, adapt_character_id id, adapt_target target, adapt_error *err);
/* A point: navigate there (snap: to the nearest walkable point); a character:
** follow it, stopping `distance` metres short. Either ends a drive or hold
** (adapt_character_drive). */
bool adapt_body_go_to(adapt_world *w, adapt_character_id id, adapt_target target, float distance, bool snap, adapt_error *err);
/* Turns toward a point or a character (and keeps turning toward it); NONE:
** back to facing the direction of movement. face_heading: a fixed heading. */
bool adapt_body_face(adapt_world *w, adapt_character_id id, adapt_target target, adapt_error *err);
bool adapt_body_face_heading(adapt_world *w, adapt_character_id id, float heading, adapt_error *err);
/* An upper-body clip for its duration; NULL stops the current one.
** gesture_at: played speed times as fast (0.1..10) from clip time `from`,
** and with loop held (repeating: a phone at the ear) until stopped. */
bool adapt_body_gesture(adapt_world *w, adapt_character_id id, const char *name, adapt_error *err);
bool adapt_body_gesture_at(adapt_world *w, adapt_character_id id, const char *name, float speed, float from, bool loop, adapt_error *err);
/* How much of the body a gaze turns: "eyes", "neck", "head" (the head
** alone), "shoulder", "waist", "whole" (the default). */
bool adapt_body_gaze_influence(adapt_world *w, adapt_character_id id, const char *level, adapt_error *err);
/* A procedural head movement on the node "head": "nod", "shake" or "tilt",
** amount 0..1, repeats >= 1, duration seconds (< 0: the usual length,
** adapt_head_duration); NULL stops it. */
bool adapt_body_head(adapt_world *w, adapt_character_id id, const char *move, float amount, int repeats, float duration, adapt_error *err);
bool adapt_body_sit_down(adapt_world *w, adapt_character_id id, adapt_error *err);
bool adapt_body_stand_up(adapt_world *w, adapt_character_id id, adapt_error *err);

/* Plays clip `name` on the node "locomotion" from time 0 (NULL: stop, and
** return to velocity-driven blending); speed scales playback (negative
** plays backwards). Fails for an unknown clip, listing the model's clips. */
bool adapt_body_play(adapt_world *w, adapt_character_id id, const char *name, bool loop, float speed, adapt_error *err);

/* Walks on footprints (core/adapt_footstep.h) with the node "locomotion":
** each footprint reached from the one before it (the first from the foot
** that stands now) within the gait's limits, else false naming the step
** ("footstep 3: a step 1.02 m long is beyond the gait's 0.70 m"); a
** footprint whose y is NAN stands on the environment's ground there (the
** surface under it nearest below the previous footprint's height plus the
** gait's rise), or at the root's height without an environment. From then
** on the character's root follows its feet (its navigation agent waits and
** is carried along; it faces the way its feet turn it) until a go_to, and
** the flag footsteps is 1 until the last footprint lands (the event
** done_footsteps). n = 0 ends the walk after the step under way. At most
** 128 footprints at a time. */
bool adapt_body_follow_footsteps(adapt_world *w, adapt_character_id id, const adapt_footprint *steps, int n, adapt_error *err);
/* Where a character's feet stand now (ground points under the ankles, and
** the way they point), left then right; false without foot-tagged legs. */
bool adapt_body_feet(const adapt_world *w, adapt_character_id id, adapt_footprint feet[2]);
/* Plans footsteps (nav/adapt_footplan.h) from where the feet stand to goal
** (the feet's midpoint within radius metres; <= 0: 0.15) over a surface:
** PATCHES, only the given rectangles (stepping stones); NAVMESH, the world's
** navigation mesh, heights from the ground; GROUND, anywhere, heights from
** the environment (flat at the root's height without one); AUTO, NAVMESH
** when the world has a navigation mesh, else GROUND. Writes up to cap
** footprints (result: how many, and how many placements the search
** expanded); false with a message when there is no plan. */
typedef enum adapt_surface_kind { ADAPT_SURFACE_AUTO = 0, ADAPT_SURFACE_PATCHES, ADAPT_SURFACE_NAVMESH, ADAPT_SURFACE_GROUND } adapt_surface_kind;
typedef struct adapt_footstep_surface {
  adapt_surface_kind kind;
  const adapt_foot_patch *patches;
  int patch_count;
} adapt_footstep_surface;
bool adapt_body_plan_footsteps(adapt_world *w, adapt_character_id id, adapt_vec3 goal, float radius, const adapt_footstep_surface *surface,
                               adapt_footprint *out, int cap, adapt_footplan_result *result, adapt_error *err);
/* Its gait's reach (adapt_gait_limits_of on its skeleton). */
bool adapt_body_gait_limits(const adapt_world *w, adapt_character_id id, adapt_gait_limits *out);

/* Props (adapt_props.h): attach one to a joint (by name, e.g. "hand_r"; it
** follows the joint), hand what this character holds to another (into the
** same-named joint of the other), drop it (it falls from where it is). A prop
** has one holder at a time; attaching a held prop takes it over. */
bool adapt_body_attach(adapt_world *w, adapt_character_id id, adapt_prop_id prop, const char *joint, adapt_error *err);
bool adapt_body_hand_to(adapt_world *w, adapt_character_id id, adapt_character_id other, adapt_error *err);
bool adapt_body_drop(adapt_world *w, adapt_character_id id, adapt_error *err);
/* The prop a character holds, or 0. */
adapt_prop_id adapt_body_held(const adapt_world *w, adapt_character_id id);

typedef struct adapt_body_state {
  bool moving, has_arrived, nav_failed; /* navigation */
  bool is_sitting, is_gesturing;
  bool stepping;                        /* on footprints (the flag footsteps) */
  int footsteps_landed;                 /* of the last follow_footsteps */
  bool reaching, reached;               /* a reach target is set / the hand, fully faded in, is within tolerance */
  adapt_hand reach_hand;                /* the hand reaching most (AUTO: none) */
  bool gazing;
  float reach_error, gaze_error;        /* metres, radians (0 without a target) */
  float reach_weight, reach_l_weight, gaze_weight, gesture_weight, sitting_weight;
} adapt_body_state;

bool adapt_body_query(const adapt_world *w, adapt_character_id id, adapt_body_state *out);
/* Where the hips end up when this character sits, relative to where its
** root stood: *back metres behind it (along its heading) and *height metres
** above the floor. Read from the last frame of the sitting node's idle clip
** (params.idle, default "sit_idle"); false when there is none. A chair's
** sit point is its seat centre moved forward by back. */
bool adapt_body_seat_offset(const adapt_world *w, adapt_character_id id, float *back, float *height);
/* Sight: whether the character's eyes (its last joint tagged head, a
** little above it; else 1.6 m over its root) see the target (a point, or
** another character's head) within fov_degrees of the way its head faces
** (its heading without a head) and range metres, with nothing of the
** environment in between. *why (when not NULL, on false) says which:
** "behind" (outside the field of view), "too far", "blocked", "gone". */
bool adapt_body_can_see(const adapt_world *w, adapt_character_id id, adapt_target target, float fov_degrees, float range, const char **why);

/* Whether a point is within the arm's span of either shoulder (world). */
bool adapt_body_can_reach(const adapt_world *w, adapt_character_id id, adapt_vec3 point);
/* How far the point is beyond the nearer arm's span (metres; <= 0: within
** reach now), and which hand that is; INFINITY for a character with no
** arms it knows (upper_arm/forearm/hand _l and _r). */
float adapt_body_reach_gap(const adapt_world *w, adapt_character_id id, adapt_vec3 point, adapt_hand *hand);

#endif
