/*
** gait.h -- procedural stepping for the humanoid's clips: feet planted on the
** ground during stance (so they do not slide), swung in an arc otherwise,
** legs solved by two-bone IK from the hips to the ankles.
*/
#ifndef HUMANOID_GAIT_H
#define HUMANOID_GAIT_H

#include "rig.h"

typedef struct gait {
  float forward, side;   /* travel, m/s (side: + is to the character's left) */
  float cycle;           /* seconds per stride (two steps) */
  float duty;            /* fraction of the cycle a foot is on the ground */
  float step_height;     /* metres the swinging foot lifts */
  float hip_drop;        /* how much lower than standing the hips ride */
  float bob;             /* vertical bounce, twice per stride */
  float arm_swing;       /* degrees */
  float lean;            /* forward lean of the torso, degrees */
  float elbow;           /* elbow bend, degrees */
} gait;

/* Poses the whole body at phase p of the stride; the left foot strikes at
** p = 0, the right at p = 0.5. The hips travel forward * cycle * p. */
void gait_pose(const gait *g, float p, clip_pose *pose);

/* Solves a leg so its ankle reaches `ankle` (clip space, metres) from the
** hips at `hips` (clip space) rotated by the pose's hips angles; the knee
** points forward and the foot stays level. side 0 left, 1 right. */
void leg_ik(clip_pose *pose, int side, const float hips[3], const float ankle[3]);

#endif
