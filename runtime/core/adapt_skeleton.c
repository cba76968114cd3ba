/*
** adapt_skeleton.c -- skeleton builder, queries and body-part tagging.
*/
#include "core/adapt_skeleton.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* One allocation: the struct followed by its arrays, largest alignment first. */
typedef struct skeleton_block {
  adapt_skeleton s;
  /* arrays follow */
} skeleton_block;

adapt_skeleton *adapt_skeleton_make(const adapt_skeleton_desc *d, adapt_error *err) {
  int n = d ? d->joint_count : 0;
  if (n < 1 || n > ADAPT_MAX_JOINTS) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "skeleton: joint count %d is outside 1..%d", n, ADAPT_MAX_JOINTS);
    return NULL;
  }
  if (!d->parents || !d->names) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "skeleton: parents and names are required");
    return NULL;
  }
  for (int i = 0; i < n; i++) {
    if (d->parents[i] >= i || d->parents[i] < -1) {
      adapt_error_set(err, ADAPT_ERR_INVALID,
                      "skeleton: joint %d (%s) has parent %d; joints must be in depth-first order (parent < child)",
                      i, d->names[i] ? d->names[i] : "?", d->parents[i]);
      return NULL;
    }
    if (!d->names[i] || !d->names[i][0]) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "skeleton: joint %d has no name", i);
      return NULL;
    }
    for (int j = 0; j < i; j++)
      if (strncmp(d->names[i], d->names[j], ADAPT_NAME_MAX - 1) == 0) {
        adapt_error_set(err, ADAPT_ERR_INVALID, "skeleton: joint name '%s' is used twice (joints %d and %d)",
                        d->names[i], j, i);
        return NULL;
      }
  }
  size_t sz = sizeof(skeleton_block) + n * (sizeof(adapt_xform) + sizeof(adapt_vec3) + sizeof(float) +
                                            ADAPT_NAME_MAX + sizeof(int16_t) + sizeof(uint8_t)) + 16;
  char *mem = calloc(1, sz);
  if (!mem) { adapt_error_set(err, ADAPT_ERR_NOMEM, "skeleton: out of memory"); return NULL; }
  adapt_skeleton *s = (adapt_skeleton *)mem;
  char *p = mem + sizeof(skeleton_block);
  adapt_xform *rest = (adapt_xform *)p;           p += n * sizeof(adapt_xform);
  adapt_vec3 *scale = (adapt_vec3 *)p;            p += n * sizeof(adapt_vec3);
  float *len = (float *)p;                        p += n * sizeof(float);
  char (*names)[ADAPT_NAME_MAX] = (char (*)[ADAPT_NAME_MAX])p; p += n * ADAPT_NAME_MAX;
  int16_t *parents = (int16_t *)p;                p += n * sizeof(int16_t);
  uint8_t *parts = (uint8_t *)p;

  s->joint_count = n;
  s->has_scale = false;
  if (d->root_matrix) memcpy(s->root_matrix, d->root_matrix, sizeof s->root_matrix);
  else adapt_m4_identity(s->root_matrix);
  s->root_xform.t = adapt_v3(s->root_matrix[12], s->root_matrix[13], s->root_matrix[14]);
  s->root_xform.r = adapt_m4_rotation(s->root_matrix);
  if (!adapt_m4_invert(s->root_inverse, s->root_matrix)) adapt_m4_identity(s->root_inverse);
  for (int c = 0; c < 3; c++) {
    float l = sqrtf(s->root_matrix[c * 4] * s->root_matrix[c * 4] + s->root_matrix[c * 4 + 1] * s->root_matrix[c * 4 + 1] +
                    s->root_matrix[c * 4 + 2] * s->root_matrix[c * 4 + 2]);
    if (fabsf(l - 1.0f) > 1e-4f) s->has_scale = true;
  }
  for (int i = 0; i < n; i++) {
    parents[i] = (int16_t)d->parents[i];
    strncpy(names[i], d->names[i], ADAPT_NAME_MAX - 1);
    rest[i] = d->rest ? d->rest[i] : adapt_xform_identity();
    rest[i].r = adapt_q_normalize(rest[i].r);
    scale[i] = d->rest_scale ? d->rest_scale[i] : adapt_v3(1, 1, 1);
    if (fabsf(scale[i].x - 1) > 1e-4f || fabsf(scale[i].y - 1) > 1e-4f || fabsf(scale[i].z - 1) > 1e-4f)
      s->has_scale = true;
    len[i] = parents[i] < 0 ? 0.0f : adapt_v3_length(rest[i].t);
  }
  /* tags: derived from the name, else inherited, overrides win */
  for (int i = 0; i < n; i++) {
    adapt_part part = adapt_part_from_name(names[i]);
    if (part == ADAPT_PART_NONE) part = parents[i] < 0 ? ADAPT_PART_ROOT : (adapt_part)parts[parents[i]];
    for (int k = 0; k < d->override_count; k++)
      if (d->overrides[k].joint && strcmp(d->overrides[k].joint, names[i]) == 0) part = d->overrides[k].part;
    parts[i] = (uint8_t)part;
  }
  s->rest = rest; s->rest_scale = scale; s->bone_length = len;
  s->names = (const char (*)[ADAPT_NAME_MAX])names; s->parents = parents; s->parts = parts;
  return s;
}

void adapt_skeleton_destroy(adapt_skeleton *s) { free(s); }

int adapt_skeleton_find(const adapt_skeleton *s, const char *name) {
  if (!name) return -1;
  for (int i = 0; i < s->joint_count; i++)
    if (strcmp(s->names[i], name) == 0) return i;
  return -1;
}

int adapt_skeleton_depth(const adapt_skeleton *s, int joint) {
  int d = 0;
  for (int j = s->parents[joint]; j >= 0; j = s->parents[j]) d++;
  return d;
}

bool adapt_skeleton_is_below(const adapt_skeleton *s, int descendant, int ancestor) {
  for (int j = descendant; j >= 0; j = s->parents[j])
    if (j == ancestor) return true;
  return false;
}

/* ---- body-part tags from names ------------------------------------------ */

static const char *const part_names[ADAPT_PART_COUNT] = {
  "none", "root", "spine", "head", "arm.l", "arm.r", "hand.l", "hand.r", "leg.l", "leg.r", "foot.l", "foot.r",
};

const char *adapt_part_name(adapt_part p) { return p >= 0 && p < ADAPT_PART_COUNT ? part_names[p] : "none"; }

adapt_part adapt_part_parse(const char *name) {
  for (int i = 1; i < ADAPT_PART_COUNT; i++)
    if (name && strcmp(part_names[i], name) == 0) return (adapt_part)i;
  return ADAPT_PART_NONE;
}

/* -1 left, +1 right, 0 unknown. Recognizes "left"/"right" anywhere, one-letter
** tokens l/r delimited by '_', '.', ' ', '-', ':' or the ends of the name, and
** the camel-case prefixes "lShldr" / "LHipJoint". */
static int name_side(const char *orig, const char *low) {
  if (strstr(low, "left")) return -1;
  if (strstr(low, "right")) return 1;
  size_t n = strlen(low);
  for (size_t i = 0; i < n; i++) {
    if (low[i] != 'l' && low[i] != 'r') continue;
    int before = i == 0 || strchr("_. -:", low[i - 1]) != NULL;
    int after = i + 1 == n || strchr("_. -:0123456789", low[i + 1]) != NULL;
    if (before && after) return low[i] == 'l' ? -1 : 1;
  }
  if ((orig[0] == 'l' || orig[0] == 'r' || orig[0] == 'L' || orig[0] == 'R') && isupper((unsigned char)orig[1]))
    return (orig[0] == 'l' || orig[0] == 'L') ? -1 : 1;
  return 0;
}

static int has_any(const char *low, const char *const *words) {
  for (; *words; words++)
    if (strstr(low, *words)) return 1;
  return 0;
}

adapt_part adapt_part_from_name(const char *name) {
  static const char *const foot[] = {"foot", "toe", "ankle", "heel", NULL};
  static const char *const hand[] = {"hand", "finger", "thumb", "index", "middle", "ring", "pinky", "palm", "wrist", NULL};
  static const char *const leg[] = {"thigh", "upleg", "upperleg", "lowerleg", "leg", "shin", "knee", "calf", "hip", NULL};
  static const char *const arm[] = {"clavicle", "shoulder", "collar", "shldr", "arm", "elbow", NULL};
  static const char *const head[] = {"neck", "head", "jaw", "eye", "skull", NULL};
  static const char *const spine[] = {"spine", "chest", "torso", "abdomen", "body", "back", "belly", NULL};
  static const char *const root[] = {"hips", "hip", "pelvis", "root", NULL};
  char low[ADAPT_NAME_MAX];
  size_t i = 0;
  const char *colon = strrchr(name, ':'); /* "mixamorig:LeftArm" */
  const char *src = colon ? colon + 1 : name;
  for (; src[i] && i < sizeof low - 1; i++) low[i] = (char)tolower((unsigned char)src[i]);
  low[i] = '\0';
  int side = name_side(src, low);
  if (side) {
    if (has_any(low, foot)) return side < 0 ? ADAPT_PART_FOOT_L : ADAPT_PART_FOOT_R;
    if (has_any(low, hand)) return side < 0 ? ADAPT_PART_HAND_L : ADAPT_PART_HAND_R;
    if (has_any(low, leg)) return side < 0 ? ADAPT_PART_LEG_L : ADAPT_PART_LEG_R;
    if (has_any(low, arm)) return side < 0 ? ADAPT_PART_ARM_L : ADAPT_PART_ARM_R;
  }
  if (has_any(low, head)) return ADAPT_PART_HEAD;
  if (has_any(low, spine)) return ADAPT_PART_SPINE;
  if (has_any(low, root)) return ADAPT_PART_ROOT;
  return ADAPT_PART_NONE;
}

adapt_vec3 adapt_skeleton_root_to_model(const adapt_skeleton *s, adapt_vec3 v) {
  const float *m = s->root_matrix;
  return adapt_v3(m[0] * v.x + m[4] * v.y + m[8] * v.z, m[1] * v.x + m[5] * v.y + m[9] * v.z, m[2] * v.x + m[6] * v.y + m[10] * v.z);
}

adapt_vec3 adapt_skeleton_model_to_root(const adapt_skeleton *s, adapt_vec3 v) {
  const float *inv = s->root_inverse;
  return adapt_v3(inv[0] * v.x + inv[4] * v.y + inv[8] * v.z, inv[1] * v.x + inv[5] * v.y + inv[9] * v.z, inv[2] * v.x + inv[6] * v.y + inv[10] * v.z);
}
