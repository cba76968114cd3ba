/*
** adapt_gesture.h -- the "gesture" generator: upper-body clips, played once
** or held.
**
** Its default shadow is the upper body (arms, hands, head and the spine above
** its first joint), so it never overrides sitting or walking legs.
** play(name [, loop [, speed [, from]]]) starts a clip at time `from`
** (seconds, default 0) playing `speed` times as fast (0.1..10, default 1: a
** time warp); it plays once unless loop is given as true, when it repeats
** (a phone held to the ear) until stop, which fades it out
** and raises the node's weight (params.weight, default "gesture") to 1 over
** params.fade seconds of clip time (default 0.3); the weight fades back out
** over the clip's last fade seconds, so the
** arm swing of walking returns, and done_animation is raised at the end. An
** unknown name is an error naming it and listing the clips. is_gesturing
** is published while a gesture plays, and gesture_time (the clip time, -1
** when none plays) every step.
*/
#ifndef ADAPT_GESTURE_H
#define ADAPT_GESTURE_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_gesture_type;

#endif
