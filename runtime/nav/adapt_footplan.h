/*
** adapt_footplan.h -- a footstep planner: A* over foot placements.
**
** The search is in footstep space, after the footstep-based navigation of
** Singh, Kapadia et al.: a state is the footprint just placed; from it the
** other foot may go to any of a fixed set of placements relative to it
** (lengths, widths and turns spread over the gait's limits,
** core/adapt_footstep.h), kept when its whole sole (four corners and the
** ankle's point) stands on the surface at one height and the step is within
** reach. Each step costs 1 (a step takes about the same time whatever its
** length), plus a little for turning, for an unusual width and for stepping
** back, so plans take few, natural steps; the heuristic is the distance left
** over the longest step. The plan ends when the midpoint of the last two
** footprints is within the goal's radius, with a closing step that brings
** the trailing foot alongside when there is room for it.
**
** The surface is a callback: where a sole's point may stand and at what
** height. Two are provided: patches (the stepping stones a scene marks,
** rectangles with a top height) and anything (flat, everywhere).
*/
#ifndef ADAPT_FOOTPLAN_H
#define ADAPT_FOOTPLAN_H

#include <stdbool.h>

#include "core/adapt_footstep.h"

/* Whether a sole's point (x, z) may stand, and the height there; near is the
** height of the support foot (a surface with layers answers the nearest). */
typedef bool (*adapt_walkable_fn)(const void *ud, float x, float z, float near, float *y);

typedef struct adapt_footplan_request {
  adapt_footprint feet[2];        /* where the feet stand now: left, right */
  float goal_x, goal_z;           /* where the body should end up (its feet's midpoint) */
  float goal_radius;              /* metres; <= 0: 0.15 */
  const adapt_gait_limits *limits;
  adapt_walkable_fn walkable;
  const void *ud;
  int max_nodes;                  /* search budget; <= 0: 60000 */
} adapt_footplan_request;

typedef struct adapt_footplan_result {
  int count;                      /* footprints written */
  int expanded;                   /* nodes the search expanded */
  char why[160];                  /* when it failed */
} adapt_footplan_result;

/* Plans into out[cap]; false with result->why when no plan is found within
** the budget or the plan would not fit. */
bool adapt_footplan(const adapt_footplan_request *req, adapt_footprint *out, int cap, adapt_footplan_result *result);

/* A rectangle a foot may stand on: centre (x, z), half sizes along its own
** axes (turned by heading about +Y), top height. */
typedef struct adapt_foot_patch { float x, z, half_x, half_z, heading, top; } adapt_foot_patch;
typedef struct adapt_foot_patches { const adapt_foot_patch *patch; int count; } adapt_foot_patches;
/* The walkable of an adapt_foot_patches (ud): the highest patch under the
** point at or below near + the gait's rise (any, when near is NAN). */
bool adapt_foot_patches_walkable(const void *ud, float x, float z, float near, float *y);

#endif
