/*
** adapt_rig.h -- rig profiles, and characters that stand the same way
** whatever their file says.
**
** A rig profile says what a model's file does not (JSON, beside the model as
** NAME.rig.json, or named at spawn):
**
**   { "tags":   { "joint7": "head", "12": "hand.l" },  joint name or index -> tag
**     "up":      "+y",        the file's up axis (glTF's is +y)
**     "forward": "+x",        the way the character faces in the file
**     "scale":   0.01,        or "height": 1.75 (metres, feet to crown)
**     "feet":  { "left": "foot_L", "right": "foot_R" },   tagged foot.l / foot.r
**     "hands": { "left": "hand_L", "right": "hand_R" },   tagged hand.l / hand.r
**     "clips": { "walk": "Walking", "run": "Running", "idle": "Idle" } }
**
** Every key is optional. Whatever a profile leaves out is inferred
** (adapt_rig_infer): up is +y; forward from the character's left and right
** (its joints tagged .l against those tagged .r, where the bind pose puts
** them: left x up is forward), else from a walking clip's travel, else +z;
** scale 1, except a humanoid (head and both feet tagged, taller than long)
** standing under 1 m or over 2.3 m, which is made 1.75 m tall, and another
** rig over 10 units tall, read as centimetres.
**
** adapt_rig_normalized makes the character a profile and the inference
** describe: in metres, +y up, facing +z, tags and clip roles applied, the
** clips analysed again. It draws as authored, only turned and scaled.
*/
#ifndef ADAPT_RIG_H
#define ADAPT_RIG_H

#include <stdbool.h>

#include "core/adapt_model.h"

#define ADAPT_RIG_MAX_TAGS 64

typedef enum adapt_clip_role { ADAPT_ROLE_WALK, ADAPT_ROLE_RUN, ADAPT_ROLE_IDLE, ADAPT_ROLE_COUNT } adapt_clip_role;

typedef struct adapt_rig_profile {
  int tag_count;
  struct { char joint[ADAPT_NAME_MAX]; int index; adapt_part part; } tags[ADAPT_RIG_MAX_TAGS]; /* index >= 0: by index */
  bool has_up, has_forward;
  adapt_vec3 up, forward;              /* unit axes of the file */
  float scale, height;                 /* 0: not given */
  char feet[2][ADAPT_NAME_MAX], hands[2][ADAPT_NAME_MAX]; /* left, right; "" not given */
  char clips[ADAPT_ROLE_COUNT][ADAPT_NAME_MAX];            /* "" not given */
} adapt_rig_profile;

/* Reads a profile from JSON text; source names it in messages. A key that is
** not known, or a value of the wrong kind, fails with a message naming the
** key (and the joint or tag). */
bool adapt_rig_profile_parse(const char *text, const char *source, adapt_rig_profile *out, adapt_error *err);
bool adapt_rig_profile_load(const char *path, adapt_rig_profile *out, adapt_error *err);

/* What a model is, read from the file and the profile (NULL: none). */
typedef struct adapt_rig_report {
  adapt_vec3 up, forward;              /* the file's axes */
  const char *forward_from;            /* "profile", "its left and right in the bind pose", "the clip <name>", "default" */
  float height;                        /* the file's, its units, along up */
  float scale;                         /* applied */
  const char *scale_from;              /* "profile scale", "profile height", "a humanoid of ...", "centimetres", "as it is" */
  bool humanoid;                       /* head and both feet tagged, and taller than it is long */
  char missing[160];                   /* tags not found, e.g. "head foot.l foot.r", or "" */
  int role_clip[ADAPT_ROLE_COUNT];     /* clip index of each role, -1 none */
} adapt_rig_report;

/* Infers what p does not say about m (a skinned model); p may be NULL.
** Joint names in p that m lacks fail with the name. */
bool adapt_rig_infer(const adapt_model *m, const adapt_rig_profile *p, adapt_rig_report *out, adapt_error *err);

/* A copy of m standing as r says (r from adapt_rig_infer with the same p): p's
** tags, m turned so up is +y and forward +z, scaled to metres, roles named.
** NULL with err when out of memory. */
adapt_model *adapt_rig_normalized(const adapt_model *m, const adapt_rig_profile *p, const adapt_rig_report *r, adapt_error *err);

/* Whether normalizing changes anything (false: m is already as r says). */
bool adapt_rig_changes(const adapt_model *m, const adapt_rig_profile *p, const adapt_rig_report *r);

/* A starting profile for m, as JSON text (the inferred values written out,
** every joint's tag listed for editing); free() it. NULL when out of memory. */
char *adapt_rig_profile_write(const adapt_model *m, const adapt_rig_report *r);

const char *adapt_clip_role_name(adapt_clip_role role); /* "walk", "run", "idle" */

#endif
