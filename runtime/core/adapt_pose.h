/*
** adapt_pose.h -- poses, joint masks and the local-to-model job.
**
** A pose is a caller-owned array of adapt_xform, one per joint of a skeleton
** (or, for a shadow, one per covered joint), in the skeleton's depth-first
** order: position xyz + orientation quaternion xyzw, local to the parent
** joint. Serialized, each joint is exactly 28 bytes: 7 little-endian IEEE-754
** float32 in that order. This is the shadow pose and the trace format.
*/
#ifndef ADAPT_POSE_H
#define ADAPT_POSE_H

#include <stddef.h>
#include <stdint.h>

#include "core/adapt_skeleton.h"

#define ADAPT_POSE_JOINT_BYTES 28

/* Copies the skeleton's rest pose into out[joint_count]. */
void adapt_pose_rest(const adapt_skeleton *skeleton, adapt_xform *out);

/*
** Serialization. Returns the number of bytes the pose takes (28 * count). When
** cap is smaller, nothing is written and the needed size is still returned, so
** a NULL/0 call asks for the size.
*/
size_t adapt_pose_serialize(const adapt_xform *pose, int count, void *buf, size_t cap);
/* Reads count joints from buf of size len. Returns false when len is short. */
bool adapt_pose_deserialize(adapt_xform *pose, int count, const void *buf, size_t len);

/*
** Local-to-model job (ozz-style): validate, then run. Owns no buffers.
** model[i] is joint i relative to the model origin (the skeleton's root space
** with root_matrix applied). matrices, when given, also carry the rest scale:
** they are what skinning needs. Either output may be NULL, not both.
*/
typedef struct adapt_l2m_job {
  const adapt_skeleton *skeleton;
  const adapt_xform *local;  /* joint_count */
  adapt_xform *model;        /* joint_count, optional */
  float (*matrices)[16];     /* joint_count, optional */
} adapt_l2m_job;

bool adapt_l2m_validate(const adapt_l2m_job *job);
bool adapt_l2m_run(const adapt_l2m_job *job); /* false (and no work) when invalid */

/* The root's model transform (root_matrix without its scale). */
adapt_xform adapt_l2m_root(const adapt_skeleton *skeleton);
/* Model space of some joints only, for solvers that touch a few: joints[]
** ascending and closed under parents (every listed joint's parent is listed),
** model[] indexed by joint. Rigid chain (rotation and translation): for a
** skeleton with rest scale the translations are what the rigid chain gives,
** not the scaled ones adapt_l2m_run puts in model[].t. */
void adapt_l2m_partial(const adapt_skeleton *skeleton, const adapt_xform *local, adapt_xform *model, const uint8_t *joints, int count);

/* A two-legged rig's legs, left then right: the first joints tagged foot.l
** and foot.r (the ankles), their parents (knees) and grandparents (hips),
** each leg's length (shin and thigh bones) and its ankle's height at rest
** (model space). False when a foot is missing or not two joints below
** another joint. */
typedef struct adapt_legs {
  int foot[2], knee[2], hip[2];
  float length[2], standing[2];
} adapt_legs;
bool adapt_legs_of(const adapt_skeleton *skeleton, adapt_legs *out);

/*
** Joint mask: which joints of a skeleton a shadow covers. A joint mask is a
** byte per joint (1 covered, 0 not) plus the sorted list of covered joints.
*/
typedef struct adapt_joint_mask {
  int joint_count;              /* of the skeleton */
  int covered_count;
  uint8_t covers[ADAPT_MAX_JOINTS];
  int16_t joints[ADAPT_MAX_JOINTS]; /* covered joints, ascending */
} adapt_joint_mask;

void adapt_mask_clear(adapt_joint_mask *mask, const adapt_skeleton *skeleton);
void adapt_mask_all(adapt_joint_mask *mask, const adapt_skeleton *skeleton);
void adapt_mask_set(adapt_joint_mask *mask, int joint, bool covered);
/* Sets (or clears) joint and every joint below it. */
void adapt_mask_set_below(adapt_joint_mask *mask, const adapt_skeleton *skeleton, int joint, bool covered);
void adapt_mask_set_part(adapt_joint_mask *mask, const adapt_skeleton *skeleton, adapt_part part, bool covered);
/* Recomputes covered_count/joints from covers; call after a batch of sets. */
void adapt_mask_finish(adapt_joint_mask *mask);

#endif
