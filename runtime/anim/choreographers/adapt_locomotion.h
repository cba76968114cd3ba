/*
** adapt_locomotion.h -- the "locomotion" generator: velocity-driven blending
** of analysed clips, as in the semi-procedural locomotion ADAPT used.
**
** Each step the root's velocity, in the character's frame, picks weights over
** the clips' analysed velocities by polar gradient-band interpolation
** (Johansen 2009: distances measured in speed ratio and angle, so walking
** forward and strafing do not mix through zero). The weights are smoothed
** (time constant 0.2 s). Moving clips share one normalized phase, advanced
** by the weighted cycle duration and aligned on their left-foot contact, so
** feet agree while blending; standing clips (idle) run on their own time.
** Turning on the spot (angular speed above 0.5 rad/s while nearly still)
** blends in the turn clips. Slower than the slowest gait, the gaits play at
** the reduced rate (their planted feet then match the ground speed) and
** only the last 0.3 m/s fade to standing. Above params.run_speed (default
** 3 m/s) the node publishes the flag is_running.
**
** Commands: play(clip [, loop [, speed]]) overrides the blending with one clip
** (with its root motion, as clip_player does) until auto(); this keeps scripts
** that play clips directly working. give_way(on [, rate = 4]) fades the
** node's own weight (params.weight, default "locomotion") out, or back in,
** while another node (sitting) takes the body. Params: clips = {names} (default: the
** model's looping clips that travel, the first idle, and turn_left/right).
*/
#ifndef ADAPT_LOCOMOTION_H
#define ADAPT_LOCOMOTION_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_locomotion_type;
/* The weights the locomotion node gives velocity (vx, vz) over the named
** clips (character frame, m/s); returns how many clips, names[i] each's. */
int adapt_locomotion_weights(const adapt_model *model, const char *const *clips, int clip_count, float vx, float vz, float *weights,
                             const char **names);

#endif
