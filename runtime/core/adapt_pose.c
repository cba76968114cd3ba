/*
** adapt_pose.c -- pose utilities and the local-to-model job.
*/
#include "core/adapt_pose.h"

#include <math.h>
#include <string.h>

void adapt_pose_rest(const adapt_skeleton *s, adapt_xform *out) {
  memcpy(out, s->rest, sizeof(adapt_xform) * (size_t)s->joint_count);
}

_Static_assert(sizeof(adapt_xform) == ADAPT_POSE_JOINT_BYTES, "a pose joint is 7 packed float32");

static void put_f32(unsigned char *p, float f) {
  uint32_t u;
  memcpy(&u, &f, 4);
  p[0] = (unsigned char)u; p[1] = (unsigned char)(u >> 8); p[2] = (unsigned char)(u >> 16); p[3] = (unsigned char)(u >> 24);
}

static float get_f32(const unsigned char *p) {
  uint32_t u = (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
  float f;
  memcpy(&f, &u, 4);
  return f;
}

size_t adapt_pose_serialize(const adapt_xform *pose, int count, void *buf, size_t cap) {
  size_t need = (size_t)count * ADAPT_POSE_JOINT_BYTES;
  if (!buf || cap < need) return need;
  unsigned char *p = buf;
  for (int i = 0; i < count; i++) {
    const float *f = &pose[i].t.x;
    for (int k = 0; k < 7; k++, p += 4) put_f32(p, f[k]);
  }
  return need;
}

bool adapt_pose_deserialize(adapt_xform *pose, int count, const void *buf, size_t len) {
  if (len < (size_t)count * ADAPT_POSE_JOINT_BYTES) return false;
  const unsigned char *p = buf;
  for (int i = 0; i < count; i++) {
    float *f = &pose[i].t.x;
    for (int k = 0; k < 7; k++, p += 4) f[k] = get_f32(p);
  }
  return true;
}

bool adapt_l2m_validate(const adapt_l2m_job *job) {
  return job && job->skeleton && job->local && (job->model || job->matrices);
}

adapt_xform adapt_l2m_root(const adapt_skeleton *s) {
  return s->root_xform;
}

void adapt_l2m_partial(const adapt_skeleton *s, const adapt_xform *local, adapt_xform *model, const uint8_t *joints, int count) {
  const adapt_xform root = s->root_xform;
  adapt_xform last = root; /* the joint before, kept in hand: down a chain the parent is the joint before */
  int last_joint = -2;
  for (int k = 0; k < count; k++) {
    int j = joints[k], p = s->parents[j];
    last = adapt_xform_mul(p == last_joint ? last : p < 0 ? root : model[p], local[j]);
    model[j] = last;
    last_joint = j;
  }
}

bool adapt_l2m_run(const adapt_l2m_job *job) {
  if (!adapt_l2m_validate(job)) return false;
  const adapt_skeleton *s = job->skeleton;
  const int16_t *parent = s->parents;
  const adapt_xform *local = job->local;
  adapt_xform *model = job->model;
  float (*mat)[16] = job->matrices;

  if (!s->has_scale && model) {
    /* rigid fast path: root_matrix is a rotation+translation */
    const adapt_xform root = s->root_xform;
    adapt_xform last = root; /* down a chain the parent is the joint before: kept in hand */
    for (int i = 0; i < s->joint_count; i++) {
      last = adapt_xform_mul(parent[i] == i - 1 && i > 0 ? last : parent[i] < 0 ? root : model[parent[i]], local[i]);
      model[i] = last;
    }
    if (mat)
      for (int i = 0; i < s->joint_count; i++) adapt_m4_from_trs(mat[i], model[i].t, model[i].r, adapt_v3(1, 1, 1));
    return true;
  }

  /* general path: matrices carry the rest scale; model rotations ignore it */
  float tmp[ADAPT_MAX_JOINTS][16];
  float (*m)[16] = mat ? mat : tmp;
  adapt_quat root_r = s->root_xform.r;
  for (int i = 0; i < s->joint_count; i++) {
    float lm[16];
    adapt_m4_from_trs(lm, local[i].t, local[i].r, s->rest_scale[i]);
    adapt_m4_mul(m[i], parent[i] < 0 ? s->root_matrix : m[parent[i]], lm);
    if (model) {
      model[i].t = adapt_v3(m[i][12], m[i][13], m[i][14]);
      model[i].r = adapt_q_mul(parent[i] < 0 ? root_r : model[parent[i]].r, local[i].r);
    }
  }
  return true;
}

void adapt_mask_clear(adapt_joint_mask *m, const adapt_skeleton *s) {
  memset(m, 0, sizeof *m);
  m->joint_count = s->joint_count;
}

void adapt_mask_all(adapt_joint_mask *m, const adapt_skeleton *s) {
  adapt_mask_clear(m, s);
  memset(m->covers, 1, (size_t)s->joint_count);
  adapt_mask_finish(m);
}

void adapt_mask_set(adapt_joint_mask *m, int joint, bool covered) {
  if (joint >= 0 && joint < m->joint_count) m->covers[joint] = covered ? 1 : 0;
}

void adapt_mask_set_below(adapt_joint_mask *m, const adapt_skeleton *s, int joint, bool covered) {
  for (int i = joint; i >= 0 && i < s->joint_count; i++)
    if (adapt_skeleton_is_below(s, i, joint)) m->covers[i] = covered ? 1 : 0;
}

void adapt_mask_set_part(adapt_joint_mask *m, const adapt_skeleton *s, adapt_part part, bool covered) {
  for (int i = 0; i < s->joint_count; i++)
    if (s->parts[i] == part) m->covers[i] = covered ? 1 : 0;
}

void adapt_mask_finish(adapt_joint_mask *m) {
  m->covered_count = 0;
  for (int i = 0; i < m->joint_count; i++)
    if (m->covers[i]) m->joints[m->covered_count++] = (int16_t)i;
}

bool adapt_legs_of(const adapt_skeleton *s, adapt_legs *g) {
  g->foot[0] = g->foot[1] = -1;
  for (int j = 0; j < s->joint_count; j++) {
    if (s->parts[j] == ADAPT_PART_FOOT_L && g->foot[0] < 0) g->foot[0] = j;
    if (s->parts[j] == ADAPT_PART_FOOT_R && g->foot[1] < 0) g->foot[1] = j;
  }
  for (int k = 0; k < 2; k++)
    if (g->foot[k] < 0 || (g->knee[k] = s->parents[g->foot[k]]) < 0 || (g->hip[k] = s->parents[g->knee[k]]) < 0) return false;
  adapt_xform rest[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {s, s->rest, rest, NULL};
  adapt_l2m_run(&l2m);
  for (int k = 0; k < 2; k++) {
    g->length[k] = s->bone_length[g->knee[k]] + s->bone_length[g->foot[k]];
    g->standing[k] = rest[g->foot[k]].t.y;
  }
  return true;
}
