/*
** adapt_retarget.h -- motion from one skeleton onto another by rest-pose
** alignment.
**
** Joints correspond by their body-part tags, not their names: the hips (the
** joint the legs hang from), the spine from the hips to the neck, neck and
** head, and on each side the arm chain above the hand, the hand, the leg
** chain above the foot and the foot chain. Chains of different lengths are
** matched from their ends (the forearm with the forearm, the lower leg with
** the lower leg; spines proportionally). Each mapped target bone is turned,
** at rest, to lie along its source bone (so a target in an A-pose takes a
** source's T-pose as its own), and then moved as the source bone moves:
**
**   target model rotation = source rotation * source rest^-1 * align * target rest
**
** The hips go where the source's go, scaled by the ratio of leg lengths;
** the horizontal part of that travel is carried by the target's first root
** (root motion). A mapped joint not hung from its source's ancestor (a foot
** that is an IK target under the root) moves as its source moves, scaled.
** Joints that nothing maps keep their rest relative to their parent
** (fingers, tails, props). adapt_retarget_clip bakes a whole clip at
** 30 keys a second; the BVH recording (anim/choreographers/adapt_recording)
** uses the same alignment per frame.
*/
#ifndef ADAPT_RETARGET_H
#define ADAPT_RETARGET_H

#include "core/adapt_clip.h"
#include "core/adapt_model.h"
#include "core/adapt_skeleton.h"

typedef struct adapt_retarget {
  const adapt_skeleton *source, *target;
  int map[ADAPT_MAX_JOINTS];            /* target joint -> source joint, -1 */
  adapt_quat align[ADAPT_MAX_JOINTS];   /* per mapped target joint, model space */
  adapt_quat source_rest_inv[ADAPT_MAX_JOINTS]; /* per source joint: its rest model rotation, inverted */
  adapt_vec3 source_rest_pos[ADAPT_MAX_JOINTS]; /* and position */
  bool detached[ADAPT_MAX_JOINTS];      /* mapped, but not hung from its source's ancestor: placed where its source moves */
  adapt_xform target_rest[ADAPT_MAX_JOINTS];    /* target rest, model space */
  adapt_vec3 source_hips_rest;          /* model space */
  int source_hips, target_hips;
  float scale;                          /* target leg length / source leg length */
  int mapped;
} adapt_retarget;

/* The correspondence of source onto target; false with err when the target
** lacks the tags it needs (hips with two legs, a spine or head) -- the
** message names what is missing. */
bool adapt_retarget_make(adapt_retarget *r, const adapt_skeleton *source, const adapt_skeleton *target, adapt_error *err);

/* As adapt_retarget_make, with the correspondence given instead of found
** by tags: map[j] the source joint target joint j follows, -1 none (a BVH
** recording's joints by name). The hips are the shallowest mapped joint,
** the scale their height over the lowest joint against the source's. */
bool adapt_retarget_make_mapped(adapt_retarget *r, const adapt_skeleton *source, const adapt_skeleton *target, const int *map, adapt_error *err);

/* A source pose (its model space: what l2m gives for source locals) as the
** target's local pose. */
void adapt_retarget_pose(const adapt_retarget *r, const adapt_xform *source_model, adapt_xform *target_local);

/* The clip on the target skeleton: 30 keys a second (and one at the end),
** rotations of the mapped joints, translations of the first root, the
** hips and the placed joints; its name and in-place flag the source's. NULL with err when out of
** memory. */
adapt_clip *adapt_retarget_clip(const adapt_retarget *r, const adapt_clip *source, adapt_error *err);

/* A copy of target whose clips are every clip of library, retargeted (its
** own are left out: one gait, not two mixed), each analysed on target (foot
** contacts and travel found again). NULL with err when the rig lacks what
** retargeting needs, or out of memory. */
adapt_model *adapt_retarget_model(const adapt_model *target, const adapt_model *library, adapt_error *err);

#endif
