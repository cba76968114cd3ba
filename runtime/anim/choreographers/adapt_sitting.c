/*
** adapt_sitting.c -- the "sitting" node type; its contract is in adapt_sitting.h.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "anim/choreographers/adapt_sitting.h"

typedef enum { STANDING, SITTING_DOWN, SITTING, STANDING_UP } sit_state;

typedef struct sitting {
  sit_state state;
  int down, idle, up;
  float time;
  char weight[ADAPT_NAME_MAX];
} sitting;

static const char *const sit_commands[] = {"sit_down", "stand_up", NULL};

/* Asks the nodes that move the body (locomotion) to fade out, or back in. */
static void give_way(adapt_choreo_context *ctx, bool on) {
  adapt_value v[2] = {{ADAPT_VALUE_BOOL, {.boolean = on}}, {ADAPT_VALUE_NUMBER, {.number = 4.0}}};
  adapt_message m = {"give_way", 2, v};
  adapt_choreo_send(ctx, &m);
}

static bool sit_validate(const adapt_choreo_setup *s, adapt_error *err) {
  if (adapt_param_clip(s, "down", "sit_down") < 0 || adapt_param_clip(s, "idle", "sit_idle") < 0 || adapt_param_clip(s, "up", "stand_up") < 0) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "sitting '%s': the model lacks its clips (params down, idle, up; default sit_down, sit_idle, stand_up)", s->node);
    return false;
  }
  return true;
}

static bool sit_init(void *state, const adapt_choreo_setup *s, adapt_error *err) {
  sitting *st = state;
  if (!sit_validate(s, err)) return false;
  st->down = adapt_param_clip(s, "down", "sit_down");
  st->idle = adapt_param_clip(s, "idle", "sit_idle");
  st->up = adapt_param_clip(s, "up", "stand_up");
  adapt_param_name(s, "weight", "sitting", st->weight);
  return true;
}

static bool sit_message(void *state, adapt_choreo_context *ctx, const adapt_message *m, adapt_error *err) {
  sitting *st = state;
  if (!strcmp(m->command, "sit_down")) {
    if (st->state == SITTING || st->state == SITTING_DOWN) return true;
    st->state = SITTING_DOWN;
    st->time = 0;
    adapt_choreo_set_weight(ctx, st->weight, 1, 4.0f);
    give_way(ctx, true);
    adapt_choreo_set_flag(ctx, "is_sitting", 1);
    return true;
  }
  if (!strcmp(m->command, "stand_up")) {
    if (st->state == STANDING || st->state == STANDING_UP) return true;
    st->state = STANDING_UP;
    adapt_choreo_set_flag(ctx, "is_seated", 0);
    st->time = 0;
    return true;
  }
  adapt_error_set(err, ADAPT_ERR_INVALID, "sitting: unknown command '%s'", m->command);
  return false;
}

static void sit_update(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out) {
  (void)in;
  sitting *st = state;
  st->time += ctx->dt;
  switch (st->state) {
    case STANDING:
      adapt_choreo_sample_shadow(ctx, st->up, ctx->model->clips[st->up]->duration, false, out); /* the standing end pose */
      break;
    case SITTING_DOWN:
      adapt_choreo_sample_shadow(ctx, st->down, st->time, false, out);
      if (st->time >= ctx->model->clips[st->down]->duration) { st->state = SITTING; st->time = 0; adapt_choreo_set_flag(ctx, "is_seated", 1); adapt_choreo_raise(ctx, "done_sitting"); }
      break;
    case SITTING:
      adapt_choreo_sample_shadow(ctx, st->idle, st->time, true, out);
      break;
    case STANDING_UP:
      adapt_choreo_sample_shadow(ctx, st->up, st->time, false, out);
      if (st->time >= ctx->model->clips[st->up]->duration) {
        st->state = STANDING;
        adapt_choreo_set_weight(ctx, st->weight, 0, 4.0f);
        give_way(ctx, false);
        adapt_choreo_set_flag(ctx, "is_sitting", 0);
        adapt_choreo_raise(ctx, "done_standing");
      }
      break;
  }
}

static bool sit_busy(const void *state) { return ((const sitting *)state)->state != STANDING; }

const adapt_choreo_type adapt_sitting_type = {
  "sitting", ADAPT_GENERATOR, sizeof(sitting), sit_commands, sit_validate, NULL, sit_init, NULL, sit_message, sit_update, NULL, sit_busy, false };

