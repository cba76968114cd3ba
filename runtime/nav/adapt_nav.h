/*
** adapt_nav.h -- navigation: where characters can walk, paths, and crowd
** steering with predictive avoidance (DESIGN section 6).
**
** One small interface with pluggable backends:
**   - detour: Recast builds a tiled navigation mesh from the scene's
**     triangles, Detour plans paths, DetourCrowd steers, DetourTileCache
**     carves dynamic obstacles;
**   - local: no mesh; ORCA-style predictive steering toward straight-line
**     goals among circle and box obstacles (proof that users can bring their
**     own solution through the same interface).
**
** This layer adds what every backend shares: goal status (moving, arrived,
** failed with a reason), moving targets (follow another agent), arrival
** radii, and stuck detection, so no agent stays "moving" forever. Agents are
** small integers (slots, reused after removal); the world maps characters to
** them. Units: metres, seconds; y is up and only x, z steer.
*/
#ifndef ADAPT_NAV_H
#define ADAPT_NAV_H

#include <stdbool.h>
#include <stdint.h>

#include "core/adapt_handle.h"
#include "core/adapt_math.h"
#include "core/adapt_status.h"

typedef struct adapt_nav adapt_nav;

/* Area kinds: boxes of the ground marked when the mesh is built, whose
** walking costs (per metre, 1 for plain ground) cost tables set; an agent
** plans by one table (its filter; 0 is the default every agent starts with). */
#define ADAPT_NAV_MAX_AREAS 30   /* kinds 1..30; 0 is plain ground */
#define ADAPT_NAV_MAX_FILTERS 16

typedef struct adapt_nav_area {
  adapt_vec3 min, max;     /* world space; the walkable ground inside is marked */
  int kind;                /* 1..ADAPT_NAV_MAX_AREAS */
} adapt_nav_area;

/* Links: off-mesh connections, built into the mesh, that paths may take
** where walking cannot (a gap, a ledge): from -> to (and back when
** both_ways); an agent on one is moved along it by the backend, and what
** the character does there is said by kind (ADAPT_NAV_LINK_JUMP: it jumps). */
#define ADAPT_NAV_MAX_LINKS 256
enum { ADAPT_NAV_LINK_JUMP = 1 };

typedef struct adapt_nav_link {
  adapt_vec3 from, to;
  float radius;            /* how near `from` an agent must come to take it; 0: 0.6 m */
  bool both_ways;
  int kind;
} adapt_nav_link;

typedef struct adapt_nav_build_desc {
  const float *vertices;   /* x, y, z per vertex, world space */
  int vertex_count;
  const int *triangles;    /* 3 indices per triangle, counter-clockwise seen from above */
  int triangle_count;
  float agent_radius;      /* 0: 0.3 m */
  float agent_height;      /* 0: 1.8 m */
  float agent_climb;       /* 0: 0.4 m (steps) */
  float max_slope;         /* 0: 45 degrees */
  float cell_size;         /* 0: agent_radius / 3 */
  float cell_height;       /* 0: 0.1 m */
  int tile_size;           /* cells per tile side; 0: 64 */
  int max_obstacles;       /* 0: 256 */
  int max_agents;          /* 0: 1024 */
  const adapt_nav_area *areas; /* marked on the mesh (later ones win where they overlap) */
  int area_count;
  const adapt_nav_link *links;
  int link_count;
} adapt_nav_build_desc;

typedef struct adapt_nav_build_report {
  double seconds;          /* wall time of the build */
  int polygons, tiles, layers;
  adapt_vec3 bounds_min, bounds_max;
} adapt_nav_build_report;

/* The Detour backend: builds the navigation mesh now. */
adapt_nav *adapt_nav_make_detour(const adapt_nav_build_desc *desc, adapt_nav_build_report *report, adapt_error *err);

typedef struct adapt_nav_local_desc {
  int max_agents;          /* 0: 1024 */
  float time_horizon;      /* seconds of look-ahead for other agents; 0: 2.0 */
  float obstacle_horizon;  /* for obstacles; 0: 1.0 */
  float neighbour_distance;/* 0: 6 m */
} adapt_nav_local_desc;

/* The local-steering backend (no mesh). */
adapt_nav *adapt_nav_make_local(const adapt_nav_local_desc *desc, adapt_error *err);

void adapt_nav_destroy(adapt_nav *nav);
const char *adapt_nav_backend(const adapt_nav *nav);  /* "detour" or "local" */

enum { ADAPT_NAV_STAY = 1, ADAPT_NAV_MAKE_ROOM = 2, ADAPT_NAV_REMOVE = 3 };

typedef struct adapt_nav_agent_desc {
  adapt_vec3 position;
  float radius;            /* 0: 0.3 m */
  float height;            /* 0: 1.8 m */
  float max_speed;         /* 0: 1.4 m/s */
  float max_accel;         /* 0: 8 m/s^2 */
  float arrival_radius;    /* goal reached within this; 0: 0.35 m */
  int quality;             /* avoidance (RecastDemo's presets): 1 low, 2 medium, 3 good, 4 high; 0: high */
  int filter;              /* the cost table it plans by: 0 the default, 1..15 others */
  int on_arrival;          /* 0 or ADAPT_NAV_STAY: it stands where it arrived;
                              ADAPT_NAV_MAKE_ROOM: it steps aside for anyone
                              still coming to a goal it stands on;
                              ADAPT_NAV_REMOVE: it leaves (navigation stands it
                              there; the world despawns its character, see
                              adapt_world_step) */
  bool separation_set;     /* separation given (else the backend's default) */
  float separation;        /* how hard it keeps off its neighbours, 0..20: Detour's
                              separation weight (default 2); the local backend's
                              push, in m/s at contact (default 0: prediction alone) */
} adapt_nav_agent_desc;

typedef enum adapt_nav_status {
  ADAPT_NAV_IDLE = 0, ADAPT_NAV_MOVING, ADAPT_NAV_ARRIVED, ADAPT_NAV_FAILED
} adapt_nav_status;

/* Returns the agent (>= 0) or -1 with err. */
int adapt_nav_add_agent(adapt_nav *nav, const adapt_nav_agent_desc *desc, adapt_error *err);
/* Changes an agent's radius, height, speed, acceleration, quality and
** separation (desc's position and arrival radius are not used; a 0 field
** takes its default, as at add). False with err for a value out of range. */
bool adapt_nav_set_agent(adapt_nav *nav, int agent, const adapt_nav_agent_desc *desc, adapt_error *err);
/* The cost of walking a metre of area `kind` in cost table `filter` (> 0;
** 1 is plain ground's). False with err for a backend without areas (the
** local one steers straight, with no paths to weigh). */
bool adapt_nav_set_area_cost(adapt_nav *nav, int filter, int kind, float cost, adapt_error *err);
/* The link an agent is crossing now (its index in the build's links, with
** where it goes from and to, as the agent crosses it), or -1. */
int adapt_nav_link_of(const adapt_nav *nav, int agent, adapt_vec3 *from, adapt_vec3 *to, int *kind);
/* Holds an agent where it is (its goal kept) or lets it go on. */
void adapt_nav_hold(adapt_nav *nav, int agent, bool hold);
/* Moves an agent to p keeping its goal (teleport forgets it). */
void adapt_nav_place(adapt_nav *nav, int agent, adapt_vec3 p);
/* The settings an agent has now (defaults filled in). */
bool adapt_nav_agent_settings(const adapt_nav *nav, int agent, adapt_nav_agent_desc *out);
void adapt_nav_remove_agent(adapt_nav *nav, int agent);

/*
** Sends the agent toward goal. A goal off the mesh snaps to the nearest
** walkable point when snap, else fails; a goal with no path fails at once.
** On failure the agent's status is FAILED (with the reason) and false is
** returned with err.
*/
bool adapt_nav_set_goal(adapt_nav *nav, int agent, adapt_vec3 goal, bool snap, adapt_error *err);
/* Moving target: keep re-targeting another agent, stopping within distance. */
bool adapt_nav_follow(adapt_nav *nav, int agent, int target, float distance, adapt_error *err);
void adapt_nav_stop(adapt_nav *nav, int agent);
void adapt_nav_set_speed(adapt_nav *nav, int agent, float max_speed);
void adapt_nav_teleport(adapt_nav *nav, int agent, adapt_vec3 position);

void adapt_nav_step(adapt_nav *nav, float dt);

adapt_vec3 adapt_nav_position(const adapt_nav *nav, int agent);
adapt_vec3 adapt_nav_velocity(const adapt_nav *nav, int agent);
adapt_vec3 adapt_nav_goal(const adapt_nav *nav, int agent);
/* reason (may be NULL) receives why a FAILED agent failed. */
adapt_nav_status adapt_nav_status_of(const adapt_nav *nav, int agent, const char **reason);
const char *adapt_nav_status_name(adapt_nav_status status);
int adapt_nav_agent_count(const adapt_nav *nav);

/* Path as corner points from..to. ADAPT_ERR_BUFFER when cap is too small
** (count says how many were written); ADAPT_ERR_NOT_FOUND when there is no
** path (partial paths count as none). */
bool adapt_nav_find_path(adapt_nav *nav, adapt_vec3 from, adapt_vec3 to, adapt_vec3 *points, int cap, int *count,
                         adapt_error *err);
bool adapt_nav_reachable(adapt_nav *nav, adapt_vec3 from, adapt_vec3 to);
/* Nearest walkable point (within a few metres); false when none. */
bool adapt_nav_nearest(adapt_nav *nav, adapt_vec3 p, adapt_vec3 *out);
/* A random walkable point within radius of center; u01 draws from [0, 1). */
bool adapt_nav_random_point(adapt_nav *nav, adapt_vec3 center, float radius, double (*u01)(void *), void *rng, adapt_vec3 *out);

/* Dynamic obstacles: agents route around them. Returns a handle with a
** generation counter (core/adapt_handle.h), or 0 with err; removing a stale
** or unknown handle returns false and changes nothing. */
typedef adapt_handle adapt_obstacle_id;
adapt_obstacle_id adapt_nav_add_box(adapt_nav *nav, adapt_vec3 center, adapt_vec3 half_extents, float yaw, adapt_error *err);
adapt_obstacle_id adapt_nav_add_cylinder(adapt_nav *nav, adapt_vec3 base, float radius, float height, adapt_error *err);
bool adapt_nav_remove_obstacle(adapt_nav *nav, adapt_obstacle_id obstacle);

/* Debug drawing: calls line(a, b, rgb) for the mesh edges, each agent's path
** ahead and velocity. */
void adapt_nav_debug_draw(const adapt_nav *nav, void (*line)(void *ud, adapt_vec3 a, adapt_vec3 b, adapt_vec3 rgb), void *ud);

#endif
