/*
** adapt_world.h -- a simulated scene: characters, time, randomness, and the
** modules a world is made of.
**
** The world advances in fixed steps of simulation time (default 1/60 s);
** nothing in it reads the wall clock, so the same script and seed give the
** same frames. It is split into modules, each with its header and its own
** part of the world's state (world/world_state.h, private):
**
**   adapt_world.h      slots (spawn, despawn, lookup), the step, time, RNG,
**                      the navigation backend, trace notes, marker lines
**   adapt_character.h  a character's root, movement and orientation
**   adapt_assets.h     asset lookup, model and graph caches, node types
**   adapt_ground.h     the environment and ray casts to the ground
**   adapt_props.h      thrown, placed and held props
**
** This header includes the other four. The Body layer (adapt_body.h) sits on
** top and is the only part of the world that knows node names.
*/
#ifndef ADAPT_WORLD_H
#define ADAPT_WORLD_H

#include <stdbool.h>
#include <stdint.h>

#include "world/adapt_assets.h"
#include "world/adapt_character.h"
#include "world/adapt_ground.h"
#include "world/adapt_props.h"

#define ADAPT_MAX_ASSET_PATHS 8

typedef struct adapt_world_desc {
  double dt;                /* seconds per step; 0: 1/60 */
  uint64_t seed;            /* RNG seed; 0 is a valid seed */
  const char *asset_paths[ADAPT_MAX_ASSET_PATHS]; /* folders searched for named assets, in order */
  int threads;              /* threads animating characters (1..16); 0: 1. Results are the same for any count */
} adapt_world_desc;

typedef struct adapt_character_desc {
  const char *name;         /* unique in the world, required */
  const char *model;        /* asset name ("humanoid") or path; NULL: "humanoid" */
  adapt_vec3 position;      /* root on the ground, metres */
  float heading;            /* radians about +Y; 0 faces +Z */
  /* The pose graph. graph_doc (a parsed document, with graph_source naming
  ** where it came from) wins over graph (an asset name or path of a JSON
  ** file). With neither: the model's own "<model>.graph.json" when it
  ** exists, else the default graph of the model. */
  const char *graph;
  const cJSON *graph_doc;
  const char *graph_source;
  const char *graph_key;    /* identity of graph_doc for sharing; NULL: graph_source */
  float scale;              /* its size against the model's (0: 1; 0.6 a child): gaits, reach and steps scale too */
  const char *rig;          /* a rig profile (io/adapt_rig.h) over the model's own NAME.rig.json; NULL: that one, if any */
  const char *clips;        /* a model whose clips are retargeted onto this one ("humanoid": the clip library); NULL: its own */
} adapt_character_desc;

adapt_world *adapt_world_make(const adapt_world_desc *desc, adapt_error *err);
void adapt_world_destroy(adapt_world *world);

adapt_character_id adapt_world_spawn(adapt_world *world, const adapt_character_desc *desc, adapt_error *err);
bool adapt_world_despawn(adapt_world *world, adapt_character_id id);
adapt_character_id adapt_world_find(const adapt_world *world, const char *name);
/* Live characters in spawn order: ids[0..n). Returns n (all of them even when
** more than cap; only cap are written). */
int adapt_world_characters(const adapt_world *world, adapt_character_id *ids, int cap);
/* What changed for those who wait on characters instead of asking every
** tick (a behavior scheduler): calls changed(name, ud) once for every
** character whose navigation status (idle, moving, arrived, failed) is not
** what the previous call saw or whose graph raised an event since then
** (done_animation, done_sitting, reached, ...), and for every character
** that left the world since then (despawned, or removed on arrival). The
** first call reports every character. Returns how many it reported. */
int adapt_world_changes(adapt_world *world, void (*changed)(const char *name, void *ud), void *ud);

/* Turns the contribution debug view on or off for every character. */
void adapt_world_track_contributions(adapt_world *world, bool on);
bool adapt_world_tracking_contributions(const adapt_world *world);
/* Totals of the last step over all characters. */
adapt_coord_stats adapt_world_last_stats(const adapt_world *world);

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
/* Marks the walkable ground inside [min, max] as an area of kind `name`
** (made on its first mark; at most ADAPT_NAV_MAX_AREAS kinds), costing
** `cost` per metre for everyone (1 is plain ground; > 1 avoided, < 1
** preferred; a later mark's cost replaces the kind's). Part of the mesh:
** marks must come before build_navmesh (false with err after). */
bool adapt_world_mark_area(adapt_world *world, const char *name, adapt_vec3 min, adapt_vec3 max, float cost, adapt_error *err);
/* A link from -> to (both ways when asked) that paths may take where
** walking cannot, for the navmeshes built from now on (false with err
** after build_navmesh, or past ADAPT_NAV_MAX_LINKS). A character crossing
** a jump link jumps it (its graph's "jump" node), and its agent waits at
** the far end until it lands. */
bool adapt_world_add_link(adapt_world *world, const adapt_nav_link *link, adapt_error *err);
/* The kind of a named area, 0 when there is none. */
int adapt_world_area_kind(const adapt_world *world, const char *name);
/* The cost table (1..15) that is the default one with n kinds' costs
** replaced, made on first use (the same overrides give the same table);
** -1 with err when every table is taken or a kind is unknown. */
int adapt_world_cost_table(adapt_world *world, const int *kinds, const float *costs, int n, adapt_error *err);
adapt_nav *adapt_world_nav(adapt_world *world);
const adapt_nav *adapt_world_nav_const(const adapt_world *world);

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

/* Where a step's time goes, for benchmarks: seconds spent in each part since
** profiling started. The world reads no clock itself; the caller hands it
** one (monotonic seconds), or NULL to stop. Starting resets the totals. */
typedef struct adapt_world_profile {
  double props, navigation, animation; /* seconds */
  int64_t steps;
} adapt_world_profile;
void adapt_world_set_profiler(adapt_world *world, double (*clock)(void));
adapt_world_profile adapt_world_profile_totals(const adapt_world *world);

/* Advances one fixed step: props, navigation, every character (in spawn
** slots' order), held props. A character whose agent arrived in a step with
** on_arrival = ADAPT_NAV_REMOVE is despawned as the next step begins (so
** between the two it is there, its status "arrived", and the events of its
** last step are dispatched as for anyone). */
void adapt_world_step(adapt_world *world);
double adapt_world_time(const adapt_world *world);   /* seconds of simulation */
int64_t adapt_world_frame(const adapt_world *world); /* steps taken */
double adapt_world_dt(const adapt_world *world);

/* Deterministic RNG (xoshiro256**), seeded from desc.seed. */
uint64_t adapt_world_random_u64(adapt_world *world);
double adapt_world_random(adapt_world *world);       /* [0, 1) */

#endif
