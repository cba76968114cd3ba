/*
** adapt_gaze.c -- the "gaze" node type; its contract is in adapt_gaze.h.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "anim/choreographers/adapt_gaze.h"

#define DEG (ADAPT_PI / 180.0f)

typedef struct segment {
  int count, joints[16];
  float threshold, multiplier, max_difference, max_bend, responsiveness; /* radians, per second */
  float yaw, pitch;                                                      /* current */
  float ease_dt, ease;                                                   /* 1 - exp(-dt responsiveness), for that dt */
} segment;

typedef struct gaze {
  segment seg[2];
  float spine_share;                /* influence: 1 the whole spine, 0.2 the shoulders, 0 the head alone */
  bool has_target, is_character, letting_go;
  adapt_vec3 point;
  uint32_t character;
  char weight[ADAPT_NAME_MAX];
  int path_count;                   /* the shadow and its ancestors, parents first: */
  uint8_t path[ADAPT_MAX_JOINTS];   /* the only joints whose model space the solve needs */
  adapt_xform root;                 /* the skeleton root's model transform */
  adapt_quat rest_parent[2];        /* each segment's parent's rest rotation in model space, */
  adapt_quat rest_head;             /* and the head's: a joint's turn is its model rotation against these */
} gaze;

_Static_assert(ADAPT_MAX_JOINTS <= 256, "gaze paths store joints in bytes");

static const char *const gaze_commands[] = {"set_target", "set", "influence", NULL};

static void read_segment(const cJSON *p, segment *s) {
  const char *keys[5] = {"threshold", "multiplier", "max_difference", "max_bend", "responsiveness"};
  float *vals[5] = {&s->threshold, &s->multiplier, &s->max_difference, &s->max_bend, &s->responsiveness};
  for (int k = 0; k < 5; k++) {
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(p, keys[k]);
    if (cJSON_IsNumber(v)) *vals[k] = (float)v->valuedouble * (k == 1 || k == 4 ? 1.0f : DEG);
  }
}

static bool gaze_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  gaze *g = state;
  segment def[2] = {{0, {0}, 30 * DEG, 0.75f, 35 * DEG, 90 * DEG, 3.5f, 0, 0, 0, 0}, {0, {0}, 10 * DEG, 1.0f, 90 * DEG, 55 * DEG, 10.0f, 0, 0, 0, 0}};
  g->seg[0] = def[0];
  g->seg[1] = def[1];
  g->spine_share = 1;
  for (int k = 0; k < s->shadow->covered_count; k++) {
    int j = s->shadow->joints[k];
    int which = s->skeleton->parts[j] == ADAPT_PART_SPINE ? 0 : s->skeleton->parts[j] == ADAPT_PART_HEAD ? 1 : -1;
    if (which >= 0 && g->seg[which].count < 16) g->seg[which].joints[g->seg[which].count++] = j;
  }
  if (g->seg[1].count == 0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "gaze '%s': the shadow has no joint tagged head", s->node);
    return false;
  }
  read_segment(cJSON_GetObjectItemCaseSensitive(s->params, "spine"), &g->seg[0]);
  read_segment(cJSON_GetObjectItemCaseSensitive(s->params, "head"), &g->seg[1]);
  const cJSON *w = cJSON_GetObjectItemCaseSensitive(s->params, "weight");
  snprintf(g->weight, sizeof g->weight, "%s", cJSON_IsString(w) ? w->valuestring : "gaze");
  bool needed[ADAPT_MAX_JOINTS] = {false};
  for (int k = 0; k < s->shadow->covered_count; k++)
    for (int j = s->shadow->joints[k]; j >= 0 && !needed[j]; j = s->skeleton->parents[j]) needed[j] = true;
  for (int j = 0; j < s->skeleton->joint_count; j++)
    if (needed[j]) g->path[g->path_count++] = (uint8_t)j;
  g->root = adapt_l2m_root(s->skeleton);
  { /* rest rotations in model space (a rig's rest locals need not be identities) */
    adapt_xform local[ADAPT_MAX_JOINTS], model[ADAPT_MAX_JOINTS];
    adapt_pose_rest(s->skeleton, local);
    adapt_l2m_job job = {s->skeleton, local, model, NULL};
    adapt_l2m_run(&job);
    for (int si = 0; si < 2; si++) {
      int parent = g->seg[si].count ? s->skeleton->parents[g->seg[si].joints[0]] : -1;
      g->rest_parent[si] = parent >= 0 ? model[parent].r : adapt_q_identity();
    }
    g->rest_head = model[g->seg[1].joints[g->seg[1].count - 1]].r;
  }
  return true;
}

/* set(segment, parameter, value): "spine" or "head"; a parameter of
   read_segment's, in degrees (multiplier: a factor, responsiveness: per second) */
static bool gaze_set(gaze *g, const adapt_message *m, adapt_error *err) {
  static const char *const keys[5] = {"threshold", "multiplier", "max_difference", "max_bend", "responsiveness"};
  if (m->argc != 3 || m->argv[0].type != ADAPT_VALUE_STRING || m->argv[1].type != ADAPT_VALUE_STRING || m->argv[2].type != ADAPT_VALUE_NUMBER ||
      !isfinite(m->argv[2].as.number)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "set: give the segment (\"spine\" or \"head\"), the parameter and a number");
    return false;
  }
  const char *which = m->argv[0].as.string, *key = m->argv[1].as.string;
  segment *seg = !strcmp(which, "spine") ? &g->seg[0] : !strcmp(which, "head") ? &g->seg[1] : NULL;
  if (!seg) { adapt_error_set(err, ADAPT_ERR_INVALID, "set: no gaze segment '%s' (spine, head)", which); return false; }
  float *vals[5] = {&seg->threshold, &seg->multiplier, &seg->max_difference, &seg->max_bend, &seg->responsiveness};
  for (int k = 0; k < 5; k++)
    if (!strcmp(key, keys[k])) {
      if (m->argv[2].as.number < 0) { adapt_error_set(err, ADAPT_ERR_INVALID, "set: %s must not be negative", key); return false; }
      *vals[k] = (float)m->argv[2].as.number * (k == 1 || k == 4 ? 1.0f : DEG);
      return true;
    }
  adapt_error_set(err, ADAPT_ERR_INVALID, "set: no gaze parameter '%s' (threshold, multiplier, max_difference, max_bend, responsiveness)", key);
  return false;
}

static bool gaze_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  gaze *g = state;
  if (!strcmp(m->command, "set")) return gaze_set(g, m, err);
  if (!strcmp(m->command, "influence")) {
    const char *level;
    if (!adapt_message_string(m, 0, &level, err)) return false;
    static const char *const NAMES[] = {"eyes", "neck", "head", "shoulder", "waist", "whole"};
    static const float SHARE[] = {0, 0, 0, 0.2f, 1, 1};
    for (int i = 0; i < 6; i++)
      if (!strcasecmp(level, NAMES[i])) { g->spine_share = SHARE[i]; return true; }
    adapt_error_set(err, ADAPT_ERR_INVALID, "influence: no level '%s' (eyes, neck, head, shoulder, waist, whole)", level);
    return false;
  }
  if (m->argc == 0 || m->argv[0].type == ADAPT_VALUE_NIL) {
    g->letting_go = true;
    adapt_choreo_set_weight(ctx, g->weight, 0, 2.0f);
    return true;
  }
  if (m->argv[0].type == ADAPT_VALUE_VEC3) { g->point = m->argv[0].as.vec3; g->is_character = false; }
  else if (m->argv[0].type == ADAPT_VALUE_CHARACTER) { g->character = m->argv[0].as.character; g->is_character = true; }
  else { adapt_error_set(err, ADAPT_ERR_INVALID, "set_target: give a point {x, y, z}, a character, or nothing"); return false; }
  g->has_target = true;
  g->letting_go = false;
  adapt_choreo_set_weight(ctx, g->weight, 1, 2.0f);
  return true;
}

static float signed_angle(adapt_vec3 from, adapt_vec3 to, adapt_vec3 axis) {
  return adapt_atan2_fast(adapt_v3_dot(adapt_v3_cross(from, to), axis), adapt_v3_dot(from, to));
}

/* Model space along the path, refreshed lazily: entries before valid are
   current. ensure() brings them up to joint j; touched() marks j's subtree
   stale after its local rotation changed (j itself is updated). */
typedef struct path_state {
  const gaze *g;
  const adapt_skeleton *s;
  const adapt_xform *pose;
  adapt_xform *model, root;
  int valid;
} path_state;

static void ensure(path_state *p, int j) {
  while (p->valid < p->g->path_count && p->g->path[p->valid] <= j) {
    int k = p->g->path[p->valid++], parent = p->s->parents[k];
    p->model[k] = adapt_xform_mul(parent < 0 ? p->root : p->model[parent], p->pose[k]);
  }
}

static void touched(path_state *p, int j) {
  int i = p->valid - 1;
  while (i > 0 && p->g->path[i] > j) i--;
  p->valid = i + 1; /* everything after j is recomputed on demand */
  int parent = p->s->parents[j]; /* j's position stands: only its rotation changed */
  p->model[j].r = adapt_q_mul(parent < 0 ? p->root.r : p->model[parent].r, p->pose[j].r);
}

static void gaze_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  gaze *g = state;
  const adapt_skeleton *s = ctx->skeleton;
  adapt_xform *pose = ctx->scratch; /* the input on the path, then our changes */
  adapt_xform model[ADAPT_MAX_JOINTS];
  for (int k = 0; k < g->path_count; k++) pose[g->path[k]] = in[g->path[k]];
  path_state ps = {g, s, pose, model, g->root, 0};
  adapt_vec3 target = g->point;
  if (g->has_target && g->is_character && ctx->character_point && !ctx->character_point(ctx->ground_ud, g->character, NULL, &target))
    g->has_target = false;
  /* the target in model space: from the root, turned back by the heading */
  float sh = sinf(ctx->heading), ch = cosf(ctx->heading);
  adapt_vec3 rel = adapt_v3_sub(target, ctx->root_position);
  adapt_vec3 t = adapt_v3(ch * rel.x - sh * rel.z, rel.y, sh * rel.x + ch * rel.z);
  const adapt_vec3 up = adapt_v3(0, 1, 0); /* yaw about the vertical, pitch about each joint's right */
  const bool running = adapt_choreo_flag(ctx, "is_running") > 0.5f;
  for (int si = 0; si < 2; si++) {
    segment *sg = &g->seg[si];
    if (sg->count == 0) continue;
    float goal_yaw = 0, goal_pitch = 0;
    int top = sg->joints[0], last = sg->joints[sg->count - 1];
    int parent = s->parents[top];
    if (g->has_target && !g->letting_go) {
      ensure(&ps, last);
      adapt_vec3 from = model[last].t;
      adapt_vec3 dir = adapt_v3_normalize(adapt_v3_sub(t, from));
      /* the segment's forward: the character's forward turned by what the
         animation already turned the segment's parent */
      adapt_vec3 fwd = adapt_v3(0, 0, 1);
      if (parent >= 0) {
        adapt_vec3 f2 = adapt_q_axis_z(adapt_q_mul(model[parent].r, adapt_q_conj(g->rest_parent[si])));
        f2.y = 0;
        if (adapt_v3_length(f2) > 0.1f) fwd = adapt_v3_normalize(f2);
      }
      adapt_vec3 flat = adapt_v3(dir.x, 0, dir.z);
      float flat_len = adapt_v3_length(flat);
      float yaw = flat_len > 1e-4f ? signed_angle(fwd, adapt_v3_scale(flat, 1.0f / flat_len), up) : 0;
      float pitch = adapt_atan2_fast(dir.y, flat_len);
      float bend = sg->max_bend * (si == 0 && running ? 1.0f / 3.0f : 1.0f) * (si == 0 ? g->spine_share : 1.0f);
      float angles[2] = {yaw, pitch}, goals[2];
      for (int a = 0; a < 2; a++) {
        float full = fabsf(angles[a]), sign = angles[a] < 0 ? -1.0f : 1.0f;
        float v = full > sg->threshold ? (full - sg->threshold) * sg->multiplier : 0.0f;
        if (v < full - sg->max_difference) v = full - sg->max_difference; /* never lag more than max_difference behind */
        if (v > bend) v = bend;
        if (v > full) v = full;
        goals[a] = sign * v;
      }
      goal_yaw = goals[0];
      goal_pitch = -goals[1]; /* a positive pitch about +X tips the head down */
    }
    if (sg->ease_dt != ctx->dt * sg->responsiveness) { sg->ease_dt = ctx->dt * sg->responsiveness; sg->ease = 1.0f - expf(-sg->ease_dt); }
    float k = sg->ease;
    sg->yaw += (goal_yaw - sg->yaw) * k;
    sg->pitch += (goal_pitch - sg->pitch) * k;
    /* spread over the segment's joints, each about axes in its parent's frame:
       the same two small rotations for every joint of the segment */
    float half_yaw = 0.5f * sg->yaw / (float)sg->count, half_pitch = 0.5f * sg->pitch / (float)sg->count;
    float sy = sinf(half_yaw), cy = cosf(half_yaw), sp = sinf(half_pitch), cp = cosf(half_pitch);
    for (int q = 0; q < sg->count; q++) {
      int j = sg->joints[q];
      ensure(&ps, j);
      adapt_quat inv = s->parents[j] >= 0 ? adapt_q_conj(model[s->parents[j]].r) : adapt_q_conj(ps.root.r);
      /* the vertical and the joint's right (its own +X), both in its parent's frame */
      adapt_vec3 yaw_axis = adapt_q_axis_y(inv), right = adapt_q_axis_x(pose[j].r);
      adapt_quat yaw_q = adapt_q(yaw_axis.x * sy, yaw_axis.y * sy, yaw_axis.z * sy, cy);
      adapt_quat pitch_q = adapt_q(right.x * sp, right.y * sp, right.z * sp, cp);
      pose[j].r = adapt_q_normalize(adapt_q_mul(yaw_q, adapt_q_mul(pitch_q, pose[j].r)));
      touched(&ps, j);
    }
  }
  if (g->has_target) { /* how far the head's forward is from the target */
    int head = g->seg[1].joints[g->seg[1].count - 1];
    ensure(&ps, head);
    adapt_vec3 f = adapt_q_axis_z(adapt_q_mul(model[head].r, adapt_q_conj(g->rest_head)));
    adapt_vec3 d = adapt_v3_normalize(adapt_v3_sub(t, model[head].t));
    float error = acosf(fmaxf(-1, fminf(1, adapt_v3_dot(adapt_v3_normalize(f), d))));
    adapt_choreo_set_flag(ctx, "gaze_error", error);
  }
  if (g->letting_go && fabsf(g->seg[0].yaw) + fabsf(g->seg[1].yaw) + fabsf(g->seg[0].pitch) + fabsf(g->seg[1].pitch) < 1e-3f) {
    g->has_target = false;
    g->letting_go = false;
  }
  for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = pose[ctx->shadow->joints[k]];
}

static bool gaze_busy(const void *state) { const gaze *g = state; return g->has_target; }

const adapt_choreo_type adapt_gaze_type = {
  "gaze", ADAPT_TRANSFORMER, sizeof(gaze), gaze_commands, NULL, NULL, gaze_init, NULL, gaze_message, gaze_update, NULL, gaze_busy, false };
