/*
** adapt_gaze.h -- the "gaze" transformer: head and torso turn toward a target.
**
** Its shadow's joints form two segments, the spine (joints tagged spine) and
** the neck-head (joints tagged head), solved in that order on whatever pose
** the graph hands in. For each segment, the yaw and pitch from the character's
** forward to the target, seen from the segment's top joint, are reduced by a
** threshold, scaled by a multiplier, clamped to a maximum bend and kept
** within a maximum difference of the full angle; the segment's current angles
** move toward that goal with a responsiveness (per second), and are spread
** evenly over its joints. The defaults are the original's (degrees):
**   spine     threshold 30, multiplier 0.75, max difference 35, max bend 90, responsiveness 3.5
**   neck-head threshold 10, multiplier 1,    max difference 90, max bend 55, responsiveness 10
** (params.spine / params.head override them: {threshold=, multiplier=, ...}).
** While the flag is_running is set, the spine's max bend narrows to a third.
**
** set(segment, parameter, value) changes one of them for this character
** (degrees, as above). influence(level) says how much of the body turns
** (BML's gaze influence): "eyes", "neck" and "head" keep the spine still
** (the head segment alone turns, up to its own limits), "shoulder" lets the
** spine bend a fifth of its maximum, "waist" and "whole" (the default) all of
** it. set_target(point | character) aims at a point (world) or a character's
** head; set_target() with no argument lets go. The node raises its weight
** (params.weight, default "gaze") when it takes a target (a new target for a
** gaze already held leaves the weight alone) and fades it when it lets go;
** reports gaze_error (radians between the head's forward and the target).
** Each segment is composed in one walk down the path (adapt_gaze.c, walk).
*/
#ifndef ADAPT_GAZE_H
#define ADAPT_GAZE_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_gaze_type;

#endif
