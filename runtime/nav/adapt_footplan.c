/*
** adapt_footplan.c -- the footstep planner (see adapt_footplan.h).
*/
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nav/adapt_footplan.h"

#define GRID 0.04f                      /* metres: placements closer than this are one state */
#define HEADING_BINS 48                 /* 7.5 degrees */
#define EPSILON 1.5f

typedef struct node {
  adapt_footprint p;                    /* the footprint just placed (the next step's support) */
  int parent;                           /* -1 for the two start states */
  float g;
  int steps;
} node;

typedef struct slot { uint64_t key; int node; } slot; /* node < 0: empty */

typedef struct heap_item { float f; int node; } heap_item;

typedef struct search {
  node *nodes;
  int count, cap;
  slot *table;
  uint32_t mask;
  heap_item *heap;
  int heap_count;
} search;


static uint64_t key_of(const adapt_footprint *p) {
  int64_t ix = (int64_t)lrintf(p->x / GRID), iz = (int64_t)lrintf(p->z / GRID);
  int64_t ih = (int64_t)lrintf(adapt_wrap_angle(p->heading) / (2 * ADAPT_PI / HEADING_BINS));
  ih = ((ih % HEADING_BINS) + HEADING_BINS) % HEADING_BINS;
  return ((uint64_t)(ix & 0xFFFFFF) << 40) | ((uint64_t)(iz & 0xFFFFFF) << 16) | ((uint64_t)ih << 1) | (uint64_t)p->foot;
}

/* The table slot for key: its own, or the empty one it would go in. */
static slot *find(search *s, uint64_t key) {
  uint32_t h = (uint32_t)((key * 0x9E3779B97F4A7C15ull) >> 32) & s->mask;
  while (s->table[h].node >= 0 && s->table[h].key != key) h = (h + 1) & s->mask;
  return &s->table[h];
}

static void push(search *s, float f, int n) {
  int i = s->heap_count++;
  while (i > 0) {
    int up = (i - 1) / 2;
    if (s->heap[up].f <= f) break;
    s->heap[i] = s->heap[up];
    i = up;
  }
  s->heap[i] = (heap_item){f, n};
}

static int pop(search *s) {
  int top = s->heap[0].node;
  heap_item last = s->heap[--s->heap_count];
  int i = 0;
  for (;;) {
    int c = 2 * i + 1;
    if (c >= s->heap_count) break;
    if (c + 1 < s->heap_count && s->heap[c + 1].f < s->heap[c].f) c++;
    if (s->heap[c].f >= last.f) break;
    s->heap[i] = s->heap[c];
    i = c;
  }
  if (s->heap_count > 0) s->heap[i] = last;
  return top;
}

/* Where the body stands over footprint p and the other foot beside it. */
static void stance_middle(const adapt_gait_limits *g, const adapt_footprint *p, float *x, float *z) {
  float side = p->foot == ADAPT_FOOT_LEFT ? 1.0f : -1.0f; /* the other foot is to the other side */
  float lx = cosf(p->heading), lz = -sinf(p->heading);
  *x = p->x - side * lx * 0.5f * g->hip_width;
  *z = p->z - side * lz * 0.5f * g->hip_width;
}

/* Whether p's whole sole stands at one height; its height into p->y. */
static bool sole_stands(const adapt_footplan_request *r, adapt_footprint *p, float near) {
  float y;
  if (!r->walkable(r->ud, p->x, p->z, near, &y)) return false;
  float c[4][2];
  adapt_footprint_sole(r->limits, p, c);
  for (int i = 0; i < 4; i++) {
    float yc;
    if (!r->walkable(r->ud, c[i][0], c[i][1], near, &yc) || fabsf(yc - y) > 0.02f) return false;
  }
  p->y = y;
  return true;
}

/* The placement of the other foot `length` ahead of support, `width` toward its own side, turned outward by `turn`. */
static adapt_footprint place(const adapt_footprint *support, float length, float width, float turn) {
  adapt_footprint p;
  p.foot = support->foot == ADAPT_FOOT_LEFT ? ADAPT_FOOT_RIGHT : ADAPT_FOOT_LEFT;
  float side = p.foot == ADAPT_FOOT_LEFT ? 1.0f : -1.0f;
  float fx = sinf(support->heading), fz = cosf(support->heading), lx = fz, lz = -fx;
  p.x = support->x + length * fx + side * width * lx;
  p.z = support->z + length * fz + side * width * lz;
  p.heading = adapt_wrap_angle(support->heading + side * turn);
  p.y = support->y;
  p.duration = 0;
  return p;
}

bool adapt_footplan(const adapt_footplan_request *r, adapt_footprint *out, int cap, adapt_footplan_result *res) {
  memset(res, 0, sizeof *res);
  const adapt_gait_limits *g = r->limits;
  float radius = r->goal_radius > 0 ? r->goal_radius : 0.15f;
  if (hypotf(0.5f * (r->feet[0].x + r->feet[1].x) - r->goal_x, 0.5f * (r->feet[0].z + r->feet[1].z) - r->goal_z) <= radius) return true; /* there */
  int cap_nodes = r->max_nodes > 0 ? r->max_nodes : 60000;
  /* the placements tried from every support */
  const float deg = ADAPT_PI / 180.0f, hw = g->hip_width;
  const float lengths[] = {-0.6f * g->max_back, 0.0f, 0.2f * g->max_length, 0.4f * g->max_length, 0.55f * g->max_length,
                           0.7f * g->max_length, 0.8f * g->max_length, 0.9f * g->max_length, g->max_length};
  const float widths[] = {0.0f, 0.5f * hw, hw, 1.8f * hw};
  float turns[] = {-20 * deg, -10 * deg, 0, 10 * deg, 20 * deg, 35 * deg, 0 /* toward the goal, per support */};
  const int fixed_turns = 6;
  search s = {0};
  s.cap = cap_nodes;
  uint32_t size = 1;
  while (size < (uint32_t)cap_nodes * 2u) size <<= 1;
  s.mask = size - 1;
  s.nodes = malloc(sizeof(node) * (size_t)s.cap);
  s.table = malloc(sizeof(slot) * size);
  s.heap = malloc(sizeof(heap_item) * (size_t)s.cap);
  if (!s.nodes || !s.table || !s.heap) {
    free(s.nodes); free(s.table); free(s.heap);
    snprintf(res->why, sizeof res->why, "plan_footsteps: out of memory");
    return false;
  }
  for (uint32_t i = 0; i < size; i++) s.table[i].node = -1;
  /* two starts: either foot may step first (the state is the foot that stays) */
  for (int k = 0; k < 2; k++) {
    s.nodes[s.count] = (node){r->feet[k], -1, 0, 0};
    slot *sl = find(&s, key_of(&r->feet[k]));
    sl->key = key_of(&r->feet[k]);
    sl->node = s.count;
    float mx, mz;
    stance_middle(g, &r->feet[k], &mx, &mz);
    push(&s, EPSILON * fmaxf(0, hypotf(mx - r->goal_x, mz - r->goal_z) - radius) / (0.9f * g->max_length), s.count);
    s.count++;
  }
  int found = -1;
  float closest = INFINITY; /* metres from the goal of the nearest stance expanded */
  while (s.heap_count > 0) {
    int n = pop(&s);
    node cur = s.nodes[n];
    slot *mine = find(&s, key_of(&cur.p));
    if (mine->node != n) continue; /* a cheaper way here was found since */
    res->expanded++;
    /* the body's middle after the other foot joins this one: at the goal? */
    {
      float sx, sz;
      stance_middle(g, &cur.p, &sx, &sz);
      float d = hypotf(sx - r->goal_x, sz - r->goal_z);
      closest = fminf(closest, d);
      if (cur.parent >= 0 && d <= radius) { found = n; break; }
    }
    /* the turn that points the next foot at the goal (feet line up on a beam) */
    float side = cur.p.foot == ADAPT_FOOT_LEFT ? -1.0f : 1.0f; /* the next foot's side */
    float toward = side * adapt_wrap_angle(atan2f(r->goal_x - cur.p.x, r->goal_z - cur.p.z) - cur.p.heading);
    turns[fixed_turns] = fminf(g->max_turn_out, fmaxf(-g->max_turn_in, toward));
    for (size_t a = 0; a < sizeof lengths / sizeof lengths[0]; a++)
      for (size_t b = 0; b < sizeof widths / sizeof widths[0]; b++)
        for (size_t c = 0; c < sizeof turns / sizeof turns[0]; c++) {
          if (lengths[a] < 0 && (turns[c] != 0 || widths[b] == 0)) continue; /* back steps: straight, apart */
          adapt_footprint p = place(&cur.p, lengths[a], widths[b], turns[c]);
          if (!adapt_footstep_reachable(g, &cur.p, &p, NULL, 0)) continue;
          if (!sole_stands(r, &p, cur.p.y) || !adapt_footstep_reachable(g, &cur.p, &p, NULL, 0)) continue; /* again, with its height */
          float dw = (widths[b] - hw) / (hw > 0 ? hw : 1);
          float cost = 1.0f + 1.2f * fabsf(turns[c]) + 0.15f * dw * dw + (lengths[a] < 0 ? 0.6f : 0.0f) + (lengths[a] == 0 ? 0.3f : 0.0f);
          float gn = cur.g + cost;
          uint64_t key = key_of(&p);
          slot *sl = find(&s, key);
          if (sl->node >= 0 && s.nodes[sl->node].g <= gn) continue;
          if (s.count == s.cap || s.heap_count == s.cap) goto budget;
          s.nodes[s.count] = (node){p, n, gn, cur.steps + 1};
          sl->key = key;
          sl->node = s.count;
          float sx, sz;
          stance_middle(g, &p, &sx, &sz);
          float h = fmaxf(0, hypotf(sx - r->goal_x, sz - r->goal_z) - radius) / (0.9f * g->max_length);
          push(&s, gn + EPSILON * h, s.count);
          s.count++;
        }
  }
budget:
  if (found < 0) {
    if (s.heap_count == 0)
      snprintf(res->why, sizeof res->why, "plan_footsteps: no footholds lead to the goal (the closest stance is %.2f m from it, %d placements searched)",
               closest, res->expanded);
    else
      snprintf(res->why, sizeof res->why, "plan_footsteps: no way to the goal found within the search budget (%d placements; the closest stance is %.2f m from it)",
               cap_nodes, closest);
    free(s.nodes); free(s.table); free(s.heap);
    return false;
  }
  int steps = s.nodes[found].steps;
  adapt_footprint close = place(&s.nodes[found].p, 0, hw, 0); /* the trailing foot alongside */
  bool closing = sole_stands(r, &close, s.nodes[found].p.y) && adapt_footstep_reachable(g, &s.nodes[found].p, &close, NULL, 0);
  if (steps + (closing ? 1 : 0) > cap) {
    snprintf(res->why, sizeof res->why, "plan_footsteps: the plan takes %d steps, more than %d", steps + (closing ? 1 : 0), cap);
    free(s.nodes); free(s.table); free(s.heap);
    return false;
  }
  for (int n = found, i = steps - 1; i >= 0; n = s.nodes[n].parent, i--) out[i] = s.nodes[n].p;
  if (closing) out[steps++] = close;
  res->count = steps;
  free(s.nodes); free(s.table); free(s.heap);
  return true;
}

bool adapt_foot_patches_walkable(const void *ud, float x, float z, float near, float *y) {
  const adapt_foot_patches *ps = ud;
  bool found = false;
  float best = -INFINITY, top = isnan(near) ? INFINITY : near + 0.5f;
  for (int i = 0; i < ps->count; i++) {
    const adapt_foot_patch *p = &ps->patch[i];
    float dx = x - p->x, dz = z - p->z, c = cosf(p->heading), s = sinf(p->heading);
    float lx = c * dx - s * dz, lz = s * dx + c * dz; /* into the patch's own axes */
    if (fabsf(lx) > p->half_x || fabsf(lz) > p->half_z) continue;
    if (p->top <= top && p->top > best) { best = p->top; found = true; }
  }
  if (found) *y = best;
  return found;
}
