/*
** adapt_retarget.c -- rest-pose alignment between skeletons (see the header).
*/
#include "core/adapt_retarget.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/adapt_analysis.h"
#include "core/adapt_pose.h"

#define MAX_CHAIN 16

/* A skeleton's parts as chains of joint indices, top first. */
typedef struct body_chains {
  int hips;
  int spine[MAX_CHAIN], spine_n;
  int head[MAX_CHAIN], head_n;
  int arm[2][MAX_CHAIN], arm_n[2];
  int hand[2];
  int leg[2][MAX_CHAIN], leg_n[2];
  int foot[2][MAX_CHAIN], foot_n[2];
} body_chains;

static int shallowest(const adapt_skeleton *s, adapt_part p) {
  int best = -1;
  for (int j = 0; j < s->joint_count; j++)
    if (s->parts[j] == p && (best < 0 || adapt_skeleton_depth(s, j) < adapt_skeleton_depth(s, best))) best = j;
  return best;
}

/* The ancestors of j (not j) while tagged p, top first; returns the count. */
static int chain_above(const adapt_skeleton *s, int j, adapt_part p, int *out) {
  int tmp[MAX_CHAIN], n = 0;
  for (int a = j >= 0 ? s->parents[j] : -1; a >= 0 && s->parts[a] == p && n < MAX_CHAIN; a = s->parents[a]) tmp[n++] = a;
  for (int k = 0; k < n; k++) out[k] = tmp[n - 1 - k];
  return n;
}

static int subtree_size(const adapt_skeleton *s, int j) {
  int n = 0;
  for (int k = j; k < s->joint_count; k++) n += adapt_skeleton_is_below(s, k, j);
  return n;
}

/* j and down the largest child tagged p at each step, top first. */
static int chain_below(const adapt_skeleton *s, int j, adapt_part p, int *out) {
  int n = 0;
  while (j >= 0 && n < MAX_CHAIN) {
    out[n++] = j;
    int next = -1, size = -1;
    for (int c = j + 1; c < s->joint_count; c++)
      if (s->parents[c] == j && s->parts[c] == p && subtree_size(s, c) > size) { next = c; size = subtree_size(s, c); }
    j = next;
  }
  return n;
}

static const char *chains_of(const adapt_skeleton *s, body_chains *b) {
  memset(b, 0, sizeof *b);
  static const adapt_part feet[2] = {ADAPT_PART_FOOT_L, ADAPT_PART_FOOT_R}, legs[2] = {ADAPT_PART_LEG_L, ADAPT_PART_LEG_R};
  static const adapt_part hands[2] = {ADAPT_PART_HAND_L, ADAPT_PART_HAND_R}, arms[2] = {ADAPT_PART_ARM_L, ADAPT_PART_ARM_R};
  for (int k = 0; k < 2; k++) {
    int foot = shallowest(s, feet[k]);
    if (foot < 0) return k ? "foot.r" : "foot.l";
    b->leg_n[k] = chain_above(s, foot, legs[k], b->leg[k]);
    if (b->leg_n[k] == 0) { /* a foot that is an IK target under the root (RobotExpressive): the leg is the longest chain tagged leg */
      int best = -1, best_n = 0, chain[MAX_CHAIN];
      for (int j = 0; j < s->joint_count; j++) {
        if (s->parts[j] != legs[k]) continue;
        int n = chain_above(s, j, legs[k], chain) + 1;
        if (n > best_n) { best_n = n; best = j; }
      }
      if (best >= 0) {
        b->leg_n[k] = chain_above(s, best, legs[k], b->leg[k]);
        b->leg[k][b->leg_n[k]++] = best;
      }
    }
    b->foot_n[k] = chain_below(s, foot, feet[k], b->foot[k]);
    b->hand[k] = shallowest(s, hands[k]);
    b->arm_n[k] = b->hand[k] >= 0 ? chain_above(s, b->hand[k], arms[k], b->arm[k]) : 0;
  }
  int top = b->leg_n[0] ? b->leg[0][0] : b->foot[0][0];
  b->hips = s->parents[top];
  if (b->hips < 0) return "hips (a joint the left leg hangs from)";
  int neck = shallowest(s, ADAPT_PART_HEAD);
  if (neck >= 0) {
    b->spine_n = chain_above(s, neck, ADAPT_PART_SPINE, b->spine);
    b->head_n = chain_below(s, neck, ADAPT_PART_HEAD, b->head);
  }
  return NULL;
}

/* Target chain t[0..n) onto source chain u[0..m): from the ends (the last
** with the last), or spread over the whole chain when proportional. */
static void match(adapt_retarget *r, const int *t, int n, const int *u, int m, bool from_end, bool proportional) {
  if (n == 0 || m == 0) return;
  for (int k = 0; k < n; k++) {
    int i;
    if (proportional) i = n == 1 ? m - 1 : (int)lroundf((float)k * (float)(m - 1) / (float)(n - 1));
    else if (from_end) { i = m - (n - k); if (i < 0) continue; }
    else { i = k; if (i >= m) continue; }
    r->map[t[k]] = u[i];
  }
}

static void rest_model(const adapt_skeleton *s, adapt_xform *model) {
  adapt_xform local[ADAPT_MAX_JOINTS];
  adapt_pose_rest(s, local);
  adapt_l2m_job job = {s, local, model, NULL};
  adapt_l2m_run(&job);
}

static float leg_height(const body_chains *b, const adapt_xform *model) {
  float top = 0, foot = INFINITY;
  for (int k = 0; k < 2; k++) {
    top += model[b->leg_n[k] ? b->leg[k][0] : b->foot[k][0]].t.y * 0.5f;
    foot = fminf(foot, model[b->foot[k][0]].t.y);
  }
  return top - foot;
}

/* Aligns, rests, placed joints and scale for the map in r (hips set). */
static void finish(adapt_retarget *r, const body_chains *sb, const body_chains *tb) {
  const adapt_skeleton *source = r->source, *target = r->target;
  /* rest poses, and each mapped bone turned to lie along its source bone:
     the bone from a joint toward the next mapped joint below it */
  adapt_xform sm[ADAPT_MAX_JOINTS];
  rest_model(source, sm);
  rest_model(target, r->target_rest);
  for (int j = 0; j < source->joint_count; j++) { r->source_rest_inv[j] = adapt_q_conj(sm[j].r); r->source_rest_pos[j] = sm[j].t; }
  r->source_hips_rest = sm[r->source_hips].t;
  r->mapped = 0;
  for (int j = 0; j < target->joint_count; j++) {
    int p = target->parents[j];
    /* a mapped joint whose parent is not (or does not map to) its source's
       ancestor is placed, not hung: an IK foot under the root */
    r->detached[j] = r->map[j] >= 0 && j != r->target_hips && (p < 0 || r->map[p] < 0 || !adapt_skeleton_is_below(source, r->map[j], r->map[p]));
    if (r->map[j] < 0) continue;
    r->mapped++;
    if (j == r->target_hips) continue; /* the pelvis turns as the source's does */
    int below = -1;
    for (int c = j + 1; c < target->joint_count && below < 0; c++)
      if (r->map[c] >= 0 && adapt_skeleton_is_below(target, c, j) && adapt_skeleton_is_below(source, r->map[c], r->map[j]) && r->map[c] != r->map[j]) below = c;
    if (below < 0) continue;
    adapt_vec3 td = adapt_v3_sub(r->target_rest[below].t, r->target_rest[j].t), sd = adapt_v3_sub(sm[r->map[below]].t, sm[r->map[j]].t);
    if (adapt_v3_length(td) > 1e-6f && adapt_v3_length(sd) > 1e-6f) r->align[j] = adapt_q_from_to(td, sd);
  }
  /* leg length: where the legs start (the hip joints, which some rigs hang
     from a root on the floor) over the feet, ours over the source's; without
     legs on both, the hips over the lowest joint */
  float th, sh;
  if (sb && tb) { th = leg_height(tb, r->target_rest); sh = leg_height(sb, sm); }
  else {
    float tl = INFINITY, sl = INFINITY;
    for (int j = 0; j < target->joint_count; j++) tl = fminf(tl, r->target_rest[j].t.y);
    for (int j = 0; j < source->joint_count; j++) sl = fminf(sl, sm[j].t.y);
    th = r->target_rest[r->target_hips].t.y - tl;
    sh = sm[r->source_hips].t.y - sl;
  }
  r->scale = sh > 1e-4f && th > 1e-4f ? th / sh : 1.0f;
}

static void clear(adapt_retarget *r, const adapt_skeleton *source, const adapt_skeleton *target) {
  memset(r, 0, sizeof *r);
  r->source = source;
  r->target = target;
  for (int j = 0; j < ADAPT_MAX_JOINTS; j++) { r->map[j] = -1; r->align[j] = adapt_q_identity(); }
}

bool adapt_retarget_make(adapt_retarget *r, const adapt_skeleton *source, const adapt_skeleton *target, adapt_error *err) {
  clear(r, source, target);
  body_chains sb, tb;
  const char *missing = chains_of(source, &sb);
  if (missing) { adapt_error_set(err, ADAPT_ERR_INVALID, "retarget: the source skeleton has no %s", missing); return false; }
  if ((missing = chains_of(target, &tb))) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "retarget: the rig has no joint tagged %s (a rig profile can tag one)", missing);
    return false;
  }
  if (!tb.spine_n && !tb.head_n) { adapt_error_set(err, ADAPT_ERR_INVALID, "retarget: the rig has no joints tagged spine or head"); return false; }
  { /* upright: a fox has head, hands and feet too */
    adapt_xform tm[ADAPT_MAX_JOINTS];
    rest_model(target, tm);
    float y0 = INFINITY, y1 = -INFINITY, z0 = INFINITY, z1 = -INFINITY;
    for (int j = 0; j < target->joint_count; j++) { y0 = fminf(y0, tm[j].t.y); y1 = fmaxf(y1, tm[j].t.y); z0 = fminf(z0, tm[j].t.z); z1 = fmaxf(z1, tm[j].t.z); }
    if (z1 - z0 > y1 - y0) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "retarget: the rig is longer than it is tall (%.2f against %.2f: four-legged?); the clips are for upright rigs",
                      (double)(z1 - z0), (double)(y1 - y0));
      return false;
    }
  }
  r->map[tb.hips] = sb.hips;
  match(r, tb.spine, tb.spine_n, sb.spine, sb.spine_n, false, true);
  match(r, tb.head, tb.head_n, sb.head, sb.head_n, true, false);
  for (int k = 0; k < 2; k++) {
    match(r, tb.arm[k], tb.arm_n[k], sb.arm[k], sb.arm_n[k], true, false);
    if (tb.hand[k] >= 0 && sb.hand[k] >= 0) r->map[tb.hand[k]] = sb.hand[k];
    match(r, tb.leg[k], tb.leg_n[k], sb.leg[k], sb.leg_n[k], true, false);
    match(r, tb.foot[k], tb.foot_n[k], sb.foot[k], sb.foot_n[k], false, false);
  }
  r->source_hips = sb.hips;
  r->target_hips = tb.hips;
  finish(r, &sb, &tb);
  return true;
}

bool adapt_retarget_make_mapped(adapt_retarget *r, const adapt_skeleton *source, const adapt_skeleton *target, const int *map, adapt_error *err) {
  clear(r, source, target);
  int hips = -1;
  for (int j = 0; j < target->joint_count; j++) {
    if (map[j] < -1 || map[j] >= source->joint_count) { adapt_error_set(err, ADAPT_ERR_INVALID, "retarget: joint %d maps to %d, not a source joint", j, map[j]); return false; }
    r->map[j] = map[j];
    if (map[j] >= 0 && (hips < 0 || adapt_skeleton_depth(target, j) < adapt_skeleton_depth(target, hips))) hips = j;
  }
  if (hips < 0) { adapt_error_set(err, ADAPT_ERR_INVALID, "retarget: no joint is mapped"); return false; }
  r->target_hips = hips;
  r->source_hips = map[hips];
  finish(r, NULL, NULL); /* scale: the hips over the lowest joint, ours over the source's */
  return true;
}

void adapt_retarget_pose(const adapt_retarget *r, const adapt_xform *src, adapt_xform *out) {
  const adapt_skeleton *t = r->target;
  adapt_xform root = adapt_l2m_root(t), model[ADAPT_MAX_JOINTS];
  adapt_vec3 travel = adapt_v3_scale(adapt_v3_sub(src[r->source_hips].t, r->source_hips_rest), r->scale);
  for (int j = 0; j < t->joint_count; j++) {
    int p = t->parents[j];
    adapt_xform parent = p >= 0 ? model[p] : root;
    adapt_xform m;
    m.r = r->map[j] >= 0 ? adapt_q_normalize(adapt_q_mul(adapt_q_mul(src[r->map[j]].r, r->source_rest_inv[r->map[j]]), adapt_q_mul(r->align[j], r->target_rest[j].r)))
                         : adapt_q_mul(parent.r, t->rest[j].r);
    m.t = adapt_v3_add(parent.t, adapt_q_rotate(parent.r, t->rest[j].t));
    bool placed = r->detached[j] || j == r->target_hips;
    if (r->detached[j]) /* not hung from what its source hangs from: moved as the source moves, scaled */
      m.t = adapt_v3_add(r->target_rest[j].t, adapt_v3_scale(adapt_v3_sub(src[r->map[j]].t, r->source_rest_pos[r->map[j]]), r->scale));
    if (j == r->target_hips) m.t = adapt_v3_add(r->target_rest[j].t, travel);
    else if (p < 0 && j == 0) m.t = adapt_v3_add(r->target_rest[j].t, adapt_v3(travel.x, 0, travel.z)); /* root motion */
    if (placed && !adapt_skeleton_is_below(t, j, 0)) m.t = adapt_v3_sub(m.t, adapt_v3(travel.x, 0, travel.z)); /* the travel is the first root's alone */
    model[j] = m;
    adapt_quat inv = adapt_q_conj(parent.r);
    out[j].r = adapt_q_normalize(adapt_q_mul(inv, m.r));
    out[j].t = adapt_q_rotate(inv, adapt_v3_sub(m.t, parent.t));
  }
}

adapt_clip *adapt_retarget_clip(const adapt_retarget *r, const adapt_clip *c, adapt_error *err) {
  const adapt_skeleton *t = r->target, *s = r->source;
  int keys = (int)ceilf(c->duration * 30.0f) + 1;
  if (keys < 2) keys = 2;
  int detached = 0;
  for (int j = 0; j < t->joint_count; j++) detached += r->detached[j];
  int tracks = r->mapped + 2 + detached;
  float *times = malloc(sizeof(float) * (size_t)keys);
  float *values = malloc(sizeof(float) * 4 * (size_t)keys * (size_t)tracks);
  adapt_track_desc *desc = calloc((size_t)tracks, sizeof *desc);
  adapt_xform *src_local = malloc(sizeof(adapt_xform) * (size_t)s->joint_count * 3), *src_model = src_local + s->joint_count,
              *out = malloc(sizeof(adapt_xform) * (size_t)t->joint_count);
  adapt_clip *clip = NULL;
  if (!times || !values || !desc || !src_local || !out) { adapt_error_set(err, ADAPT_ERR_NOMEM, "retarget: out of memory"); goto done; }
  /* which joint each track is: the mapped joints' rotations, then the
     first root's and the hips' translations */
  int joint_of[2 * ADAPT_MAX_JOINTS + 2], n = 0;
  for (int j = 0; j < t->joint_count; j++) if (r->map[j] >= 0) joint_of[n++] = j;
  int rot_tracks = n;
  joint_of[n++] = 0;
  if (r->target_hips != 0) joint_of[n++] = r->target_hips;
  for (int j = 0; j < t->joint_count; j++) /* and where the placed joints go */
    if (r->detached[j] && j != 0 && j != r->target_hips) joint_of[n++] = j;
  for (int k = 0; k < keys; k++) {
    float time = k == keys - 1 ? c->duration : (float)k / 30.0f;
    if (time > c->duration) time = c->duration;
    times[k] = time;
    adapt_sample_job job = {c, s, time, false, false, src_local};
    adapt_sample_run(&job);
    adapt_l2m_job l2m = {s, src_local, src_model, NULL};
    adapt_l2m_run(&l2m);
    adapt_retarget_pose(r, src_model, out);
    for (int i = 0; i < n; i++) {
      float *v = values + ((size_t)i * (size_t)keys + (size_t)k) * 4;
      const adapt_xform *x = &out[joint_of[i]];
      if (i < rot_tracks) { v[0] = x->r.x; v[1] = x->r.y; v[2] = x->r.z; v[3] = x->r.w; }
      else { v[0] = x->t.x; v[1] = x->t.y; v[2] = x->t.z; }
    }
  }
  /* translations are 3 floats a key: pack them */
  for (int i = rot_tracks; i < n; i++) {
    float *v = values + (size_t)i * (size_t)keys * 4;
    for (int k = 0; k < keys; k++) memmove(v + k * 3, v + k * 4, sizeof(float) * 3);
  }
  for (int i = 0; i < n; i++)
    desc[i] = (adapt_track_desc){joint_of[i], i < rot_tracks ? ADAPT_CHANNEL_ROTATION : ADAPT_CHANNEL_TRANSLATION, ADAPT_INTERP_LINEAR, keys, times,
                                 values + (size_t)i * (size_t)keys * 4};
  adapt_clip_desc d = {c->name, t, n, desc, c->duration, !c->has_root_motion}; /* as adapt_model_scaled keeps it */
  clip = adapt_clip_make(&d, err);
done:
  free(times);
  free(values);
  free(desc);
  free(src_local);
  free(out);
  return clip;
}

adapt_model *adapt_retarget_model(const adapt_model *target, const adapt_model *library, adapt_error *err) {
  if (!target->skeleton || !library->skeleton) { adapt_error_set(err, ADAPT_ERR_INVALID, "retarget: both models need skeletons"); return NULL; }
  adapt_retarget *r = malloc(sizeof *r);
  if (!r) { adapt_error_set(err, ADAPT_ERR_NOMEM, "retarget: out of memory"); return NULL; }
  adapt_model *o = NULL;
  if (!adapt_retarget_make(r, library->skeleton, target->skeleton, err)) goto done;
  o = adapt_model_scaled(target, 1.0f, err); /* a copy */
  if (!o) goto done;
  for (int i = 0; i < o->clip_count; i++) adapt_clip_destroy(o->clips[i]);
  free(o->clips);
  free(o->analysis);
  o->clip_count = 0;
  memset(o->role, 0, sizeof o->role); /* the library's names play walk, run and idle */
  o->clips = calloc((size_t)library->clip_count + 1, sizeof *o->clips);
  o->analysis = calloc((size_t)library->clip_count + 1, sizeof *o->analysis);
  if (!o->clips || !o->analysis) { adapt_error_set(err, ADAPT_ERR_NOMEM, "retarget: out of memory"); adapt_model_destroy(o); o = NULL; goto done; }
  r->target = o->skeleton;
  for (int i = 0; i < library->clip_count; i++) {
    adapt_clip *c = adapt_retarget_clip(r, library->clips[i], err);
    if (!c) { adapt_model_destroy(o); o = NULL; goto done; }
    o->clips[o->clip_count] = c;
    adapt_clip_analyze(c, o->skeleton, 0, &o->analysis[o->clip_count]);
    o->clip_count++;
  }
done:
  free(r);
  return o;
}
