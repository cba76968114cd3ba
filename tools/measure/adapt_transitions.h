/*
** adapt_transitions.h -- how much a planted foot slides when a character
** starts, stops and turns on the spot: the measure behind `adapt bench
** foot_slide` and the locomotion test.
**
** A foot is planted while its ankle is within 2.5 cm of the height it has at
** rest above the floor. Over the transition's window, for each planted
** stretch of each foot: how far the foot drifts from where it came down
** (the worst stretch, metres) and its fastest horizontal speed (m/s; the
** first and last frame of a stretch, touching down and lifting off, are left
** out). The transitions, on the built-in humanoid on flat ground, driven the
** way navigation does (accelerating at 8 m/s^2, turning at 120 degrees/s):
**   start     standing 1 s, then walking at 1.4 m/s; window: the first 1.2 s
**   stop      walking 3 s at 1.4 m/s, then stopping; window: 1.5 s
**   turn90    standing, turning 90 degrees on the spot; window: 1.5 s
**   turn180   the same, 180 degrees; window: 2.2 s
*/
#ifndef ADAPT_TRANSITIONS_H
#define ADAPT_TRANSITIONS_H

#include "world/adapt_world.h"

typedef enum adapt_transition { ADAPT_START = 0, ADAPT_STOP, ADAPT_TURN90, ADAPT_TURN180, ADAPT_TRANSITION_COUNT } adapt_transition;

extern const char *const adapt_transition_names[ADAPT_TRANSITION_COUNT];

typedef struct adapt_transition_slide {
  float slide;           /* metres: the worst drift of a planted foot */
  float max_speed;       /* m/s: the fastest a planted foot moved */
  int planted;           /* planted stretches seen */
} adapt_transition_slide;

/* Runs one transition in a new world made from desc (its asset paths);
** graph: the pose graph (NULL: the humanoid's own). False with err when the
** world or the character cannot be made. */
bool adapt_transition_measure(const adapt_world_desc *desc, const char *graph, adapt_transition t, adapt_transition_slide *out,
                              adapt_error *err);

#endif
