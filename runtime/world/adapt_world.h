/*
** adapt_world.h -- a simulated scene: models, environment, characters, time.
**
** The world advances in fixed steps of simulation time (default 1/60 s);
** nothing in it reads the wall clock, so the same script and seed give the
** same frames. Characters are addressed by adapt_character_id handles: a slot
** index plus a generation counter, so a handle to a removed character is
** detected rather than reused by accident. Models are loaded once per world
** and shared by every character made from them.
**
** Each character's pose comes from its coordinator, an instance of the pose
** graph of its character type. Graphs are built once per (graph source,
** model) and shared; the world also owns the registry of node types and the
** evaluation scratch every coordinator uses.
*/
#ifndef ADAPT_WORLD_H
#define ADAPT_WORLD_H

#include <stdbool.h>
#include <stdint.h>

#include "anim/adapt_coord.h"
#include "core/adapt_model.h"
#include "nav/adapt_nav.h"
#include "core/adapt_pose.h"

#define ADAPT_MAX_ASSET_PATHS 8
#define ADAPT_MAX_ENVIRONMENT 64

typedef uint32_t adapt_character_id; /* 0 is never a valid id */

typedef struct adapt_world_desc {
  double dt;                /* seconds per step; 0: 1/60 */
  uint64_t seed;            /* RNG seed; 0 is a valid seed */
  const char *asset_paths[ADAPT_MAX_ASSET_PATHS]; /* folders searched for named assets, in order */
} adapt_world_desc;

typedef struct adapt_character_desc {
  const char *name;         /* unique in the world, required */
  const char *model;        /* asset name ("humanoid") or path; NULL: "humanoid" */
  adapt_vec3 position;      /* root on the ground, metres */
  float heading;            /* radians about +Y; 0 faces +Z */
  /* The pose graph. graph_doc (a parsed document, with graph_source naming
  ** where it came from) wins over graph (an asset name or path of a JSON
  ** file). With neither: the model's own "<model>.graph.json" when it
  ** exists, else one clip_player "locomotion" over the whole body. */
  const char *graph;
  const cJSON *graph_doc;
  const char *graph_source;
  const char *graph_key;    /* identity of graph_doc for sharing; NULL: graph_source */
} adapt_character_desc;

/* How a character's heading is chosen each step (DESIGN section 6), turning
** at most turn_rate radians per second. */
typedef enum adapt_facing {
  ADAPT_FACE_MOVEMENT = 0,  /* the direction of its velocity (default) */
  ADAPT_FACE_POINT,         /* a fixed point */
  ADAPT_FACE_CHARACTER,     /* another character */
  ADAPT_FACE_FIXED          /* a fixed heading */
} adapt_facing;

typedef struct adapt_character {
  char name[ADAPT_NAME_MAX];
  const adapt_model *model;
  adapt_vec3 position;      /* root position, world */
  float heading;            /* radians */
  adapt_vec3 velocity;      /* root velocity over the last step, world, m/s */
  adapt_coord *coord;       /* its graph instance */
  bool root_motion;         /* apply the graph's root travel (default true; not while navigating) */
  int agent;                /* navigation agent, -1 none */
  bool driven;              /* moved at drive_velocity each step (a script's direct control) */
  adapt_vec3 drive_velocity;
  adapt_facing facing;
  adapt_vec3 face_point;
  adapt_character_id face_character;
  float face_heading, turn_rate; /* radians, radians per second (default 120 degrees) */
  /* poses of the current frame */
  adapt_xform *local;       /* joint_count */
  adapt_xform *model_pose;  /* joint_count, model space */
} adapt_character;

typedef struct adapt_environment_item {
  const adapt_model *model;
  adapt_xform transform;
} adapt_environment_item;

typedef struct adapt_world adapt_world;

adapt_world *adapt_world_make(const adapt_world_desc *desc, adapt_error *err);
void adapt_world_destroy(adapt_world *world);

/* Resolves an asset name or path to a readable file (see adapt_world.c for
** the search order). Returns false with err listing where it looked. */
bool adapt_world_resolve_asset(const adapt_world *world, const char *name, char *out, size_t cap, adapt_error *err);
/* Loads (once) and returns a model; NULL with err on failure. */
const adapt_model *adapt_world_load_model(adapt_world *world, const char *name, adapt_error *err);

bool adapt_world_add_environment(adapt_world *world, const char *name, adapt_xform at, adapt_error *err);
int adapt_world_environment_count(const adapt_world *world);
const adapt_environment_item *adapt_world_environment(const adapt_world *world, int index);

adapt_character_id adapt_world_spawn(adapt_world *world, const adapt_character_desc *desc, adapt_error *err);
bool adapt_world_despawn(adapt_world *world, adapt_character_id id);
/* NULL for a stale or invalid id. */
adapt_character *adapt_world_character(adapt_world *world, adapt_character_id id);
const adapt_character *adapt_world_character_const(const adapt_world *world, adapt_character_id id);
adapt_character_id adapt_world_find(const adapt_world *world, const char *name);
/* Live characters in spawn order: ids[0..n). Returns n (all of them even when
** more than cap; only cap are written). */
int adapt_world_characters(const adapt_world *world, adapt_character_id *ids, int cap);

/* Shorthand for sending "play" (or "stop" when name is NULL) to the graph's
** node named "locomotion": starts clip `name` from time 0; speed scales
** playback (negative plays backwards). */
bool adapt_character_play(adapt_world *world, adapt_character_id id, const char *name, bool loop, float speed,
                          adapt_error *err);

/* The node types graphs may use; add your own before spawning. */
adapt_registry *adapt_world_registry(adapt_world *world);
/* The (shared, world-owned) graph of a character; rearranging it affects
** every character of the type. */
adapt_graph *adapt_world_graph_of(adapt_world *world, adapt_character_id id);
/* Loads (once per source and model) a graph. */
adapt_graph *adapt_world_load_graph(adapt_world *world, const adapt_model *model, const char *graph,
                                    const cJSON *doc, const char *source, const char *key, adapt_error *err);
/* Turns the contribution debug view on or off for every character. */
void adapt_world_track_contributions(adapt_world *world, bool on);
bool adapt_world_tracking_contributions(const adapt_world *world);
/*
** Navigation. A world has at most one navigation backend: a Recast/Detour
** mesh built from its environment (or from an OBJ file), or the mesh-free
** local steering. Building again replaces it (characters' agents are
** re-created where they stand). Characters get an agent on their first
** go_to/follow; while an agent drives a character, its root follows the
** agent and the graph's own root travel is ignored.
*/
bool adapt_world_build_navmesh(adapt_world *world, const adapt_nav_build_desc *params, const char *obj_path,
                               adapt_nav_build_report *report, adapt_error *err);
bool adapt_world_use_local_navigation(adapt_world *world, const adapt_nav_local_desc *desc, adapt_error *err);
adapt_nav *adapt_world_nav(adapt_world *world);
const adapt_nav *adapt_world_nav_const(const adapt_world *world);

bool adapt_character_go_to(adapt_world *world, adapt_character_id id, adapt_vec3 goal, bool snap, adapt_error *err);
bool adapt_character_follow(adapt_world *world, adapt_character_id id, adapt_character_id target, float distance, adapt_error *err);
void adapt_character_stop_moving(adapt_world *world, adapt_character_id id);
bool adapt_character_set_speed(adapt_world *world, adapt_character_id id, float speed, adapt_error *err);
adapt_nav_status adapt_character_nav_status(const adapt_world *world, adapt_character_id id, const char **reason);
/* Moves the character at velocity (m/s, world) every step from now on, or
** stops that when velocity is NULL; locomotion follows from the velocity. */
void adapt_character_drive(adapt_world *world, adapt_character_id id, const adapt_vec3 *velocity);
/* Orientation rule; point or target is used by the matching mode. */
void adapt_character_face(adapt_world *world, adapt_character_id id, adapt_facing mode, adapt_vec3 point,
                          adapt_character_id target, float heading);

/* Height of the environment under (x, z): the highest surface at or below
** y + 0.5 m (a ray cast down against every environment triangle). */
bool adapt_world_ground_height(const adapt_world *world, float x, float z, float y, float *height);

/*
** Props: thrown balls under gravity. One that meets a character's capsule
** (radius 0.25 m, from 0.3 m to 1.6 m above its root) hits it: the
** character's node "reaction" is sent hit(point, impulse = mass * velocity),
** the event prop_hit is raised on the character, and the ball bounces off.
** Balls bounce on the ground and are removed after `life` seconds. Placed
** props (adapt_world_place) stay until removed; a prop held by a character
** (adapt_body_attach) follows its joint each step and neither falls nor hits.
*/
#define ADAPT_MAX_PROPS 64
typedef struct adapt_prop {
  bool alive;
  adapt_vec3 position, velocity;
  float radius, mass, life;      /* life: seconds left (INFINITY: placed) */
  adapt_character_id holder;     /* 0: free */
  int joint;                     /* the holder's joint */
} adapt_prop;
int adapt_world_throw(adapt_world *world, adapt_vec3 from, adapt_vec3 velocity, float radius, float mass, adapt_error *err);
/* A prop at rest at `at` (it falls to the ground if above it). */
int adapt_world_place(adapt_world *world, adapt_vec3 at, float radius, float mass, adapt_error *err);
bool adapt_world_remove_prop(adapt_world *world, int index);
adapt_prop *adapt_world_prop_mut(adapt_world *world, int index); /* NULL past the end or dead */
const adapt_prop *adapt_world_prop(const adapt_world *world, int index); /* NULL past the end or dead */

/* Notes for the trace of the current frame (behavior statuses, say): the
** world takes ownership of note; the trace writes them as "notes": [...] and
** the next step clears them. */
void adapt_world_trace_note(adapt_world *world, cJSON *note);
const cJSON *adapt_world_trace_notes(const adapt_world *world); /* NULL: none */

/* Marker lines drawn with the scene (smart objects, regions, ...), world
** space, rgb 0..1; they stay until cleared. add returns false when full. */
#define ADAPT_MAX_MARKER_LINES 4096
typedef struct adapt_marker_line { adapt_vec3 a, b, rgb; } adapt_marker_line;
bool adapt_world_add_line(adapt_world *world, adapt_vec3 a, adapt_vec3 b, adapt_vec3 rgb);
void adapt_world_clear_lines(adapt_world *world);
int adapt_world_lines(const adapt_world *world, const adapt_marker_line **lines);

/* Totals of the last step over all characters. */
adapt_coord_stats adapt_world_last_stats(const adapt_world *world);
/* World position of a joint in the current frame. */
bool adapt_character_joint_world(const adapt_world *world, adapt_character_id id, int joint, adapt_vec3 *out);
adapt_xform adapt_character_root(const adapt_character *c);

/* Advances one fixed step. */
void adapt_world_step(adapt_world *world);
double adapt_world_time(const adapt_world *world);   /* seconds of simulation */
int64_t adapt_world_frame(const adapt_world *world); /* steps taken */
double adapt_world_dt(const adapt_world *world);

/* Deterministic RNG (xoshiro256**), seeded from desc.seed. */
uint64_t adapt_world_random_u64(adapt_world *world);
double adapt_world_random(adapt_world *world);       /* [0, 1) */

#endif
