/*
** adapt_steer.c -- the standard scenarios and the metric-taking runner.
*/
#include "adapt_steer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "nav/adapt_nav.h"

const char *const adapt_steer_builtin_names[] = {
  "oncoming", "crossing", "overtaking", "doorway", "doorway_two_way", "bottleneck", "hallway", "circle", "random", NULL,
};

bool adapt_steer_builtin(const char *name, int n, uint64_t seed, adapt_steer_scenario *out, adapt_error *err) {
  memset(out, 0, sizeof *out);
  adapt_scenario_builder b = adapt_scenario_builder_make(out, seed);
  snprintf(out->name, sizeof out->name, "%s", name ? name : "");
  out->time_limit = 60;
  const float r = 0.3f;
  if (!name) name = "";
  if (!strcmp(name, "oncoming")) {
    adapt_scenario_set_bounds(out, -12, 12, -4, 4);
    adapt_scenario_add_agent(&b, adapt_v3(-8, 0, 0), adapt_v3(8, 0, 0), r, 1.4f);
    adapt_scenario_add_agent(&b, adapt_v3(8, 0, 0.1f), adapt_v3(-8, 0, 0.1f), r, 1.4f);
  } else if (!strcmp(name, "crossing")) {
    adapt_scenario_set_bounds(out, -12, 12, -12, 12);
    adapt_scenario_add_agent(&b, adapt_v3(-8, 0, 0), adapt_v3(8, 0, 0), r, 1.4f);
    adapt_scenario_add_agent(&b, adapt_v3(0, 0, -8), adapt_v3(0, 0, 8), r, 1.4f);
  } else if (!strcmp(name, "overtaking")) {
    adapt_scenario_set_bounds(out, -12, 12, -3, 3);
    adapt_scenario_add_agent(&b, adapt_v3(-9, 0, 0), adapt_v3(9, 0, 0), r, 1.8f);
    adapt_scenario_add_agent(&b, adapt_v3(-6, 0, 0.05f), adapt_v3(9, 0, 1.2f), r, 0.7f);
  } else if (!strcmp(name, "doorway") || !strcmp(name, "doorway_two_way")) {
    adapt_scenario_set_bounds(out, -10, 10, -8, 8);
    adapt_scenario_add_box(&b, -0.2f, 0.2f, -8, -0.6f, 2, 0); /* a wall with a 1.2 m door */
    adapt_scenario_add_box(&b, -0.2f, 0.2f, 0.6f, 8, 2, 0);
    adapt_scenario_add_agent(&b, adapt_v3(-6, 0, 1.5f), adapt_v3(6, 0, 1.5f), r, 1.4f);
    adapt_scenario_add_agent(&b, adapt_v3(-6, 0, -1.5f), adapt_v3(6, 0, -1.5f), r, 1.4f);
    if (!strcmp(name, "doorway_two_way")) {
      adapt_scenario_add_agent(&b, adapt_v3(6, 0, 0.5f), adapt_v3(-6, 0, 0.5f), r, 1.4f);
      adapt_scenario_add_agent(&b, adapt_v3(6, 0, -0.5f), adapt_v3(-6, 0, -0.5f), r, 1.4f);
    }
  } else if (!strcmp(name, "bottleneck")) {
    if (n <= 0) n = 20;
    adapt_scenario_set_bounds(out, -12, 12, -8, 8);
    adapt_scenario_add_box(&b, -0.2f, 0.2f, -8, -0.6f, 2, 0);
    adapt_scenario_add_box(&b, -0.2f, 0.2f, 0.6f, 8, 2, 0);
    for (int i = 0; i < n; i++) adapt_scenario_add_agent(&b, adapt_scenario_free_point(&b, -10, -2, -6, 6, r + 0.1f, true), adapt_v3(8, 0, 0), r, 1.4f);
    /* all to one exit point would crowd the goal: spread the goals */
    for (int i = 0; i < out->agent_count; i++) out->agents[i].goal = out->agents[i].goals[0] = adapt_v3(6 + (float)(i % 4), 0, -3 + 2 * (float)(i / 4 % 4));
    out->time_limit = 120;
  } else if (!strcmp(name, "hallway")) {
    if (n <= 0) n = 10;
    adapt_scenario_set_bounds(out, -16, 16, -4, 4);
    adapt_scenario_add_box(&b, -15, 15, 2, 2.4f, 2, 0);
    adapt_scenario_add_box(&b, -15, 15, -2.4f, -2, 2, 0);
    for (int i = 0; i < n; i++) {
      bool east = i % 2 == 0;
      float z = -1.4f + 2.8f * (float)((i / 2) % 5) / 4.0f;
      adapt_scenario_add_agent(&b, adapt_v3(east ? -13.0f - (float)(i / 10) : 13.0f + (float)(i / 10), 0, z), adapt_v3(east ? 13.0f : -13.0f, 0, -z), r, 1.4f);
    }
  } else if (!strcmp(name, "circle")) {
    if (n <= 0) n = 20;
    float radius = fmaxf(8.0f, (float)n * 0.9f / (2 * ADAPT_PI));
    adapt_scenario_set_bounds(out, -radius - 3, radius + 3, -radius - 3, radius + 3);
    for (int i = 0; i < n; i++) {
      float a = (float)i / (float)n * 2 * ADAPT_PI;
      adapt_scenario_add_agent(&b, adapt_v3(radius * cosf(a), 0, radius * sinf(a)), adapt_v3(-radius * cosf(a), 0, -radius * sinf(a)), r, 1.4f);
    }
    out->time_limit = 60 + radius * 2;
  } else if (!strcmp(name, "random")) {
    if (n <= 0) n = 50;
    adapt_scenario_set_bounds(out, -16, 16, -16, 16);
    for (int k = 0; k < 4; k++) adapt_scenario_add_circle(&b, adapt_v3(k & 1 ? 6.0f : -6.0f, 0, k & 2 ? 6.0f : -6.0f), 1.0f, 2);
    for (int i = 0; i < n; i++) {
      adapt_vec3 s0 = adapt_scenario_free_point(&b, -14, 14, -14, 14, r + 0.15f, true);
      adapt_scenario_add_agent(&b, s0, adapt_scenario_free_point(&b, -14, 14, -14, 14, r + 0.15f, false), r, 1.4f);
    }
    out->time_limit = 90;
  } else {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "steer: no standard scenario named '%s' (oncoming, crossing, overtaking, doorway, doorway_two_way, bottleneck, hallway, circle, random)", name);
    adapt_scenario_builder_done(&b);
    return false;
  }
  adapt_scenario_builder_done(&b);
  if (b.failed) { adapt_steer_free(out); adapt_error_set(err, ADAPT_ERR_NOMEM, "steer: out of memory"); return false; }
  return true;
}

static bool scenario_triangles(const adapt_steer_scenario *s, float **verts, int *nv, int **tris, int *nt) {
  int maxv = 4 + s->obstacle_count * 24, maxt = 2 + s->obstacle_count * 32; /* 10-sided circles: 20 side + 8 top triangles */
  *verts = malloc(sizeof(float) * 3 * (size_t)maxv);
  *tris = malloc(sizeof(int) * 3 * (size_t)maxt);
  if (!*verts || !*tris) { free(*verts); free(*tris); return false; }
  int v = 0, t = 0;
#define V(X, Y, Z) ((*verts)[v * 3] = (X), (*verts)[v * 3 + 1] = (Y), (*verts)[v * 3 + 2] = (Z), v++)
#define T(A, B, C) ((*tris)[t * 3] = (A), (*tris)[t * 3 + 1] = (B), (*tris)[t * 3 + 2] = (C), t++)
  /* the ground: the world's bounds, grown to every start and goal (some
  ** files' bounds miss the agents: circle-10's are [-200, -100]^2) */
  float x0 = s->bounds_min.x, x1 = s->bounds_max.x, z0 = s->bounds_min.z, z1 = s->bounds_max.z;
  for (int i = 0; i < s->agent_count; i++) {
    const adapt_steer_agent *a = &s->agents[i];
    x0 = fminf(x0, fminf(a->start.x, a->goal.x)); x1 = fmaxf(x1, fmaxf(a->start.x, a->goal.x));
    z0 = fminf(z0, fminf(a->start.z, a->goal.z)); z1 = fmaxf(z1, fmaxf(a->start.z, a->goal.z));
  }
  x0 -= 2; x1 += 2; z0 -= 2; z1 += 2;
  V(x0, 0, z0); V(x0, 0, z1); V(x1, 0, z1); V(x1, 0, z0);
  T(0, 1, 2); T(0, 2, 3);
  for (int i = 0; i < s->obstacle_count; i++) {
    const adapt_steer_obstacle *o = &s->obstacles[i];
    int sides = o->circle ? 10 : 4, base = v;
    float h = fmaxf(o->height, 1.0f);
    for (int k = 0; k < sides; k++) {
      float px, pz;
      if (o->circle) { /* circumscribed: an inscribed polygon's sides cut 5 % of the radius off the circle */
        float a = (float)k / (float)sides * 2 * ADAPT_PI, r = o->radius / cosf(ADAPT_PI / (float)sides);
        px = o->center.x + r * cosf(a); pz = o->center.z + r * sinf(a);
      }
      else {
        static const float cx[4] = {-1, -1, 1, 1}, cz[4] = {-1, 1, 1, -1};
        float lx = cx[k] * o->half.x, lz = cz[k] * o->half.z, c = cosf(o->yaw), sn = sinf(o->yaw);
        px = o->center.x + c * lx + sn * lz;
        pz = o->center.z - sn * lx + c * lz;
      }
      V(px, 0, pz);
      V(px, h, pz);
    }
    for (int k = 0; k < sides; k++) { /* sides and a fan on top */
      int a = base + k * 2, b = base + ((k + 1) % sides) * 2;
      T(a, a + 1, b + 1); T(a, b + 1, b);
      if (k >= 1 && k + 1 < sides) T(base + 1, base + k * 2 + 1, base + (k + 1) * 2 + 1);
    }
  }
#undef V
#undef T
  *nv = v;
  *nt = t;
  return true;
}

/* A hash grid of items (agents, obstacles) for the contact count. */
typedef struct grid { float cell; int *head, *next, *item, buckets, count, cap; bool failed; } grid;

static int grid_cell(const grid *g, float v) { return (int)floorf(v / g->cell); }
static int grid_bucket(const grid *g, int cx, int cz) { return (int)(((unsigned)cx * 73856093u ^ (unsigned)cz * 19349663u) & (unsigned)(g->buckets - 1)); }

static bool grid_init(grid *g, float cell, int expected) {
  memset(g, 0, sizeof *g);
  g->cell = cell;
  g->buckets = 64;
  while (g->buckets < 2 * expected) g->buckets *= 2;
  g->head = malloc(sizeof(int) * (size_t)g->buckets);
  if (!g->head) return false;
  memset(g->head, 0xff, sizeof(int) * (size_t)g->buckets);
  return true;
}

static void grid_clear(grid *g) { memset(g->head, 0xff, sizeof(int) * (size_t)g->buckets); g->count = 0; }

/* Files item under every cell of [x0,x1]x[z0,z1]. */
static void grid_add(grid *g, float x0, float z0, float x1, float z1, int item) {
  for (int cz = grid_cell(g, z0); cz <= grid_cell(g, z1); cz++)
    for (int cx = grid_cell(g, x0); cx <= grid_cell(g, x1); cx++) {
      if (g->count == g->cap) {
        int cap = g->cap ? g->cap * 2 : 256;
        int *nn = realloc(g->next, sizeof(int) * (size_t)cap), *ni = nn ? realloc(g->item, sizeof(int) * (size_t)cap) : NULL;
        if (nn) g->next = nn;
        if (!nn || !ni) { g->failed = true; return; }
        g->item = ni;
        g->cap = cap;
      }
      int b = grid_bucket(g, cx, cz);
      g->item[g->count] = item;
      g->next[g->count] = g->head[b];
      g->head[b] = g->count++;
    }
}

static void grid_free(grid *g) { free(g->head); free(g->next); free(g->item); }

/* No agent's body over a's start (agents filed in g, cells two radii wide). */
static bool start_clear(const grid *g, const adapt_steer_scenario *s, const int *id, const adapt_vec3 *at, const adapt_steer_agent *a) {
  int cx = grid_cell(g, a->start.x), cz = grid_cell(g, a->start.z);
  for (int gz = cz - 1; gz <= cz + 1; gz++)
    for (int gx = cx - 1; gx <= cx + 1; gx++)
      for (int e = g->head[grid_bucket(g, gx, gz)]; e >= 0; e = g->next[e]) {
        int j = g->item[e];
        float dx = at[j].x - a->start.x, dz = at[j].z - a->start.z, r = a->radius + s->agents[j].radius;
        if (id[j] >= 0 && dx * dx + dz * dz < r * r) return false;
      }
  return true;
}

/* The straight-line length of an agent's goal legs, metres. */
static double agent_walk(const adapt_steer_agent *a) {
  double straight = 0;
  adapt_vec3 from = a->start;
  for (int g = 0; g < a->goal_count; g++) {
    straight += sqrt((double)(a->goals[g].x - from.x) * (a->goals[g].x - from.x) + (double)(a->goals[g].z - from.z) * (a->goals[g].z - from.z));
    from = a->goals[g];
  }
  return straight;
}

/* The time an emitted agent is owed: a file without limits' rule for one agent. */
static float emitter_time(const adapt_steer_agent *a) { return 3.0f * (float)agent_walk(a) / fmaxf(a->speed, 0.01f) + 30.0f; }

bool adapt_steer_run(const adapt_steer_scenario *s, const char *backend, float dt, adapt_steer_metrics *m, adapt_error *err) {
  memset(m, 0, sizeof *m);
  if (dt <= 0) dt = 1.0f / 60.0f;
  float max_r = 0.1f;
  for (int i = 0; i < s->agent_count; i++) max_r = fmaxf(max_r, s->agents[i].radius);
  adapt_nav *nav;
  if (!backend || !strcmp(backend, "detour")) {
    float *verts;
    int *tris, nv, nt;
    if (!scenario_triangles(s, &verts, &nv, &tris, &nt)) { adapt_error_set(err, ADAPT_ERR_NOMEM, "steer: out of memory"); return false; }
    adapt_nav_build_desc d = {0};
    d.vertices = verts; d.vertex_count = nv; d.triangles = tris; d.triangle_count = nt;
    d.agent_radius = max_r;
    d.cell_size = fminf(max_r / 5.0f, 0.2f);
    d.max_agents = s->agent_count + 8;
    /* large worlds: keep the tile count sensible */
    float extent = fmaxf(s->bounds_max.x - s->bounds_min.x, s->bounds_max.z - s->bounds_min.z);
    if (extent / d.cell_size > 3000) d.cell_size = extent / 3000;
    nav = adapt_nav_make_detour(&d, NULL, err);
    free(verts);
    free(tris);
  } else if (!strcmp(backend, "local")) {
    adapt_nav_local_desc d = {0};
    d.max_agents = s->agent_count + 8;
    nav = adapt_nav_make_local(&d, err);
    for (int i = 0; nav && i < s->obstacle_count; i++) {
      const adapt_steer_obstacle *o = &s->obstacles[i];
      if (o->circle) adapt_nav_add_cylinder(nav, o->center, o->radius, o->height, NULL);
      else adapt_nav_add_box(nav, o->center, o->half, o->yaw, NULL);
    }
  } else {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "steer: unknown backend '%s' (detour, local)", backend);
    return false;
  }
  if (!nav) return false;
  int n = s->agent_count;
  int *id = malloc(sizeof(int) * (size_t)n);
  float *arrive = malloc(sizeof(float) * (size_t)n), *len = calloc((size_t)n, sizeof(float)), *energy = calloc((size_t)n, sizeof(float));
  int *hits = calloc((size_t)n, sizeof(int));
  bool *touching = calloc((size_t)n * 2, sizeof(bool)), *touching_obstacle = touching ? touching + n : NULL;
  int *next = calloc((size_t)n, sizeof(int)); /* the goal each agent is on */
  /* emitters: agents[i] with emitter set is a slot that runs one agent after
     another; born: when the slot's agent started, emitted: how many it has run */
  float *born = calloc((size_t)n, sizeof(float));
  int *emitted = calloc((size_t)n, sizeof(int));
  bool *waiting = calloc((size_t)n, sizeof(bool)); /* an emitter between agents */
  float *since = calloc((size_t)n, sizeof(float));  /* since when it waits */
  int *queue = malloc(sizeof(int) * (size_t)n), queued = 0; /* the waiting emitters, in the order they began to wait */
  float *retry = calloc((size_t)n, sizeof(float)); /* when a failed agent tries again (0: not failed) */
  adapt_vec3 *last = malloc(sizeof(adapt_vec3) * (size_t)n);
  if (!id || !arrive || !len || !energy || !hits || !touching || !last || !next || !retry || !born || !emitted || !waiting || !queue || !since) {
    adapt_error_set(err, ADAPT_ERR_NOMEM, "steer: out of memory");
    free(id); free(arrive); free(len); free(energy); free(hits); free(touching); free(last); free(next); free(retry); free(born); free(emitted); free(waiting); free(queue); free(since);
    adapt_nav_destroy(nav);
    return false;
  }
  /* agents: cells two radii wide (a contact is within one cell); obstacles:
     filed under every cell their box, grown by the widest agent, covers */
  grid ag, og;
  bool grids = grid_init(&ag, 2 * max_r + 0.01f, n), ogrid = grid_init(&og, 2.0f, s->obstacle_count);
  for (int o = 0; grids && ogrid && o < s->obstacle_count; o++) {
    const adapt_steer_obstacle *ob = &s->obstacles[o];
    float c = fabsf(cosf(ob->yaw)), sn = fabsf(sinf(ob->yaw));
    float hx = (ob->circle ? ob->radius : c * ob->half.x + sn * ob->half.z) + max_r, hz = (ob->circle ? ob->radius : sn * ob->half.x + c * ob->half.z) + max_r;
    if ((hx / 2 + 1) * (hz / 2 + 1) > 1e6f) { ogrid = false; break; } /* absurdly large: refuse below */
    grid_add(&og, ob->center.x - hx, ob->center.z - hz, ob->center.x + hx, ob->center.z + hz, o);
  }
  if (!grids || !ogrid || ag.failed || og.failed) {
    grid_free(&ag); grid_free(&og);
    adapt_error_set(err, ADAPT_ERR_NOMEM, "steer: out of memory (or an obstacle too large to index)");
    free(id); free(arrive); free(len); free(energy); free(hits); free(touching); free(last); free(next); free(retry); free(born); free(emitted); free(waiting); free(queue); free(since);
    adapt_nav_destroy(nav);
    return false;
  }
  struct timespec w0, w1;
  clock_gettime(CLOCK_MONOTONIC, &w0);
  for (int i = 0; i < n; i++) {
    adapt_nav_agent_desc a = {0};
    a.position = s->agents[i].start;
    a.radius = s->agents[i].radius;
    a.max_speed = s->agents[i].speed;
    id[i] = adapt_nav_add_agent(nav, &a, NULL);
    arrive[i] = -1;
    if (id[i] >= 0 && !adapt_nav_set_goal(nav, id[i], s->agents[i].goal, true, NULL)) { /* counted as not arrived */ }
    last[i] = id[i] >= 0 ? adapt_nav_position(nav, id[i]) : s->agents[i].start;
    emitted[i] = 1;
  }
  for (int i = 0; i < n; i++)
    if (s->agents[i].emitter) { /* emitters start theirs in the loop, one on a spot at a time */
      if (id[i] >= 0) adapt_nav_remove_agent(nav, id[i]);
      id[i] = -1;
      emitted[i] = 0;
      waiting[i] = true;
      queue[queued++] = i;
    }
  for (int i = 0; i < n; i++)
    if (id[i] >= 0) grid_add(&ag, last[i].x, last[i].z, last[i].x, last[i].z, i);
  float t = 0;
  int arrived = 0, finished = 0; /* arrivals (an emitter's agents each count); slots done for good */
  double sum_time = 0, late_time = 0;
  for (; t < s->time_limit && finished < n; t += dt) {
    /* emitters: the next agent starts the step after the last arrived (as in
       SteerSuite's engine), once no body is over its start -- SteerSuite
       emits at once, and two emitters on one spot (simple-emitter2) put two
       bodies on top of each other, a collision of the file's making -- and
       while the run leaves it the time a file without limits would give it
       (3x its walk + 30 s), so no agent is cut off unfairly at the end (an
       emitter's first agent starts whenever its start clears) */
    int kept = 0;
    for (int q = 0; q < queued; q++) { /* the longest waiting first */
      int i = queue[q];
      const adapt_steer_agent *a = &s->agents[i];
      if (emitted[i] > 0 && t + emitter_time(a) > s->time_limit) { waiting[i] = false; finished++; continue; }
      if (!start_clear(&ag, s, id, last, a)) { queue[kept++] = i; continue; }
      adapt_nav_agent_desc d = {0};
      d.position = a->start;
      d.radius = a->radius;
      d.max_speed = a->speed;
      id[i] = adapt_nav_add_agent(nav, &d, NULL);
      waiting[i] = false;
      if (id[i] < 0) { finished++; continue; }
      adapt_nav_set_goal(nav, id[i], a->goal, true, NULL);
      next[i] = 0;
      born[i] = t;
      arrive[i] = -1;
      emitted[i]++;
      m->emit_wait = fmaxf(m->emit_wait, t - since[i]);
      last[i] = adapt_nav_position(nav, id[i]);
      grid_add(&ag, last[i].x, last[i].z, last[i].x, last[i].z, i); /* seen by the emitters after it */
    }
    queued = kept;
    adapt_nav_step(nav, dt);
    for (int i = 0; i < n; i++) {
      if (id[i] < 0) continue;
      adapt_vec3 p = adapt_nav_position(nav, id[i]), v = adapt_nav_velocity(nav, id[i]);
      len[i] += sqrtf((p.x - last[i].x) * (p.x - last[i].x) + (p.z - last[i].z) * (p.z - last[i].z));
      energy[i] += (v.x * v.x + v.z * v.z) * dt;
      last[i] = p;
      /* SteerSuite's rule: a goal is reached within the agent's radius, a
         box region's on entering it (or when navigation says it arrived:
         beside a goal others hold); then
         the next goal of its sequence, and after the last the agent leaves
         the simulation */
      const adapt_steer_agent *a = &s->agents[i];
      adapt_vec3 g = a->goals[next[i]];
      float dx = p.x - g.x, dz = p.z - g.z;
      adapt_nav_status st = adapt_nav_status_of(nav, id[i], NULL);
      const float *box = a->box[next[i]]; /* a box region's goal: reached on entering it */
      bool there = a->in_box[next[i]] ? p.x >= box[0] && p.x <= box[1] && p.z >= box[2] && p.z <= box[3] : dx * dx + dz * dz < a->radius * a->radius;
      /* a SteerSuite agent keeps at its goal until its time is up: one that
         navigation gave up on (stuck in a crowd) tries again a second later */
      if (st == ADAPT_NAV_FAILED && !there) {
        if (retry[i] == 0) retry[i] = t + 1.0f;
        else if (t >= retry[i]) { retry[i] = 0; m->retries++; adapt_nav_set_goal(nav, id[i], g, true, NULL); }
        continue;
      }
      if (!there && st != ADAPT_NAV_ARRIVED) continue;
      if (++next[i] < a->goal_count) { adapt_nav_set_goal(nav, id[i], a->goals[next[i]], true, NULL); continue; }
      arrive[i] = t + dt - born[i];
      arrived++;
      sum_time += arrive[i];
      m->max_time = fmaxf(m->max_time, arrive[i]);
      adapt_nav_remove_agent(nav, id[i]);
      id[i] = -1;
      if (a->emitter) { waiting[i] = true; since[i] = t + dt; queue[queued++] = i; } /* it runs another, at the queue's end */
      else finished++;
    }
    /* contacts: agents through a hash grid refilled each step, obstacles
       through one made at the start (a 5000-agent file was quadratic) */
    grid_clear(&ag);
    for (int i = 0; i < n; i++)
      if (id[i] >= 0) grid_add(&ag, last[i].x, last[i].z, last[i].x, last[i].z, i);
    for (int i = 0; i < n; i++) {
      if (id[i] < 0) continue;
      bool now = false;
      int cx = grid_cell(&ag, last[i].x), cz = grid_cell(&ag, last[i].z);
      for (int gz = cz - 1; gz <= cz + 1 && !now; gz++)
        for (int gx = cx - 1; gx <= cx + 1 && !now; gx++)
          for (int e = ag.head[grid_bucket(&ag, gx, gz)]; e >= 0 && !now; e = ag.next[e]) {
            int j = ag.item[e];
            if (j == i || id[j] < 0) continue;
            float dx = last[i].x - last[j].x, dz = last[i].z - last[j].z, r = s->agents[i].radius + s->agents[j].radius - 0.01f;
            now = dx * dx + dz * dz < r * r;
          }
      bool wall = false;
      int ox = grid_cell(&og, last[i].x), oz = grid_cell(&og, last[i].z);
      for (int e = og.head[grid_bucket(&og, ox, oz)]; e >= 0 && !wall; e = og.next[e])
        wall = adapt_scenario_obstacle_sdf(&s->obstacles[og.item[e]], last[i].x, last[i].z) < s->agents[i].radius - 0.01f;
      now = now || wall;
      if (now && !touching[i]) hits[i]++;
      if (wall && !touching_obstacle[i]) m->obstacle_collisions++;
      if (now) m->collision_time += dt;
      touching[i] = now;
      touching_obstacle[i] = wall;
    }
  }
  clock_gettime(CLOCK_MONOTONIC, &w1);
  if (getenv("ADAPT_STEER_DEBUG"))
    for (int i = 0; i < n; i++) {
      const char *why = NULL;
      adapt_nav_status st = id[i] >= 0 ? adapt_nav_status_of(nav, id[i], &why) : arrive[i] >= 0 ? ADAPT_NAV_ARRIVED : ADAPT_NAV_FAILED;
      adapt_vec3 g = s->agents[i].goals[next[i] < s->agents[i].goal_count ? next[i] : s->agents[i].goal_count - 1];
      fprintf(stderr, "agent %d: %s %s at (%.2f, %.2f) goal %d of %d (%.2f, %.2f)\n", i, adapt_nav_status_name(st), why ? why : "", last[i].x, last[i].z,
              next[i] + 1, s->agents[i].goal_count, g.x, g.z);
    }
  m->agents = 0;
  m->arrived = arrived;
  m->time_limit = s->time_limit;
  m->completion_time = t;
  double score = 0, straight = 0;
  for (int i = 0; i < n; i++) {
    m->agents += emitted[i] ? emitted[i] : 1; /* an emitter that never could: one that did not arrive */
    m->collisions += hits[i];
    m->path_length += len[i];
    m->energy += energy[i];
    if (id[i] >= 0) late_time += t - born[i]; /* still on its way at the end */
    if (waiting[i] && emitted[i] == 0) m->emit_wait = fmaxf(m->emit_wait, t - since[i]); /* never could start one */
    score += 50.0 * hits[i] + energy[i];
    straight += emitted[i] * agent_walk(&s->agents[i]);
  }
  score += sum_time + late_time;
  m->mean_time = arrived ? (float)(sum_time / arrived) : 0;
  m->path_ratio = straight > 1e-6 ? (float)(m->path_length / straight) : 0;
  m->composite = m->agents ? (float)(score / m->agents) : 0;
  m->wall_seconds = (double)(w1.tv_sec - w0.tv_sec) + (double)(w1.tv_nsec - w0.tv_nsec) * 1e-9;
  grid_free(&ag);
  grid_free(&og);
  free(id); free(arrive); free(len); free(energy); free(hits); free(touching); free(last); free(next); free(retry); free(born); free(emitted); free(waiting); free(queue); free(since);
  adapt_nav_destroy(nav);
  return true;
}
