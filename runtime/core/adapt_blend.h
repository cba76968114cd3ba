/*
** adapt_blend.h -- the blend job: B({(P_i, w_i)}) -> P' (DESIGN section 3).
**
** Per joint, only inputs that cover the joint and whose weight is above
** epsilon take part, and their weights are renormalized over those inputs
** (so a joint covered by one such input is copied, and sums above 1 are
** normalized). Positions average linearly. Orientations: every quaternion
** whose dot with the first participant's is negative is flipped, the
** weighted sum is taken and normalized.
**
** A joint that no input with weight above epsilon covers falls back to the
** first input that covers it at all (zero weight or not), so a base layer
** keeps the joints a faded-in layer does not reach (the legs under a
** full-weight upper-body gesture). A joint no input covers at all gets
** `fallback` (the rest pose) and is marked uncovered.
**
** The job owns no buffers; every pointer is the caller's.
*/
#ifndef ADAPT_BLEND_H
#define ADAPT_BLEND_H

#include <stdbool.h>
#include <stdint.h>

#include "core/adapt_math.h"

#define ADAPT_MAX_BLEND_INPUTS 16
#define ADAPT_WEIGHT_EPSILON 1e-4f

typedef struct adapt_blend_input {
  const adapt_xform *pose;  /* joint_count local transforms */
  const uint8_t *covers;    /* joint_count bytes, 1 = covered; NULL = covers all */
  float weight;             /* >= 0 */
} adapt_blend_input;

typedef struct adapt_blend_job {
  int joint_count;
  int input_count;                  /* 1..ADAPT_MAX_BLEND_INPUTS */
  const adapt_blend_input *inputs;
  const adapt_xform *fallback;      /* joint_count; for joints no input covers */
  adapt_xform *out;                 /* joint_count */
  uint8_t *out_covers;              /* joint_count, optional: 1 where some input covered */
  float *out_weights;               /* joint_count * input_count, optional: the normalized
                                       weight each input got at each joint (debug view) */
} adapt_blend_job;

bool adapt_blend_validate(const adapt_blend_job *job);
bool adapt_blend_run(const adapt_blend_job *job); /* false, and no work, when invalid */

#endif
