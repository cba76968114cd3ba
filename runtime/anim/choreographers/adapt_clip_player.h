/*
** adapt_clip_player.h -- the "clip_player" generator: plays one clip of the model.
**
** Commands: play(name [, loop [, speed]]), stop(), set_speed(s). params.clip
** (a clip name) and params.loop (boolean) start it playing. Raises
** done_animation when a clip that does not loop ends.
*/
#ifndef ADAPT_CLIP_PLAYER_H
#define ADAPT_CLIP_PLAYER_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_clip_player_type;

#endif
