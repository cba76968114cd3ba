/*
** adapt_recording.c -- the "recording" node type; its contract is in adapt_recording.h.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/adapt_retarget.h"
#include "io/adapt_bvh.h"
#include "anim/choreographers/adapt_recording.h"

typedef struct recording {
  adapt_bvh *bvh;
  adapt_skeleton *performer;       /* the recording's skeleton (its rest: offsets, no turns) */
  adapt_retarget *retarget;        /* the performer onto the target (core/adapt_retarget.h) */
  float time, speed;
  float ground_y;                  /* the recording's floor: its lowest joint in the first frame, file units */
  float height_fix;                /* metres added to the hips: our first frame's lowest joint on our floor */
  bool loop, in_place;
} recording;

static const char *const conventions[3][26][2] = {
  { /* MotionBuilder-style (CMU 01_01) */
   {"hips", "Hips"}, {"spine", "LowerBack"}, {"spine1", "Spine"}, {"chest", "Spine1"}, {"neck", "Neck"}, {"head", "Head"},
   {"clavicle_l", "LeftShoulder"}, {"upper_arm_l", "LeftArm"}, {"forearm_l", "LeftForeArm"}, {"hand_l", "LeftHand"},
   {"clavicle_r", "RightShoulder"}, {"upper_arm_r", "RightArm"}, {"forearm_r", "RightForeArm"}, {"hand_r", "RightHand"},
   {"thigh_l", "LeftUpLeg"}, {"shin_l", "LeftLeg"}, {"foot_l", "LeftFoot"}, {"toes_l", "LeftToeBase"},
   {"thigh_r", "RightUpLeg"}, {"shin_r", "RightLeg"}, {"foot_r", "RightFoot"}, {"toes_r", "RightToeBase"}, {NULL, NULL}},
  { /* 3ds Max-style (CMU 131_xx) */
   {"hips", "Hips"}, {"spine", "lowerback"}, {"spine1", "Chest"}, {"chest", "Chest2"}, {"neck", "Neck"}, {"head", "Head"},
   {"clavicle_l", "LeftCollar"}, {"upper_arm_l", "LeftShoulder"}, {"forearm_l", "LeftElbow"}, {"hand_l", "LeftWrist"},
   {"clavicle_r", "RightCollar"}, {"upper_arm_r", "RightShoulder"}, {"forearm_r", "RightElbow"}, {"hand_r", "RightWrist"},
   {"thigh_l", "LeftHip"}, {"shin_l", "LeftKnee"}, {"foot_l", "LeftAnkle"}, {"toes_l", "LeftToe"},
   {"thigh_r", "RightHip"}, {"shin_r", "RightKnee"}, {"foot_r", "RightAnkle"}, {"toes_r", "RightToe"}, {NULL, NULL}},
  { /* Poser-style (pirouette) */
   {"hips", "hip"}, {"spine", "abdomen"}, {"chest", "chest"}, {"neck", "neck"}, {"head", "head"},
   {"clavicle_l", "lCollar"}, {"upper_arm_l", "lShldr"}, {"forearm_l", "lForeArm"}, {"hand_l", "lHand"},
   {"clavicle_r", "rCollar"}, {"upper_arm_r", "rShldr"}, {"forearm_r", "rForeArm"}, {"hand_r", "rHand"},
   {"thigh_l", "lThigh"}, {"shin_l", "lShin"}, {"foot_l", "lFoot"},
   {"thigh_r", "rThigh"}, {"shin_r", "rShin"}, {"foot_r", "rFoot"}, {NULL, NULL}},
};

/* The lowest joint of frame 0, in file units: the performer's floor (as the
** lowest joint, a toe, stands over it). */
static float first_frame_floor(const adapt_bvh *b) {
  adapt_xform local[ADAPT_BVH_MAX_JOINTS];
  adapt_vec3 pos[ADAPT_BVH_MAX_JOINTS];
  adapt_quat rot[ADAPT_BVH_MAX_JOINTS];
  adapt_bvh_sample(b, 0.0f, false, local);
  float low = INFINITY;
  for (int j = 0; j < b->joint_count; j++) {
    int p = b->parent[j];
    rot[j] = p < 0 ? local[j].r : adapt_q_mul(rot[p], local[j].r);
    pos[j] = p < 0 ? local[j].t : adapt_v3_add(pos[p], adapt_q_rotate(rot[p], local[j].t));
    low = fminf(low, pos[j].y);
  }
  return low;
}

static void retarget(const struct recording *r, const adapt_skeleton *s, float t, adapt_xform *pose);

static bool rec_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  recording *r = state;
  const adapt_skeleton *sk = s->skeleton;
  const cJSON *file = cJSON_GetObjectItemCaseSensitive(s->params, "file");
  if (!cJSON_IsString(file)) { adapt_error_set(err, ADAPT_ERR_INVALID, "recording '%s': params.file must name a BVH file", s->node); return false; }
  r->bvh = adapt_bvh_load(file->valuestring, err);
  if (!r->bvh) return false;
  const cJSON *v;
  r->loop = !((v = cJSON_GetObjectItemCaseSensitive(s->params, "loop")) && cJSON_IsFalse(v));
  r->in_place = !((v = cJSON_GetObjectItemCaseSensitive(s->params, "in_place")) && cJSON_IsFalse(v));
  r->speed = (v = cJSON_GetObjectItemCaseSensitive(s->params, "speed")) && cJSON_IsNumber(v) ? (float)v->valuedouble : 1.0f;
  if (!(fabsf(r->speed) <= 100)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "recording '%s': params.speed must be a number between -100 and 100", s->node);
    adapt_bvh_destroy(r->bvh);
    return false;
  }
  int map[ADAPT_MAX_JOINTS];
  for (int j = 0; j < sk->joint_count; j++) map[j] = -1;
  const cJSON *mapping = cJSON_GetObjectItemCaseSensitive(s->params, "mapping");
  int mapped = 0;
  if (cJSON_IsObject(mapping)) {
    const cJSON *e;
    cJSON_ArrayForEach(e, mapping) {
      int j = adapt_skeleton_find(sk, e->string), b = cJSON_IsString(e) ? adapt_bvh_find(r->bvh, e->valuestring) : -1;
      if (j < 0 || b < 0) {
        adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "recording '%s': mapping %s = %s names no %s joint", s->node, e->string,
                        cJSON_IsString(e) ? e->valuestring : "?", j < 0 ? "target" : "recorded");
        adapt_bvh_destroy(r->bvh);
        return false;
      }
      map[j] = b;
      mapped++;
    }
  } else { /* the convention whose names match best */
    int best = -1, best_hits = 0;
    for (int c = 0; c < 3; c++) {
      int hits = 0;
      for (int k = 0; conventions[c][k][0]; k++) hits += adapt_bvh_find(r->bvh, conventions[c][k][1]) >= 0 && adapt_skeleton_find(sk, conventions[c][k][0]) >= 0;
      if (hits > best_hits) { best_hits = hits; best = c; }
    }
    for (int k = 0; best >= 0 && conventions[best][k][0]; k++) {
      int j = adapt_skeleton_find(sk, conventions[best][k][0]), b = adapt_bvh_find(r->bvh, conventions[best][k][1]);
      if (j >= 0 && b >= 0) { map[j] = b; mapped++; }
    }
  }
  if (mapped == 0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "recording '%s': no joint of %s matches the skeleton; give params.mapping", s->node, file->valuestring);
    adapt_bvh_destroy(r->bvh);
    return false;
  }
  /* the performer as a skeleton (rest: its offsets, no turns), retargeted
     onto ours by the one module every retargeting uses */
  int parents[ADAPT_BVH_MAX_JOINTS];
  const char *names[ADAPT_BVH_MAX_JOINTS];
  adapt_xform rest[ADAPT_BVH_MAX_JOINTS];
  for (int b = 0; b < r->bvh->joint_count; b++) {
    parents[b] = r->bvh->parent[b];
    names[b] = r->bvh->names[b];
    rest[b] = (adapt_xform){r->bvh->offset[b], adapt_q_identity()};
  }
  adapt_skeleton_desc pd = {r->bvh->joint_count, parents, names, rest, NULL, NULL, NULL, 0};
  r->performer = adapt_skeleton_make(&pd, err);
  r->retarget = r->performer ? malloc(sizeof *r->retarget) : NULL;
  if (!r->retarget || !adapt_retarget_make_mapped(r->retarget, r->performer, sk, map, err)) {
    if (r->performer && !r->retarget) adapt_error_set(err, ADAPT_ERR_NOMEM, "recording '%s': out of memory", s->node);
    free(r->retarget);
    adapt_skeleton_destroy(r->performer);
    adapt_bvh_destroy(r->bvh);
    return false;
  }
  adapt_xform model[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {sk, sk->rest, model, NULL};
  adapt_l2m_run(&l2m);
  float target_low = INFINITY;
  for (int j = 0; j < sk->joint_count; j++) target_low = fminf(target_low, model[j].t.y);
  int hips = r->retarget->target_hips;
  r->ground_y = first_frame_floor(r->bvh);
  /* the first frame on our skeleton: its lowest joint goes where ours is at rest */
  adapt_xform first[ADAPT_MAX_JOINTS], first_model[ADAPT_MAX_JOINTS];
  r->height_fix = 0;
  retarget(r, sk, 0.0f, first);
  adapt_l2m_job l2m0 = {sk, first, first_model, NULL};
  adapt_l2m_run(&l2m0);
  /* how far the feet (joints tagged foot.l/r) sink below (or float over)
     their height at rest; without foot tags, the lowest joint over ours */
  float sink = INFINITY, low0 = INFINITY;
  for (int j = 0; j < sk->joint_count; j++) {
    low0 = fminf(low0, first_model[j].t.y);
    if (sk->parts[j] == ADAPT_PART_FOOT_L || sk->parts[j] == ADAPT_PART_FOOT_R) sink = fminf(sink, first_model[j].t.y - model[j].t.y);
  }
  if (!isfinite(sink)) sink = low0 - target_low;
  r->height_fix = hips >= 0 ? -sink : 0;
  return true;
}

static void rec_destroy(void *state) {
  recording *r = state;
  adapt_bvh_destroy(r->bvh);
  free(r->retarget);
  adapt_skeleton_destroy(r->performer);
}

/* The retargeted local pose at time t (seconds into the recording). */
static void retarget(const recording *r, const adapt_skeleton *s, float t, adapt_xform *pose) {
  adapt_xform blocal[ADAPT_BVH_MAX_JOINTS], bmodel[ADAPT_BVH_MAX_JOINTS];
  adapt_bvh_sample(r->bvh, t, r->loop, blocal);
  adapt_l2m_job job = {r->performer, blocal, bmodel, NULL};
  adapt_l2m_run(&job);
  adapt_retarget_pose(r->retarget, bmodel, pose);
  int hips = r->retarget->target_hips, root = r->bvh->parent[0] < 0 ? 0 : -1;
  for (int j = 0; r->in_place && j < s->joint_count; j++) /* the travel dropped */
    if (j == hips || (j == 0 && s->parents[0] < 0)) { pose[j].t.x = s->rest[j].t.x; pose[j].t.z = s->rest[j].t.z; }
  /* height: above the recording's floor, scaled, less what our first
     frame's lowest joint would sink or float (our feet are not its) */
  if (hips >= 0 && root >= 0 && s->parents[hips] < 0) pose[hips].t.y = (blocal[r->retarget->source_hips].t.y - r->ground_y) * r->retarget->scale + r->height_fix;
}

static void rec_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  recording *r = state;
  r->time += ctx->dt * r->speed;
  retarget(r, ctx->skeleton, r->time, ctx->scratch);
  for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = ctx->scratch[ctx->shadow->joints[k]];
}

const adapt_choreo_type adapt_recording_type = {
  "recording", ADAPT_GENERATOR, sizeof(recording), NULL, NULL, NULL, rec_init, rec_destroy, NULL, rec_update, NULL, NULL, false };
