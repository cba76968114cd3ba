/*
** adapt_passthrough.h -- the "passthrough" transformer: hands its shadow joints on unchanged
** (a placeholder node while a graph is being built up).
*/
#ifndef ADAPT_PASSTHROUGH_H
#define ADAPT_PASSTHROUGH_H

#include "anim/adapt_choreo.h"

extern const adapt_choreo_type adapt_passthrough_type;

#endif
