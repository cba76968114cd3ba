/*
** gen_assets.c -- writes the built-in assets as glTF binaries:
**   humanoid.glb  the 26-joint humanoid: low-poly skinned body and its clips
**   plaza.glb     the demo environment: ground, pillars, benches, wall, ramp
**
** usage: gen_assets OUTDIR
**
** The body is a set of tapered boxes, one per bone, whose ends meet at the
** joints and are skinned half to either side of them (blend_ends), so it
** bends as one surface. Clips
** come from clips.c, sampled at 30 frames per second with LINEAR keys; a
** looping clip's last key repeats its first pose (plus hips travel), so it
** loops seamlessly. Vertex colours with alpha 0.5 mark the shirt, which the
** renderer tints per character.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../tools/glb_writer.h"
#include "core/adapt_math.h"
#include "rig.h"

#define CLIP_FPS 60 /* keys a frame: linear keys then follow the IK'd feet closely */

typedef struct mesh_buf {
  float *pos, *nrm, *col, *wgt;
  uint16_t *jnt;
  uint32_t *idx;
  int nv, ni, cap_v, cap_i;
} mesh_buf;

static void *grow(void *p, size_t n) {
  void *q = realloc(p, n);
  if (!q) { fprintf(stderr, "gen_assets: out of memory\n"); exit(1); }
  return q;
}

static void add_vertex(mesh_buf *m, adapt_vec3 p, adapt_vec3 n, const float col[4], int joint) {
  if (m->nv == m->cap_v) {
    m->cap_v = m->cap_v ? m->cap_v * 2 : 256;
    m->pos = grow(m->pos, sizeof(float) * 3 * m->cap_v);
    m->nrm = grow(m->nrm, sizeof(float) * 3 * m->cap_v);
    m->col = grow(m->col, sizeof(float) * 4 * m->cap_v);
    m->wgt = grow(m->wgt, sizeof(float) * 4 * m->cap_v);
    m->jnt = grow(m->jnt, sizeof(uint16_t) * 4 * m->cap_v);
  }
  int i = m->nv++;
  m->pos[i * 3] = p.x; m->pos[i * 3 + 1] = p.y; m->pos[i * 3 + 2] = p.z;
  m->nrm[i * 3] = n.x; m->nrm[i * 3 + 1] = n.y; m->nrm[i * 3 + 2] = n.z;
  memcpy(&m->col[i * 4], col, sizeof(float) * 4);
  m->jnt[i * 4] = (uint16_t)(joint < 0 ? 0 : joint); m->jnt[i * 4 + 1] = m->jnt[i * 4 + 2] = m->jnt[i * 4 + 3] = 0;
  m->wgt[i * 4] = 1; m->wgt[i * 4 + 1] = m->wgt[i * 4 + 2] = m->wgt[i * 4 + 3] = 0;
}

static void add_index(mesh_buf *m, uint32_t i) {
  if (m->ni == m->cap_i) { m->cap_i = m->cap_i ? m->cap_i * 2 : 512; m->idx = grow(m->idx, sizeof(uint32_t) * m->cap_i); }
  m->idx[m->ni++] = i;
}

/* A box tapered from (w0, d0) half-extents at `from` to (w1, d1) at `to`.
** Width runs along X for upright segments, across the segment for flat ones;
** depth runs along Z for upright segments, along Y for flat ones. */
static void add_box(mesh_buf *m, adapt_vec3 from, adapt_vec3 to, float w0, float d0, float w1, float d1,
                    const float col[4], int joint) {
  adapt_vec3 a = adapt_v3_normalize(adapt_v3_sub(to, from)), u, v;
  if (fabsf(a.y) > 0.7f) { u = adapt_v3(1, 0, 0); v = adapt_v3_normalize(adapt_v3_cross(u, a)); u = adapt_v3_cross(a, v); }
  else { v = adapt_v3(0, 1, 0); u = adapt_v3_normalize(adapt_v3_cross(v, a)); v = adapt_v3_cross(a, u); }
  adapt_vec3 c[8];
  for (int k = 0; k < 8; k++) {
    int end = k >> 2, su = (k & 1) ? 1 : -1, sv = (k & 2) ? 1 : -1;
    adapt_vec3 base = end ? to : from;
    float w = end ? w1 : w0, d = end ? d1 : d0;
    c[k] = adapt_v3_add(base, adapt_v3_add(adapt_v3_scale(u, su * w), adapt_v3_scale(v, sv * d)));
  }
  static const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  adapt_vec3 center = adapt_v3_scale(adapt_v3_add(from, to), 0.5f);
  for (int f = 0; f < 6; f++) {
    adapt_vec3 p0 = c[faces[f][0]], p1 = c[faces[f][1]], p2 = c[faces[f][2]], p3 = c[faces[f][3]];
    adapt_vec3 n = adapt_v3_normalize(adapt_v3_cross(adapt_v3_sub(p1, p0), adapt_v3_sub(p2, p0)));
    adapt_vec3 fc = adapt_v3_scale(adapt_v3_add(adapt_v3_add(p0, p1), adapt_v3_add(p2, p3)), 0.25f);
    int flip = adapt_v3_dot(n, adapt_v3_sub(fc, center)) < 0;
    if (flip) n = adapt_v3_scale(n, -1);
    uint32_t b = (uint32_t)m->nv;
    add_vertex(m, p0, n, col, joint); add_vertex(m, p1, n, col, joint);
    add_vertex(m, p2, n, col, joint); add_vertex(m, p3, n, col, joint);
    if (!flip) { add_index(m, b); add_index(m, b + 1); add_index(m, b + 2); add_index(m, b); add_index(m, b + 2); add_index(m, b + 3); }
    else { add_index(m, b); add_index(m, b + 2); add_index(m, b + 1); add_index(m, b); add_index(m, b + 3); add_index(m, b + 2); }
  }
}

static int write_mesh(glb_writer *w, const mesh_buf *m, int skinned, int material, const char *name) {
  cJSON *attrs = cJSON_CreateObject();
  cJSON_AddNumberToObject(attrs, "POSITION", glb_accessor(w, m->pos, m->nv, "VEC3", 5126, 1, 34962));
  cJSON_AddNumberToObject(attrs, "NORMAL", glb_accessor(w, m->nrm, m->nv, "VEC3", 5126, 0, 34962));
  cJSON_AddNumberToObject(attrs, "COLOR_0", glb_accessor(w, m->col, m->nv, "VEC4", 5126, 0, 34962));
  if (skinned) {
    cJSON_AddNumberToObject(attrs, "JOINTS_0", glb_accessor(w, m->jnt, m->nv, "VEC4", 5123, 0, 34962));
    cJSON_AddNumberToObject(attrs, "WEIGHTS_0", glb_accessor(w, m->wgt, m->nv, "VEC4", 5126, 0, 34962));
  }
  cJSON *prim = cJSON_CreateObject();
  cJSON_AddItemToObject(prim, "attributes", attrs);
  cJSON_AddNumberToObject(prim, "indices", glb_accessor(w, m->idx, m->ni, "SCALAR", 5125, 0, 34963));
  cJSON_AddNumberToObject(prim, "material", material);
  cJSON *mesh = cJSON_CreateObject();
  cJSON_AddStringToObject(mesh, "name", name);
  cJSON *prims = cJSON_AddArrayToObject(mesh, "primitives");
  cJSON_AddItemToArray(prims, prim);
  cJSON_AddItemToArray(w->meshes, mesh);
  return cJSON_GetArraySize(w->meshes) - 1;
}

static void free_mesh(mesh_buf *m) { free(m->pos); free(m->nrm); free(m->col); free(m->wgt); free(m->jnt); free(m->idx); }

/* ---- humanoid ---------------------------------------------------------- */

static const float skin[4] = {0.87f, 0.68f, 0.55f, 1}, shirt[4] = {0.25f, 0.45f, 0.75f, 0.5f},
                   pants[4] = {0.22f, 0.22f, 0.28f, 1}, shoes[4] = {0.15f, 0.12f, 0.10f, 1},
                   hair[4] = {0.25f, 0.15f, 0.08f, 1}, nose[4] = {0.80f, 0.55f, 0.45f, 1};

typedef struct segment {
  int joint;
  float from[3], to[3]; /* relative to the joint, rest pose */
  float w0, d0, w1, d1;
  const float *color;
} segment;

static const segment body[] = {
  {HIPS, {0, -0.08f, 0}, {0, 0.10f, 0}, 0.15f, 0.10f, 0.14f, 0.10f, pants},
  {SPINE, {0, 0, 0}, {0, 0.12f, 0}, 0.14f, 0.09f, 0.15f, 0.10f, shirt},
  {SPINE1, {0, 0, 0}, {0, 0.13f, 0}, 0.15f, 0.10f, 0.17f, 0.11f, shirt},
  {CHEST, {0, 0, 0}, {0, 0.20f, 0}, 0.17f, 0.11f, 0.19f, 0.10f, shirt},
  {NECK, {0, 0, 0}, {0, 0.10f, 0}, 0.05f, 0.05f, 0.05f, 0.05f, skin},
  {HEAD, {0, -0.02f, 0}, {0, 0.19f, 0}, 0.085f, 0.10f, 0.08f, 0.095f, skin},
  {HEAD, {0, 0.13f, -0.01f}, {0, 0.205f, -0.01f}, 0.09f, 0.105f, 0.085f, 0.10f, hair},
  {HEAD, {0, 0.07f, 0.09f}, {0, 0.06f, 0.13f}, 0.018f, 0.02f, 0.012f, 0.012f, nose},
  {CLAVICLE_L, {0, 0, 0}, {0.15f, 0, 0}, 0.05f, 0.05f, 0.055f, 0.05f, shirt},
  {CLAVICLE_R, {0, 0, 0}, {-0.15f, 0, 0}, 0.05f, 0.05f, 0.055f, 0.05f, shirt},
  {UPPER_ARM_L, {0, 0.02f, 0}, {0, -0.28f, 0}, 0.05f, 0.05f, 0.04f, 0.045f, shirt},
  {UPPER_ARM_R, {0, 0.02f, 0}, {0, -0.28f, 0}, 0.05f, 0.05f, 0.04f, 0.045f, shirt},
  {FOREARM_L, {0, 0, 0}, {0, -0.25f, 0}, 0.04f, 0.04f, 0.03f, 0.035f, skin},
  {FOREARM_R, {0, 0, 0}, {0, -0.25f, 0}, 0.04f, 0.04f, 0.03f, 0.035f, skin},
  {HAND_L, {0, 0, 0}, {0, -0.09f, 0}, 0.02f, 0.04f, 0.02f, 0.045f, skin},
  {HAND_R, {0, 0, 0}, {0, -0.09f, 0}, 0.02f, 0.04f, 0.02f, 0.045f, skin},
  {FINGERS_L, {0, 0, 0}, {0, -0.08f, 0}, 0.015f, 0.04f, 0.012f, 0.035f, skin},
  {FINGERS_R, {0, 0, 0}, {0, -0.08f, 0}, 0.015f, 0.04f, 0.012f, 0.035f, skin},
  {THUMB_L, {0, 0, 0}, {0, -0.05f, 0.02f}, 0.012f, 0.012f, 0.01f, 0.01f, skin},
  {THUMB_R, {0, 0, 0}, {0, -0.05f, 0.02f}, 0.012f, 0.012f, 0.01f, 0.01f, skin},
  {THIGH_L, {0, 0.03f, 0}, {0, -0.42f, 0}, 0.075f, 0.08f, 0.055f, 0.06f, pants},
  {THIGH_R, {0, 0.03f, 0}, {0, -0.42f, 0}, 0.075f, 0.08f, 0.055f, 0.06f, pants},
  {SHIN_L, {0, 0, 0}, {0, -0.40f, 0}, 0.05f, 0.055f, 0.04f, 0.045f, pants},
  {SHIN_R, {0, 0, 0}, {0, -0.40f, 0}, 0.05f, 0.055f, 0.04f, 0.045f, pants},
  {FOOT_L, {0, -0.035f, -0.05f}, {0, -0.04f, 0.13f}, 0.045f, 0.045f, 0.045f, 0.02f, shoes},
  {FOOT_R, {0, -0.035f, -0.05f}, {0, -0.04f, 0.13f}, 0.045f, 0.045f, 0.045f, 0.02f, shoes},
  {TOES_L, {0, 0, 0}, {0, 0, 0.07f}, 0.045f, 0.02f, 0.04f, 0.015f, shoes},
  {TOES_R, {0, 0, 0}, {0, 0, 0.07f}, 0.045f, 0.02f, 0.04f, 0.015f, shoes},
};

static adapt_vec3 rest_global(int j) {
  adapt_vec3 p = adapt_v3(0, 0, 0);
  for (; j >= 0; j = humanoid_joints[j].parent)
    p = adapt_v3_add(p, adapt_v3(humanoid_joints[j].offset[0], humanoid_joints[j].offset[1], humanoid_joints[j].offset[2]));
  return p;
}

static adapt_vec3 arr3(const float *f) { return adapt_v3(f[0], f[1], f[2]); }

/* Sets vertex i's weights to half joint a, half joint b. */
static void share(mesh_buf *m, int i, int a, int b) {
  m->jnt[i * 4] = (uint16_t)a; m->jnt[i * 4 + 1] = (uint16_t)b;
  m->wgt[i * 4] = 0.5f; m->wgt[i * 4 + 1] = 0.5f;
}

/* One continuous surface where segments meet: a segment end that lies at a
** joint (its own, where it starts; a child's, where it ends) is skinned half
** to either side of that joint, so the rings of two neighbouring segments,
** which coincide at rest, move together however the joint turns: the torso
** twists, the elbows and knees bend, without the blocks parting. Ends away
** from any joint (hair, nose, the foot's heel) stay rigid. */
static void blend_ends(mesh_buf *m, int first, const segment *seg) {
  const int j = seg->joint, parent = humanoid_joints[j].parent;
  adapt_vec3 from = arr3(seg->from), to = arr3(seg->to);
  int child = -1; /* the child joint the segment ends at */
  for (int c = 0; c < JOINT_COUNT; c++)
    if (humanoid_joints[c].parent == j && adapt_v3_length(adapt_v3_sub(arr3(humanoid_joints[c].offset), to)) < 0.03f) child = c;
  const bool at_start = parent >= 0 && adapt_v3_length(from) < 0.03f;
  adapt_vec3 o = rest_global(j), axis = adapt_v3_sub(to, from);
  float len2 = adapt_v3_dot(axis, axis);
  for (int i = first; i < m->nv; i++) {
    adapt_vec3 p = adapt_v3_sub(adapt_v3(m->pos[i * 3], m->pos[i * 3 + 1], m->pos[i * 3 + 2]), o);
    float t = len2 > 0 ? adapt_v3_dot(adapt_v3_sub(p, from), axis) / len2 : 0;
    if (t < 0.5f && at_start) share(m, i, j, parent);
    else if (t >= 0.5f && child >= 0) share(m, i, j, child);
  }
}

static void write_clip(glb_writer *w, const clip_def *c, int first_joint_node) {
  int keys = (int)lroundf(c->duration * CLIP_FPS) + 1;
  float *times = grow(NULL, sizeof(float) * keys);
  float *rot = grow(NULL, sizeof(float) * 4 * keys * JOINT_COUNT);
  float *hip = grow(NULL, sizeof(float) * 3 * keys);
  for (int k = 0; k < keys; k++) {
    float p = (float)k / (float)(keys - 1);
    times[k] = p * c->duration;
    clip_pose pose;
    memset(&pose, 0, sizeof pose);
    c->fn(p, &pose);
    for (int j = 0; j < JOINT_COUNT; j++) {
      adapt_quat q = adapt_q_euler_xyz(pose.angle[j][0] * ADAPT_PI / 180, pose.angle[j][1] * ADAPT_PI / 180,
                                       pose.angle[j][2] * ADAPT_PI / 180);
      if (pose.has_rotation[j]) /* IK gave the whole rotation; angles add on top */
        q = adapt_q_normalize(adapt_q_mul(adapt_q(pose.rotation[j][0], pose.rotation[j][1], pose.rotation[j][2], pose.rotation[j][3]), q));
      memcpy(&rot[(j * keys + k) * 4], &q, sizeof q);
    }
    for (int i = 0; i < 3; i++) hip[k * 3 + i] = humanoid_joints[HIPS].offset[i] + pose.hips[i];
  }
  cJSON *anim = cJSON_CreateObject();
  cJSON_AddStringToObject(anim, "name", c->name);
  cJSON *extras = cJSON_AddObjectToObject(anim, "extras");
  cJSON_AddBoolToObject(extras, "loops", c->loops != 0);
  cJSON_AddBoolToObject(extras, "root_motion", !c->in_place);
  cJSON *channels = cJSON_AddArrayToObject(anim, "channels"), *samplers = cJSON_AddArrayToObject(anim, "samplers");
  int input = glb_accessor(w, times, keys, "SCALAR", 5126, 1, 0);
  for (int j = -1; j < JOINT_COUNT; j++) {
    const float *data = j < 0 ? hip : &rot[j * keys * 4];
    if (j >= 0) { /* skip joints that never leave identity */
      int moves = 0;
      for (int k = 0; k < keys && !moves; k++) moves = fabsf(data[k * 4 + 3]) < 0.999999f;
      if (!moves) continue;
    }
    cJSON *s = cJSON_CreateObject();
    cJSON_AddNumberToObject(s, "input", input);
    cJSON_AddNumberToObject(s, "output", glb_accessor(w, data, keys, j < 0 ? "VEC3" : "VEC4", 5126, 0, 0));
    cJSON_AddStringToObject(s, "interpolation", "LINEAR");
    cJSON_AddItemToArray(samplers, s);
    cJSON *ch = cJSON_CreateObject(), *target = cJSON_AddObjectToObject(ch, "target");
    cJSON_AddNumberToObject(ch, "sampler", cJSON_GetArraySize(samplers) - 1);
    cJSON_AddNumberToObject(target, "node", first_joint_node + (j < 0 ? HIPS : j));
    cJSON_AddStringToObject(target, "path", j < 0 ? "translation" : "rotation");
    cJSON_AddItemToArray(channels, ch);
  }
  cJSON_AddItemToArray(w->animations, anim);
  free(times); free(rot); free(hip);
}

static void write_humanoid(const char *path) {
  glb_writer w;
  glb_init(&w, "ADAPT gen_assets (humanoid)");
  int root = glb_add_node(&w, cJSON_CreateObject());
  cJSON_AddStringToObject(cJSON_GetArrayItem(w.nodes, root), "name", "humanoid");
  int first = root + 1;
  for (int j = 0; j < JOINT_COUNT; j++) {
    cJSON *n = cJSON_CreateObject();
    cJSON_AddStringToObject(n, "name", humanoid_joints[j].name);
    cJSON_AddItemToObject(n, "translation", cJSON_CreateFloatArray(humanoid_joints[j].offset, 3));
    int idx = glb_add_node(&w, n);
    glb_add_child(&w, humanoid_joints[j].parent < 0 ? root : first + humanoid_joints[j].parent, idx);
  }
  mesh_buf m = {0};
  for (size_t s = 0; s < sizeof body / sizeof body[0]; s++) {
    adapt_vec3 o = rest_global(body[s].joint);
    int first = m.nv;
    add_box(&m, adapt_v3_add(o, arr3(body[s].from)), adapt_v3_add(o, arr3(body[s].to)), body[s].w0, body[s].d0, body[s].w1,
            body[s].d1, body[s].color, body[s].joint);
    blend_ends(&m, first, &body[s]);
  }
  int material = glb_add_material(&w, "vertex_colour", 1, 1, 1);
  int mesh = write_mesh(&w, &m, 1, material, "humanoid_body");
  free_mesh(&m);
  float ibm[JOINT_COUNT][16];
  for (int j = 0; j < JOINT_COUNT; j++) {
    adapt_vec3 g = rest_global(j);
    adapt_m4_identity(ibm[j]);
    ibm[j][12] = -g.x; ibm[j][13] = -g.y; ibm[j][14] = -g.z;
  }
  cJSON *skin = cJSON_CreateObject();
  cJSON_AddStringToObject(skin, "name", "humanoid_skin");
  cJSON_AddNumberToObject(skin, "inverseBindMatrices", glb_accessor(&w, ibm, JOINT_COUNT, "MAT4", 5126, 0, 0));
  cJSON_AddNumberToObject(skin, "skeleton", first + HIPS);
  cJSON *joints = cJSON_AddArrayToObject(skin, "joints");
  for (int j = 0; j < JOINT_COUNT; j++) cJSON_AddItemToArray(joints, cJSON_CreateNumber(first + j));
  cJSON_AddItemToArray(w.skins, skin);
  cJSON *body_node = cJSON_CreateObject();
  cJSON_AddStringToObject(body_node, "name", "humanoid_body");
  cJSON_AddNumberToObject(body_node, "mesh", mesh);
  cJSON_AddNumberToObject(body_node, "skin", 0);
  int bn = glb_add_node(&w, body_node);
  glb_add_child(&w, root, bn);
  for (int c = 0; c < humanoid_clip_count; c++) write_clip(&w, &humanoid_clips[c], first);
  glb_set_scene(&w, &root, 1);
  glb_write(&w, path);
}

/* ---- plaza ------------------------------------------------------------- */

/* An axis-aligned block: centre x, z on the ground, size sx, sy, sz, rotated
** about X by tilt degrees (a ramp). */
typedef struct block { const char *name; float x, y, z, sx, sy, sz, tilt; float color[4]; } block;

static const block plaza[] = {
  {"ground", 0, -0.05f, 0, 30, 0.1f, 30, 0, {0.55f, 0.58f, 0.52f, 1}},
  {"pillar_ne", 6, 1.5f, 6, 0.6f, 3, 0.6f, 0, {0.75f, 0.72f, 0.65f, 1}},
  {"pillar_nw", -6, 1.5f, 6, 0.6f, 3, 0.6f, 0, {0.75f, 0.72f, 0.65f, 1}},
  {"pillar_se", 6, 1.5f, -6, 0.6f, 3, 0.6f, 0, {0.75f, 0.72f, 0.65f, 1}},
  {"pillar_sw", -6, 1.5f, -6, 0.6f, 3, 0.6f, 0, {0.75f, 0.72f, 0.65f, 1}},
  {"wall", 0, 0.5f, -9, 10, 1, 0.3f, 0, {0.65f, 0.45f, 0.35f, 1}},
  {"bench_w", -4, 0.22f, 7.5f, 1.6f, 0.45f, 0.5f, 0, {0.45f, 0.30f, 0.18f, 1}},
  {"bench_e", 4, 0.22f, 7.5f, 1.6f, 0.45f, 0.5f, 0, {0.45f, 0.30f, 0.18f, 1}},
  {"crate_a", 8, 0.4f, -3, 0.8f, 0.8f, 0.8f, 0, {0.70f, 0.55f, 0.30f, 1}},
  {"crate_b", 8.9f, 0.3f, -3.4f, 0.6f, 0.6f, 0.6f, 0, {0.70f, 0.55f, 0.30f, 1}},
  {"platform", 9, 0.15f, 6, 4, 0.3f, 4, 0, {0.60f, 0.60f, 0.66f, 1}},
  {"ramp", -9, 0.0f, -1, 2.5f, 0.2f, 5, -8, {0.60f, 0.60f, 0.66f, 1}},
};

static void write_plaza(const char *path) {
  glb_writer w;
  glb_init(&w, "ADAPT gen_assets (plaza)");
  int material = glb_add_material(&w, "vertex_colour", 1, 1, 1);
  int roots[sizeof plaza / sizeof plaza[0]];
  int n = (int)(sizeof plaza / sizeof plaza[0]);
  for (int i = 0; i < n; i++) {
    const block *b = &plaza[i];
    mesh_buf m = {0};
    add_box(&m, adapt_v3(0, -b->sy / 2, 0), adapt_v3(0, b->sy / 2, 0), b->sx / 2, b->sz / 2, b->sx / 2, b->sz / 2, b->color, -1);
    int mesh = write_mesh(&w, &m, 0, material, b->name);
    free_mesh(&m);
    cJSON *node = cJSON_CreateObject();
    cJSON_AddStringToObject(node, "name", b->name);
    cJSON_AddNumberToObject(node, "mesh", mesh);
    float t[3] = {b->x, b->y, b->z};
    cJSON_AddItemToObject(node, "translation", cJSON_CreateFloatArray(t, 3));
    if (b->tilt != 0) {
      adapt_quat q = adapt_q_axis_angle(adapt_v3(1, 0, 0), b->tilt * ADAPT_PI / 180);
      float r[4] = {q.x, q.y, q.z, q.w};
      cJSON_AddItemToObject(node, "rotation", cJSON_CreateFloatArray(r, 4));
    }
    roots[i] = glb_add_node(&w, node);
  }
  glb_set_scene(&w, roots, n);
  glb_write(&w, path);
}

int main(int argc, char **argv) {
  if (argc != 2) { fprintf(stderr, "usage: gen_assets OUTDIR\n"); return 2; }
  char path[4096];
  snprintf(path, sizeof path, "%s/humanoid.glb", argv[1]);
  write_humanoid(path);
  snprintf(path, sizeof path, "%s/plaza.glb", argv[1]);
  write_plaza(path);
  return 0;
}
