/*
** adapt_reaction.h -- the "reaction" transformer: a short, passive ragdoll.
**
** hit(point, impulse) turns the shadow (the upper body) into a position-based
** ragdoll seeded with the pose it was handed: one particle per covered joint
** plus the shadow's parent joint, which stays pinned to the animation. The
** particles share params.mass (kg, default 30: an upper body) equally. The
** impulse (world, N s) is shared by the particles near the point (weights
** falling off over 0.3 m) so that the momentum given is the impulse. Verlet
** integration with gravity and damping, then twenty passes of constraints
** (the angle limits -- a joint and its grandparent no closer than the bend
** limit allows, params.bend, default 60 degrees, or the seed pose's bend if
** that is further -- then the bone lengths), then one exact
** follow-the-leader pass that puts every joint at its bone length from its
** parent. No springs, no actuators: the body buckles under the blow for
** params.buckle seconds (0.3), is held where it got to, and is faded back
** into the animation over params.recover seconds (0.5). The node raises its
** own weight (params.weight, default "reaction") and publishes the flags
** ragdoll_stretch (largest relative bone-length error of the particles),
** ragdoll_residual (the same before the exact pass: how far the passes got)
** and ragdoll_energy (J: kinetic energy plus the potential energy gained
** since the blow; it starts at the kick's kinetic energy and a sound solver
** never lets it grow). Raises done_reacting when fully faded out.
*/
#ifndef ADAPT_REACTION_H
#define ADAPT_REACTION_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_reaction_type;

#endif
