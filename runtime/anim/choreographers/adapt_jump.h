/*
** adapt_jump.h -- the "jump" generator (full body).
**
** jump: jump(target) plays params.clip (default "jump") over the body with
** the root travelling on the clip's flight phase toward target (a point), so
** it lands there whatever the distance (the recorded clip flies 1.2 m); it
** supersedes locomotion by raising its weight (params.weight, default "jump")
** for the clip's duration, and raises done_jumping on landing.
*/
#ifndef ADAPT_JUMP_H
#define ADAPT_JUMP_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_jump_type;

#endif
