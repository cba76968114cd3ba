/*
** adapt_gesture.h -- the "gesture" generator: upper-body clips played once.
**
** Its default shadow is the upper body (arms, hands, head and the spine above
** its first joint), so it never overrides sitting or walking legs.
** play(name) starts a clip from its beginning and raises the node's weight
** (params.weight, default "gesture") to 1 over params.fade seconds (default
** 0.3); the weight fades back out over the clip's last fade seconds, so the
** arm swing of walking returns, and done_animation is raised at the end. An
** unknown name is an error naming it and listing the clips. is_gesturing
** is published while a gesture plays.
*/
#ifndef ADAPT_GESTURE_H
#define ADAPT_GESTURE_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_gesture_type;

#endif
