/*
** adapt_steer.h -- steering scenarios, their runner and SteerBench-style
** metrics.
**
** A scenario is a flat world (its bounds), box and circle obstacles, and
** agents with a start, a goal, a radius and a desired speed. Scenarios come
** from the built-in standard set (adapt_steer_builtin) or from SteerSuite
** test-case XML (adapt_steer_load_steersuite, read with expat). The runner
** drives them through a navigation backend and measures, per agent and in
** total:
**   collisions        pairs of agents (or agent and obstacle) coming into
**                     contact (overlap deeper than 1 cm), counted on contact
**   collision_time    agent-seconds spent in contact
**   completion_time   seconds until the last agent arrived (or the limit)
**   path_length       metres walked
**   energy            the integral of speed squared, m^2/s (SteerBench's
**                     "total kinetic energy" with unit mass, halved)
**   composite         50 * collisions + completion_time + energy / agents
*/
#ifndef ADAPT_STEER_H
#define ADAPT_STEER_H

#include <stdbool.h>
#include <stdint.h>

#include "adapt_math.h"
#include "adapt_status.h"

typedef struct adapt_steer_agent {
  adapt_vec3 start, goal;
  float radius, speed;
} adapt_steer_agent;

typedef struct adapt_steer_obstacle {
  bool circle;
  adapt_vec3 center;        /* on the ground */
  adapt_vec3 half;          /* boxes: half extents (y = half height) */
  float yaw, radius, height;
} adapt_steer_obstacle;

typedef struct adapt_steer_scenario {
  char name[64];
  adapt_vec3 bounds_min, bounds_max;
  int agent_count, obstacle_count;
  adapt_steer_agent *agents;
  adapt_steer_obstacle *obstacles;
  float time_limit;         /* seconds */
  int ignored;              /* elements of the source not supported (emitters, dynamic targets) */
} adapt_steer_scenario;

/* The standard set: "oncoming", "crossing", "overtaking", "doorway" (one
** way), "doorway_two_way", "bottleneck", "hallway", "circle" (n agents to
** antipodes), "random" (n agents among pillars). n is used by circle,
** random and bottleneck (0: a default). */
bool adapt_steer_builtin(const char *name, int n, uint64_t seed, adapt_steer_scenario *out, adapt_error *err);
extern const char *const adapt_steer_builtin_names[];

/* Reads a SteerSuite test case. Agent regions and obstacle regions are
** filled deterministically from seed. Tolerates an XML declaration placed
** after a comment (as some upstream files do). */
bool adapt_steer_load_steersuite(const char *path, uint64_t seed, adapt_steer_scenario *out, adapt_error *err);
void adapt_steer_free(adapt_steer_scenario *s);

typedef struct adapt_steer_metrics {
  int agents, arrived;
  int collisions;
  float collision_time;
  float completion_time;
  float path_length;        /* total over agents */
  float energy;             /* total over agents */
  float composite;
  double wall_seconds;      /* how long the run took */
} adapt_steer_metrics;

/* Runs the scenario on backend "detour" (a navmesh built from the ground and
** the obstacles) or "local", at dt, until every agent arrived or the time
** limit passed. */
bool adapt_steer_run(const adapt_steer_scenario *s, const char *backend, float dt, adapt_steer_metrics *out, adapt_error *err);

#endif
