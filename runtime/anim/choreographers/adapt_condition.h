/*
** adapt_condition.h -- the "condition" filter: publishes a flag (and an event on its rising
** edge) when the distance between two joints crosses a threshold.
**
** params: joint, from (default the model origin), above and/or below (metres),
** flag and/or event (names to publish).
*/
#ifndef ADAPT_CONDITION_H
#define ADAPT_CONDITION_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_condition_type;

#endif
