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

/*
** A gesture's phases (BML's sync points), in seconds from its start, into
** out[7]: start, ready, strokeStart, stroke, strokeEnd, relax, end. Read from
** how far the upper body (joints tagged spine, head, arm, hand) has turned
** away from the clip's first pose, its extent: ready and strokeStart when the
** extent first reaches 80 % of its largest, stroke at the largest, strokeEnd
** and relax when it last leaves 80 %, end at the clip's end. A clip that
** hardly moves (largest extent under 2 degrees: a held pose) gets 20, 50 and
** 80 % of its length. The times never decrease.
*/
void adapt_clip_gesture_syncs(const adapt_clip *clip, const adapt_skeleton *skeleton, float out[7]);

/*
** The procedural head movements (the head choreographer draws them, the BML
** realizer schedules them): an angle, as a fraction of the movement's
** amplitude, at phase u in [0, 1] of a movement with `repeats` repetitions.
** NOD: down and back up, repeats times (about the character's right axis);
** SHAKE: side to side, repeats times, easing in and out (about up); TILT:
** over to one side, held, and back (about forward; repeats ignored). syncs:
** the seven sync points as phases.
*/
typedef enum adapt_head_move { ADAPT_HEAD_NOD, ADAPT_HEAD_SHAKE, ADAPT_HEAD_TILT } adapt_head_move;
float adapt_head_curve(adapt_head_move move, int repeats, float u);
void adapt_head_syncs(adapt_head_move move, int repeats, float out[7]);
/* The usual length of a movement (seconds): 0.6 a repetition, a tilt 1.2. */
float adapt_head_duration(adapt_head_move move, int repeats);

#endif
