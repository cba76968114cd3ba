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
** Retargeting is core/adapt_retarget's, the one every retargeting uses: the
** recording becomes a skeleton (its offsets as rest, no turns: a BVH's
** rest pose has identity rotations, so a joint's world rotation in the
** recording is its turn from rest), each mapped joint's rest bone is
** aligned with the recorded one, and the target joint then turns as the
** recorded bone does, keeping its own bone lengths. The hips move by the
** recorded root motion scaled by the ratio of hip heights (over the lowest
** joint); their height is the recorded root's height above the recording's
** floor (its lowest point in the first frame), scaled the same way, so a
** full-body recording stands on the ground, not a hip height above it.
*/
#ifndef ADAPT_RECORDING_H
#define ADAPT_RECORDING_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_recording_type;

#endif
