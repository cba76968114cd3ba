/*
** adapt_skeleton.h -- immutable runtime skeletons.
**
** A skeleton is an array of joints in depth-first order: parents[i] < i for
** every joint with a parent, -1 for roots. It is made once from a
** description (adapt_skeleton_make copies everything it is given) and never
** changes afterwards, so any number of characters can share it.
**
** Body-part tags are derived from joint names (see adapt_part_from_name);
** an override table in the description wins over the derived tag. A joint whose
** name says nothing inherits its parent's tag.
*/
#ifndef ADAPT_SKELETON_H
#define ADAPT_SKELETON_H

#include <stdbool.h>
#include <stdint.h>

#include "core/adapt_math.h"
#include "core/adapt_status.h"

#define ADAPT_MAX_JOINTS 256
#define ADAPT_NAME_MAX 64

typedef enum adapt_part {
  ADAPT_PART_NONE = 0,
  ADAPT_PART_ROOT,
  ADAPT_PART_SPINE,
  ADAPT_PART_HEAD,
  ADAPT_PART_ARM_L, ADAPT_PART_ARM_R,
  ADAPT_PART_HAND_L, ADAPT_PART_HAND_R,
  ADAPT_PART_LEG_L, ADAPT_PART_LEG_R,
  ADAPT_PART_FOOT_L, ADAPT_PART_FOOT_R,
  ADAPT_PART_COUNT
} adapt_part;

typedef struct adapt_part_override {
  const char *joint; /* joint name */
  adapt_part part;
} adapt_part_override;

typedef struct adapt_skeleton_desc {
  int joint_count;                   /* 1..ADAPT_MAX_JOINTS */
  const int *parents;                /* parents[i] < i, or -1 */
  const char *const *names;          /* unique, non-empty; truncated to 63 bytes */
  const adapt_xform *rest;           /* local rest transforms; NULL: identity */
  const adapt_vec3 *rest_scale;      /* render-only joint scale; NULL: all ones */
  const float *root_matrix;          /* transform of the roots' parent space; NULL: identity */
  const adapt_part_override *overrides; /* may be NULL */
  int override_count;
} adapt_skeleton_desc;

typedef struct adapt_skeleton {
  int joint_count;
  const int16_t *parents;
  const char (*names)[ADAPT_NAME_MAX];
  const adapt_xform *rest;       /* local, unit quaternions */
  const adapt_vec3 *rest_scale;
  const float *bone_length;      /* rest distance to the parent joint, 0 for roots (metres) */
  const uint8_t *parts;          /* adapt_part per joint */
  float root_matrix[16];
  adapt_xform root_xform;        /* root_matrix's translation and rotation (its scale removed), worked out once */
  float root_inverse[16];        /* root_matrix inverted (the identity when it cannot be) */
  bool has_scale;                /* some rest_scale differs from 1, or root_matrix scales */
} adapt_skeleton;

/* Validates and copies desc. NULL with err set on a bad description. */
adapt_skeleton *adapt_skeleton_make(const adapt_skeleton_desc *desc, adapt_error *err);
void adapt_skeleton_destroy(adapt_skeleton *skeleton);

/* Joint index by exact name, or -1. */
int adapt_skeleton_find(const adapt_skeleton *skeleton, const char *name);
/* Number of edges from joint to its root (a root has depth 0). */
int adapt_skeleton_depth(const adapt_skeleton *skeleton, int joint);
/* True when joint is ancestor or equal to descendant. */
bool adapt_skeleton_is_below(const adapt_skeleton *skeleton, int descendant, int ancestor);

/* Directions between the skeleton roots' space (where clips keep root
** travel) and model space (root_matrix applied: rotation and scale). */
adapt_vec3 adapt_skeleton_root_to_model(const adapt_skeleton *skeleton, adapt_vec3 direction);
adapt_vec3 adapt_skeleton_model_to_root(const adapt_skeleton *skeleton, adapt_vec3 direction);

/* The tag a name implies, or ADAPT_PART_NONE when it implies none. */
adapt_part adapt_part_from_name(const char *name);
const char *adapt_part_name(adapt_part part);       /* "arm.l", ... */
adapt_part adapt_part_parse(const char *name);      /* inverse; NONE if unknown */

#endif
