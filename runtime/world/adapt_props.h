/*
** adapt_props.h -- props: balls thrown under gravity, things placed at rest,
** things held in a hand.
**
** A thrown prop bounces on the ground, is removed after 5 seconds, and hits
** a character whose capsule (radius 0.25 m, from 0.3 m to 1.6 m above its
** root) it meets faster than 2 m/s: the message hit(point, impulse = mass *
** relative velocity) goes to every node of the character's graph that
** accepts "hit" (the reaction choreographer), the event prop_hit is raised
** on the character, and the ball bounces off. A placed prop (adapt_world_place)
** stays until removed. A held prop (adapt_world_prop_attach; the Body layer's
** attach and hand_to) follows its holder's joint each step, neither falls nor
** hits, and falls again when released or when its holder is gone.
**
** Props are addressed by adapt_prop_id handles with a generation counter.
*/
#ifndef ADAPT_PROPS_H
#define ADAPT_PROPS_H

#include "world/adapt_character.h"

#define ADAPT_MAX_PROPS 64

typedef adapt_handle adapt_prop_id; /* 0 is never valid */

typedef struct adapt_prop {
  adapt_vec3 position, velocity; /* world, m and m/s */
  float radius, mass, life;      /* m, kg, seconds left (INFINITY: placed or held) */
  adapt_character_id holder;     /* 0: free */
  int joint;                     /* the holder's joint */
  adapt_character_id thrower;    /* who threw it (0: nobody said) */
} adapt_prop;

/* A prop meeting a character: the world keeps the last ADAPT_MAX_HITS. */
typedef struct adapt_hit {
  adapt_prop_id prop;
  adapt_character_id character, thrower;
  double time;                   /* seconds of simulation */
} adapt_hit;
#define ADAPT_MAX_HITS 64

/* The hits after the first `since` of the world's life (since = the total an
** earlier call returned): up to cap into out, oldest first (older ones than
** the last ADAPT_MAX_HITS are gone); returns the total so far. */
int adapt_world_hits(const adapt_world *world, int since, adapt_hit *out, int cap, int *count);

/* 0 with err for non-finite numbers, a radius or mass <= 0, or a full pool. */
adapt_prop_id adapt_world_throw(adapt_world *world, adapt_vec3 from, adapt_vec3 velocity, float radius, float mass, adapt_error *err);
/* The same, saying who threw it (the thrower's capsule never stops it). */
adapt_prop_id adapt_world_throw_by(adapt_world *world, adapt_vec3 from, adapt_vec3 velocity, float radius, float mass,
                                   adapt_character_id thrower, adapt_error *err);
/* Throws at `speed` m/s from `from` so the prop falls through `target` (the
** lower of the two arcs), leading a target that moves at target_velocity by
** the flight time; *velocity (when not NULL) gets the launch velocity. 0 with
** err when the target is out of reach at that speed (the message gives the
** least speed that reaches it). */
adapt_prop_id adapt_world_throw_at(adapt_world *world, adapt_vec3 from, adapt_vec3 target, adapt_vec3 target_velocity, float speed,
                                   float radius, float mass, adapt_character_id thrower, adapt_vec3 *velocity, adapt_error *err);
/* A prop at rest at `at` (it falls to the ground if above it). */
adapt_prop_id adapt_world_place(adapt_world *world, adapt_vec3 at, float radius, float mass, adapt_error *err);
bool adapt_world_remove_prop(adapt_world *world, adapt_prop_id prop);
/* NULL for a removed or invalid handle. */
const adapt_prop *adapt_world_prop(const adapt_world *world, adapt_prop_id prop);
/* Live props: handles written to ids[0..min(n, cap)); returns n. */
int adapt_world_props(const adapt_world *world, adapt_prop_id *ids, int cap);
/* The prop holder holds, or 0. */
adapt_prop_id adapt_world_prop_held_by(const adapt_world *world, adapt_character_id holder);

/* Holding (for the Body layer): puts the prop in holder's joint (it follows
** from this step on), or lets it go where it is, at rest. */
bool adapt_world_prop_attach(adapt_world *world, adapt_prop_id prop, adapt_character_id holder, int joint);
bool adapt_world_prop_release(adapt_world *world, adapt_prop_id prop);

#endif
