/*
** rig.h -- the built-in humanoid: its skeleton, its body and its clip format.
**
** 26 joints with conventional names. Rest rotations are all identity, so each
** joint's rest offset is also the direction of the bone from its parent.
** Metres, Y up, facing +Z, the character's left is +X. Standing height 1.78 m.
*/
#ifndef HUMANOID_RIG_H
#define HUMANOID_RIG_H

enum joint {
  HIPS, SPINE, SPINE1, CHEST, NECK, HEAD,
  CLAVICLE_L, UPPER_ARM_L, FOREARM_L, HAND_L, FINGERS_L, THUMB_L,
  CLAVICLE_R, UPPER_ARM_R, FOREARM_R, HAND_R, FINGERS_R, THUMB_R,
  THIGH_L, SHIN_L, FOOT_L, TOES_L,
  THIGH_R, SHIN_R, FOOT_R, TOES_R,
  JOINT_COUNT
};

typedef struct joint_def {
  const char *name;
  int parent;
  float offset[3]; /* rest position in the parent's frame */
} joint_def;

extern const joint_def humanoid_joints[JOINT_COUNT];

/* A pose under construction: local Euler angles in degrees (applied X, then
** Y, then Z) per joint, plus the hips position. Clip functions fill it. */
typedef struct clip_pose {
  float angle[JOINT_COUNT][3];
  float hips[3];
  /* set by leg IK: a joint's whole local rotation (x, y, z, w), used instead
     of its angles */
  int has_rotation[JOINT_COUNT];
  float rotation[JOINT_COUNT][4];
} clip_pose;

/* A clip is a function of its phase p in [0, 1]. Looping clips must give the
** same pose at p = 0 and p = 1, except for travel (root motion) of the hips. */
typedef void (*clip_fn)(float p, clip_pose *pose);

typedef struct clip_def {
  const char *name;
  float duration;   /* seconds */
  int loops;
  clip_fn fn;
  int in_place;     /* 1: the hips' travel is part of the pose, not root motion (sitting) */
} clip_def;

extern const clip_def humanoid_clips[];
extern const int humanoid_clip_count;

#endif
