/*
** adapt_analysis.h -- what locomotion needs to know about a clip, computed
** once when a model loads: its root velocity, its cycle, and when each foot
** is planted.
**
** The feet are the first joint tagged foot.l and foot.r (the ankles). A foot
** is in contact while it is within 3 cm of its lowest height in the clip and
** moves slower than 20 % of the clip's speed (+ 0.1 m/s) in the world, the
** root travelling with the clip's root motion. foot_slide is the largest
** horizontal drift of a foot over one contact, the measure of how well the
** clip keeps its feet planted. An in-place clip (no root motion, as most
** third-party walks are) gets the velocity its planted feet imply: how fast
** the low foot moves back under the body. Any rig with foot tags and walk/run
** clips can be analysed, not only the built-in humanoid.
*/
#ifndef ADAPT_ANALYSIS_H
#define ADAPT_ANALYSIS_H

#include "core/adapt_clip.h"

typedef struct adapt_clip_analysis {
  adapt_vec3 velocity;        /* m/s, model space (the character's frame), y = 0 */
  float speed;                /* |velocity| */
  float cycle;                /* seconds */
  int foot[2];                /* joints, -1 when the rig has no foot tags */
  bool has_contact[2];
  float contact_start[2], contact_end[2]; /* normalized phase [0, 1), end may wrap below start */
  float foot_slide[2];        /* metres */
} adapt_clip_analysis;

/* samples: how many poses over the clip (0: 120). */
void adapt_clip_analyze(const adapt_clip *clip, const adapt_skeleton *skeleton, int samples, adapt_clip_analysis *out);

#endif
