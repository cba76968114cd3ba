/*
** adapt_choreo.c -- the registry of node types, message and parameter
** helpers. The built-in types live in choreographers/, one file pair each.
*/
#include "anim/adapt_choreo.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/adapt_clip.h"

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

const char *adapt_param_string(const cJSON *params, const char *key) {
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(params, key);
  return cJSON_IsString(v) ? v->valuestring : NULL;
}

bool adapt_param_number(const cJSON *params, const char *key, double *out) {
  const cJSON *v = cJSON_GetObjectItemCaseSensitive(params, key);
  if (!cJSON_IsNumber(v)) return false;
  *out = v->valuedouble;
  return true;
}

int adapt_param_clip(const adapt_choreo_setup *s, const char *key, const char *fallback) {
  const char *name = adapt_param_string(s->params, key);
  return adapt_model_find_clip_index(s->model, name ? name : fallback);
}

void adapt_param_name(const adapt_choreo_setup *s, const char *key, const char *fallback, char *out) {
  const char *name = adapt_param_string(s->params, key);
  snprintf(out, ADAPT_NAME_MAX, "%s", name ? name : fallback);
}

void adapt_choreo_sample_shadow(adapt_choreo_context *ctx, int clip, float t, bool loop, adapt_xform *out) {
  adapt_sample_job job = {ctx->model->clips[clip], ctx->skeleton, t, loop, true, ctx->scratch};
  adapt_sample_run(&job);
  for (int k = 0; k < ctx->shadow->covered_count; k++) out[k] = ctx->scratch[ctx->shadow->joints[k]];
}

/* The built-in types: one X(name) per choreographer or filter, generated
** by the build from the list in anim/choreographers/meson.build. Each name
** has anim/choreographers/adapt_<name>.{h,c} defining adapt_<name>_type. */
#include "adapt_builtin_types.h"

#define DECLARE_TYPE(name) extern const adapt_choreo_type adapt_##name##_type;
ADAPT_BUILTIN_TYPES(DECLARE_TYPE)

void adapt_registry_init(adapt_registry *r) {
  memset(r, 0, sizeof *r);
#define ADD_TYPE(name) adapt_registry_add(r, &adapt_##name##_type, NULL);
  ADAPT_BUILTIN_TYPES(ADD_TYPE)
}
