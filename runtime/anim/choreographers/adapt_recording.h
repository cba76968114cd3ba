/*
** adapt_recording.h -- the "recording" generator: a recorded skeleton stream
** (BVH motion capture) played onto the shadow.
**
** params: file (the BVH path), mapping ({humanoid joint = "bvh joint"},
** optional), loop (true), speed (1), in_place (true: the recording's
** horizontal travel is dropped). Without a mapping the joints are matched by
** the naming conventions of the CMU sets (MotionBuilder: Hips, LeftUpLeg,
** LeftArm...; 3ds Max: LeftHip, LeftShoulder, LeftElbow...; Poser: hip,
** lThigh, lShldr...) to the humanoid's names.
**
** Retargeting: a BVH's rest pose (all channels zero) has identity rotations,
** so a joint's world rotation D(t) in the recording is its turn from rest.
** Each mapped joint's rest bone direction in the recording is aligned with
** the target's (C = the rotation taking one to the other, computed once);
** the target joint's model rotation is then D(t) * C^-1 * its rest rotation:
** its bone points where the recorded bone points and twists with it, while
** the target's own bone lengths stay (only rotations are copied). The hips
** move by the recorded root motion scaled by the ratio of hip heights; their
** height is the recorded root's height above the recording's floor (its
** lowest point in the first frame), scaled the same way, so a full-body
** recording stands on the ground, not a hip height above it.
*/
#ifndef ADAPT_RECORDING_H
#define ADAPT_RECORDING_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_recording_type;

#endif
