/*
** adapt_clamp.h -- the "clamp" filter: per-joint swing/twist limits.
**
** params.limits = {joint = {swing = degrees, twist = degrees}}; the twist is
** about the bone (towards the first child), the swing is what is left.
*/
#ifndef ADAPT_CLAMP_H
#define ADAPT_CLAMP_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_clamp_type;

#endif
