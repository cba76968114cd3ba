/*
** adapt_foot_ik.h -- the "foot_ik" filter: feet on uneven ground.
**
** For each foot (the first joints tagged foot.l and foot.r, with their parent
** and grandparent as the leg), the ground is cast for under the ankle; the
** leg is solved (two-bone IK) so the ankle keeps the height above the ground
** the animation gave it above the root's floor, and the pelvis moves by the
** lower foot's offset so the other leg can reach. The effect vanishes on flat
** ground under the root. Without an environment it does nothing. The node
** publishes feet_grounded (1 while both feet were placed).
*/
#ifndef ADAPT_FOOT_IK_H
#define ADAPT_FOOT_IK_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_foot_ik_type;

#endif
