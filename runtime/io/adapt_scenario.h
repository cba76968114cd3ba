/*
** adapt_scenario.h -- steering scenarios as data, and the SteerSuite
** test-case loader (expat).
**
** A scenario is a flat world (its bounds), box and circle obstacles, and
** agents with a start, a goal, a radius and a desired speed. They are read
** from SteerSuite XML here, or made by the standard set in
** tools/steer/adapt_steer.h, which also runs them and takes metrics. The
** builder below grows a scenario (agents and obstacles reallocated as they
** come; `failed` is set when memory runs out) and draws random points from
** its own seeded generator, so a seed gives the same scenario.
*/
#ifndef ADAPT_SCENARIO_H
#define ADAPT_SCENARIO_H

#include <stdbool.h>
#include <stdint.h>

#include "core/adapt_math.h"
#include "core/adapt_status.h"

#define ADAPT_STEER_MAX_GOALS 8

typedef struct adapt_steer_agent {
  adapt_vec3 start, goal;   /* goal: the first of goals */
  float radius, speed;
  int goal_count;           /* a goal sequence, visited in order (SteerSuite's goalSequence) */
  adapt_vec3 goals[ADAPT_STEER_MAX_GOALS];
  bool in_box[ADAPT_STEER_MAX_GOALS]; /* reached by entering box (SteerSuite's seekAxisAlignedBoxRegion),
                                         else within the agent's radius of the point */
  float box[ADAPT_STEER_MAX_GOALS][4]; /* x min, x max, z min, z max */
  bool emitter;             /* an <agentEmitter>: when its agent has finished its goals, another
                               like it starts from start (SteerSuite's engine emits the next
                               on the step after); see adapt_steer_run for how long */
} adapt_steer_agent;

typedef struct adapt_steer_obstacle {
  bool circle;
  adapt_vec3 center;        /* on the ground */
  adapt_vec3 half;          /* boxes: half extents (y = half height) */
  float yaw, radius, height;
} adapt_steer_obstacle;

typedef struct adapt_steer_scenario {
  char name[64];            /* what results are labelled with: a file's own name (XML names repeat across files) */
  char title[64];           /* a SteerSuite file's <header><name>, else empty */
  adapt_vec3 bounds_min, bounds_max;
  int agent_count, obstacle_count;
  adapt_steer_agent *agents;
  adapt_steer_obstacle *obstacles;
  float time_limit;         /* seconds: SteerSuite files, their own (steersuite_limit)
                               when they give one, else short_limit */
  float steersuite_limit;   /* the longest of the agents' goal sequences' timeDurations
                               added up (SteerSuite moves an agent on from a goal after
                               its timeDuration); 0 when none is given, or any is over
                               a day (some files say 3e33) */
  float short_limit;        /* 3x the longest walk (its legs at the agent's speed) + 30 s */
} adapt_steer_scenario;

/* A hash grid over the agents' starts and the obstacles, so free_point
** looks only at what is near (private to adapt_scenario.c). */
typedef struct adapt_scenario_index adapt_scenario_index;

typedef struct adapt_scenario_builder {
  adapt_steer_scenario *s;
  int agent_cap, obstacle_cap;
  uint64_t rng;
  bool failed;          /* out of memory */
  int64_t work;         /* clearance checks made by free_point so far */
  bool crowded;         /* free_point ran out of ADAPT_SCENARIO_WORK: regions too full */
  adapt_scenario_index *index;
} adapt_scenario_builder;

/* The most clearance checks free_point makes for one scenario; past it, it
** gives up (crowded) and the loader refuses the file. With the index a
** check is a near neighbour, so only a region packed past what it can hold
** comes near this. */
#define ADAPT_SCENARIO_WORK 50000000

/* A builder filling out (cleared first) with a generator seeded by seed;
** adapt_scenario_builder_done frees what it kept for building (not out). */
adapt_scenario_builder adapt_scenario_builder_make(adapt_steer_scenario *out, uint64_t seed);
void adapt_scenario_builder_done(adapt_scenario_builder *b);
double adapt_scenario_random(adapt_scenario_builder *b);  /* [0, 1) */
void adapt_scenario_add_agent(adapt_scenario_builder *b, adapt_vec3 start, adapt_vec3 goal, float radius, float speed);
/* Appends a goal to the last agent's sequence (false when it has ADAPT_STEER_MAX_GOALS). */
bool adapt_scenario_add_goal(adapt_scenario_builder *b, adapt_vec3 goal);
/* A box over [x0,x1]x[z0,z1], height metres tall (<= 0: 1), turned yaw radians. */
void adapt_scenario_add_box(adapt_scenario_builder *b, float x0, float x1, float z0, float z1, float height, float yaw);
void adapt_scenario_add_circle(adapt_scenario_builder *b, adapt_vec3 center, float radius, float height);
/* A random point in [x0,x1]x[z0,z1] clear of obstacles by gap (and, when
** starts, of the agents' starts by twice gap); the last try after 200, and
** only one try once the work budget is spent (b->crowded). */
adapt_vec3 adapt_scenario_free_point(adapt_scenario_builder *b, float x0, float x1, float z0, float z1, float gap, bool starts);
/* The world's bounds, the corners in either order. */
void adapt_scenario_set_bounds(adapt_steer_scenario *s, float x0, float x1, float z0, float z1);
/* Signed distance from (x, z) to an obstacle's outline (negative inside). */
float adapt_scenario_obstacle_sdf(const adapt_steer_obstacle *o, float x, float z);

/* Reads a SteerSuite test case. Agent regions and obstacle regions are
** filled deterministically from seed. Tolerates an XML declaration placed
** after a comment (as some upstream files do). */
bool adapt_steer_load_steersuite(const char *path, uint64_t seed, adapt_steer_scenario *out, adapt_error *err);
void adapt_steer_free(adapt_steer_scenario *s);


#endif
