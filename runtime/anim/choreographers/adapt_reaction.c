/*
** adapt_reaction.c -- the "reaction" node type; its contract is in adapt_reaction.h.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "anim/choreographers/adapt_reaction.h"

#define RAG_MAX 48
#ifndef RAG_PASSES
#define RAG_PASSES 20
#endif

typedef struct reaction {
  int count;                    /* particles: [0] the anchor, then the shadow joints */
  int joint[RAG_MAX], parent[RAG_MAX], grand[RAG_MAX], child[RAG_MAX]; /* particle indices, -1 */
  float length[RAG_MAX], min_span[RAG_MAX], min_span2[RAG_MAX]; /* min_span2: its square */
  adapt_vec3 p[RAG_MAX], q[RAG_MAX]; /* position and previous, model space */
  bool active;
  float time, buckle, recover, bend, mass; /* mass: per particle */
  float seed_height[RAG_MAX];
  adapt_vec3 pending_point, pending_impulse;
  bool pending;
  char weight[ADAPT_NAME_MAX];
  adapt_flag_handle stretch, residual, energy; /* the flags it publishes */
} reaction;

static const char *const reaction_commands[] = {"hit", NULL};

static bool reaction_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  reaction *r = state;
  const adapt_skeleton *sk = s->skeleton;
  if (s->shadow->covered_count + 1 > RAG_MAX) { adapt_error_set(err, ADAPT_ERR_INVALID, "reaction '%s': more than %d joints", s->node, RAG_MAX - 1); return false; }
  int top = s->shadow->joints[0];
  r->joint[0] = sk->parents[top] >= 0 ? sk->parents[top] : top;
  r->parent[0] = r->grand[0] = -1;
  r->count = 1;
  for (int k = 0; k < s->shadow->covered_count; k++) {
    int j = s->shadow->joints[k], i = r->count++;
    r->joint[i] = j;
    r->parent[i] = r->grand[i] = -1;
    for (int m = 0; m < i; m++) if (r->joint[m] == sk->parents[j]) r->parent[i] = m;
    if (r->parent[i] >= 0) r->grand[i] = r->parent[r->parent[i]];
  }
  for (int i = 0; i < r->count; i++) { /* the first child: the bone direction a joint's rotation follows */
    r->child[i] = -1;
    for (int c = r->count - 1; c > i; c--) if (r->parent[c] == i) r->child[i] = c;
  }
  const cJSON *v;
  r->buckle = (v = cJSON_GetObjectItemCaseSensitive(s->params, "buckle")) && cJSON_IsNumber(v) ? (float)v->valuedouble : 0.3f;
  r->recover = (v = cJSON_GetObjectItemCaseSensitive(s->params, "recover")) && cJSON_IsNumber(v) ? (float)v->valuedouble : 0.5f;
  r->bend = ((v = cJSON_GetObjectItemCaseSensitive(s->params, "bend")) && cJSON_IsNumber(v) ? (float)v->valuedouble : 60.0f) * ADAPT_PI / 180;
  float mass = (v = cJSON_GetObjectItemCaseSensitive(s->params, "mass")) && cJSON_IsNumber(v) ? (float)v->valuedouble : 30.0f;
  if (!(mass > 0) || !(r->buckle >= 0) || !(r->recover > 0) || !(r->bend > 0)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "reaction '%s': mass and recover must be positive, buckle not negative, bend positive", s->node);
    return false;
  }
  r->mass = mass / (float)(r->count - 1 > 0 ? r->count - 1 : 1);
  const cJSON *w = cJSON_GetObjectItemCaseSensitive(s->params, "weight");
  snprintf(r->weight, sizeof r->weight, "%s", cJSON_IsString(w) ? w->valuestring : "reaction");
  return true;
}

static bool reaction_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  reaction *r = state;
  if (m->argc < 2 || m->argv[0].type != ADAPT_VALUE_VEC3 || m->argv[1].type != ADAPT_VALUE_VEC3) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "hit: give the point {x, y, z} and the impulse {x, y, z} (world, N s)");
    return false;
  }
  r->pending = true;
  r->pending_point = m->argv[0].as.vec3;
  r->pending_impulse = m->argv[1].as.vec3;
  adapt_choreo_set_weight(ctx, r->weight, 1, 1000.0f);
  return true;
}

/* the largest relative bone-length error of the particles */
static float bone_stretch(const reaction *r) {
  float stretch = 0;
  for (int i = 1; i < r->count; i++)
    if (r->parent[i] >= 0 && r->length[i] > 1e-4f)
      stretch = fmaxf(stretch, fabsf(adapt_v3_length(adapt_v3_sub(r->p[i], r->p[r->parent[i]])) - r->length[i]) / r->length[i]);
  return stretch;
}

/* One step of the ragdoll: Verlet under gravity g (model space), the anchor
   pinned where the animation has it, the constraint passes, then the exact
   length pass. Publishes stretch, residual (before the exact pass) and energy. */
static void simulate(reaction *r, adapt_choreo_context *ctx, adapt_vec3 anchor, adapt_vec3 g, float dt) {
  float energy = 0;
  /* Verlet, the anchor pinned to the animation */
  for (int i = 1; i < r->count; i++) {
    adapt_vec3 v = adapt_v3_scale(adapt_v3_sub(r->p[i], r->q[i]), 0.98f);
    r->q[i] = r->p[i];
    r->p[i] = adapt_v3_add(adapt_v3_add(r->p[i], v), adapt_v3_scale(g, dt * dt));
  }
  r->p[0] = r->q[0] = anchor;
  for (int it = 0; it < RAG_PASSES; it++) {
    /* the angle limits first, then the bone lengths, so each pass ends on the
       constraint that must hold best */
    for (int i = 1; i < r->count; i++) {
      int gi = r->grand[i];
      if (gi < 0 || r->min_span[i] <= 0) continue;
      adapt_vec3 e = adapt_v3_sub(r->p[i], r->p[gi]);
      float span2 = adapt_v3_dot(e, e); /* most limits hold: told apart without a square root */
      if (span2 >= r->min_span2[i] || span2 < 1e-12f) continue;
      float span = sqrtf(span2);
      float c = (span - r->min_span[i]) / span, wg = gi == 0 ? 0.0f : 0.5f, wi = gi == 0 ? 1.0f : 0.5f;
      r->p[gi] = adapt_v3_add(r->p[gi], adapt_v3_scale(e, c * wg));
      r->p[i] = adapt_v3_sub(r->p[i], adapt_v3_scale(e, c * wi));
    }
    for (int i = 1; i < r->count; i++) {
      int a = r->parent[i];
      if (a < 0) continue;
      adapt_vec3 d = adapt_v3_sub(r->p[i], r->p[a]);
      float len = adapt_v3_length(d);
      if (len < 1e-6f) continue;
      float c = (len - r->length[i]) / len, wa = a == 0 ? 0.0f : 0.5f, wb = a == 0 ? 1.0f : 0.5f;
      r->p[a] = adapt_v3_add(r->p[a], adapt_v3_scale(d, c * wa));
      r->p[i] = adapt_v3_sub(r->p[i], adapt_v3_scale(d, c * wb));
    }
  }
  float residual = bone_stretch(r);
  /* follow the leader: top-down (particles are parent first), each joint put
     at its bone length from its final parent, so lengths hold exactly
     however far the passes were from converging */
  for (int i = 1; i < r->count; i++) {
    int a = r->parent[i];
    if (a < 0) continue;
    adapt_vec3 d = adapt_v3_sub(r->p[i], r->p[a]);
    float len = adapt_v3_length(d);
    if (len > 1e-6f) r->p[i] = adapt_v3_add(r->p[a], adapt_v3_scale(d, r->length[i] / len));
  }
  float stretch = bone_stretch(r);
  for (int i = 1; i < r->count; i++) {
    adapt_vec3 v = adapt_v3_scale(adapt_v3_sub(r->p[i], r->q[i]), 1.0f / dt);
    energy += r->mass * (0.5f * adapt_v3_dot(v, v) + 9.81f * (r->p[i].y - r->seed_height[i]));
  }
  adapt_choreo_set_flag_by(ctx, &r->stretch, "ragdoll_stretch", stretch);
  adapt_choreo_set_flag_by(ctx, &r->residual, "ragdoll_residual", residual);
  adapt_choreo_set_flag_by(ctx, &r->energy, "ragdoll_energy", energy);
}

static void reaction_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  reaction *r = state;
  const adapt_skeleton *s = ctx->skeleton;
  adapt_xform model[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {s, in, model, NULL};
  adapt_l2m_run(&l2m);
  adapt_xform root = {ctx->root_position, adapt_q_axis_angle(adapt_v3(0, 1, 0), ctx->heading)};
  adapt_quat to_model = adapt_q_conj(root.r);
  const float dt = ctx->dt > 0 ? ctx->dt : 1.0f / 60.0f;
  if (r->pending) { /* seed with the pose it was handed, then the kick */
    r->pending = false;
    r->active = true;
    r->time = 0;
    adapt_vec3 hit = adapt_xform_point(adapt_xform_inverse(root), r->pending_point);
    adapt_vec3 imp = adapt_q_rotate(to_model, r->pending_impulse);
    float share[RAG_MAX], total = 0;
    for (int i = 1; i < r->count; i++) total += r->mass * (share[i] = expf(-adapt_v3_length(adapt_v3_sub(model[r->joint[i]].t, hit)) / 0.3f));
    for (int i = 0; i < r->count; i++) {
      r->p[i] = model[r->joint[i]].t;
      r->seed_height[i] = r->p[i].y;
      adapt_vec3 vel = i == 0 || total <= 0 ? adapt_v3(0, 0, 0) : adapt_v3_scale(imp, share[i] / total);
      r->q[i] = adapt_v3_sub(r->p[i], adapt_v3_scale(vel, dt));
      if (r->parent[i] >= 0) {
        r->length[i] = adapt_v3_length(adapt_v3_sub(r->p[i], r->p[r->parent[i]])); /* as posed: clips may scale bones */
        float l1 = r->length[r->parent[i]] > 0 ? r->length[r->parent[i]] : 0, l2 = r->length[i];
        /* the closest a joint may come to its grandparent: bent by r->bend at most */
        r->min_span[i] = r->grand[i] >= 0 ? sqrtf(fmaxf(0, l1 * l1 + l2 * l2 - 2 * l1 * l2 * cosf(ADAPT_PI - r->bend))) : 0;
        if (r->grand[i] >= 0) /* a pose already bent further (a clavicle to its arm) keeps its bend as the limit */
          r->min_span[i] = fminf(r->min_span[i], adapt_v3_length(adapt_v3_sub(r->p[i], r->p[r->grand[i]])));
        r->min_span2[i] = r->min_span[i] * r->min_span[i];
      }
    }
  }
  if (!r->active) { for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = in[ctx->shadow->joints[k]]; return; }
  r->time += dt;
  /* the blow buckles the body; then the ragdoll is held where it got to and
     faded back into the animation */
  if (r->time <= r->buckle) simulate(r, ctx, model[r->joint[0]].t, adapt_q_rotate(to_model, adapt_v3(0, -9.81f, 0)), dt);
  /* particles back to rotations: each bone turned from the animation's
     direction to the simulated one; then faded back into the animation */
  float w = r->time <= r->buckle ? 1.0f : 1.0f - (r->time - r->buckle) / r->recover;
  if (w < 0) w = 0;
  adapt_quat sim[ADAPT_MAX_JOINTS];
  adapt_xform pose[ADAPT_MAX_JOINTS];
  memcpy(pose, in, sizeof(adapt_xform) * (size_t)s->joint_count);
  for (int i = 1; i < r->count; i++) {
    int j = r->joint[i], child = r->child[i];
    adapt_quat parent_sim = r->parent[i] >= 0 ? (r->parent[i] == 0 ? model[r->joint[0]].r : sim[r->joint[r->parent[i]]]) : model[s->parents[j]].r;
    adapt_quat m = model[j].r;
    if (child >= 0) {
      adapt_vec3 anim = adapt_v3_sub(model[r->joint[child]].t, model[j].t), now = adapt_v3_sub(r->p[child], r->p[i]);
      m = adapt_q_mul(adapt_q_from_to(anim, now), model[j].r);
    } else {
      m = adapt_q_mul(parent_sim, in[j].r);
    }
    sim[j] = m;
    adapt_quat local = adapt_q_normalize(adapt_q_mul(adapt_q_conj(parent_sim), m));
    pose[j].r = adapt_q_slerp(in[j].r, local, w);
  }
  for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = pose[ctx->shadow->joints[k]];
  if (r->time >= r->buckle + r->recover) {
    r->active = false;
    adapt_choreo_set_weight(ctx, r->weight, 0, 1000.0f);
    adapt_choreo_raise(ctx, "done_reacting");
  }
}

static bool reaction_busy(const void *state) { const reaction *r = state; return r->active || r->pending; }

const adapt_choreo_type adapt_reaction_type = {
  "reaction", ADAPT_TRANSFORMER, sizeof(reaction), reaction_commands, NULL, NULL, reaction_init, NULL, reaction_message,
  reaction_update, NULL, reaction_busy, false };
