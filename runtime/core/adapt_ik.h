/*
** adapt_ik.h -- inverse kinematics jobs.
**
** Two-bone IK (hip-knee-ankle, shoulder-elbow-wrist): rotates the top and
** middle joints of a chain so the end joint reaches a target, keeping the
** bend in the plane the chain already bends in (its current middle joint
** gives the pole), and keeps the end joint's model-space orientation. Works
** on a local pose and its model-space pose, which it keeps consistent for the
** three joints and everything below them.
*/
#ifndef ADAPT_IK_H
#define ADAPT_IK_H

#include "core/adapt_pose.h"

typedef struct adapt_two_bone_job {
  const adapt_skeleton *skeleton;
  adapt_xform *local;        /* joint_count, edited */
  adapt_xform *model;        /* joint_count, model space of local; edited to match */
  int top, middle, end;      /* a chain: end's parent is middle, middle's parent is top */
  adapt_vec3 target;         /* model space */
  float soften;              /* 0..1 of the chain length kept from full extension; 0: 0.999 */
} adapt_two_bone_job;

bool adapt_two_bone_validate(const adapt_two_bone_job *job);
/* Returns the distance left between the end joint and the target. */
float adapt_two_bone_run(const adapt_two_bone_job *job);

#endif
