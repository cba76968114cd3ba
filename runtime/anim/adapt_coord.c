/*
** adapt_coord.c -- per-character graph instances and their evaluation.
*/
#include "anim/adapt_coord.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SHORT_NAME 32 /* flag and event names are short: keep characters small */

typedef struct flag { char name[SHORT_NAME]; float value; } flag;
typedef struct event { char name[SHORT_NAME]; int16_t node; } event;

/* One allocation: the struct, then weights (3 x weight_count), shadow
** pointers (slot_count), the state block and the shadows. */
struct adapt_coord {
  const adapt_graph *graph;
  unsigned char *state;          /* graph->state_bytes */
  adapt_xform *shadow_block;     /* all shadows, compact */
  adapt_xform **shadow;          /* per slot; NULL for filters */
  float *w_cur, *w_target, *w_rate;
  flag flags[ADAPT_MAX_FLAGS];
  int flag_count;
  event events[ADAPT_MAX_EVENTS];
  int event_head, event_count;
  uint32_t events_raised;     /* every event ever queued (adapt_coord_events_raised) */
  adapt_coord_stats stats;
  bool ran[ADAPT_MAX_NODES];     /* choreographers and filters updated in the last step */
  adapt_coord_frame frame;
  bool track;
  float *contrib;                /* joint_count * slot_count, when tracking */
};

struct adapt_coord_scratch {
  int nodes, joints, slots;      /* capacity */
  adapt_xform *pose;             /* nodes * joints */
  uint8_t *covers;               /* nodes * joints */
  adapt_xform *tmp;              /* joints: for choreographers' use */
  float *contrib;                /* nodes * joints * slots, when tracking */
  float *blend_w;                /* joints * ADAPT_MAX_BLEND_INPUTS */
};

adapt_coord_scratch *adapt_coord_scratch_make(void) { return calloc(1, sizeof(adapt_coord_scratch)); }

void adapt_coord_scratch_destroy(adapt_coord_scratch *s) {
  if (!s) return;
  free(s->pose); free(s->covers); free(s->tmp); free(s->contrib); free(s->blend_w);
  free(s);
}

static bool scratch_fit(adapt_coord_scratch *s, int nodes, int joints, int slots, bool contrib) {
  if (nodes > s->nodes || joints > s->joints || slots > s->slots || (contrib && !s->contrib)) {
    int n = nodes > s->nodes ? nodes : s->nodes, j = joints > s->joints ? joints : s->joints, k = slots > s->slots ? slots : s->slots;
    adapt_xform *pose = realloc(s->pose, sizeof(adapt_xform) * (size_t)n * (size_t)j);
    if (pose) s->pose = pose;
    uint8_t *covers = realloc(s->covers, (size_t)n * (size_t)j);
    if (covers) s->covers = covers;
    adapt_xform *tmp = realloc(s->tmp, sizeof(adapt_xform) * (size_t)j);
    if (tmp) s->tmp = tmp;
    float *bw = realloc(s->blend_w, sizeof(float) * (size_t)j * ADAPT_MAX_BLEND_INPUTS);
    if (bw) s->blend_w = bw;
    if (!pose || !covers || !tmp || !bw) return false;
    if (contrib || s->contrib) {
      float *c = realloc(s->contrib, sizeof(float) * (size_t)n * (size_t)j * (size_t)(k ? k : 1));
      if (!c) return false;
      s->contrib = c;
    }
    s->nodes = n; s->joints = j; s->slots = k;
  }
  return true;
}

static size_t align16(size_t n) { return (n + 15) & ~(size_t)15; }

static size_t block_size(const adapt_graph *g) {
  return align16(sizeof(adapt_coord)) + align16(sizeof(float) * 3 * (size_t)g->weight_count) +
         align16(sizeof(adapt_xform *) * (size_t)g->slot_count) + align16(g->state_bytes) + sizeof(adapt_xform) * g->shadow_joints;
}

adapt_coord *adapt_coord_make(const adapt_graph *g, adapt_error *err) {
  unsigned char *mem = calloc(1, block_size(g));
  if (!mem) { adapt_error_set(err, ADAPT_ERR_NOMEM, "coordinator: out of memory"); return NULL; }
  adapt_coord *c = (adapt_coord *)mem;
  size_t at = align16(sizeof(adapt_coord));
  c->graph = g;
  c->w_cur = (float *)(mem + at);
  c->w_target = c->w_cur + g->weight_count;
  c->w_rate = c->w_target + g->weight_count;
  at += align16(sizeof(float) * 3 * (size_t)g->weight_count);
  c->shadow = (adapt_xform **)(mem + at);
  at += align16(sizeof(adapt_xform *) * (size_t)g->slot_count);
  c->state = mem + at;
  at += align16(g->state_bytes);
  c->shadow_block = (adapt_xform *)(mem + at);
  size_t used = 0;
  for (int s = 0; s < g->slot_count; s++) {
    const adapt_graph_node *n = &g->nodes[g->slot_node[s]];
    if (n->type->kind == ADAPT_FILTER) continue;
    c->shadow[s] = c->shadow_block + used;
    for (int k = 0; k < n->mask.covered_count; k++) c->shadow[s][k] = g->skeleton->rest[n->mask.joints[k]];
    used += (size_t)n->mask.covered_count;
  }
  for (int w = 0; w < g->weight_count; w++) {
    c->w_cur[w] = c->w_target[w] = g->weight_initial[w];
    c->w_rate[w] = ADAPT_DEFAULT_WEIGHT_RATE;
  }
  for (int s = 0; s < g->slot_count; s++) {
    const adapt_graph_node *n = &g->nodes[g->slot_node[s]];
    if (!n->type->init) continue;
    adapt_choreo_setup setup = {g->skeleton, g->model, &n->mask, n->params, n->name, n->type->user};
    adapt_error e2;
    if (!n->type->init(c->state + n->state_offset, &setup, &e2)) {
      /* destroy only those already initialized */
      for (int k = 0; k < s; k++) {
        const adapt_graph_node *m = &g->nodes[g->slot_node[k]];
        if (m->type->destroy) m->type->destroy(c->state + m->state_offset);
      }
      free(c);
      adapt_error_set(err, e2.status, "%s: node '%s': %s", g->source, n->name, e2.message);
      return NULL;
    }
  }
  return c;
}

void adapt_coord_destroy(adapt_coord *c) {
  if (!c) return;
  const adapt_graph *g = c->graph;
  for (int s = 0; s < g->slot_count; s++) {
    const adapt_graph_node *n = &g->nodes[g->slot_node[s]];
    if (n->type->destroy) n->type->destroy(c->state + n->state_offset);
  }
  free(c->contrib);
  free(c);
}

const adapt_graph *adapt_coord_graph(const adapt_coord *c) { return c->graph; }

/* ---- flags and events ---------------------------------------------------- */

/* flags are looked up by name every step: the first byte first, as weights */
float adapt_coord_flag(const adapt_coord *c, const char *name) {
  for (int i = 0; i < c->flag_count; i++)
    if (c->flags[i].name[0] == name[0] && strcmp(c->flags[i].name, name) == 0) return c->flags[i].value;
  return 0.0f;
}

bool adapt_coord_set_flag(adapt_coord *c, const char *name, float value) {
  for (int i = 0; i < c->flag_count; i++)
    if (c->flags[i].name[0] == name[0] && strcmp(c->flags[i].name, name) == 0) { c->flags[i].value = value; return true; }
  if (c->flag_count == ADAPT_MAX_FLAGS || strlen(name) >= SHORT_NAME) return false;
  snprintf(c->flags[c->flag_count].name, SHORT_NAME, "%s", name);
  c->flags[c->flag_count++].value = value;
  return true;
}

static void push_event(adapt_coord *c, const char *name, const char *node) {
  if (c->event_count == ADAPT_MAX_EVENTS) { /* full: the oldest goes */
    c->event_head = (c->event_head + 1) % ADAPT_MAX_EVENTS;
    c->event_count--;
  }
  event *e = &c->events[(c->event_head + c->event_count++) % ADAPT_MAX_EVENTS];
  snprintf(e->name, sizeof e->name, "%s", name);
  e->node = (int16_t)adapt_graph_find_node(c->graph, node);
  c->events_raised++;
}

bool adapt_coord_pop_event(adapt_coord *c, adapt_coord_event *out) {
  if (c->event_count == 0) return false;
  const event *e = &c->events[c->event_head];
  snprintf(out->name, sizeof out->name, "%s", e->name);
  snprintf(out->node, sizeof out->node, "%s", e->node >= 0 ? c->graph->nodes[e->node].name : "");
  c->event_head = (c->event_head + 1) % ADAPT_MAX_EVENTS;
  c->event_count--;
  return true;
}

int adapt_coord_event_count(const adapt_coord *c) { return c->event_count; }
uint32_t adapt_coord_events_raised(const adapt_coord *c) { return c->events_raised; }
void adapt_coord_raise_event(adapt_coord *c, const char *name, const char *node) { push_event(c, name, node); }

float adapt_choreo_flag(const adapt_choreo_context *ctx, const char *name) { return adapt_coord_flag(ctx->coord, name); }
void adapt_choreo_set_flag(adapt_choreo_context *ctx, const char *name, float value) { adapt_coord_set_flag(ctx->coord, name, value); }
/* the handle's place, looked up when it is for another coordinator or not
   found yet (publish: added, reading 0, unless the flags are full) */
static int flag_place(adapt_coord *c, adapt_flag_handle *h, const char *name, bool publish) {
  if (h->coord == c && h->place >= 0) return h->place;
  h->coord = c;
  h->place = -1;
  for (int i = 0; i < c->flag_count && h->place < 0; i++)
    if (c->flags[i].name[0] == name[0] && strcmp(c->flags[i].name, name) == 0) h->place = i;
  if (h->place < 0 && publish && adapt_coord_set_flag(c, name, 0.0f)) h->place = c->flag_count - 1;
  return h->place;
}
float adapt_choreo_flag_by(adapt_choreo_context *ctx, adapt_flag_handle *h, const char *name) {
  int i = flag_place(ctx->coord, h, name, false);
  return i >= 0 ? ctx->coord->flags[i].value : 0.0f;
}
void adapt_choreo_set_flag_by(adapt_choreo_context *ctx, adapt_flag_handle *h, const char *name, float value) {
  int i = flag_place(ctx->coord, h, name, true);
  if (i >= 0) ctx->coord->flags[i].value = value;
}
void adapt_choreo_raise(adapt_choreo_context *ctx, const char *event) { push_event(ctx->coord, event, ctx->node); }
bool adapt_choreo_set_weight(adapt_choreo_context *ctx, const char *weight, float target, float rate) {
  return adapt_coord_set_weight(ctx->coord, weight, target, rate, NULL);
}

int adapt_choreo_send(adapt_choreo_context *ctx, const adapt_message *msg) {
  int taken = adapt_coord_send(ctx->coord, NULL, msg, NULL);
  return taken < 0 ? 0 : taken;
}

/* ---- weights -------------------------------------------------------------- */

static int weight_index(const adapt_coord *c, const char *name, adapt_error *err) {
  int k = adapt_graph_find_weight(c->graph, name);
  if (k < 0) {
    char list[256] = "";
    size_t len = 0;
    for (int i = 0; i < c->graph->weight_count && len < sizeof list - 1; i++)
      len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", i ? ", " : "", c->graph->weight_names[i]);
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "graph '%s' has no weight named '%s' (weights: %s)", c->graph->name, name ? name : "?",
                    c->graph->weight_count ? list : "none");
  }
  return k;
}

bool adapt_coord_set_weight(adapt_coord *c, const char *name, float target, float rate, adapt_error *err) {
  int k = weight_index(c, name, err);
  if (k < 0) return false;
  if (!isfinite(target) || !isfinite(rate)) { adapt_error_set(err, ADAPT_ERR_INVALID, "weight '%s': values must be finite", name); return false; }
  c->w_target[k] = target < 0 ? 0 : target;
  if (rate > 0) c->w_rate[k] = rate;
  return true;
}

bool adapt_coord_set_weight_now(adapt_coord *c, const char *name, float value, adapt_error *err) {
  int k = weight_index(c, name, err);
  if (k < 0) return false;
  if (!isfinite(value)) { adapt_error_set(err, ADAPT_ERR_INVALID, "weight '%s': value must be finite", name); return false; }
  c->w_cur[k] = c->w_target[k] = value < 0 ? 0 : value;
  return true;
}

bool adapt_coord_weight(const adapt_coord *c, const char *name, float *current, float *target) {
  int k = adapt_graph_find_weight(c->graph, name);
  if (k < 0) return false;
  if (current) *current = c->w_cur[k];
  if (target) *target = c->w_target[k];
  return true;
}

/* ---- messages ---------------------------------------------------------------- */

static adapt_choreo_context context_for(adapt_coord *c, const adapt_graph_node *n, adapt_xform *scratch) {
  adapt_choreo_context ctx;
  memset(&ctx, 0, sizeof ctx);
  ctx.skeleton = c->graph->skeleton;
  ctx.model = c->graph->model;
  ctx.shadow = &n->mask;
  ctx.node = n->name;
  ctx.root_position = c->frame.position;
  ctx.root_velocity = c->frame.velocity;
  ctx.heading = c->frame.heading;
  ctx.dt = c->frame.dt;
  ctx.scratch = scratch;
  ctx.type_user = n->type->user;
  ctx.coord = c;
  ctx.ground = c->frame.ground;
  ctx.ground_ud = c->frame.ground_ud;
  ctx.character_point = c->frame.character_point;
  return ctx;
}

int adapt_coord_send(adapt_coord *c, const char *node, const adapt_message *msg, adapt_error *err) {
  const adapt_graph *g = c->graph;
  adapt_xform scratch[ADAPT_MAX_JOINTS];
  if (!msg || !msg->command || !msg->command[0]) { adapt_error_set(err, ADAPT_ERR_INVALID, "send: no command"); return -1; }
  if (node) {
    int i = adapt_graph_find_node(g, node);
    if (i < 0) { adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "send: graph '%s' has no node named '%s'", g->name, node); return -1; }
    const adapt_graph_node *n = &g->nodes[i];
    if (n->kind != ADAPT_NODE_CHOREO || !n->type->message || (n->type->commands && !adapt_choreo_accepts(n->type, msg->command))) {
      char list[200] = "";
      size_t len = 0;
      for (const char *const *k = n->kind == ADAPT_NODE_CHOREO ? n->type->commands : NULL; k && *k && len < sizeof list - 1; k++)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%s", len ? ", " : "", *k);
      adapt_error_set(err, ADAPT_ERR_INVALID, "send: node '%s' (%s) does not accept '%s' (it accepts: %s)", node,
                      n->kind == ADAPT_NODE_CHOREO ? n->type->name : "blend", msg->command, len ? list : "nothing");
      return -1;
    }
    adapt_choreo_context ctx = context_for(c, n, scratch);
    ctx.dt = 0;
    adapt_error e2;
    if (!n->type->message(c->state + n->state_offset, &ctx, msg, &e2)) {
      adapt_error_set(err, e2.status, "node '%s': %s", node, e2.message);
      return -1;
    }
    return 1;
  }
  int taken = 0;
  for (int s = 0; s < g->slot_count; s++) {
    const adapt_graph_node *n = &g->nodes[g->slot_node[s]];
    if (!n->type->message || !adapt_choreo_accepts(n->type, msg->command)) continue;
    adapt_choreo_context ctx = context_for(c, n, scratch);
    ctx.dt = 0;
    adapt_error e2;
    if (!n->type->message(c->state + n->state_offset, &ctx, msg, &e2)) {
      adapt_error_set(err, e2.status, "node '%s': %s", n->name, e2.message);
      return -1;
    }
    taken++;
  }
  if (!taken) adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "send: no node of graph '%s' accepts '%s'", g->name, msg->command);
  return taken ? taken : -1;
}

/* ---- evaluation ---------------------------------------------------------------- */

static float input_weight(const adapt_coord *c, const adapt_graph_input *in) {
  if (in->weight < 0) return in->constant;
  float w = c->w_cur[in->weight];
  if (in->complement) w = 1.0f - w;
  return w < 0 ? 0 : w;
}

/* Normalized weights the blend gives its inputs at one joint (as the kernel). */
static void joint_weights(const adapt_blend_input *in, int n, int j, float *w) {
  if (n == 1) { w[0] = !in[0].covers || in[0].covers[j] ? 1.0f : 0.0f; return; } /* (what the loop below gives one input) */
  float sum = 0;
  int any = -1;
  for (int i = 0; i < n; i++) {
    w[i] = 0;
    if (in[i].covers && !in[i].covers[j]) continue;
    if (any < 0) any = i;
    if (in[i].weight > ADAPT_WEIGHT_EPSILON) { w[i] = in[i].weight; sum += w[i]; }
  }
  if (sum > 0) for (int i = 0; i < n; i++) w[i] /= sum;
  else if (any >= 0) w[any] = 1;
}

void adapt_coord_update(adapt_coord *c, const adapt_coord_frame *frame, adapt_coord_scratch *s, adapt_xform *out,
                        adapt_root_motion *root_motion) {
  const adapt_graph *g = c->graph;
  const adapt_skeleton *sk = g->skeleton;
  const int J = sk->joint_count, S = g->slot_count;
  c->frame = *frame;
  c->stats.updated = c->stats.skipped = 0;
  if (root_motion) *root_motion = (adapt_root_motion){{0, 0, 0}, 0};
  if (!scratch_fit(s, g->node_count, J, S, c->track)) { adapt_pose_rest(sk, out); return; }

  /* 1. weights toward their targets */
  for (int w = 0; w < g->weight_count; w++) {
    float d = c->w_target[w] - c->w_cur[w], step = c->w_rate[w] * frame->dt;
    c->w_cur[w] = fabsf(d) <= step ? c->w_target[w] : c->w_cur[w] + (d > 0 ? step : -step);
  }

  /* 2. which nodes the output needs */
  bool needed[ADAPT_MAX_NODES] = {false};
  needed[g->output] = true;
  for (int s2 = 0; s2 < g->slot_count; s2++) { /* busy choreographers finish what they started */
    const adapt_graph_node *n = &g->nodes[g->slot_node[s2]];
    if (n->type->busy && n->type->busy(c->state + n->state_offset)) needed[g->slot_node[s2]] = true;
  }
  for (int k = g->node_count - 1; k >= 0; k--) {
    int i = g->order[k];
    if (!needed[i]) continue;
    const adapt_graph_node *n = &g->nodes[i];
    if (n->kind == ADAPT_NODE_CHOREO) {
      if (n->input >= 0) needed[n->input] = true;
      continue;
    }
    /* a weighted input covering every joint (a layer over a whole body)
       leaves nothing for the faded ones: no joint-by-joint test */
    bool all = false;
    for (int x = 0; x < n->input_count; x++)
      if (input_weight(c, &n->inputs[x]) > ADAPT_WEIGHT_EPSILON) {
        needed[n->inputs[x].from] = true;
        if (g->nodes[n->inputs[x].from].mask.covered_count == J) all = true;
      }
    if (all) continue;
    uint8_t covered[ADAPT_MAX_JOINTS];
    memset(covered, 0, (size_t)J);
    for (int x = 0; x < n->input_count; x++) {
      if (!(input_weight(c, &n->inputs[x]) > ADAPT_WEIGHT_EPSILON)) continue;
      const adapt_joint_mask *m = &g->nodes[n->inputs[x].from].mask;
      for (int q = 0; q < m->covered_count; q++) covered[m->joints[q]] = 1;
    }
    for (int x = 0; x < n->input_count; x++) { /* a faded-out input still fills what no other covers */
      if (input_weight(c, &n->inputs[x]) > ADAPT_WEIGHT_EPSILON) continue;
      const adapt_joint_mask *m = &g->nodes[n->inputs[x].from].mask;
      for (int q = 0; q < m->covered_count && !needed[n->inputs[x].from]; q++)
        if (!covered[m->joints[q]]) needed[n->inputs[x].from] = true;
    }
  }

  /* 3. evaluate in order */
  adapt_root_motion delta[ADAPT_MAX_NODES];
  bool has_delta[ADAPT_MAX_NODES];
  /* each node's result: its own buffers, or a blend of one input its input's
     (a layer whose choreographer is off passes the body on without a copy) */
  const adapt_xform *view[ADAPT_MAX_NODES];
  const uint8_t *view_cov[ADAPT_MAX_NODES];
  bool view_all[ADAPT_MAX_NODES]; /* the view covers every joint (its coverage need not be read) */
  view[g->output] = s->pose + (size_t)g->output * J; /* (the output is always evaluated) */
  view_cov[g->output] = s->covers + (size_t)g->output * J;
  const bool track = c->track && s->contrib;
  for (int k = 0; k < g->node_count; k++) {
    int i = g->order[k];
    const adapt_graph_node *n = &g->nodes[i];
    adapt_xform *pose = s->pose + (size_t)i * J;
    uint8_t *cov = s->covers + (size_t)i * J;
    view[i] = pose;
    view_cov[i] = cov;
    view_all[i] = false;
    float *contrib = track ? s->contrib + (size_t)i * J * S : NULL;
    delta[i] = (adapt_root_motion){{0, 0, 0}, 0};
    has_delta[i] = false;
    c->ran[i] = needed[i] && n->kind == ADAPT_NODE_CHOREO;
    if (!needed[i]) {
      if (n->kind == ADAPT_NODE_CHOREO) c->stats.skipped++;
      continue;
    }
    if (n->kind == ADAPT_NODE_CHOREO) {
      adapt_choreo_context ctx = context_for(c, n, s->tmp);
      void *state = c->state + n->state_offset;
      const adapt_xform *in = n->input >= 0 ? view[n->input] : NULL;
      c->stats.updated++;
      if (n->type->kind == ADAPT_FILTER) {
        memcpy(pose, in, sizeof(adapt_xform) * (size_t)J);
        memcpy(cov, view_cov[n->input], (size_t)J);
        view_all[i] = view_all[n->input];
        n->type->update(state, &ctx, in, pose);
        delta[i] = delta[n->input];
        has_delta[i] = has_delta[n->input];
        if (contrib) memcpy(contrib, s->contrib + (size_t)n->input * J * S, sizeof(float) * (size_t)J * S);
        continue;
      }
      adapt_xform *shadow = c->shadow[n->slot];
      n->type->update(state, &ctx, in, shadow);
      if (n->mask.covered_count == J) { /* the shadow is the whole pose, in joint order: read in place */
        view[i] = shadow;
        view_cov[i] = n->mask.covers;
        view_all[i] = true;
      } else {
        memcpy(cov, n->mask.covers, (size_t)J);
        for (int q = 0; q < n->mask.covered_count; q++) pose[n->mask.joints[q]] = shadow[q];
        for (int j = 0; j < J; j++) if (!cov[j]) pose[j] = sk->rest[j];
      }
      int root = 0;
      if (n->mask.covers[root]) {
        if (n->type->kind == ADAPT_GENERATOR) { delta[i] = (adapt_root_motion){ctx.root_delta, ctx.root_turn}; has_delta[i] = ctx.has_root_delta; }
        else { delta[i] = delta[n->input]; has_delta[i] = has_delta[n->input]; }
      }
      if (contrib) {
        memset(contrib, 0, sizeof(float) * (size_t)J * S);
        for (int q = 0; q < n->mask.covered_count; q++) contrib[n->mask.joints[q] * S + n->slot] = 1.0f;
      }
      continue;
    }
    /* blend */
    adapt_blend_input ins[ADAPT_MAX_BLEND_INPUTS];
    int m = 0, from[ADAPT_MAX_BLEND_INPUTS];
    for (int x = 0; x < n->input_count; x++) {
      int f = n->inputs[x].from;
      if (!needed[f]) continue;
      from[m] = f;
      ins[m].pose = view[f];
      /* an input covering every joint needs no per-joint test (the kernel's fast path) */
      ins[m].covers = g->nodes[f].mask.covered_count == J ? NULL : view_cov[f];
      ins[m].weight = input_weight(c, &n->inputs[x]);
      m++;
    }
    if (m == 0) { adapt_pose_rest(sk, pose); memset(cov, 0, (size_t)J); continue; }
    if (m == 1 && !track) { view[i] = view[from[0]]; view_cov[i] = view_cov[from[0]]; view_all[i] = view_all[from[0]]; } /* what a blend of one would copy */
    else {
      adapt_blend_job job = {J, m, ins, sk->rest, pose, cov, track ? s->blend_w : NULL};
      adapt_blend_run(&job);
      for (int x = 0; x < m && !view_all[i]; x++) view_all[i] = view_all[from[x]]; /* the union of what the inputs cover */
    }
    float rw[ADAPT_MAX_BLEND_INPUTS];
    joint_weights(ins, m, 0, rw);
    for (int x = 0; x < m; x++)
      if (rw[x] > 0 && has_delta[from[x]]) {
        delta[i].travel = adapt_v3_add(delta[i].travel, adapt_v3_scale(delta[from[x]].travel, rw[x]));
        delta[i].turn += delta[from[x]].turn * rw[x];
        has_delta[i] = true;
      }
    if (contrib) {
      memset(contrib, 0, sizeof(float) * (size_t)J * S);
      for (int j = 0; j < J; j++)
        for (int x = 0; x < m; x++) {
          float w = s->blend_w[j * m + x];
          if (w <= 0) continue;
          const float *src = s->contrib + (size_t)from[x] * J * S + (size_t)j * S;
          for (int q = 0; q < S; q++) contrib[j * S + q] += w * src[q];
        }
    }
  }

  /* 4. the output */
  const adapt_xform *res = view[g->output];
  const uint8_t *cov = view_cov[g->output];
  if (view_all[g->output]) memcpy(out, res, sizeof(adapt_xform) * (size_t)J);
  else for (int j = 0; j < J; j++) out[j] = cov[j] ? res[j] : sk->rest[j];
  if (root_motion && has_delta[g->output]) *root_motion = delta[g->output];
  if (track && c->contrib) memcpy(c->contrib, s->contrib + (size_t)g->output * J * S, sizeof(float) * (size_t)J * S);
}

bool adapt_coord_node_ran(const adapt_coord *c, int node) { return node >= 0 && node < c->graph->node_count && c->ran[node]; }

adapt_coord_stats adapt_coord_last_stats(const adapt_coord *c) { return c->stats; }

void adapt_coord_track_contributions(adapt_coord *c, bool on) {
  if (on && !c->contrib) c->contrib = calloc((size_t)c->graph->skeleton->joint_count * (size_t)(c->graph->slot_count + 1), sizeof(float));
  c->track = on && c->contrib;
}

bool adapt_coord_contributions(const adapt_coord *c, float *out, int cap) {
  int need = c->graph->skeleton->joint_count * c->graph->slot_count;
  if (!c->track || !c->contrib || cap < need) return false;
  memcpy(out, c->contrib, sizeof(float) * (size_t)need);
  return true;
}

size_t adapt_coord_bytes(const adapt_coord *c) { return block_size(c->graph); }
