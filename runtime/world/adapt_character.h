/*
** adapt_character.h -- one character of a world: its root (position,
** heading, velocity), its pose graph instance, how it moves (navigation
** agent, root motion, a script's direct drive) and how it turns (the
** orientation rule of DESIGN section 6).
**
** Characters are addressed by adapt_character_id handles (core/adapt_handle.h)
** and looked up with adapt_world_character; the struct is readable by
** anyone, and each field says who may write it. Everything else goes
** through the functions below, which take effect at the next step.
**
** Each step, per character (adapt_world_step): a drive velocity, when set,
** moves the root; else a navigation agent, when it has one, sets it; off the navmesh the
** root keeps to the ground; the orientation rule turns the heading (at most
** turn_rate per second); the coordinator evaluates the graph; the graph's
** own root travel moves a character that nothing else drives.
*/
#ifndef ADAPT_CHARACTER_H
#define ADAPT_CHARACTER_H

#include <stdbool.h>
#include <stdint.h>

#include "anim/adapt_coord.h"
#include "core/adapt_handle.h"
#include "core/adapt_model.h"
#include "nav/adapt_nav.h"

typedef struct adapt_world adapt_world;
typedef adapt_handle adapt_character_id; /* 0 is never a valid id */

/* How a character's heading is chosen each step, turning at most turn_rate
** radians per second. */
typedef enum adapt_facing {
  ADAPT_FACE_MOVEMENT = 0,  /* the direction of its velocity (default) */
  ADAPT_FACE_POINT,         /* a fixed point */
  ADAPT_FACE_CHARACTER,     /* another character */
  ADAPT_FACE_FIXED,         /* a fixed heading */
  ADAPT_FACE_ANIMATION      /* the pose graph turns it (its root motion's turn): footsteps */
} adapt_facing;

typedef struct adapt_character {
  /* Set at spawn; never written after. */
  char name[ADAPT_NAME_MAX];
  const adapt_model *model;
  adapt_coord *coord;       /* its graph instance: commands and weights go through
                               adapt_coord_* (the Body layer, bindings); the step
                               evaluates it */
  /* Written by the step only (adapt_character.c); between steps,
  ** adapt_character_place and adapt_character_set_heading move it. */
  adapt_vec3 position;      /* root on the ground, world, metres */
  float heading;            /* radians about +Y; 0 faces +Z */
  adapt_vec3 velocity;      /* root velocity over the last step, world, m/s */
  adapt_xform *local;       /* joint_count: this frame's pose, local to parents */
  /* The same in model space: a cache, worked out on first use after the
  ** step animated the character (rendering, joint and body queries; most
  ** steps nobody asks): read it through adapt_character_model_pose. */
  adapt_xform *model_pose;  /* joint_count */
  bool model_stale;         /* local changed since model_pose was worked out */
  /* What the others see of it during a step (the world writes them before
  ** animating anyone): its root and local pose as the step began (a joint
  ** of it in model space is worked out along the joint's ancestors when
  ** asked). Gaze at a character, facing one, reading its joints from a
  ** choreographer all use these, so characters can be animated in any
  ** order, on any thread, with the same result. */
  adapt_xform *seen_local;  /* joint_count */
  adapt_vec3 seen_position;
  float seen_heading;
  /* Written by the functions below only. */
  bool root_motion;         /* apply the graph's root travel (default true) */
  int agent;                /* navigation agent, -1 none (created on the first go_to/follow) */
  bool driven;              /* moved at drive_velocity every step */
  bool stepping;            /* moved by the graph's root motion even with an agent,
                               which is carried along (footsteps) */
  adapt_vec3 drive_velocity;
  adapt_facing facing;
  adapt_vec3 face_point;
  adapt_character_id face_character;
  float face_heading;       /* radians */
  float turn_rate;          /* radians per second (default 120 degrees) */
  bool on_link;             /* jumping a navigation link (the agent waits at its end) */
  bool leaving;             /* arrived with on_arrival = remove: despawned as the next step begins */
  uint8_t nav_reported;     /* 1 + the navigation status adapt_world_changes last reported (0: none yet) */
  uint32_t events_reported; /* its coordinator's events_raised when adapt_world_changes last looked */
  adapt_nav_agent_desc nav; /* settings given by set_nav: its nonzero fields (and a
                               separation it sets) win over what the character's
                               size and walk suggest, now and for agents made later */
} adapt_character;

/* NULL for a stale or invalid id. */
adapt_character *adapt_world_character(adapt_world *world, adapt_character_id id);
const adapt_character *adapt_world_character_const(const adapt_world *world, adapt_character_id id);

/* The root as a transform (position, heading about +Y). */
adapt_xform adapt_character_root(const adapt_character *c);
/* World position of a joint in the current frame. */
bool adapt_character_joint_world(const adapt_world *world, adapt_character_id id, int joint, adapt_vec3 *out);
/* The character's pose in model space (joint_count), worked out now if the
** step changed it since; on the thread that steps the world, between steps. */
const adapt_xform *adapt_character_model_pose(const adapt_character *c);

/* Moves the root (and its agent) to position at once; false when id is stale
** or position is not finite. */
bool adapt_character_place(adapt_world *world, adapt_character_id id, adapt_vec3 position);
bool adapt_character_set_heading(adapt_world *world, adapt_character_id id, float heading);
/* Whether the graph's root travel moves the character (default true). */
void adapt_character_set_root_motion(adapt_world *world, adapt_character_id id, bool on);

/* Navigation (the world's backend, adapt_world_build_navmesh): go to a point
** (snap: to the nearest walkable point), follow another character stopping
** distance metres short, stop, change speed, ask how it is going. */
bool adapt_character_go_to(adapt_world *world, adapt_character_id id, adapt_vec3 goal, bool snap, adapt_error *err);
bool adapt_character_follow(adapt_world *world, adapt_character_id id, adapt_character_id target, float distance, adapt_error *err);
void adapt_character_stop_moving(adapt_world *world, adapt_character_id id);
bool adapt_character_set_speed(adapt_world *world, adapt_character_id id, float speed, adapt_error *err);
/* Per-character navigation settings (radius, height, max_speed, max_accel,
** quality, separation; a zero field is left as it was): applied to its agent
** now when it has one, and kept for the agent it gets later (so they may be
** given before the world has navigation). False with err for a bad value. */
bool adapt_character_set_nav(adapt_world *world, adapt_character_id id, const adapt_nav_agent_desc *settings, adapt_error *err);
/* The settings its agent has (or will have, when it has none yet: then what
** set_nav gave, zeros elsewhere). */
bool adapt_character_nav_settings(const adapt_world *world, adapt_character_id id, adapt_nav_agent_desc *out);
adapt_nav_status adapt_character_nav_status(const adapt_world *world, adapt_character_id id, const char **reason);
/* Moves the character at velocity (m/s, world) every step from now on, or
** stops that when velocity is NULL; locomotion follows from the velocity.
** A drive wins over navigation: the agent is carried along (and stops its
** goal), so a zero velocity holds the character where it is (seated, say);
** when the drive ends the agent resumes from there. */
void adapt_character_drive(adapt_world *world, adapt_character_id id, const adapt_vec3 *velocity);
/* Whether the graph's root motion moves the character even when it has a
** navigation agent (the agent waits, and is carried along): the Body's
** footsteps set it, its navigation commands clear it. */
void adapt_character_set_stepping(adapt_world *world, adapt_character_id id, bool on);
/* The orientation rule; point, target or heading is used by the matching mode. */
void adapt_character_face(adapt_world *world, adapt_character_id id, adapt_facing mode, adapt_vec3 point,
                          adapt_character_id target, float heading);

#endif
