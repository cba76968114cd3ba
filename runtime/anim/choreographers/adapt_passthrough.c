/*
** adapt_passthrough.c -- the "passthrough" transformer (see the header).
*/
#include "anim/choreographers/adapt_passthrough.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- passthrough ------------------------------------------------------------ */

static void passthrough_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)state;
  for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = in[ctx->shadow->joints[k]];
}


const adapt_choreo_type adapt_passthrough_type = {"passthrough", ADAPT_TRANSFORMER, 0, NULL, NULL, NULL, NULL, NULL, NULL, passthrough_update, NULL, NULL, false };
