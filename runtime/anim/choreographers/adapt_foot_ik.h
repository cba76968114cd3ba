/*
** adapt_foot_ik.h -- the "foot_ik" filter: feet on uneven ground.
**
** For each foot (the first joints tagged foot.l and foot.r, with their parent
** and grandparent as the leg), the ground is cast for under the ankle; the
** leg is solved (two-bone IK) so the ankle keeps the height above the ground
** the animation gave it above the root's floor, and the pelvis moves by the
** lower foot's offset so the other leg can reach. The effect vanishes on flat
** ground under the root. The node publishes feet_grounded (1 while both feet
** were placed) when there is an environment.
**
** Foot locking (params.lock, default true; with or without an environment):
** a foot whose ankle comes within 2.5 cm of its standing height above the
** floor is held where it came down, at the animation's height over the floor
** there, while the animation keeps it down -- through starts, stops, turns on
** the spot and blends, where the animation alone drags planted feet along.
** When the animation lifts it, it is blended back over 0.25 s (longer for a
** long way, no faster than 2 m/s); when the animation drags it more than
** 0.30 m from the lock while still down, it takes a step there instead
** (0.3 s, lifted 7 cm). A leg that cannot reach its held foot lowers the
** pelvis, by up to 12 cm.
**
** While the flag footsteps or footstep_hold is up (locomotion walks on
** footprints and puts the feet there itself) the filter leaves the pose
** alone, keeping each foot locked where the walk put it and the pelvis as
** low (flag footstep_drop), so it takes over without a jump.
*/
#ifndef ADAPT_FOOT_IK_H
#define ADAPT_FOOT_IK_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_foot_ik_type;

#endif
