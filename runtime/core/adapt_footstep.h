/*
** adapt_footstep.h -- footprints and what a gait can reach from one to the
** next: the data the footstep mode of locomotion walks on, the Body layer
** checks a sequence with, and the footstep planner searches over.
**
** A footprint is where a foot's ankle comes down, as the point on the ground
** under it (world, metres), and the way the foot points (heading, radians
** about +Y, 0 along +Z). Footsteps alternate feet; each one is reached from
** the one before it (the other foot, the support foot), measured in the
** support foot's frame:
**
**   length   forward along the support foot's heading (negative: backward)
**   width    sideways toward the stepping foot's own side (the left foot
**            steps to the support's left); at rest it is the hip width,
**            0 puts the feet on one line (a beam), negative crosses over
**   turn     the new heading less the support's, positive outward (the
**            left foot turning left)
**   rise     up (positive) or down
**
** The limits are the gait's: a fraction of the leg's length (hip to ankle)
** for length, width and their combination, angles for turns. A sequence
** one of whose steps is out of reach is refused, naming the step and the
** limit it breaks.
*/
#ifndef ADAPT_FOOTSTEP_H
#define ADAPT_FOOTSTEP_H

#include <stdbool.h>

#include "core/adapt_skeleton.h"

typedef enum adapt_foot { ADAPT_FOOT_LEFT = 0, ADAPT_FOOT_RIGHT = 1 } adapt_foot;

typedef struct adapt_footprint {
  float x, y, z;         /* the ground under the ankle, world */
  float heading;         /* radians */
  adapt_foot foot;
  float duration;        /* seconds the step onto it takes; <= 0: the gait's own */
} adapt_footprint;

typedef struct adapt_gait_limits {
  float leg;                      /* hip to ankle at rest, metres */
  float hip_width;                /* between the ankles at rest (the usual width) */
  float max_length, max_back;     /* forward and backward, metres */
  float min_width, max_width;     /* metres */
  float max_reach;                /* length and width together (their hypotenuse) */
  float max_turn_out, max_turn_in;/* radians */
  float max_rise;                 /* up or down, metres */
  float foot_front, foot_back, foot_half_width; /* the sole around the ankle's ground point */
} adapt_gait_limits;

/* The limits of a skeleton's gait, from its legs (the first joints tagged
** foot.l and foot.r, two joints below their hips) and toes (the foot's first
** child); false when it has no such legs. */
bool adapt_gait_limits_of(const adapt_skeleton *skeleton, adapt_gait_limits *out);

typedef struct adapt_step_shape { float length, width, turn, rise; } adapt_step_shape;

/* next measured from support (see above). */
adapt_step_shape adapt_footstep_shape(const adapt_footprint *support, const adapt_footprint *next);
/* Whether next is reachable from support; when not, why (a sentence naming
** the limit, e.g. "a step 1.02 m long is beyond the gait's 0.78 m") goes to
** why[why_size] when why is not NULL. Same foot twice is out of reach. */
bool adapt_footstep_reachable(const adapt_gait_limits *limits, const adapt_footprint *support, const adapt_footprint *next,
                              char *why, int why_size);
/* The four corners of a footprint's sole (world x, z pairs): front left,
** front right, back right, back left. */
void adapt_footprint_sole(const adapt_gait_limits *limits, const adapt_footprint *p, float corners[4][2]);

#endif
