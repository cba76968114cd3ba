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
**
** The footstep mode (the Body layer's follow_footsteps drives it):
** footsteps_begin(lx, ly, lz, lheading, rx, ry, rz, rheading) says where the
** feet stand; footstep(x, y, z, heading, "l" | "r", duration) queues a
** footprint (core/adapt_footstep.h; duration <= 0: the gait's own, from the
** step's length); the first footstep starts the walk and later ones extend
** it; footsteps_stop() makes the step under way the last. While it walks the
** node owns the root: its travel and turn follow a Catmull-Rom curve through
** the midpoints of consecutive footprints, from rest to rest; the walk plays
** at the phase each step's progress gives (a left step from the right foot's
** contact to the left's), its clips chosen by the step's travel; two-bone IK
** holds the support foot on its footprint and carries the swing foot from
** its last footprint to its next (lifted by the walk, higher over a rise),
** each turned to its footprint's heading; the pelvis follows the
** footprints' heights, sinking (up to 12 cm) for a leg that cannot reach.
** After the last footprint the feet stay on it while the walk fades to
** standing (0.4 s). Flags: footsteps (1 while walking), footstep (footprints
** landed), footstep_hold (1 while coming to rest), footstep_drop (the
** pelvis's sinking, for foot_ik to carry on from). Event: done_footsteps
** when the last footprint lands.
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
