/*
** adapt_locomotion.c -- the "locomotion" node type; its contract is in adapt_locomotion.h.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/adapt_blend.h"
#include "core/adapt_footstep.h"
#include "core/adapt_ik.h"
#include "anim/choreographers/adapt_locomotion.h"

#define LOCO_MAX_CLIPS 16
#define LOCO_MAX_STEPS 128 /* footprints queued at once */
#define HOLD_TIME 0.4f     /* seconds the feet stay on the last footprints while the walk fades to standing */

/* The footstep mode (see the header): contacts c[0], c[1] are where the
** feet stood when it began (c[1] the support of the first step), then the
** footprints; step j (j >= 2) swings c[j].foot from c[j - 2] to c[j] while
** c[j - 1] holds. The root's keys are the midpoints of consecutive contacts
** (key[1]: where the root stood), passed through on a Catmull-Rom curve
** that starts and ends at rest. */
typedef struct footsteps {
  bool active, rig;            /* following; the skeleton has legs it knows */
  bool begun, flagged;         /* footsteps_begin said where the feet stand; the flag footsteps is 1 */
  int count, step;             /* contacts in c[]; the one being stepped onto */
  float u;                     /* 0..1 through that step */
  float phase0, span, lift_off;/* its gait phase at the start, the phase it spans, where its swing foot lifts (0..1) */
  float drop;                  /* smoothed pelvis drop for a leg that cannot reach */
  float hold;                  /* seconds left standing on the last footprints */
  adapt_footprint c[LOCO_MAX_STEPS + 2];
  float kx[LOCO_MAX_STEPS + 2], kz[LOCO_MAX_STEPS + 2], kh[LOCO_MAX_STEPS + 2]; /* root keys (heading unwrapped) */
  float time[LOCO_MAX_STEPS + 2];  /* step j's duration */
  int foot[2], knee[2], hip[2];
  float leg[2], standing[2];   /* hip to ankle; the ankle's height at rest */
  adapt_vec3 forward[2];       /* each foot's forward, in its own frame (its rest pointing) */
} footsteps;

typedef struct locomotion {
  int count;
  int clip[LOCO_MAX_CLIPS];
  float vx[LOCO_MAX_CLIPS], vz[LOCO_MAX_CLIPS]; /* clip velocity, character frame */
  float speed[LOCO_MAX_CLIPS], angle[LOCO_MAX_CLIPS]; /* the same in polar form (atan2 once, at init) */
  float weight[LOCO_MAX_CLIPS];
  int idle, turn_left, turn_right;             /* indices into clip[], -1 none */
  /* the gradient band's per-pair angle differences (band_prepare, once the
     clips are known), and its last query and answer (a repeated query, as
     when the velocity command has not changed, is answered from them) */
  float band_a[LOCO_MAX_CLIPS][LOCO_MAX_CLIPS], band_b[LOCO_MAX_CLIPS][LOCO_MAX_CLIPS]; /* a pair's h = 1 - a (qs - pis) - b dq; */
  uint8_t band_skip[LOCO_MAX_CLIPS][LOCO_MAX_CLIPS];                                      /* 1: the pair bounds nothing */
  float band_q[2], band_w[LOCO_MAX_CLIPS];
  bool band_cached;
  float phase, idle_time, last_heading, run_speed;
  bool started;
  /* play override */
  int forced;
  float forced_time, forced_speed;
  bool forced_loop, forced_done;
  char weight_name[ADAPT_NAME_MAX];            /* its own weight (params.weight, default "locomotion") */
  int slowest;                                 /* the slowest moving clip (the walk), -1 none */
  footsteps *steps;                            /* made by the first footsteps_begin (most never step) */
  adapt_flag_handle running;                   /* the flag is_running */
} locomotion;

static void band_prepare(locomotion *l);

static const char *const loco_commands[] = {"play", "stop", "auto", "set_speed", "give_way",
                                            "footsteps_begin", "footstep", "footsteps_stop", NULL};
static bool steps_init(locomotion *l, const adapt_skeleton *s);

static int add(locomotion *l, const adapt_model *m, int k) {
  if (l->count == LOCO_MAX_CLIPS || k < 0) return -1;
  for (int i = 0; i < l->count; i++) if (l->clip[i] == k) return i;
  const adapt_clip_analysis *a = &m->analysis[k];
  l->clip[l->count] = k;
  l->vx[l->count] = a->velocity.x; /* model space: the character's frame */
  l->vz[l->count] = a->velocity.z;
  l->speed[l->count] = sqrtf(a->velocity.x * a->velocity.x + a->velocity.z * a->velocity.z);
  l->angle[l->count] = atan2f(a->velocity.x, a->velocity.z);
  return l->count++;
}

static bool loco_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  locomotion *l = state;
  const adapt_model *m = s->model;
  l->idle = l->turn_left = l->turn_right = -1;
  l->forced = -1;
  l->slowest = -1;
  l->run_speed = 3.0f;
  adapt_param_name(s, "weight", "locomotion", l->weight_name);
  const cJSON *rs = cJSON_GetObjectItemCaseSensitive(s->params, "run_speed");
  if (cJSON_IsNumber(rs)) l->run_speed = (float)rs->valuedouble;
  if (!m || !m->analysis) return true;
  const cJSON *list = cJSON_GetObjectItemCaseSensitive(s->params, "clips");
  if (cJSON_IsArray(list)) {
    const cJSON *e;
    cJSON_ArrayForEach(e, list) {
      int k = cJSON_IsString(e) ? adapt_model_find_clip_index(m, e->valuestring) : -1;
      if (k < 0) {
        adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "locomotion '%s': no clip named '%s'", s->node, cJSON_IsString(e) ? e->valuestring : "?");
        return false;
      }
      int i = add(l, m, k);
      if (i >= 0 && m->analysis[k].speed < 0.05f && l->idle < 0) l->idle = i;
    }
  } else if (m->role[0] > 0 && m->role[0] <= m->clip_count) { /* a rig profile's roles: walk, run, idle */
    for (int r = 0; r < 3; r++) {
      int k = m->role[r] - 1;
      if (k < 0 || k >= m->clip_count) continue;
      int i = add(l, m, k);
      if (r == 2 && i >= 0) l->idle = i;
    }
  } else {
    for (int k = 0; k < m->clip_count; k++) {
      const char *n = m->clips[k]->name;
      if (strstr(n, "turn")) continue;
      if (m->analysis[k].speed >= 0.2f && m->analysis[k].has_contact[0] && m->analysis[k].has_contact[1]) add(l, m, k);
      else if (l->idle < 0 && (strstr(n, "idle") || strstr(n, "Idle"))) l->idle = add(l, m, k);
    }
  }
  for (int k = 0; k < m->clip_count; k++) {
    if (!strcmp(m->clips[k]->name, "turn_left")) l->turn_left = add(l, m, k);
    if (!strcmp(m->clips[k]->name, "turn_right")) l->turn_right = add(l, m, k);
  }
  band_prepare(l);
  l->slowest = -1;
  for (int i = 0; i < l->count; i++)
    if (i != l->idle && i != l->turn_left && i != l->turn_right && l->speed[i] > 0.05f && (l->slowest < 0 || l->speed[i] < l->speed[l->slowest]))
      l->slowest = i;
  return true;
}

static void loco_destroy(void *state) {
  locomotion *l = state;
  free(l->steps);
  l->steps = NULL;
}

/* What the gradient band needs of each clip pair, computed once. The pair's
** vector in polar band space is pij = ((pjs - pis) / mean, alpha dpj), dpj
** the angle from clip i to clip j wrapped to [-pi, pi] (an idle, zero-speed
** point takes its partner's direction), mean their mean speed; a query's
** h = 1 - piq . pij / |pij|^2 with piq = ((qs - pis) / mean, alpha dq), so
** all but the query's speed and angle is known ahead: h = 1 - a (qs - pis)
** - b dq. A pair with no mean speed or no length bounds nothing. */
static void band_prepare(locomotion *l) {
  const float alpha = 2.0f;
  for (int i = 0; i < l->count; i++)
    for (int j = 0; j < l->count; j++) {
      float pis = l->speed[i], pia = l->angle[i], pjs = l->speed[j], pja = l->angle[j];
      float ai = pis < 1e-3f ? pja : pia;
      float dpj = pjs < 1e-3f ? 0 : adapt_wrap_angle(pja - ai);
      float mean = 0.5f * (pis + pjs);
      float pij0 = mean >= 1e-4f ? (pjs - pis) / mean : 0, pij1 = alpha * dpj, len2 = pij0 * pij0 + pij1 * pij1;
      l->band_skip[i][j] = mean < 1e-4f || len2 < 1e-8f;
      l->band_a[i][j] = l->band_skip[i][j] ? 0 : pij0 / (mean * len2);
      l->band_b[i][j] = l->band_skip[i][j] ? 0 : alpha * pij1 / len2;
    }
  l->band_cached = false;
}

/* Polar gradient-band weights of query (qx, qz) over the moving clips. */
static void gradient_band(locomotion *l, float qx, float qz, float *w) {
  if (l->band_cached && qx == l->band_q[0] && qz == l->band_q[1]) {
    memcpy(w, l->band_w, sizeof(float) * (size_t)l->count);
    return;
  }
  float qs = sqrtf(qx * qx + qz * qz), qa = atan2f(qx, qz);
  /* the query's angle from each clip's (the same wrap the pairs would
     each call: from clip i's angle, or from clip j's when i is idle) */
  float dq_of[LOCO_MAX_CLIPS];
  for (int k = 0; k < l->count; k++) dq_of[k] = qs < 1e-3f ? 0 : adapt_wrap_angle(qa - l->angle[k]);
  float sum = 0;
  for (int i = 0; i < l->count; i++) {
    w[i] = 0;
    if (i == l->turn_left || i == l->turn_right) continue;
    float pis = l->speed[i];
    float h_min = 1.0f;
    for (int j = 0; j < l->count; j++) {
      if (j == i || j == l->turn_left || j == l->turn_right || l->band_skip[i][j]) continue;
      float dq = dq_of[pis < 1e-3f ? j : i]; /* the query's angle from pi (or from pj when pi is idle) */
      float h = 1.0f - l->band_a[i][j] * (qs - pis) - l->band_b[i][j] * dq;
      if (h < h_min) h_min = h;
    }
    w[i] = h_min > 0 ? h_min : 0;
    sum += w[i];
  }
  if (sum > 0) for (int i = 0; i < l->count; i++) w[i] /= sum;
  else if (l->idle >= 0) w[l->idle] = 1;
  l->band_q[0] = qx;
  l->band_q[1] = qz;
  memcpy(l->band_w, w, sizeof(float) * (size_t)l->count);
  l->band_cached = true;
}


/* ---- the footstep mode ------------------------------------------------------ */

static float smooth(float u) { u = u < 0 ? 0 : u > 1 ? 1 : u; return u * u * (3 - 2 * u); }

/* Makes l->steps: false when the rig has no legs it knows or no walk. */
static bool steps_init(locomotion *l, const adapt_skeleton *s) {
  if (l->steps) return l->steps->rig;
  footsteps *st = l->steps = calloc(1, sizeof *st);
  if (!st) return false;
  adapt_legs legs;
  st->rig = l->slowest >= 0 && adapt_legs_of(s, &legs);
  if (!st->rig) return false;
  adapt_xform rest[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {s, s->rest, rest, NULL};
  adapt_l2m_run(&l2m);
  for (int k = 0; k < 2; k++) {
    st->foot[k] = legs.foot[k];
    st->knee[k] = legs.knee[k];
    st->hip[k] = legs.hip[k];
    st->leg[k] = legs.length[k];
    st->standing[k] = legs.standing[k];
    st->forward[k] = adapt_q_rotate(adapt_q_conj(rest[st->foot[k]].r), adapt_v3(0, 0, 1));
  }
  return true;
}

/* The gait's own step: half the walk's cycle, and the length it covers. */
static void nominal_step(const locomotion *l, const adapt_model *m, float *time, float *length) {
  *time = 0.5f * m->analysis[l->clip[l->slowest]].cycle;
  if (!(*time > 0.1f)) *time = 0.5f;
  *length = l->speed[l->slowest] * *time;
}

/* Root keys, durations from contact `from` on (the keys before it stand). */
static void steps_keys(locomotion *l, const adapt_model *m, int from) {
  footsteps *st = l->steps;
  float t0, len0;
  nominal_step(l, m, &t0, &len0);
  for (int j = from < 2 ? 2 : from; j < st->count; j++) {
    const adapt_footprint *a = &st->c[j - 1], *b = &st->c[j];
    st->kx[j] = 0.5f * (a->x + b->x);
    st->kz[j] = 0.5f * (a->z + b->z);
    float mean = a->heading + 0.5f * adapt_wrap_angle(b->heading - a->heading);
    st->kh[j] = st->kh[j - 1] + adapt_wrap_angle(mean - st->kh[j - 1]);
    float L = hypotf(st->kx[j] - st->kx[j - 1], st->kz[j] - st->kz[j - 1]);
    float f = 0.65f + 0.35f * (len0 > 1e-3f ? L / len0 : 1.0f);
    st->time[j] = b->duration > 0 ? b->duration : t0 * (f < 0.7f ? 0.7f : f > 1.3f ? 1.3f : f);
  }
}

/* The root's key velocity at key j (x, z, heading): at rest at the first and last. */
static void key_velocity(const footsteps *st, int j, float v[3]) {
  v[0] = v[1] = v[2] = 0;
  if (j <= 1 || j >= st->count - 1) return;
  float T = st->time[j] + st->time[j + 1];
  v[0] = (st->kx[j + 1] - st->kx[j - 1]) / T;
  v[1] = (st->kz[j + 1] - st->kz[j - 1]) / T;
  v[2] = (st->kh[j + 1] - st->kh[j - 1]) / T;
}

/* Where the root is at u of step j: x, z, heading. */
static void root_at(const footsteps *st, int j, float u, float out[3]) {
  float v0[3], v1[3], T = st->time[j];
  key_velocity(st, j - 1, v0);
  key_velocity(st, j, v1);
  float u2 = u * u, u3 = u2 * u;
  float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  const float p0[3] = {st->kx[j - 1], st->kz[j - 1], st->kh[j - 1]}, p1[3] = {st->kx[j], st->kz[j], st->kh[j]};
  for (int i = 0; i < 3; i++) out[i] = h00 * p0[i] + h10 * T * v0[i] + h01 * p1[i] + h11 * T * v1[i];
}

/* The gait phase step j starts at, the phase it spans, and where in it the
** swing foot leaves the ground, from the walk's contacts (phase 0 is the
** left foot's contact, as in the velocity mode). */
static void step_phases(locomotion *l, const adapt_model *m) {
  footsteps *st = l->steps;
  const adapt_clip_analysis *a = &m->analysis[l->clip[l->slowest]];
  float right = fmodf(a->contact_start[1] - a->contact_start[0] + 1.0f, 1.0f);
  if (!(right > 0.2f && right < 0.8f)) right = 0.5f;
  int f = st->c[st->step].foot;
  st->phase0 = f == ADAPT_FOOT_LEFT ? right : 0.0f;
  st->span = f == ADAPT_FOOT_LEFT ? 1.0f - right : right;
  float off = fmodf(a->contact_end[f] - a->contact_start[0] + 2.0f, 1.0f);
  float u = fmodf(off - st->phase0 + 1.0f, 1.0f) / st->span;
  st->lift_off = u < 0.6f ? u : 0.25f;
}

static bool steps_message(locomotion *l, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  footsteps *st = l->steps;
  if (!strcmp(m->command, "footsteps_stop")) { /* the step under way is the last */
    if (st && st->active) { st->count = st->step + 1; steps_keys(l, ctx->model, st->step); }
    return true;
  }
  if (!steps_init(l, ctx->skeleton)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "locomotion '%s': footsteps need legs tagged foot.l and foot.r and a walking clip", ctx->node);
    return false;
  }
  st = l->steps;
  double v[8];
  int need = !strcmp(m->command, "footsteps_begin") ? 8 : 6;
  for (int i = 0; i < need; i++) {
    if (i == 4 && need == 6) continue; /* the foot, below */
    if (!adapt_message_number(m, i, i == 5 ? 0 : NAN, &v[i], err)) return false;
    if (!isfinite(v[i])) { adapt_error_set(err, ADAPT_ERR_INVALID, "locomotion: %s argument %d must be a finite number", m->command, i + 1); return false; }
  }
  if (need == 8) { /* footsteps_begin(left x, y, z, heading, right x, y, z, heading): where the feet stand */
    memset(st->c, 0, sizeof st->c);
    for (int k = 0; k < 2; k++) st->c[k] = (adapt_footprint){(float)v[4 * k], (float)v[4 * k + 1], (float)v[4 * k + 2], (float)v[4 * k + 3], (adapt_foot)k, 0};
    st->count = 0; /* the first footstep says which foot moves first */
    st->active = false;
    adapt_choreo_set_flag(ctx, "footstep_hold", 0.0f); /* a walk that was coming to rest is over */
    st->begun = true;
    adapt_choreo_set_flag(ctx, "footstep", 0.0f);
    st->kx[1] = ctx->root_position.x;
    st->kz[1] = ctx->root_position.z;
    st->kh[1] = ctx->heading;
    return true;
  }
  /* footstep(x, y, z, heading, "l" | "r", duration) */
  const char *foot;
  if (!adapt_message_string(m, 4, &foot, err)) return false;
  if (strcmp(foot, "l") && strcmp(foot, "r")) { adapt_error_set(err, ADAPT_ERR_INVALID, "locomotion: footstep foot must be \"l\" or \"r\", not '%s'", foot); return false; }
  adapt_footprint p = {(float)v[0], (float)v[1], (float)v[2], (float)v[3], foot[0] == 'l' ? ADAPT_FOOT_LEFT : ADAPT_FOOT_RIGHT, (float)v[5]};
  if (st->count == 0) { /* c[0]: the first stepping foot where it stands, c[1] the other */
    if (!st->begun) { adapt_error_set(err, ADAPT_ERR_INVALID, "locomotion: footstep before footsteps_begin"); return false; }
    if (st->c[0].foot != p.foot) { adapt_footprint t = st->c[0]; st->c[0] = st->c[1]; st->c[1] = t; }
    st->count = 2;
  }
  if (st->count >= LOCO_MAX_STEPS + 2) { adapt_error_set(err, ADAPT_ERR_INVALID, "locomotion: more than %d footsteps at once", LOCO_MAX_STEPS); return false; }
  if (p.foot == st->c[st->count - 1].foot) { adapt_error_set(err, ADAPT_ERR_INVALID, "locomotion: footsteps alternate feet"); return false; }
  st->c[st->count++] = p;
  steps_keys(l, ctx->model, st->count - 1);
  if (!st->active) { st->active = true; st->step = 2; st->u = 0; step_phases(l, ctx->model); }
  if (!st->flagged) { adapt_choreo_set_flag(ctx, "footsteps", 1.0f); st->flagged = true; } /* stepping from now */
  return true;
}

/* World to model space of a root at (x, y, z) turned by heading h. */
static adapt_vec3 to_model(adapt_vec3 p, float x, float y, float z, float h) {
  return adapt_q_rotate(adapt_q_axis_angle(adapt_v3(0, 1, 0), -h), adapt_v3(p.x - x, p.y - y, p.z - z));
}

/* One step of the footstep mode: the walk's phase from the step's progress,
** the root along its curve, the pelvis at the footprints' height, and each
** leg (two-bone IK) on its footprint or on its way to the next. */
static void steps_update(locomotion *l, adapt_choreo_context *ctx, adapt_xform *out) {
  footsteps *st = l->steps;
  const adapt_skeleton *s = ctx->skeleton;
  const adapt_model *m = ctx->model;
  const adapt_joint_mask *mask = ctx->shadow;
  int j = st->step;
  /* after the last footprint: the feet stay on their footprints while the
     walk, its phase held, fades to standing (then foot_ik holds them) */
  bool holding = st->u >= 1.0f && j == st->count - 1;
  if (holding && (st->hold -= ctx->dt) <= 0) {
    st->active = false;
    adapt_choreo_set_flag(ctx, "footstep_hold", 0.0f);
  }
  if (st->u >= 1.0f && !holding) { /* the last frame landed step j: on to the next */
    st->u -= 1.0f;
    st->step = ++j;
    step_phases(l, m);
  }
  float T = st->time[j];
  if (!holding) st->u = fminf(1.0f, st->u + (ctx->dt > 0 ? ctx->dt / T : 0));
  float u = st->u;
  l->phase = fmodf(st->phase0 + u * st->span, 1.0f);
  float root[3];
  root_at(st, j, u, root);
  /* the gait the step's travel asks for (character frame), no slower than the walk */
  float dx = (st->kx[j] - st->kx[j - 1]) / T, dz = (st->kz[j] - st->kz[j - 1]) / T;
  float ch = cosf(root[2]), sh = sinf(root[2]);
  float qx = ch * dx - sh * dz, qz = sh * dx + ch * dz;
  float qs = sqrtf(qx * qx + qz * qz), slow = l->speed[l->slowest];
  if (qs < slow) { if (qs > 1e-3f) { qx *= slow / qs; qz *= slow / qs; } else { qx = 0; qz = slow; } }
  float target[LOCO_MAX_CLIPS];
  float sum = 0;
  if (holding && l->idle >= 0) { /* standing */
    memset(target, 0, sizeof target);
    target[l->idle] = sum = 1;
  } else {
    gradient_band(l, qx, qz, target);
    for (int i = 0; i < l->count; i++) { if (i == l->idle || i == l->turn_left || i == l->turn_right) target[i] = 0; sum += target[i]; }
    if (sum <= 0) { memset(target, 0, sizeof target); target[l->slowest] = 1; sum = 1; }
  }
  float k = ctx->dt > 0 ? 1.0f - expf(-ctx->dt / 0.2f) : 1.0f;
  for (int i = 0; i < l->count; i++) l->weight[i] += (target[i] / sum - l->weight[i]) * k;
  adapt_xform poses[LOCO_MAX_CLIPS][ADAPT_MAX_JOINTS];
  adapt_blend_input ins[LOCO_MAX_CLIPS];
  int n = 0;
  for (int i = 0; i < l->count && n < ADAPT_MAX_BLEND_INPUTS; i++) {
    if (l->weight[i] <= 1e-3f || i == l->turn_left || i == l->turn_right) continue;
    const adapt_clip *clip = m->clips[l->clip[i]];
    float t = i == l->idle ? l->idle_time : fmodf(l->phase + m->analysis[l->clip[i]].contact_start[0], 1.0f) * clip->duration;
    adapt_sample_job job = {clip, s, t, true, true, poses[n]};
    adapt_sample_run(&job);
    ins[n] = (adapt_blend_input){poses[n], NULL, l->weight[i]};
    n++;
  }
  adapt_xform *local = ctx->scratch;
  if (n > 0) {
    adapt_blend_job bj = {s->joint_count, n, ins, s->rest, local, NULL, NULL};
    adapt_blend_run(&bj);
  } else {
    memcpy(local, s->rest, sizeof(adapt_xform) * (size_t)s->joint_count);
  }
  adapt_xform model[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {s, local, model, NULL};
  adapt_l2m_run(&l2m);
  /* where each foot goes (world): the support on its footprint, the swing
     foot from its last footprint to its next over the animation's lift */
  const adapt_footprint *sup = &st->c[j - 1], *from = &st->c[j - 2], *to = &st->c[j];
  float ry = ctx->root_position.y, rh = root[2];
  adapt_vec3 goal[2];
  float yaw[2];
  float sw = u <= st->lift_off ? 0.0f : smooth((u - st->lift_off) / (1.0f - st->lift_off));
  for (int q = 0; q < 2; q++) {
    /* the animation's ankle over its floor, never below standing (a blend of
       two gaits can hold the ankle lower than either: the sole would sink) */
    float height = fmaxf(model[st->foot[q]].t.y, st->standing[q]);
    if (q == (int)sup->foot) { goal[q] = adapt_v3(sup->x, sup->y + height, sup->z); yaw[q] = sup->heading; continue; }
    float rise = to->y - from->y, base;
    if (rise >= 0) base = from->y + rise * smooth(sw / 0.6f);        /* up early */
    else base = from->y + rise * smooth((sw - 0.4f) / 0.6f);         /* down late */
    float clear = (0.5f * fabsf(rise) + 0.02f) * sinf(ADAPT_PI * sw);
    goal[q] = adapt_v3(from->x + (to->x - from->x) * sw, base + height + clear, from->z + (to->z - from->z) * sw);
    yaw[q] = from->heading + adapt_wrap_angle(to->heading - from->heading) * sw;
  }
  /* the body over its feet: the floor under it follows the footprints */
  float floor0 = 0.5f * (sup->y + from->y), floor1 = 0.5f * (sup->y + to->y);
  float body = floor0 + (floor1 - floor0) * smooth(u);
  adapt_vec3 tgt[2];
  for (int q = 0; q < 2; q++) tgt[q] = to_model(goal[q], root[0], body, root[1], rh);
  /* a leg that cannot reach: the pelvis sinks (up to 12 cm) */
  float need = 0;
  for (int q = 0; q < 2; q++) {
    adapt_vec3 d = adapt_v3_sub(tgt[q], model[st->hip[q]].t);
    float h2 = d.x * d.x + d.z * d.z, L = st->leg[q] * 0.995f;
    if (h2 >= L * L) { need = 0.12f; continue; }
    float v = -d.y, reach = sqrtf(L * L - h2);
    if (v > reach) need = fmaxf(need, v - reach);
  }
  need = fminf(need, 0.12f);
  /* down at once (the need grows smoothly with the root's travel), up gently */
  if (need >= st->drop) st->drop = need;
  else st->drop += (need - st->drop) * (ctx->dt > 0 ? 1.0f - expf(-ctx->dt / 0.15f) : 1.0f);
  /* the pelvis: the body's floor is `body`, the root's is ry */
  adapt_vec3 lift = adapt_v3(0, body - ry - st->drop, 0);
  local[0].t = adapt_v3_add(local[0].t, adapt_skeleton_model_to_root(s, lift));
  adapt_l2m_run(&l2m);
  for (int q = 0; q < 2; q++) {
    tgt[q] = to_model(goal[q], root[0], ry, root[1], rh);
    /* the foot turned about up to its footprint's heading, then the leg to it */
    int f = st->foot[q], kn = st->knee[q];
    adapt_vec3 fw = adapt_q_rotate(model[f].r, st->forward[q]);
    float turn = adapt_wrap_angle((yaw[q] - rh) - atan2f(fw.x, fw.z));
    model[f].r = adapt_q_normalize(adapt_q_mul(adapt_q_axis_angle(adapt_v3(0, 1, 0), turn), model[f].r));
    local[f].r = adapt_q_normalize(adapt_q_mul(adapt_q_conj(model[kn].r), model[f].r));
    adapt_two_bone_job job = {s, local, model, st->hip[q], kn, f, tgt[q], 0};
    adapt_two_bone_run(&job);
  }
  for (int q = 0; q < mask->covered_count; q++) out[q] = local[mask->joints[q]];
  /* the root to where the curve has it now (skeleton root space) and turned to its heading */
  adapt_vec3 travel = to_model(adapt_v3(root[0], ry, root[1]), ctx->root_position.x, ry, ctx->root_position.z, ctx->heading);
  ctx->root_delta = adapt_skeleton_model_to_root(s, travel);
  ctx->root_turn = adapt_wrap_angle(rh - ctx->heading);
  ctx->has_root_delta = true;
  if (!st->flagged && !holding) { adapt_choreo_set_flag(ctx, "footsteps", 1.0f); st->flagged = true; }
  adapt_choreo_set_flag(ctx, "footstep_drop", st->drop); /* foot_ik carries on from it */
  if (u >= 1.0f && !holding) {
    adapt_choreo_set_flag(ctx, "footstep", (float)(j - 1)); /* footprints landed */
    if (j == st->count - 1) { /* the last: done, and standing still from here */
      st->begun = false;
      st->hold = HOLD_TIME;
      adapt_choreo_set_flag(ctx, "footsteps", 0.0f);
      adapt_choreo_set_flag(ctx, "footstep_hold", 1.0f);
      st->flagged = false;
      adapt_choreo_raise(ctx, "done_footsteps");
    }
  }
  l->idle_time += ctx->dt;
  l->started = true;
}

static bool loco_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  locomotion *l = state;
  if (!strncmp(m->command, "footstep", 8)) return steps_message(l, ctx, m, err);
  if (!strcmp(m->command, "auto") || !strcmp(m->command, "stop")) { l->forced = -1; return true; }
  if (!strcmp(m->command, "set_speed")) {
    double sp;
    if (!adapt_message_number(m, 0, 1, &sp, err)) return false;
    l->forced_speed = (float)sp;
    return true;
  }
  if (!strcmp(m->command, "give_way")) { /* give_way(on [, rate]): another node takes the body */
    bool on = m->argc > 0 && m->argv[0].type == ADAPT_VALUE_BOOL ? m->argv[0].as.boolean : true;
    double rate;
    if (!adapt_message_number(m, 1, 4.0, &rate, err)) return false;
    adapt_choreo_set_weight(ctx, l->weight_name, on ? 0.0f : 1.0f, (float)rate);
    return true;
  }
  if (!strcmp(m->command, "play")) {
    int k;
    bool loop;
    float speed;
    if (!adapt_message_play(m, ctx->model, &k, &loop, &speed, err)) return false;
    l->forced = k;
    l->forced_loop = loop;
    l->forced_speed = speed;
    l->forced_time = speed < 0 ? ctx->model->clips[k]->duration : 0;
    l->forced_done = false;
    return true;
  }
  adapt_error_set(err, ADAPT_ERR_INVALID, "locomotion: unknown command '%s'", m->command);
  return false;
}

static void loco_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  locomotion *l = state;
  const adapt_joint_mask *mask = ctx->shadow;
  const adapt_skeleton *s = ctx->skeleton;
  const int J = s->joint_count;
  if (l->forced >= 0) { /* the override: one clip with its root motion */
    const adapt_clip *clip = ctx->model->clips[l->forced];
    float t0 = l->forced_time, t1 = t0 + ctx->dt * l->forced_speed;
    if (!l->forced_loop && (t1 >= clip->duration || t1 <= 0)) {
      t1 = t1 <= 0 ? 0 : clip->duration;
      if (!l->forced_done) { l->forced_done = true; adapt_choreo_raise(ctx, "done_animation"); }
    }
    if (clip->root_joint >= 0 && mask->covers[clip->root_joint] && t1 != t0) {
      ctx->root_delta = t1 > t0 ? adapt_clip_root_delta(clip, t0, t1, l->forced_loop)
                                : adapt_v3_scale(adapt_clip_root_delta(clip, t1, t0, l->forced_loop), -1.0f);
      ctx->has_root_delta = true;
    }
    l->forced_time = t1;
    adapt_sample_job job = {clip, s, t1, l->forced_loop, true, ctx->scratch};
    adapt_sample_run(&job);
    for (int k = 0; k < mask->covered_count; k++) out[k] = ctx->scratch[mask->joints[k]];
    return;
  }
  if (l->steps && l->steps->active) { steps_update(l, ctx, out); return; }
  if (l->steps && l->steps->flagged) { adapt_choreo_set_flag(ctx, "footsteps", 0.0f); l->steps->flagged = false; }
  if (l->count == 0) return;
  /* the root's velocity in the character's frame (= model space) */
  float sh = sinf(ctx->heading), ch = cosf(ctx->heading); /* turned back by the heading, about +Y */
  adapt_vec3 v = adapt_v3(ch * ctx->root_velocity.x - sh * ctx->root_velocity.z, ctx->root_velocity.y,
                          sh * ctx->root_velocity.x + ch * ctx->root_velocity.z);
  float speed = sqrtf(v.x * v.x + v.z * v.z);
  float target[LOCO_MAX_CLIPS];
  /* slower than the slowest gait: play the gaits slower (feet stay planted)
     instead of mixing them with standing, which would slide the feet; only
     the last 0.3 m/s fade to idle */
  float slowest = INFINITY, rate = 1.0f;
  for (int i = 0; i < l->count; i++)
    if (l->speed[i] > 0.05f && i != l->turn_left && i != l->turn_right && l->speed[i] < slowest) slowest = l->speed[i];
  float qx = v.x, qz = v.z, standing = 0;
  if (speed > 1e-3f && slowest < INFINITY && speed < slowest) {
    rate = speed / slowest;
    qx *= slowest / speed;
    qz *= slowest / speed;
    standing = speed < 0.3f ? 1.0f - speed / 0.3f : 0.0f;
  }
  gradient_band(l, qx, qz, target);
  if (standing > 0 && l->idle >= 0) {
    for (int i = 0; i < l->count; i++) target[i] *= 1 - standing;
    target[l->idle] += standing;
  }
  /* turning on the spot */
  float omega = 0;
  if (l->started && ctx->dt > 0) {
    omega = adapt_wrap_angle(ctx->heading - l->last_heading) / ctx->dt;
  }
  l->last_heading = ctx->heading;
  int turn = omega > 0.5f ? l->turn_left : omega < -0.5f ? l->turn_right : -1;
  if (turn >= 0 && speed < 0.3f) {
    float tw = fminf(1.0f, fabsf(omega) / 1.5f);
    for (int i = 0; i < l->count; i++) target[i] *= 1 - tw;
    target[turn] += tw;
  }
  float k = l->started && ctx->dt > 0 ? 1.0f - expf(-ctx->dt / 0.2f) : 1.0f;
  for (int i = 0; i < l->count; i++) l->weight[i] += (target[i] - l->weight[i]) * k;
  l->started = true;
  /* one normalized phase for the moving clips */
  float cycle = 0, wsum = 0;
  for (int i = 0; i < l->count; i++)
    if (i != l->idle && l->weight[i] > 1e-3f) { cycle += l->weight[i] * ctx->model->clips[l->clip[i]]->duration; wsum += l->weight[i]; }
  if (wsum > 0) l->phase = fmodf(l->phase + rate * ctx->dt / (cycle / wsum), 1.0f);
  l->idle_time += ctx->dt;
  /* sample the clips that count and blend them */
  adapt_xform poses[LOCO_MAX_CLIPS][ADAPT_MAX_JOINTS];
  adapt_blend_input ins[LOCO_MAX_CLIPS];
  int n = 0;
  for (int i = 0; i < l->count && n < ADAPT_MAX_BLEND_INPUTS; i++) {
    if (l->weight[i] <= 1e-3f) continue;
    const adapt_clip *clip = ctx->model->clips[l->clip[i]];
    const adapt_clip_analysis *a = &ctx->model->analysis[l->clip[i]];
    float t = i == l->idle ? l->idle_time : fmodf(l->phase + a->contact_start[0], 1.0f) * clip->duration;
    adapt_sample_job job = {clip, s, t, true, true, poses[n]};
    adapt_sample_run(&job);
    ins[n].pose = poses[n];
    ins[n].covers = NULL;
    ins[n].weight = l->weight[i];
    n++;
  }
  if (n == 0) return;
  const bool whole = mask->covered_count == J; /* the shadow is the body in joint order: blend straight into it */
  adapt_blend_job bj = {J, n, ins, s->rest, whole ? out : ctx->scratch, NULL, NULL};
  adapt_blend_run(&bj);
  if (!whole)
    for (int q = 0; q < mask->covered_count; q++) out[q] = ctx->scratch[mask->joints[q]];
  adapt_choreo_set_flag_by(ctx, &l->running, "is_running", speed > l->run_speed ? 1.0f : 0.0f);
}

/* Weights the node would give velocity (vx, vz) (character frame), for tests
** and the inspector. Returns the clip count; names[i] is clip i's name. */
int adapt_locomotion_weights(const adapt_model *model, const char *const *clips, int clip_count, float vx, float vz, float *weights,
                             const char **names) {
  locomotion l;
  memset(&l, 0, sizeof l);
  l.idle = l.turn_left = l.turn_right = -1;
  for (int i = 0; i < clip_count; i++) {
    int k = adapt_model_find_clip_index(model, clips[i]);
    int j = add(&l, model, k);
    if (j >= 0 && model->analysis[k].speed < 0.05f && l.idle < 0) l.idle = j;
  }
  band_prepare(&l);
  gradient_band(&l, vx, vz, weights);
  for (int i = 0; i < l.count; i++) names[i] = model->clips[l.clip[i]]->name;
  return l.count;
}

const adapt_choreo_type adapt_locomotion_type = {
  "locomotion", ADAPT_GENERATOR, sizeof(locomotion), loco_commands, NULL, NULL, loco_init, loco_destroy, loco_message, loco_update, NULL, NULL, false };
