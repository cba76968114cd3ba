/*
** adapt_foot_ik.c -- the "foot_ik" node type; its contract is in adapt_foot_ik.h.
*/
#include <math.h>
#include <string.h>

#include "anim/choreographers/adapt_foot_ik.h"
#include "core/adapt_ik.h"

#define LOCK_HEIGHT 0.025f  /* an ankle this close to its standing height is down */
#define LOCK_REACH 0.30f    /* the animation this far from a lock: the foot steps after it */
#define MAX_DROP 0.12f      /* the most the pelvis sinks so the legs reach their locks */
#define LOCK_RELEASE 0.25f  /* seconds to blend a released foot back to the animation */
#define STEP_TIME 0.30f     /* a foot the animation drags along the floor steps instead, over this long */
#define STEP_LIFT 0.07f     /* and this high */

typedef struct foot_lock {
  bool locked;
  adapt_vec3 at;      /* world: where the foot came down */
  float ground;       /* the floor's height there */
  float release;      /* 1 right after letting go, falling to 0 over LOCK_RELEASE (or STEP_TIME) */
  bool step;          /* let go while still down: it steps (lifts on the way) */
  float duration;     /* seconds the release takes */
  adapt_vec3 from;    /* world: where it was let go from */
} foot_lock;

typedef struct foot_ik {
  int foot[2], knee[2], hip[2], pelvis;
  float standing[2];  /* each ankle's height above the floor at rest */
  float offset;       /* smoothed pelvis offset */
  float drop;         /* smoothed pelvis drop for locked feet */
  float leg[2];       /* thigh + shin, metres */
  bool started, lock;
  foot_lock locks[2];
  int legs_count;     /* the joints whose model transform the filter needs (the feet's */
  uint8_t legs[ADAPT_MAX_JOINTS]; /* ancestors and the legs below the hips), in order */
  adapt_flag_handle stepping, holding; /* footsteps, footstep_hold */
} foot_ik;


/* Model space of the legs and what they hang from (f->legs) only: the rest
** of the body is not the filter's business, and it runs for every
** character every step. Skeletons with scale take the full job. */
static void legs_to_model(const foot_ik *f, const adapt_skeleton *s, const adapt_xform *local, adapt_xform *model) {
  if (s->has_scale) {
    adapt_l2m_job l2m = {s, local, model, NULL};
    adapt_l2m_run(&l2m);
  } else {
    adapt_l2m_partial(s, local, model, f->legs, f->legs_count);
  }
}

/* The pelvis moved by d (model space): everything the filter needs hangs
** from it, so its model transforms move by d too (no rotation changed). */
static void shift_legs(const foot_ik *f, adapt_xform *model, adapt_vec3 d) {
  for (int k = 0; k < f->legs_count; k++) model[f->legs[k]].t = adapt_v3_add(model[f->legs[k]].t, d);
}

static bool fik_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  foot_ik *f = state;
  const adapt_skeleton *sk = s->skeleton;
  adapt_legs legs;
  if (!adapt_legs_of(sk, &legs)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "foot_ik '%s': the skeleton needs joints tagged foot.l and foot.r, each two joints below a hip", s->node);
    return false;
  }
  for (int k = 0; k < 2; k++) {
    f->foot[k] = legs.foot[k];
    f->knee[k] = legs.knee[k];
    f->hip[k] = legs.hip[k];
    f->standing[k] = legs.standing[k];
    f->leg[k] = legs.length[k];
  }
  uint8_t need[ADAPT_MAX_JOINTS] = {0};
  for (int k = 0; k < 2; k++) {
    for (int j = f->foot[k]; j >= 0; j = sk->parents[j]) need[j] = 1;                /* the foot and what it hangs from */
    for (int j = f->hip[k] + 1; j < sk->joint_count && sk->parents[j] >= f->hip[k]; j++) need[j] = 1; /* the leg below the hip */
  }
  f->legs_count = 0;
  for (int j = 0; j < sk->joint_count; j++)
    if (need[j]) f->legs[f->legs_count++] = (uint8_t)j;
  const cJSON *lock = cJSON_GetObjectItemCaseSensitive(s->params, "lock");
  f->lock = !cJSON_IsFalse(lock);
  f->pelvis = 0;
  return true;
}

/* Where foot k should be (world), from where the animation puts it (anim) and
** the floor under it: locked where it came down while it stays down, blended
** back to the animation after it lifts (or strays too far from the lock). */
static adapt_vec3 locked_target(foot_ik *f, int k, adapt_vec3 anim, float floor_y, const adapt_choreo_context *ctx) {
  float dt = ctx->dt;
  foot_lock *l = &f->locks[k];
  bool down = anim.y <= floor_y + f->standing[k] + LOCK_HEIGHT;
  float dx = anim.x - l->at.x, dz = anim.z - l->at.z;
  if (l->locked && (!down || dx * dx + dz * dz > LOCK_REACH * LOCK_REACH)) {
    l->locked = false;
    l->release = 1.0f;
    l->step = down; /* dragged, not lifted, by the animation: take a step */
    l->from = adapt_v3(l->at.x, l->ground + (anim.y - floor_y), l->at.z);
    /* no faster than a swing foot moves (about 2 m/s) */
    float far = sqrtf(dx * dx + dz * dz) / 2.0f, least = l->step ? STEP_TIME : LOCK_RELEASE;
    l->duration = far > least ? (far < 0.4f ? far : 0.4f) : least;
  }
  adapt_vec3 p = anim;
  /* held, at the animation's height over the floor there (never below
     standing: a blend can hold an ankle lower than any of its clips) */
  if (l->locked) p = adapt_v3(l->at.x, l->ground + (anim.y - floor_y), l->at.z);
  else if (l->release > 0) {
    /* smooth; a step moves across only in the middle 70 % of its time, so
       the foot is off the ground before it travels and down after */
    float r = l->step ? fminf(1.0f, fmaxf(0.0f, (l->release - 0.15f) / 0.7f)) : l->release;
    float u = r * r * (3 - 2 * r);
    float lift = l->step ? STEP_LIFT * sinf(ADAPT_PI * l->release) : 0;
    l->release -= dt / l->duration;
    p = adapt_v3(anim.x + (l->from.x - anim.x) * u, anim.y + (l->from.y - anim.y) * u + lift, anim.z + (l->from.z - anim.z) * u);
  }
  /* down again: held where it is now (a step runs its course first) */
  if (!l->locked && down && !(l->release > 0 && l->step)) {
    l->locked = true;
    l->release = 0;
    l->at = p;
    l->ground = floor_y;
    float g;
    if (ctx->ground && (p.x != anim.x || p.z != anim.z) && ctx->ground(ctx->ground_ud, p.x, p.z, anim.y, &g)) l->ground = g;
    p.y = l->ground + (anim.y - floor_y);
  }
  return p;
}

static void fik_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  foot_ik *f = state;
  const adapt_skeleton *s = ctx->skeleton;
  adapt_xform root = {ctx->root_position, adapt_q(0, sinf(0.5f * ctx->heading), 0, cosf(0.5f * ctx->heading))}; /* about +Y */
  if (adapt_choreo_flag_by(ctx, &f->stepping, "footsteps") > 0.5f || adapt_choreo_flag_by(ctx, &f->holding, "footstep_hold") > 0.5f) {
    /* the locomotion node places the feet on footprints; they are held
       where it put them, the pelvis as low, when it hands the body back */
    legs_to_model(f, s, out, ctx->scratch);
    for (int k = 0; k < 2; k++) {
      adapt_vec3 w = adapt_xform_point(root, ctx->scratch[f->foot[k]].t);
      f->locks[k] = (foot_lock){true, w, w.y - f->standing[k], 0, false, 0, w};
    }
    f->drop = adapt_choreo_flag(ctx, "footstep_drop"); /* and the pelvis as low as the walk had it */
    return;
  }
  bool terrain = ctx->ground != NULL;
  float floor_y = root.t.y;
  if (terrain && !ctx->ground(ctx->ground_ud, root.t.x, root.t.z, root.t.y, &floor_y)) { terrain = false; floor_y = root.t.y; }
  if (!terrain && !f->lock) return; /* nothing to do: flat, and no locking */
  adapt_xform *model = ctx->scratch;
  legs_to_model(f, s, out, model);
  float delta[2] = {0, 0};
  bool ok = terrain;
  for (int k = 0; terrain && k < 2; k++) {
    adapt_vec3 w = adapt_xform_point(root, model[f->foot[k]].t);
    float g;
    if (!ctx->ground(ctx->ground_ud, w.x, w.z, w.y, &g)) { ok = false; continue; }
    delta[k] = g - root.t.y; /* the animation assumed the floor at the root's height */
  }
  adapt_quat inv_root = adapt_q_conj(root.r);
  if (terrain) {
    float want = fminf(delta[0], delta[1]);
    float k = f->started ? 1.0f - expf(-ctx->dt / 0.03f) : 1.0f; /* smooth the pelvis a little (30 ms) */
    f->offset += (want - f->offset) * k;
    /* pelvis down (or up) by the lower foot's offset, then each leg to its ground */
    adapt_vec3 d = adapt_q_rotate(inv_root, adapt_v3(0, f->offset, 0));
    out[f->pelvis].t = adapt_v3_add(out[f->pelvis].t, adapt_skeleton_model_to_root(s, d));
    shift_legs(f, model, d);
  }
  f->started = true;
  adapt_vec3 target[2];
  for (int q = 0; q < 2; q++) {
    target[q] = adapt_v3_add(model[f->foot[q]].t, adapt_q_rotate(inv_root, adapt_v3(0, delta[q] - f->offset, 0)));
    if (f->lock) {
      adapt_vec3 w = adapt_xform_point(root, target[q]);
      adapt_vec3 held = locked_target(f, q, w, root.t.y + delta[q], ctx);
      target[q] = adapt_q_rotate(inv_root, adapt_v3_sub(held, root.t));
    }
  }
  if (f->lock) { /* a leg that cannot reach its held foot: the pelvis sinks a little */
    float need = 0;
    for (int q = 0; q < 2; q++) {
      adapt_vec3 d = adapt_v3_sub(target[q], model[f->hip[q]].t);
      float h2 = d.x * d.x + d.z * d.z, L = f->leg[q] * 0.995f;
      if (h2 >= L * L) { need = MAX_DROP; continue; }
      float v = -d.y, reach = sqrtf(L * L - h2);
      if (v > reach) need = fmaxf(need, v - reach);
    }
    need = fminf(need, MAX_DROP);
    float k = 1.0f - expf(-ctx->dt / (need > f->drop ? 0.05f : 0.15f)); /* down quickly, up gently */
    f->drop += (need - f->drop) * k;
    if (f->drop > 1e-4f) {
      adapt_vec3 d = adapt_q_rotate(inv_root, adapt_v3(0, -f->drop, 0));
      out[f->pelvis].t = adapt_v3_add(out[f->pelvis].t, adapt_skeleton_model_to_root(s, d));
      shift_legs(f, model, d);
    }
  }
  for (int q = 0; q < 2; q++) {
    adapt_vec3 miss = adapt_v3_sub(target[q], model[f->foot[q]].t);
    if (adapt_v3_dot(miss, miss) < 1e-8f) continue; /* already there (a swinging foot, flat ground): no IK */
    adapt_two_bone_job job = {s, out, model, f->hip[q], f->knee[q], f->foot[q], target[q], 0};
    adapt_two_bone_run(&job);
  }
  if (terrain) adapt_choreo_set_flag(ctx, "feet_grounded", ok ? 1.0f : 0.0f);
}

/* A node that was bypassed (or a character placed anew) starts afresh. */
const adapt_choreo_type adapt_foot_ik_type = {
  "foot_ik", ADAPT_FILTER, sizeof(foot_ik), NULL, NULL, NULL, fik_init, NULL, NULL, fik_update, NULL, NULL, false };
