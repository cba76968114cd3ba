/*
** adapt_steer.h -- the standard steering scenarios, their runner and
** SteerBench-style metrics (scenario data and the SteerSuite loader are in
** io/adapt_scenario.h).
**
** The runner drives a scenario through a navigation backend and measures,
** per agent and in total:
**   collisions        pairs of agents (or agent and obstacle) coming into
**                     contact (overlap deeper than 1 cm), counted on contact
**   obstacle_collisions  those of them with an obstacle
**   collision_time    agent-seconds spent in contact
**   completion_time   seconds until the last agent arrived (or the limit)
**   path_length       metres walked
**   energy            the integral of speed squared, m^2/s (SteerBench's
**                     "total kinetic energy" with unit mass, halved)
**   composite         50 * collisions + completion_time + energy / agents
*/
#ifndef ADAPT_STEER_H
#define ADAPT_STEER_H

#include "io/adapt_scenario.h"

/* The standard set: "oncoming", "crossing", "overtaking", "doorway" (one
** way), "doorway_two_way", "bottleneck", "hallway", "circle" (n agents to
** antipodes), "random" (n agents among pillars). n is used by circle,
** random and bottleneck (0: a default). */
bool adapt_steer_builtin(const char *name, int n, uint64_t seed, adapt_steer_scenario *out, adapt_error *err);
extern const char *const adapt_steer_builtin_names[];

typedef struct adapt_steer_metrics {
  int agents, arrived;
  int collisions;
  int obstacle_collisions;  /* of them, an agent coming into contact with an obstacle */
  float collision_time;
  float completion_time;
  float path_length;        /* total over agents */
  float energy;             /* total over agents */
  float composite;
  float mean_time, max_time;/* over the agents that arrived: how long they took */
  float path_ratio;         /* path length over the straight-line length of the goal legs */
  int retries;              /* goals set again after navigation gave up on them (stuck) */
  float emit_wait;          /* the longest an emitter waited for its start to clear (0 without emitters) */
  float time_limit;         /* the limit the run had */
  double wall_seconds;      /* how long the run took */
} adapt_steer_metrics;

/* Runs the scenario on backend "detour" (a navmesh built from the ground and
** the obstacles) or "local", at dt, until every agent arrived or the time
** limit passed. An emitter (adapt_steer_agent.emitter) starts its next agent
** when one arrives, while the time left is at least that agent's own short
** limit (3x its walk + 30 s), so no agent is cut off unfairly; each emitted
** agent is one of `agents`, and its time is counted from when it started. */
bool adapt_steer_run(const adapt_steer_scenario *s, const char *backend, float dt, adapt_steer_metrics *out, adapt_error *err);

#endif
