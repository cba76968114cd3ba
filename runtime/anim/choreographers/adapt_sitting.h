/*
** adapt_sitting.h -- the "sitting" generator (full body).
**
** A state machine standing -> sitting_down -> sitting -> standing_up ->
** standing over the clips params.down / .idle / .up (default sit_down,
** sit_idle, stand_up), raising done_sitting and done_standing. While it is
** not standing it takes the body: it raises its own weight (params.weight,
** default "sitting") and asks the nodes that move the legs to give way with
** the message give_way(true) relayed by the coordinator to every node that
** accepts it (locomotion does, lowering its own weight); once standing it
** lowers its weight and sends give_way(false). It knows no other node's name
** or weight. The clips keep the feet where they stand (leg IK in the clip),
** which is what removes the foot slide of the stand-to-sit blend: both ends
** of every fade are poses with the same planted feet. Publishes is_sitting
** (from sit_down until fully standing again) and is_seated (while fully
** seated).
*/
#ifndef ADAPT_SITTING_H
#define ADAPT_SITTING_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_sitting_type;

#endif
