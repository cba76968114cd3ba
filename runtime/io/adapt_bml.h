/*
** adapt_bml.h -- BML 1.0 blocks as data (expat): the behaviors of one <bml>
** element, their attributes and their sync constraints. Realizing them is
** world/adapt_bml_realizer.h; this module only reads and checks the text.
**
** A block is <bml id= [composition="MERGE|APPEND|REPLACE"] [priority=N]>
** (the namespace is not checked; priority is this runtime's extension,
** default 0). Its children are behaviors, each with an id unique in the
** block (an id is optional unless something refers to it):
**
**   gaze, gazeShift     target=, influence=EYES|NECK|HEAD|SHOULDER|WAIST|WHOLE
**   gesture             lexeme= (looked up in the lexicon), target= for pointing lexemes, mode=
**   pointing            target=, mode=LEFT_HAND|RIGHT_HAND|BOTH_HANDS
**   head                lexeme=NOD|SHAKE|TILT, repetition=, amount= (0..1)
**   locomotion          target=, manner=WALK|JOG|RUN (and STROLL, SPRINT...)
**   posture, postureShift  a <stance type="SITTING|STANDING"/> child, target= a seat
**   speech              a <text> child: words and <sync id=/> marks
**   wait                duration= (seconds)
**   constraint          <synchronize ref="a:stroke"><sync ref="b:start"/>...</synchronize>
**
** Sync points (start ready strokeStart stroke strokeEnd relax end) are
** attributes: a number (seconds from the block's start) or a reference
** "id:sync" or "id:mark" (a speech's sync mark), with an optional "+s" or
** "-s". References to ids not in the block, unknown sync names, repeated ids,
** and malformed numbers are errors naming the line and element. Behaviors
** and attributes this runtime does not realize (face, faceLexeme, ...) are
** kept as warnings, and the rest of the block still runs, as BML asks.
*/
#ifndef ADAPT_BML_H
#define ADAPT_BML_H

#include <stdbool.h>

#include "core/adapt_status.h"

#define ADAPT_BML_ID_MAX 32
#define ADAPT_BML_MAX_BEHAVIORS 64
#define ADAPT_BML_MAX_WARNINGS 16

typedef enum adapt_bml_sync {
  ADAPT_BML_START, ADAPT_BML_READY, ADAPT_BML_STROKE_START, ADAPT_BML_STROKE, ADAPT_BML_STROKE_END, ADAPT_BML_RELAX,
  ADAPT_BML_END, ADAPT_BML_SYNC_COUNT
} adapt_bml_sync;

typedef enum adapt_bml_kind {
  ADAPT_BML_GAZE, ADAPT_BML_GAZE_SHIFT, ADAPT_BML_GESTURE, ADAPT_BML_POINTING, ADAPT_BML_HEAD, ADAPT_BML_LOCOMOTION,
  ADAPT_BML_POSTURE, ADAPT_BML_POSTURE_SHIFT, ADAPT_BML_SPEECH, ADAPT_BML_WAIT, ADAPT_BML_KIND_COUNT
} adapt_bml_kind;

typedef enum adapt_bml_composition { ADAPT_BML_MERGE, ADAPT_BML_APPEND, ADAPT_BML_REPLACE } adapt_bml_composition;

/* A constraint on one sync point: at `offset` seconds after the block's start
** (behavior < 0), or after sync `sync` (or speech mark `mark` >= 0) of
** behaviour number `behavior` of the block. */
typedef struct adapt_bml_ref {
  bool set;
  int behavior;             /* index in the block, -1: the block's start */
  int sync;                 /* adapt_bml_sync, or -1 for a mark */
  int mark;                 /* index into the speech's marks, -1: a sync */
  float offset;             /* seconds */
} adapt_bml_ref;

typedef struct adapt_bml_mark {
  char id[ADAPT_BML_ID_MAX];
  int word;                 /* the mark stands before this word (0-based); == words: after the last */
} adapt_bml_mark;

typedef struct adapt_bml_behavior {
  adapt_bml_kind kind;
  char id[ADAPT_BML_ID_MAX]; /* "" when it has none */
  int line;
  adapt_bml_ref sync[ADAPT_BML_SYNC_COUNT];
  char target[64], lexeme[32], manner[16], influence[16], mode[16], stance[16];
  float amount, repetition, duration; /* < 0: not given */
  char *text;               /* speech: the words, marks taken out (malloc'd) */
  int words;
  adapt_bml_mark *marks;
  int mark_count;
} adapt_bml_behavior;

typedef struct adapt_bml_block {
  char id[ADAPT_BML_ID_MAX];
  char character[64];       /* characterId=, "" when absent */
  adapt_bml_composition composition;
  int priority;
  int count;
  adapt_bml_behavior behaviors[ADAPT_BML_MAX_BEHAVIORS];
  int warning_count;
  char warnings[ADAPT_BML_MAX_WARNINGS][160];
} adapt_bml_block;

/* Parses one <bml> element from text (length n). NULL with err (naming the
** line and element) on malformed XML, a bad value or a reference that does
** not resolve. */
adapt_bml_block *adapt_bml_parse(const char *text, size_t n, adapt_error *err);
void adapt_bml_free(adapt_bml_block *block);

const char *adapt_bml_sync_name(int sync);      /* "stroke", ... */
const char *adapt_bml_kind_name(adapt_bml_kind kind); /* "gazeShift", ... */

#endif
