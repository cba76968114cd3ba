/*
** adapt_choreo.c -- the registry and the built-in node types:
**   clip_player  generator: plays one clip of the model (play/stop/set_speed)
**   passthrough  transformer: hands its shadow joints on unchanged (a stand-in
**                for the procedural choreographers still to come)
**   clamp        filter: per-joint swing/twist limits, degrees
**   condition    filter: publishes a flag (and an event on its rising edge)
**                when the distance between two joints crosses a threshold
*/
#include "adapt_choreo.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "adapt_clip.h"

/* ---- registry ------------------------------------------------------------- */

bool adapt_registry_add(adapt_registry *r, const adapt_choreo_type *t, adapt_error *err) {
  if (!t || !t->name || !t->name[0] || !t->update) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "registry: a type needs a name and an update function");
    return false;
  }
  for (int i = 0; i < r->count; i++)
    if (strcmp(r->types[i].name, t->name) == 0) { r->types[i] = *t; return true; }
  if (r->count == ADAPT_MAX_TYPES) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "registry: more than %d types", ADAPT_MAX_TYPES);
    return false;
  }
  r->types[r->count++] = *t;
  return true;
}

const adapt_choreo_type *adapt_registry_find(const adapt_registry *r, const char *name) {
  for (int i = 0; name && i < r->count; i++)
    if (strcmp(r->types[i].name, name) == 0) return &r->types[i];
  return NULL;
}

bool adapt_choreo_accepts(const adapt_choreo_type *t, const char *command) {
  for (const char *const *c = t->commands; c && *c; c++)
    if (strcmp(*c, command) == 0) return true;
  return false;
}

bool adapt_message_string(const adapt_message *m, int i, const char **out, adapt_error *err) {
  if (i >= m->argc || m->argv[i].type != ADAPT_VALUE_STRING) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "%s: argument %d must be a string", m->command, i + 1);
    return false;
  }
  *out = m->argv[i].as.string;
  return true;
}

bool adapt_message_number(const adapt_message *m, int i, double fallback, double *out, adapt_error *err) {
  if (i >= m->argc || m->argv[i].type == ADAPT_VALUE_NIL) { *out = fallback; return true; }
  if (m->argv[i].type != ADAPT_VALUE_NUMBER || !isfinite(m->argv[i].as.number)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "%s: argument %d must be a finite number", m->command, i + 1);
    return false;
  }
  *out = m->argv[i].as.number;
  return true;
}

int adapt_choreo_find_clip(const adapt_model *model, const char *name, const char *what, adapt_error *err) {
  int k = adapt_model_find_clip_index(model, name);
  if (k >= 0) return k;
  char list[256] = "";
  size_t len = 0;
  for (int i = 0; i < model->clip_count && len < sizeof list - 1; i++)
    len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", i ? ", " : "", model->clips[i]->name);
  adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "%s: no clip named '%s' (clips: %s)", what, name, model->clip_count ? list : "none");
  return -1;
}

bool adapt_message_play(const adapt_message *m, const adapt_model *model, int *clip, bool *loop, float *speed, adapt_error *err) {
  const char *name;
  double looping = 1, sp = 1;
  if (!adapt_message_string(m, 0, &name, err)) return false;
  if (m->argc > 1 && m->argv[1].type == ADAPT_VALUE_BOOL) looping = m->argv[1].as.boolean;
  else if (!adapt_message_number(m, 1, 1, &looping, err)) return false;
  if (!adapt_message_number(m, 2, 1, &sp, err)) return false;
  if ((*clip = adapt_choreo_find_clip(model, name, m->command, err)) < 0) return false;
  *loop = looping != 0;
  *speed = (float)sp;
  return true;
}

static const char *param_string(const cJSON *params, const char *key) {
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(params, key);
  return cJSON_IsString(v) ? v->valuestring : NULL;
}

static bool param_number(const cJSON *params, const char *key, double *out) {
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(params, key);
  if (!cJSON_IsNumber(v)) return false;
  *out = v->valuedouble;
  return true;
}

/* ---- clip_player ------------------------------------------------------------ */

typedef struct clip_player {
  int clip;            /* -1: holds its last pose */
  float time, speed;
  bool loop, finished;
} clip_player;

static const char *const clip_player_commands[] = {"play", "stop", "set_speed", NULL};

static bool clip_player_validate(const adapt_choreo_setup *s, adapt_error *err) {
  const char *clip = param_string(s->params, "clip");
  if (clip && s->model && !adapt_model_find_clip(s->model, clip)) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "clip_player '%s': the model has no clip named '%s'", s->node, clip);
    return false;
  }
  return true;
}

static bool clip_player_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  (void)err;
  clip_player *p = state;
  p->clip = -1;
  p->speed = 1.0f;
  p->loop = true;
  const char *clip = param_string(s->params, "clip");
  const cJSON *loop = cJSON_GetObjectItemCaseSensitive(s->params, "loop");
  if (cJSON_IsBool(loop)) p->loop = cJSON_IsTrue(loop);
  if (clip && s->model) p->clip = adapt_model_find_clip_index(s->model, clip);
  return true;
}

static bool clip_player_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  clip_player *p = state;
  if (strcmp(m->command, "play") == 0) {
    int k;
    bool loop;
    float speed;
    if (!adapt_message_play(m, ctx->model, &k, &loop, &speed, err)) return false;
    p->clip = k;
    p->loop = loop;
    p->speed = speed;
    p->time = speed < 0 ? ctx->model->clips[k]->duration : 0.0f;
    p->finished = false;
    return true;
  }
  if (strcmp(m->command, "stop") == 0) { p->clip = -1; return true; }
  if (strcmp(m->command, "set_speed") == 0) {
    double speed;
    if (!adapt_message_number(m, 0, 1, &speed, err)) return false;
    p->speed = (float)speed;
    return true;
  }
  adapt_error_set(err, ADAPT_ERR_INVALID, "clip_player: unknown command '%s'", m->command);
  return false;
}

static void clip_player_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  clip_player *p = state;
  const adapt_joint_mask *mask = ctx->shadow;
  if (p->clip < 0) return; /* holds its last pose (the rest pose before the first play) */
  const adapt_clip *clip = ctx->model->clips[p->clip];
  float t0 = p->time, t1 = t0 + ctx->dt * p->speed;
  if (!p->loop) {
    if (t1 >= clip->duration || t1 <= 0) {
      t1 = t1 <= 0 ? 0 : clip->duration;
      if (!p->finished) { p->finished = true; adapt_choreo_raise(ctx, "done_animation"); }
    }
  }
  int root = clip->root_joint;
  if (root >= 0 && mask->covers[root] && t1 != t0) {
    ctx->root_delta = t1 > t0 ? adapt_clip_root_delta(clip, t0, t1, p->loop)
                              : adapt_v3_scale(adapt_clip_root_delta(clip, t1, t0, p->loop), -1.0f);
    ctx->has_root_delta = true;
  }
  p->time = t1;
  adapt_sample_job job = {clip, ctx->skeleton, t1, p->loop, true, ctx->scratch};
  adapt_sample_run(&job);
  for (int k = 0; k < mask->covered_count; k++) out[k] = ctx->scratch[mask->joints[k]];
}

/* ---- passthrough ------------------------------------------------------------ */

static void passthrough_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)state;
  for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = in[ctx->shadow->joints[k]];
}

/* ---- clamp: swing/twist limits --------------------------------------------- */

typedef struct clamp_limit {
  int16_t joint;
  adapt_vec3 axis;     /* bone direction in the joint's rest frame */
  float swing, twist;  /* radians */
} clamp_limit;

typedef struct clamp_state {
  int count;
  clamp_limit limits[ADAPT_MAX_JOINTS];
} clamp_state;

static bool clamp_read(const adapt_choreo_setup *s, clamp_state *st, adapt_error *err) {
  const cJSON *limits = cJSON_GetObjectItemCaseSensitive(s->params, "limits");
  if (!cJSON_IsObject(limits)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "clamp '%s': params.limits must be an object {joint = {swing=, twist=}}", s->node);
    return false;
  }
  const cJSON *e;
  int n = 0;
  cJSON_ArrayForEach(e, limits) {
    int j = adapt_skeleton_find(s->skeleton, e->string);
    if (j < 0) {
      adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "clamp '%s': no joint named '%s'", s->node, e->string);
      return false;
    }
    double swing = 180, twist = 180;
    if (!cJSON_IsObject(e) || (!param_number(e, "swing", &swing) && !param_number(e, "twist", &twist))) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "clamp '%s': limit for '%s' needs swing and/or twist (degrees)", s->node, e->string);
      return false;
    }
    param_number(e, "swing", &swing);
    param_number(e, "twist", &twist);
    if (swing < 0 || twist < 0) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "clamp '%s': limits for '%s' must be >= 0", s->node, e->string);
      return false;
    }
    if (st && n < ADAPT_MAX_JOINTS) {
      clamp_limit *l = &st->limits[n];
      l->joint = (int16_t)j;
      l->swing = (float)(swing * ADAPT_PI / 180);
      l->twist = (float)(twist * ADAPT_PI / 180);
      /* the bone: towards the first child, else along the offset from the parent */
      adapt_vec3 axis = s->skeleton->rest[j].t;
      for (int c = j + 1; c < s->skeleton->joint_count; c++)
        if (s->skeleton->parents[c] == j) { axis = s->skeleton->rest[c].t; break; }
      if (adapt_v3_length(axis) < 1e-6f) axis = adapt_v3(0, 1, 0);
      l->axis = adapt_v3_normalize(axis);
    }
    n++;
  }
  if (st) st->count = n;
  return true;
}

static bool clamp_validate(const adapt_choreo_setup *s, adapt_error *err) { return clamp_read(s, NULL, err); }
static bool clamp_init(void *state, const adapt_choreo_setup *s, adapt_error *err) { return clamp_read(s, state, err); }

static void clamp_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  clamp_state *st = state;
  for (int i = 0; i < st->count; i++) {
    const clamp_limit *l = &st->limits[i];
    adapt_quat rest = ctx->skeleton->rest[l->joint].r;
    adapt_quat q = adapt_q_mul(adapt_q_conj(rest), out[l->joint].r); /* relative to rest */
    if (q.w < 0) q = adapt_q(-q.x, -q.y, -q.z, -q.w);
    /* twist: the rotation about the bone axis; swing: what is left */
    float d = q.x * l->axis.x + q.y * l->axis.y + q.z * l->axis.z;
    adapt_quat twist = adapt_q_normalize(adapt_q(l->axis.x * d, l->axis.y * d, l->axis.z * d, q.w));
    adapt_quat swing = adapt_q_mul(q, adapt_q_conj(twist));
    float ta = 2.0f * atan2f(fabsf(d), twist.w);
    if (ta > l->twist) twist = adapt_q_axis_angle(adapt_v3_scale(l->axis, d < 0 ? -1.0f : 1.0f), l->twist);
    if (swing.w < 0) swing = adapt_q(-swing.x, -swing.y, -swing.z, -swing.w);
    float sa = 2.0f * acosf(fminf(1.0f, swing.w));
    if (sa > l->swing) {
      adapt_vec3 axis = adapt_v3(swing.x, swing.y, swing.z);
      swing = adapt_q_axis_angle(axis, l->swing);
    }
    out[l->joint].r = adapt_q_normalize(adapt_q_mul(rest, adapt_q_mul(swing, twist)));
  }
}

/* ---- condition ------------------------------------------------------------ */

typedef struct condition_state {
  int joint, from;        /* from = -1: the model origin */
  float above, below;     /* NAN when unused */
  char flag[ADAPT_NAME_MAX], event[ADAPT_NAME_MAX];
  bool was_true;
} condition_state;

static bool condition_read(const adapt_choreo_setup *s, condition_state *st, adapt_error *err) {
  condition_state tmp;
  if (!st) st = &tmp;
  memset(st, 0, sizeof *st);
  const char *joint = param_string(s->params, "joint"), *from = param_string(s->params, "from");
  const char *flag = param_string(s->params, "flag"), *event = param_string(s->params, "event");
  st->joint = joint ? adapt_skeleton_find(s->skeleton, joint) : -1;
  if (st->joint < 0) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "condition '%s': params.joint must name a joint (got '%s')", s->node, joint ? joint : "nothing");
    return false;
  }
  st->from = from ? adapt_skeleton_find(s->skeleton, from) : -1;
  if (from && st->from < 0) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "condition '%s': no joint named '%s'", s->node, from);
    return false;
  }
  double v;
  st->above = param_number(s->params, "above", &v) ? (float)v : NAN;
  st->below = param_number(s->params, "below", &v) ? (float)v : NAN;
  if (isnan(st->above) && isnan(st->below)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "condition '%s': give params.above or params.below (metres)", s->node);
    return false;
  }
  if (!flag && !event) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "condition '%s': give params.flag and/or params.event to publish", s->node);
    return false;
  }
  snprintf(st->flag, sizeof st->flag, "%s", flag ? flag : "");
  snprintf(st->event, sizeof st->event, "%s", event ? event : "");
  return true;
}

static bool condition_validate(const adapt_choreo_setup *s, adapt_error *err) { return condition_read(s, NULL, err); }
static bool condition_init(void *state, const adapt_choreo_setup *s, adapt_error *err) { return condition_read(s, state, err); }

static void condition_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)out;
  condition_state *st = state;
  adapt_l2m_job job = {ctx->skeleton, in, ctx->scratch, NULL};
  adapt_l2m_run(&job);
  adapt_vec3 a = ctx->scratch[st->joint].t, b = st->from >= 0 ? ctx->scratch[st->from].t : adapt_v3(0, 0, 0);
  float d = adapt_v3_length(adapt_v3_sub(a, b));
  bool now = (isnan(st->above) || d > st->above) && (isnan(st->below) || d < st->below);
  if (st->flag[0]) adapt_choreo_set_flag(ctx, st->flag, now ? 1.0f : 0.0f);
  if (now && !st->was_true && st->event[0]) adapt_choreo_raise(ctx, st->event);
  st->was_true = now;
}

void adapt_registry_init(adapt_registry *r) {
  memset(r, 0, sizeof *r);
  adapt_choreo_type clip = {"clip_player", ADAPT_GENERATOR, sizeof(clip_player), clip_player_commands, clip_player_validate, NULL,
                            clip_player_init, NULL, clip_player_message, clip_player_update, NULL, NULL};
  adapt_choreo_type pass = {"passthrough", ADAPT_TRANSFORMER, 0, NULL, NULL, NULL, NULL, NULL, NULL, passthrough_update, NULL, NULL};
  adapt_choreo_type clamp = {"clamp", ADAPT_FILTER, sizeof(clamp_state), NULL, clamp_validate, NULL, clamp_init, NULL, NULL, clamp_update, NULL, NULL};
  adapt_choreo_type cond = {"condition", ADAPT_FILTER, sizeof(condition_state), NULL, condition_validate, NULL, condition_init, NULL,
                            NULL, condition_update, NULL, NULL};
  adapt_registry_add(r, &clip, NULL);
  adapt_registry_add(r, &pass, NULL);
  adapt_registry_add(r, &clamp, NULL);
  adapt_registry_add(r, &cond, NULL);
  adapt_registry_add(r, &adapt_locomotion_type, NULL);
  adapt_registry_add(r, &adapt_gesture_type, NULL);
  adapt_registry_add(r, &adapt_sitting_type, NULL);
  adapt_registry_add(r, &adapt_jump_type, NULL);
  adapt_registry_add(r, &adapt_foot_ik_type, NULL);
  adapt_registry_add(r, &adapt_gaze_type, NULL);
  adapt_registry_add(r, &adapt_reach_type, NULL);
  adapt_registry_add(r, &adapt_recording_type, NULL);
  adapt_registry_add(r, &adapt_reaction_type, NULL);
}
