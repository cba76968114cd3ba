/*
** adapt_reach.h -- the "reach" transformer: CCD toward a point.
**
** The chain runs from the shadow's top joint (a clavicle; put spine joints in
** the shadow and the torso takes part) down to the hand; the effector is the
** hand's first child (the end of the palm). Each step, on the pose the graph
** hands in (walking, sitting, gazing: it re-solves from whatever torso it is
** given), starting from last step's solve (the arm itself the first time):
**   - up to params.iterations (100) CCD passes, stopping once the effector is
**     within params.tolerance (0.01 m) of the target, or once a pass gets it
**     less than 0.1 mm closer (a target out of reach: the arm is as straight
**     toward it as it goes; the next step carries on from there);
**   - each pass first relaxes every joint toward the animation's posture by
**     params.relax (0.05), so the arm stays human rather than naive CCD;
**   - per-joint limits: no joint turns more than its limit from rest
**     (params.limits = {joint = degrees}; defaults: clavicle 25, upper arm
**     150, forearm 150, hand 80, others 90);
**   - no joint turns faster than params.max_speed (6 rad/s), so reaches are
**     not instant.
** A target out of reach ends with the arm stretched along the line to it.
** set(parameter, value) changes iterations, tolerance, relax or max_speed for
** this character. set_target(point) (world) starts, set_target() lets go (the weight,
** params.weight default "reach", fades). Publishes reach_error (metres) and
** reached (0/1), each followed by params.suffix (default none: a second arm's
** node says "_l"), and raises the event reached when the hand first gets there.
*/
#ifndef ADAPT_REACH_H
#define ADAPT_REACH_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_reach_type;

#endif
