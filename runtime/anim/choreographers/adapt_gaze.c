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
  uint8_t slots[16];                /* the joints' places in the path */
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
  int16_t up[ADAPT_MAX_JOINTS];     /* each path joint's parent's place in the path, -1 the root */
  int8_t seg_of[ADAPT_MAX_JOINTS];  /* which segment a path joint belongs to, -1 none */
  uint8_t cover[ADAPT_MAX_JOINTS];  /* each covered joint's place in the path */
  adapt_xform root;                 /* the skeleton root's model transform */
  adapt_quat rest_parent[2];        /* each segment's parent's rest rotation in model space, */
  adapt_quat rest_head;             /* and the head's: a joint's turn is its model rotation against these */
  adapt_flag_handle running, error;/* is_running, gaze_error */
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
  segment def[2] = {{.threshold = 30 * DEG, .multiplier = 0.75f, .max_difference = 35 * DEG, .max_bend = 90 * DEG, .responsiveness = 3.5f},
                    {.threshold = 10 * DEG, .multiplier = 1.0f, .max_difference = 90 * DEG, .max_bend = 55 * DEG, .responsiveness = 10.0f}};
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
  int place[ADAPT_MAX_JOINTS];
  for (int j = 0; j < s->skeleton->joint_count; j++)
    if (needed[j]) {
      int parent = s->skeleton->parents[j];
      place[j] = g->path_count;
      g->up[g->path_count] = (int16_t)(parent >= 0 ? place[parent] : -1); /* parents come first */
      g->seg_of[g->path_count] = -1;
      g->path[g->path_count++] = (uint8_t)j;
    }
  for (int si = 0; si < 2; si++)
    for (int q = 0; q < g->seg[si].count; q++) {
      g->seg[si].slots[q] = (uint8_t)place[g->seg[si].joints[q]];
      g->seg_of[place[g->seg[si].joints[q]]] = (int8_t)si;
    }
  for (int k = 0; k < s->shadow->covered_count; k++) g->cover[k] = (uint8_t)place[s->shadow->joints[k]];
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
  if (!g->has_target || g->letting_go) adapt_choreo_set_weight(ctx, g->weight, 1, 2.0f); /* raised when a target is taken */
  g->has_target = true;
  g->letting_go = false;
  return true;
}

static float signed_angle(adapt_vec3 from, adapt_vec3 to, adapt_vec3 axis) {
  return adapt_atan2_fast(adapt_v3_dot(adapt_v3_cross(from, to), axis), adapt_v3_dot(from, to));
}

/* The solve's working set, by place in the path, in four lanes: each
   joint's local rotation and offset (the input, then the segments' turns)
   and its model rotation and position, current for the places up to done;
   place -1 of mr and mt is the skeleton root's model transform, the top
   joints' parent. h and d are the walk's, while a segment turns. */
typedef struct path_pose {
  adapt_f4 *mr, *mt; /* mr_ and mt_ from their second entry */
  adapt_f4 lr[ADAPT_MAX_JOINTS], lt[ADAPT_MAX_JOINTS], h[ADAPT_MAX_JOINTS];
  uint8_t d[ADAPT_MAX_JOINTS];
  int done;
  adapt_f4 mr_[ADAPT_MAX_JOINTS + 1], mt_[ADAPT_MAX_JOINTS + 1];
} path_pose;

/* A segment's turn, the same for each of its joints: the yaw about the
   vertical (half-angle sine and cosine), the pitch about the joint's own
   right (as a quaternion about +X), and the yaw's powers: yaw[d] turns
   about the vertical by d joints' yaw. */
typedef struct turn {
  int seg;
  float sy, cy;
  adapt_f4 pitch, yaw[17];
} turn;

/* Model space for the places from..to (everything before from current),
   turning the joints of segment t->seg (t NULL: none) on the way.

   A turned joint's new local is Y l X: X its pitch about its own +X, Y its
   yaw about the vertical seen from its (turned) parent's frame. Its model
   rotation N = P Y l X = R P l X, R the yaw about the model's vertical, so
   down a segment N = R^d H, where H = H(parent) l X (l alone for a joint not
   turned) and d counts the turned joints from the segment's top to this one;
   Y's axis, the vertical in the parent's frame, is conj(H(parent)) up, as R
   keeps the vertical. The segment is composed in one product per joint
   (H), with no joint waiting on its parent's turn. */
static void walk(const gaze *g, path_pose *p, int from, int to, const turn *t) {
  const adapt_f4 vertical = {0, 1, 0, 0};
  for (int i = from; i <= to; i++) {
    int up = g->up[i];
    adapt_f4 pr = p->mr[up], pt = p->mt[up];
    if (t) {
      adapt_f4 hp = up >= from ? p->h[up] : pr; /* above the walk: turned by nobody */
      int d = up >= from ? p->d[up] : 0;
      adapt_f4 l = p->lr[i];
      if (g->seg_of[i] == t->seg) {
        l = adapt_f4_qmul(l, t->pitch);
        adapt_f4 y = adapt_f4_rotate(adapt_f4_conj(hp), vertical) * t->sy;
        y[3] = t->cy;
        p->lr[i] = adapt_f4_qmul(y, l);
        d++;
      }
      adapt_f4 h = adapt_f4_qmul(hp, l);
      p->h[i] = h;
      p->d[i] = (uint8_t)d;
      p->mr[i] = adapt_f4_qmul(t->yaw[d], h);
    } else {
      p->mr[i] = adapt_f4_qmul(pr, p->lr[i]);
    }
    if (up < from && i <= p->done) continue; /* below a joint that did not move: the position stands */
    p->mt[i] = pt + adapt_f4_rotate(pr, p->lt[i]);
  }
  if (to > p->done) p->done = to;
}

/* model space current through place k */
static void through(const gaze *g, path_pose *p, int k) {
  if (p->done < k) walk(g, p, p->done + 1, k, NULL);
}

static void gaze_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  gaze *g = state;
  path_pose p;
  p.mr = p.mr_ + 1, p.mt = p.mt_ + 1;
  p.mr[-1] = adapt_f4_quat(g->root.r);
  p.mt[-1] = adapt_f4_vec3(g->root.t);
  for (int i = 0; i < g->path_count; i++) {
    p.lr[i] = adapt_f4_quat(in[g->path[i]].r);
    p.lt[i] = adapt_f4_vec3(in[g->path[i]].t);
  }
  p.done = -1;
  adapt_vec3 target = g->point;
  if (g->has_target && g->is_character && ctx->character_point && !ctx->character_point(ctx->ground_ud, g->character, NULL, &target))
    g->has_target = false;
  /* the target in model space: from the root, turned back by the heading */
  float sh = sinf(ctx->heading), ch = cosf(ctx->heading);
  adapt_vec3 rel = adapt_v3_sub(target, ctx->root_position);
  adapt_vec3 t = adapt_v3(ch * rel.x - sh * rel.z, rel.y, sh * rel.x + ch * rel.z);
  const adapt_vec3 up = adapt_v3(0, 1, 0); /* yaw about the vertical, pitch about each joint's right */
  const bool running = adapt_choreo_flag_by(ctx, &g->running, "is_running") > 0.5f;
  for (int si = 0; si < 2; si++) {
    segment *sg = &g->seg[si];
    if (sg->count == 0) continue;
    float goal_yaw = 0, goal_pitch = 0;
    int first = sg->slots[0], last = sg->slots[sg->count - 1], parent = g->up[first];
    if (g->has_target && !g->letting_go) {
      through(g, &p, last);
      /* the angles are ratios: nothing here needs normalising */
      adapt_vec3 dir = adapt_v3_sub(t, adapt_f4_as_vec3(p.mt[last]));
      /* the segment's forward: the character's forward turned by what the
         animation already turned the segment's parent */
      adapt_vec3 fwd = adapt_v3(0, 0, 1);
      if (parent >= 0) {
        adapt_vec3 f2 = adapt_q_axis_z(adapt_q_mul(adapt_f4_as_quat(p.mr[parent]), adapt_q_conj(g->rest_parent[si])));
        f2.y = 0;
        if (adapt_v3_dot(f2, f2) > 0.01f) fwd = f2; /* longer than 0.1: not looking straight up or down */
      }
      adapt_vec3 flat = adapt_v3(dir.x, 0, dir.z);
      float flat2 = adapt_v3_dot(flat, flat), flat_len = sqrtf(flat2);
      float yaw = flat2 > 1e-8f * adapt_v3_dot(dir, dir) ? signed_angle(fwd, flat, up) : 0;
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
    if (sg->yaw == 0 && sg->pitch == 0) continue; /* nothing to turn */
    /* spread evenly over the segment's joints */
    float half_yaw = 0.5f * sg->yaw / (float)sg->count, half_pitch = 0.5f * sg->pitch / (float)sg->count;
    turn tn; /* (not an initialiser: the powers past count stay unwritten) */
    tn.seg = si, tn.sy = sinf(half_yaw), tn.cy = cosf(half_yaw);
    tn.pitch = (adapt_f4){sinf(half_pitch), 0, 0, cosf(half_pitch)};
    tn.yaw[0] = (adapt_f4){0, 0, 0, 1};
    for (int d = 1; d <= sg->count; d++) /* R^d = R^(d-1) R */
      tn.yaw[d] = (adapt_f4){0, tn.yaw[d - 1][1] * tn.cy + tn.yaw[d - 1][3] * tn.sy, 0, tn.yaw[d - 1][3] * tn.cy - tn.yaw[d - 1][1] * tn.sy};
    through(g, &p, first - 1);
    walk(g, &p, first, g->path_count - 1, &tn);
  }
  if (g->has_target) { /* how far the head's forward is from the target */
    int head = g->seg[1].slots[g->seg[1].count - 1];
    through(g, &p, head);
    adapt_vec3 f = adapt_q_axis_z(adapt_q_mul(adapt_f4_as_quat(p.mr[head]), adapt_q_conj(g->rest_head)));
    adapt_vec3 d = adapt_v3_sub(t, adapt_f4_as_vec3(p.mt[head])); /* the angle from f to d, a ratio: d need not be unit */
    float error = adapt_atan2_fast(adapt_v3_length(adapt_v3_cross(f, d)), adapt_v3_dot(f, d));
    adapt_choreo_set_flag_by(ctx, &g->error, "gaze_error", error);
  }
  if (g->letting_go && fabsf(g->seg[0].yaw) + fabsf(g->seg[1].yaw) + fabsf(g->seg[0].pitch) + fabsf(g->seg[1].pitch) < 1e-3f) {
    g->has_target = false;
    g->letting_go = false;
  }
  for (int k = 0; k < ctx->shadow->covered_count; k++) {
    out[k].r = adapt_f4_as_quat(p.lr[g->cover[k]]);
    out[k].t = adapt_f4_as_vec3(p.lt[g->cover[k]]);
  }
}

static bool gaze_busy(const void *state) { const gaze *g = state; return g->has_target; }

const adapt_choreo_type adapt_gaze_type = {
  "gaze", ADAPT_TRANSFORMER, sizeof(gaze), gaze_commands, NULL, NULL, gaze_init, NULL, gaze_message, gaze_update, NULL, gaze_busy, false };
