/*
** adapt_choreo.h -- the choreographer interface, message values, and the
** registry of node types (choreographers and filters) by name.
**
** A choreographer is an animation controller with a private shadow (a subset
** of the display skeleton, see adapt_pose.h's joint mask). Its type is a
** table of functions; a node of the pose graph names the type and holds its
** parameters; every character gets its own instance state of state_size
** bytes. Choreographers never call each other: they see the character's
** root, the broadcast flags, and messages the coordinator relays.
**
**   generator    update(state, ctx, NULL, out) -- out holds the node's
**                previous shadow pose on entry (it starts from its own pose)
**   transformer  update(state, ctx, in, out) -- in is the full pose the graph
**                hands it; it writes its shadow joints into out
**   filter       update(state, ctx, in, out) -- out is a full pose, a copy
**                of in on entry, to be adjusted in place
**
** Shadow poses are compact: out[k] is the joint shadow->joints[k], local to
** its parent; 28 bytes per covered joint. Full poses have joint_count entries.
**
** New types plug in with adapt_registry_add, without touching the
** coordinator or any other type.
*/
#ifndef ADAPT_CHOREO_H
#define ADAPT_CHOREO_H

#include <cjson/cJSON.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/adapt_model.h"
#include "core/adapt_pose.h"

/* ---- values and messages -------------------------------------------------- */

typedef enum adapt_value_type {
  ADAPT_VALUE_NIL = 0, ADAPT_VALUE_NUMBER, ADAPT_VALUE_BOOL, ADAPT_VALUE_STRING, ADAPT_VALUE_VEC3,
  ADAPT_VALUE_CHARACTER
} adapt_value_type;

typedef struct adapt_value {
  adapt_value_type type;
  union {
    double number;
    bool boolean;
    const char *string;     /* borrowed for the duration of the call */
    adapt_vec3 vec3;
    uint32_t character;     /* adapt_character_id */
  } as;
} adapt_value;

#define ADAPT_MAX_MESSAGE_ARGS 8

typedef struct adapt_message {
  const char *command;
  int argc;
  const adapt_value *argv;
} adapt_message;

/* ---- the context a choreographer runs in ------------------------------------ */

typedef struct adapt_coord adapt_coord;

typedef struct adapt_choreo_context {
  const adapt_skeleton *skeleton;   /* the display skeleton */
  const adapt_model *model;         /* for its clips */
  const adapt_joint_mask *shadow;   /* what this node covers */
  const char *node;                 /* the node's name */
  adapt_vec3 root_position;         /* the character's root, world, metres */
  adapt_vec3 root_velocity;         /* m/s */
  float heading;                    /* radians */
  float dt;                         /* seconds of this step (0 inside message) */
  adapt_xform *scratch;             /* joint_count scratch pose, free to use */
  /* The ground under (x, z) nearest below y + 0.5 m (world), or false when
  ** there is none (no environment). May be NULL. */
  bool (*ground)(const void *ud, float x, float z, float y, float *height);
  const void *ground_ud;
  /* World position of another character's joint (by name; NULL: its head,
  ** or its root when it has none). May be NULL. */
  bool (*character_point)(const void *ud, uint32_t character, const char *joint, adapt_vec3 *out);
  adapt_vec3 root_delta;            /* out: horizontal root travel this step, skeleton root space */
  float root_turn;                  /* out: the root's turn this step, radians (heading grows) */
  bool has_root_delta;              /* out: set when root_delta and root_turn are meaningful */
  void *type_user;                  /* the type's user pointer */
  adapt_coord *coord;               /* for the functions below */
} adapt_choreo_context;

/* Broadcast flags: named numbers any choreographer may publish and read
** (locomotion publishes is_running; gaze reads it). Unknown flags read 0. */
float adapt_choreo_flag(const adapt_choreo_context *ctx, const char *name);
void adapt_choreo_set_flag(adapt_choreo_context *ctx, const char *name, float value);
/* The same through a handle, for a node that touches a flag every step:
** the handle keeps the flag's place in ctx's coordinator (flags are never
** removed) and finds it again for another coordinator, or while nobody has
** published the flag yet. A handle in zeroed node state is ready. The name
** must be the same at every call with one handle. */
typedef struct adapt_flag_handle { const adapt_coord *coord; int place; } adapt_flag_handle;
float adapt_choreo_flag_by(adapt_choreo_context *ctx, adapt_flag_handle *h, const char *name);
void adapt_choreo_set_flag_by(adapt_choreo_context *ctx, adapt_flag_handle *h, const char *name, float value);
/* Events (done_animation, done_standing, ...) queued for Lua to read. */
void adapt_choreo_raise(adapt_choreo_context *ctx, const char *event);
/* Moves one of the graph's weights toward target at rate per second (a
** gesture fades itself in while it plays and out after). False when the
** graph has no such weight. */
bool adapt_choreo_set_weight(adapt_choreo_context *ctx, const char *weight, float target, float rate);
/* Relays msg, through the coordinator, to every other node whose type
** accepts its command (sitting asks locomotion to give_way); returns how
** many took it. Nodes are never addressed by name from inside the graph. */
int adapt_choreo_send(adapt_choreo_context *ctx, const adapt_message *msg);

/* ---- types ------------------------------------------------------------------ */

typedef enum adapt_choreo_kind {
  ADAPT_GENERATOR = 0, ADAPT_TRANSFORMER, ADAPT_FILTER
} adapt_choreo_kind;

typedef struct adapt_choreo_setup {
  const adapt_skeleton *skeleton;
  const adapt_model *model;
  const adapt_joint_mask *shadow;
  const cJSON *params;              /* the node's "params" object, or NULL */
  const char *node;
  void *type_user;
} adapt_choreo_setup;

typedef struct adapt_choreo_type {
  const char *name;
  adapt_choreo_kind kind;
  size_t state_size;                 /* per-character bytes, zeroed before init */
  const char *const *commands;       /* NULL-terminated names it accepts, or NULL */
  /* Checks params once when a graph is built (optional). */
  bool (*validate)(const adapt_choreo_setup *setup, adapt_error *err);
  /* Default coverage when the node gives no shadow (optional: all joints). */
  void (*coverage)(const adapt_skeleton *skeleton, const cJSON *params, adapt_joint_mask *mask);
  bool (*init)(void *state, const adapt_choreo_setup *setup, adapt_error *err); /* optional */
  void (*destroy)(void *state);                                                /* optional */
  /* false with err for a bad command or argument (e.g. an unknown clip). */
  bool (*message)(void *state, adapt_choreo_context *ctx, const adapt_message *msg, adapt_error *err);
  void (*update)(void *state, adapt_choreo_context *ctx, const adapt_xform *in, adapt_xform *out);
  void *user;                        /* handed back as ctx->type_user */
  /* Optional: true while the choreographer has something to finish (a gesture
  ** playing). The coordinator keeps updating a busy node even when its weight
  ** is zero, so it can fade itself out and raise its events. */
  bool (*busy)(const void *state);
  /* true: update must run on the thread stepping the world (it calls into
  ** Lua, say); characters whose graph has such a node are not animated on
  ** worker threads. */
  bool main_thread;
} adapt_choreo_type;

#define ADAPT_MAX_TYPES 64

typedef struct adapt_registry {
  int count;
  adapt_choreo_type types[ADAPT_MAX_TYPES];
} adapt_registry;

/* Fills r with the built-in types, one per file pair in
** anim/choreographers/ (the list is in its meson.build): clip_player,
** locomotion, gesture, sitting, jump and recording (generators), gaze, reach,
** reaction and passthrough (transformers), clamp, condition and foot_ik
** (filters). */
void adapt_registry_init(adapt_registry *r);
/* Adds or replaces a type by name (the struct is copied; name and commands
** must outlive the registry). */
bool adapt_registry_add(adapt_registry *r, const adapt_choreo_type *type, adapt_error *err);
const adapt_choreo_type *adapt_registry_find(const adapt_registry *r, const char *name);
bool adapt_choreo_accepts(const adapt_choreo_type *type, const char *command);

/* Helpers for types: argument access with clear errors. */
bool adapt_message_string(const adapt_message *m, int i, const char **out, adapt_error *err);
bool adapt_message_number(const adapt_message *m, int i, double fallback, double *out, adapt_error *err);
/* A clip of the model by name; -1 with an error naming what asked and listing
** the model's clips when there is none. */
int adapt_choreo_find_clip(const adapt_model *model, const char *name, const char *what, adapt_error *err);
/* The arguments of play(name, loop = true, speed = 1): the clip (found as
** above), whether it loops (a boolean or a number), its speed. */
bool adapt_message_play(const adapt_message *m, const adapt_model *model, int *clip, bool *loop, float *speed, adapt_error *err);

/* Node parameters: params[key] as a string (NULL when absent or not one), as
** a number (false when absent), as a clip of the model (the named clip, or
** `fallback` when absent; -1 when the model has neither), as a name copied
** into out (ADAPT_NAME_MAX bytes; fallback when absent). */
const char *adapt_param_string(const cJSON *params, const char *key);
bool adapt_param_number(const cJSON *params, const char *key, double *out);
int adapt_param_clip(const adapt_choreo_setup *setup, const char *key, const char *fallback);
void adapt_param_name(const adapt_choreo_setup *setup, const char *key, const char *fallback, char *out);
/* Samples clip at time t into the node's shadow pose out (through ctx->scratch). */
void adapt_choreo_sample_shadow(adapt_choreo_context *ctx, int clip, float t, bool loop, adapt_xform *out);

#endif
