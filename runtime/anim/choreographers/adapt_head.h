/*
** adapt_head.h -- the "head" transformer: procedural nods, shakes and tilts.
**
** Its default shadow is the joints tagged head (neck and head). move(kind,
** amount, repeats, duration) starts a movement: kind "nod", "shake" or
** "tilt"; amount 0..1 of the largest angle (nod 25, shake 35, tilt 20
** degrees; params.nod/shake/tilt override them, degrees); repeats >= 1
** (tilt ignores it); duration in seconds (> 0). The curves and their sync
** points are core/adapt_analysis.h's adapt_head_curve and adapt_head_syncs.
** The angle turns the shadow about the character's right, up or forward
** axis (so it works whatever the joints' own axes), spread evenly over the
** joints, on top of the pose it is handed (a gaze keeps aiming while the
** head nods). stop() ends it at once. The node raises its weight
** (params.weight, default "head") while it moves -- the curves start and end
** at zero, so it can jump -- publishes head_time (seconds into the movement,
** -1 when still) and is_moving_head, and raises done_head at the end.
*/
#ifndef ADAPT_HEAD_H
#define ADAPT_HEAD_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_head_type;

#endif
