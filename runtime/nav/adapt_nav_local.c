/*
** adapt_nav_local.c -- the mesh-free navigation backend: predictive local
** steering toward straight-line goals among circle and box obstacles.
**
** Each step every moving agent scores candidate velocities (its preferred
** velocity, rings of directions and speeds around it, its current velocity,
** standing still) by the time to the first collision with a neighbour (which
** is assumed to take half the avoiding, the reciprocal trick of RVO) or an
** obstacle, and by how far the candidate strays from the preferred and the
** current velocity; it picks the cheapest, limited by its acceleration.
** Neighbours come from a uniform grid rebuilt every step. Overlaps with
** obstacles left by integration are pushed out.
**
** A goal that cannot be seen (an obstacle lies across the straight line) is
** reached through waypoints: the shortest way through the corners of the
** obstacles grown by the agent's radius (a visibility graph, searched with A*
** and its edges tested as it goes), each waypoint let go once the next one
** is in sight. Worlds with more than PLAN_MAX_OBSTACLES obstacles steer
** straight at the goal (the graph's cost grows with the square of corners).
**
** Jams: an agent that has barely moved for JAM_SECONDS while still far from
** its goal backs off -- a waypoint behind it and a little to its right, kept
** until reached -- every other time it jams, by turns that depend on its slot,
** so half of a jam steps back and the other half gets through (a circle of
** agents meeting in its centre packs into a ring no one can leave, and
** whatever all of them do alike keeps it one).
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nav/adapt_nav_backend.h"

#define PLAN_MAX_OBSTACLES 64
#define MAX_WAYPOINTS 16
#define JAM_SECONDS 1.5f

typedef struct local_agent {
  bool alive, moving;
  adapt_vec3 pos, vel, goal;
  adapt_vec3 way[MAX_WAYPOINTS]; /* waypoints before the goal */
  int way_count, way_next;
  unsigned plan_version;         /* the obstacles' version the way was planned on */
  float jammed;                  /* seconds it has barely moved while far from its goal */
  int jams;                      /* how often it was jammed (whether it backs off alternates) */
  float hold;                    /* > 0: the waypoint it heads for is kept until reached (or this runs out) */
  float radius, max_speed, max_accel;
  int quality;              /* 1..4: how many velocities it weighs (rings x directions) */
  float separation;         /* m/s of push from a neighbour at contact, fading to 0 at 3 radii */
} local_agent;

typedef struct local_obstacle {
  bool alive, box;
  float x, z, radius;       /* circle; for boxes the bounding radius */
  float hx, hz, c, s;       /* box half extents and rotation (cos, sin of yaw) */
} local_obstacle;

typedef struct local_nav {
  adapt_nav_local_desc desc;
  int cap;
  local_agent *agents;
  local_obstacle *obstacles;
  int obstacle_count, obstacle_cap;
  unsigned version;         /* bumped when an obstacle comes or goes */
  int steps;
  /* neighbour grid */
  float cell;
  int *cell_head, *next, grid_w, grid_h;
  float grid_x0, grid_z0;
} local_nav;

static void l_destroy(void *self) {
  local_nav *n = self;
  free(n->agents); free(n->obstacles); free(n->cell_head); free(n->next);
  free(n);
}

static bool l_add_agent(void *self, int slot, const adapt_nav_agent_desc *d, adapt_error *err) {
  (void)err;
  local_nav *n = self;
  local_agent *a = &n->agents[slot];
  memset(a, 0, sizeof *a);
  a->alive = true;
  a->pos = d->position;
  a->radius = d->radius;
  a->max_speed = d->max_speed;
  a->max_accel = d->max_accel;
  a->quality = d->quality;
  a->separation = d->separation_set ? d->separation : 0.0f;
  return true;
}

static bool l_set_params(void *self, int slot, const adapt_nav_agent_desc *d, adapt_error *err) {
  (void)err;
  local_agent *a = &((local_nav *)self)->agents[slot];
  a->radius = d->radius;
  a->max_speed = d->max_speed;
  a->max_accel = d->max_accel;
  a->quality = d->quality;
  a->separation = d->separation_set ? d->separation : 0.0f;
  return true;
}

static void l_remove_agent(void *self, int slot) { ((local_nav *)self)->agents[slot].alive = false; }

/* Signed distance from (x, z) to an obstacle's surface, and the outward normal. */
static float obstacle_distance(const local_obstacle *o, float x, float z, float *nx, float *nz) {
  if (!o->box) {
    float dx = x - o->x, dz = z - o->z, d = sqrtf(dx * dx + dz * dz);
    if (d > 1e-6f) { *nx = dx / d; *nz = dz / d; } else { *nx = 1; *nz = 0; }
    return d - o->radius;
  }
  float dx = x - o->x, dz = z - o->z;
  float lx = o->c * dx + o->s * dz, lz = -o->s * dx + o->c * dz; /* into the box frame */
  float qx = fabsf(lx) - o->hx, qz = fabsf(lz) - o->hz;
  float ox = qx > 0 ? qx : 0, oz = qz > 0 ? qz : 0;
  float outside = sqrtf(ox * ox + oz * oz), inside = qx > qz ? (qx < 0 ? qx : 0) : (qz < 0 ? qz : 0);
  float gx, gz; /* gradient in the box frame */
  if (outside > 0) { gx = (lx < 0 ? -ox : ox) / outside; gz = (lz < 0 ? -oz : oz) / outside; }
  else if (qx > qz) { gx = lx < 0 ? -1.0f : 1.0f; gz = 0; }
  else { gx = 0; gz = lz < 0 ? -1.0f : 1.0f; }
  *nx = o->c * gx - o->s * gz;
  *nz = o->s * gx + o->c * gz;
  return outside + inside;
}

static bool inside_obstacle(const local_nav *n, float x, float z, float margin) {
  for (int i = 0; i < n->obstacle_count; i++) {
    float nx, nz;
    if (n->obstacles[i].alive && obstacle_distance(&n->obstacles[i], x, z, &nx, &nz) < margin) return true;
  }
  return false;
}

/* A straight segment from a to b clear of obstacles by margin? Sampled. */
static bool segment_clear(const local_nav *n, adapt_vec3 a, adapt_vec3 b, float margin) {
  float len = sqrtf((b.x - a.x) * (b.x - a.x) + (b.z - a.z) * (b.z - a.z));
  int steps = (int)(len / 0.1f) + 1;
  for (int k = 0; k <= steps; k++) {
    float t = (float)k / (float)steps;
    if (inside_obstacle(n, a.x + (b.x - a.x) * t, a.z + (b.z - a.z) * t, margin)) return false;
  }
  return true;
}

/* The corners a way may turn at: each live obstacle grown by margin (a box's
** four corners, eight points around a circle), those clear of every
** obstacle by radius. Returns the count (at most cap). */
static int plan_corners(const local_nav *n, float radius, float margin, adapt_vec3 *out, int cap) {
  int k = 0;
  for (int i = 0; i < n->obstacle_count && k < cap; i++) {
    const local_obstacle *o = &n->obstacles[i];
    if (!o->alive) continue;
    for (int c = 0; c < (o->box ? 4 : 8) && k < cap; c++) {
      float x, z;
      if (o->box) {
        float lx = (c & 1 ? 1.0f : -1.0f) * (o->hx + margin), lz = (c & 2 ? 1.0f : -1.0f) * (o->hz + margin);
        x = o->x + o->c * lx - o->s * lz;
        z = o->z + o->s * lx + o->c * lz;
      } else {
        float a = (float)c * ADAPT_PI / 4, r = (o->radius + margin) / cosf(ADAPT_PI / 8);
        x = o->x + r * cosf(a);
        z = o->z + r * sinf(a);
      }
      if (!inside_obstacle(n, x, z, radius)) out[k++] = adapt_v3(x, 0, z);
    }
  }
  return k;
}

/* The shortest way from a to b through the corners, by A* over the
** visibility graph (an edge is there when the segment is clear by radius;
** tested when its end is first reached). Writes the turning points between
** a and b into way; false when b cannot be reached that way (or there are
** too many obstacles to plan among, or more turns than cap). */
static bool plan_way(const local_nav *n, adapt_vec3 a, adapt_vec3 b, float radius, adapt_vec3 *way, int cap, int *count) {
  *count = 0;
  int live = 0;
  for (int i = 0; i < n->obstacle_count; i++) live += n->obstacles[i].alive;
  if (live == 0 || live > PLAN_MAX_OBSTACLES) return false;
  enum { MAXN = 2 + PLAN_MAX_OBSTACLES * 8 };
  adapt_vec3 node[MAXN];
  float g[MAXN];
  int from[MAXN];
  bool closed[MAXN];
  node[0] = a;
  node[1] = b;
  int nn = 2 + plan_corners(n, radius, radius + 0.1f, node + 2, MAXN - 2);
  for (int i = 0; i < nn; i++) { g[i] = INFINITY; from[i] = -1; closed[i] = false; }
  g[0] = 0;
#define H(i) sqrtf((node[i].x - b.x) * (node[i].x - b.x) + (node[i].z - b.z) * (node[i].z - b.z))
  for (;;) {
    int u = -1;
    float best = INFINITY;
    for (int i = 0; i < nn; i++)
      if (!closed[i] && g[i] + H(i) < best) { best = g[i] + H(i); u = i; }
    if (u < 0) return false;
    if (u == 1) break;
    closed[u] = true;
    for (int v = 1; v < nn; v++) {
      if (closed[v]) continue;
      float dx = node[v].x - node[u].x, dz = node[v].z - node[u].z, w = sqrtf(dx * dx + dz * dz);
      if (g[u] + w >= g[v]) continue;
      if (!segment_clear(n, node[u], node[v], radius)) continue;
      g[v] = g[u] + w;
      from[v] = u;
    }
  }
#undef H
  int turns = 0;
  for (int v = from[1]; v > 0; v = from[v]) turns++;
  if (turns > cap) return false;
  int k = turns;
  for (int v = from[1]; v > 0; v = from[v]) way[--k] = node[v];
  *count = turns;
  return true;
}

/* The way to the agent's goal from where it is: none when the goal is in
** sight (or no way round is found: it steers straight, as before planning). */
static void plan_agent(local_nav *n, local_agent *a) {
  a->way_count = a->way_next = 0;
  a->plan_version = n->version;
  if (segment_clear(n, a->pos, a->goal, a->radius)) return;
  int count;
  if (plan_way(n, a->pos, a->goal, a->radius, a->way, MAX_WAYPOINTS, &count)) a->way_count = count;
}

static bool l_set_goal(void *self, int slot, adapt_vec3 goal, bool snap, adapt_vec3 *used, adapt_error *err) {
  local_nav *n = self;
  local_agent *a = &n->agents[slot];
  if (inside_obstacle(n, goal.x, goal.z, a->radius)) {
    if (!snap) { adapt_error_set(err, ADAPT_ERR_INVALID, "navigation (local): the goal is inside an obstacle"); return false; }
    /* push the goal out along the obstacle normals */
    for (int it = 0; it < 16; it++)
      for (int i = 0; i < n->obstacle_count; i++) {
        float nx, nz, d;
        if (!n->obstacles[i].alive) continue;
        d = obstacle_distance(&n->obstacles[i], goal.x, goal.z, &nx, &nz);
        if (d < a->radius + 0.05f) { goal.x += nx * (a->radius + 0.05f - d); goal.z += nz * (a->radius + 0.05f - d); }
      }
    if (inside_obstacle(n, goal.x, goal.z, a->radius)) { adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "navigation (local): no free place near the goal"); return false; }
  }
  goal.y = a->pos.y;
  a->goal = goal;
  a->moving = true;
  plan_agent(n, a);
  *used = goal;
  return true;
}

static void l_stop(void *self, int slot) { local_nav *n = self; n->agents[slot].moving = false; }
static void l_set_speed(void *self, int slot, float s) { ((local_nav *)self)->agents[slot].max_speed = s; }
static void l_teleport(void *self, int slot, adapt_vec3 p) { local_nav *n = self; n->agents[slot].pos = p; n->agents[slot].vel = adapt_v3(0, 0, 0); n->agents[slot].moving = false; n->agents[slot].way_count = 0; }

static void build_grid(local_nav *n) {
  float x0 = 1e30f, z0 = 1e30f, x1 = -1e30f, z1 = -1e30f;
  for (int i = 0; i < n->cap; i++) {
    if (!n->agents[i].alive) continue;
    x0 = fminf(x0, n->agents[i].pos.x); x1 = fmaxf(x1, n->agents[i].pos.x);
    z0 = fminf(z0, n->agents[i].pos.z); z1 = fmaxf(z1, n->agents[i].pos.z);
  }
  n->cell = n->desc.neighbour_distance;
  n->grid_x0 = x0; n->grid_z0 = z0;
  int w = x1 >= x0 ? (int)((x1 - x0) / n->cell) + 1 : 1, h = z1 >= z0 ? (int)((z1 - z0) / n->cell) + 1 : 1;
  if ((long)w * h > 1 << 20) { w = 1024; h = 1024; n->cell = fmaxf((x1 - x0), (z1 - z0)) / 1023.0f + 1e-3f; }
  if (w * h > n->grid_w * n->grid_h) {
    free(n->cell_head);
    n->cell_head = malloc(sizeof(int) * (size_t)(w * h));
  }
  n->grid_w = w; n->grid_h = h;
  if (!n->cell_head) { n->grid_w = n->grid_h = 0; return; }
  for (int i = 0; i < w * h; i++) n->cell_head[i] = -1;
  for (int i = 0; i < n->cap; i++) {
    if (!n->agents[i].alive) continue;
    int cx = (int)((n->agents[i].pos.x - x0) / n->cell), cz = (int)((n->agents[i].pos.z - z0) / n->cell);
    int c = cz * w + cx;
    n->next[i] = n->cell_head[c];
    n->cell_head[c] = i;
  }
}

/* Time until circles at relative position p (of b from a) with relative
** velocity v first touch at distance r; INFINITY if never; 0 if they
** overlap and close in (moving apart from an overlap is no collision: else
** every way out of a packed crowd cost as much as pushing in, and it froze). */
static float time_to_collision(float px, float pz, float vx, float vz, float r) {
  float c = px * px + pz * pz - r * r;
  float a = vx * vx + vz * vz, b = px * vx + pz * vz; /* |p + v t| = r */
  if (c < 0) return b < 0 ? 0.0f : INFINITY;
  if (a < 1e-9f || b >= 0) return INFINITY;
  float disc = b * b - a * c;
  if (disc < 0) return INFINITY;
  return (-b - sqrtf(disc)) / a;
}

/* A waypoint behind the agent (3 radii back, one to its right), kept until
** reached or for 3 s: the jam rule's step back. */
static void back_off(local_nav *n, local_agent *a) {
  adapt_vec3 to = a->way_next < a->way_count ? a->way[a->way_next] : a->goal;
  float tx = to.x - a->pos.x, tz = to.z - a->pos.z, tl = sqrtf(tx * tx + tz * tz);
  if (tl < 1e-3f) return;
  tx /= tl; tz /= tl;
  /* right of a heading (x, z) with y up is (-z, x) */
  adapt_vec3 p = adapt_v3(a->pos.x - tx * 3 * a->radius - tz * a->radius, a->pos.y, a->pos.z - tz * 3 * a->radius + tx * a->radius);
  if (inside_obstacle(n, p.x, p.z, a->radius)) return;
  if (a->way_next > 0) a->way[--a->way_next] = p;
  else if (a->way_count < MAX_WAYPOINTS) {
    memmove(&a->way[1], &a->way[0], sizeof(adapt_vec3) * (size_t)a->way_count);
    a->way[0] = p;
    a->way_count++;
  } else return;
  a->hold = 3.0f;
}

static void l_step(void *self, float dt) {
  local_nav *n = self;
  n->steps++;
  /* ways: planned again when the obstacles changed; a waypoint is let go
     when reached or when what comes after it is in sight (looked for every
     sixth step, agents spread over the six) */
  for (int i = 0; i < n->cap; i++) {
    local_agent *a = &n->agents[i];
    if (!a->alive || !a->moving) continue;
    if (a->plan_version != n->version) plan_agent(n, a);
    float gx = a->goal.x - a->pos.x, gz = a->goal.z - a->pos.z, gd = sqrtf(gx * gx + gz * gz);
    float speed = sqrtf(a->vel.x * a->vel.x + a->vel.z * a->vel.z);
    a->jammed = speed < 0.1f * a->max_speed && gd > 4 * a->radius + 0.5f ? a->jammed + dt : 0;
    if (a->hold > 0) a->hold -= dt;
    if (a->jammed > JAM_SECONDS) {
      a->jammed = 0;
      if ((i + a->jams++) % 2 == 1) back_off(n, a);
    }
    while (a->way_next < a->way_count) {
      adapt_vec3 w = a->way[a->way_next], after = a->way_next + 1 < a->way_count ? a->way[a->way_next + 1] : a->goal;
      float dx = w.x - a->pos.x, dz = w.z - a->pos.z;
      bool reached = dx * dx + dz * dz < (a->radius + 0.25f) * (a->radius + 0.25f);
      if (!reached && (a->hold > 0 || (n->steps + i) % 6 != 0 || !segment_clear(n, a->pos, after, a->radius))) break;
      a->hold = 0;
      a->way_next++;
    }
  }
  build_grid(n);
  adapt_vec3 *newv = malloc(sizeof(adapt_vec3) * (size_t)n->cap);
  if (!newv) return;
  const float horizon = n->desc.time_horizon, ohorizon = n->desc.obstacle_horizon;
  for (int i = 0; i < n->cap; i++) {
    local_agent *a = &n->agents[i];
    newv[i] = a->vel;
    if (!a->alive) continue;
    adapt_vec3 pref = adapt_v3(0, 0, 0);
    if (a->moving) {
      adapt_vec3 to = a->way_next < a->way_count ? a->way[a->way_next] : a->goal;
      float gx = a->goal.x - a->pos.x, gz = a->goal.z - a->pos.z;
      float dx = to.x - a->pos.x, dz = to.z - a->pos.z, d = sqrtf(dx * dx + dz * dz);
      float speed = fminf(a->max_speed, sqrtf(gx * gx + gz * gz) * 1.5f); /* slow down on arrival */
      if (d > 1e-4f) pref = adapt_v3(dx / d * speed, 0, dz / d * speed);
    }
    /* neighbours within the grid cells around */
    int nb[64], nn = 0;
    if (n->grid_w > 0) {
      int cx = (int)((a->pos.x - n->grid_x0) / n->cell), cz = (int)((a->pos.z - n->grid_z0) / n->cell);
      for (int gz = cz - 1; gz <= cz + 1; gz++)
        for (int gx = cx - 1; gx <= cx + 1; gx++) {
          if (gx < 0 || gz < 0 || gx >= n->grid_w || gz >= n->grid_h) continue;
          for (int j = n->cell_head[gz * n->grid_w + gx]; j >= 0 && nn < 64; j = n->next[j])
            if (j != i) {
              float dx = n->agents[j].pos.x - a->pos.x, dz = n->agents[j].pos.z - a->pos.z;
              if (dx * dx + dz * dz < n->desc.neighbour_distance * n->desc.neighbour_distance) nb[nn++] = j;
            }
        }
    }
    /* separation: a push away from close neighbours, on the preferred velocity */
    if (a->separation > 0 && a->moving)
      for (int k = 0; k < nn; k++) {
        const local_agent *b = &n->agents[nb[k]];
        float dx = a->pos.x - b->pos.x, dz = a->pos.z - b->pos.z, dd = sqrtf(dx * dx + dz * dz), range = 3 * (a->radius + b->radius);
        if (dd < 1e-4f || dd > range) continue;
        float w = a->separation * (1 - dd / range);
        pref.x += dx / dd * w;
        pref.z += dz / dd * w;
      }
    /* candidates */
    adapt_vec3 cand[48];
    int nc = 0;
    cand[nc++] = pref;
    cand[nc++] = a->vel;
    cand[nc++] = adapt_v3(0, 0, 0);
    float base = atan2f(pref.z, pref.x);
    if (pref.x == 0 && pref.z == 0) base = atan2f(a->vel.z, a->vel.x);
    /* quality (RecastDemo's four presets in spirit): rings of speeds x directions */
    static const int rings[5] = {3, 1, 2, 3, 3}, dirs[5] = {14, 6, 10, 12, 14};
    const int q = a->quality >= 1 && a->quality <= 4 ? a->quality : 4;
    static const float speeds[3] = {1.0f, 0.6f, 0.3f};
    for (int s = 0; s < rings[q]; s++)
      for (int k = 0; k < dirs[q] && nc < 48; k++) {
        float ang = base + (float)((k + 1) / 2) * (k % 2 ? 1.0f : -1.0f) * (ADAPT_PI / (float)(dirs[q] / 2));
        float sp = a->max_speed * speeds[s];
        cand[nc++] = adapt_v3(cosf(ang) * sp, 0, sinf(ang) * sp);
      }
    float best = INFINITY;
    adapt_vec3 choice = pref;
    for (int c = 0; c < nc; c++) {
      adapt_vec3 v = cand[c];
      float tmin = INFINITY;
      for (int k = 0; k < nn; k++) {
        const local_agent *b = &n->agents[nb[k]];
        /* reciprocal: each avoids half, so test against 2v - v_self */
        float vx = 2 * v.x - a->vel.x - b->vel.x, vz = 2 * v.z - a->vel.z - b->vel.z;
        /* b relative to a moves by -(vx, vz) */
        float t = time_to_collision(b->pos.x - a->pos.x, b->pos.z - a->pos.z, -vx, -vz, a->radius + b->radius);
        if (t < tmin) tmin = t;
      }
      float tobs = INFINITY;
      for (int o = 0; o < n->obstacle_count; o++) {
        const local_obstacle *ob = &n->obstacles[o];
        if (!ob->alive) continue;
        /* march along the candidate over the obstacle horizon */
        for (int s = 1; s <= 8; s++) {
          float t = ohorizon * (float)s / 8.0f, nx, nz;
          if (obstacle_distance(ob, a->pos.x + v.x * t, a->pos.z + v.z * t, &nx, &nz) < a->radius) { if (t < tobs) tobs = t; break; }
        }
      }
      /* straying from the preferred direction and slowing down both cost; so
         sliding along a wall beats standing in front of it */
      float dcx = v.x - a->vel.x, dcz = v.z - a->vel.z, vs = sqrtf(v.x * v.x + v.z * v.z), ps = sqrtf(pref.x * pref.x + pref.z * pref.z);
      float cost;
      if (ps < 1e-4f) cost = vs / fmaxf(a->max_speed, 1e-3f);               /* no goal: stay */
      else {
        float cosang = vs > 1e-4f ? (v.x * pref.x + v.z * pref.z) / (vs * ps) : 0.0f;
        /* keep to the right (a convention: symmetric encounters, a circle of
           agents meeting in its centre, turn into a vortex instead of a jam) */
        float left = vs > 1e-4f ? (pref.z * v.x - pref.x * v.z) / (vs * ps) : 0.0f;
        cost = 1.5f * (1.0f - cosang) + 1.0f * fabsf(ps - vs) / fmaxf(a->max_speed, 1e-3f) + (left > 0 ? 0.4f * left : 0.0f);
      }
      cost += 0.3f * sqrtf(dcx * dcx + dcz * dcz) / fmaxf(a->max_speed, 1e-3f);
      if (tmin < horizon) cost += 1.5f * (horizon / fmaxf(tmin, 1e-3f) - 1.0f);
      if (tobs < ohorizon) cost += 3.0f * (ohorizon / fmaxf(tobs, 1e-3f));
      if (cost < best) { best = cost; choice = v; }
    }
    /* limited acceleration */
    float ax = choice.x - a->vel.x, az = choice.z - a->vel.z, amag = sqrtf(ax * ax + az * az), lim = a->max_accel * dt;
    if (amag > lim) { ax *= lim / amag; az *= lim / amag; }
    newv[i] = adapt_v3(a->vel.x + ax, 0, a->vel.z + az);
  }
  for (int i = 0; i < n->cap; i++) {
    local_agent *a = &n->agents[i];
    if (!a->alive) continue;
    a->vel = newv[i];
    a->pos.x += a->vel.x * dt;
    a->pos.z += a->vel.z * dt;
  }
  /* steering is soft: a few passes push overlapping agents apart (half each) */
  build_grid(n);
  for (int iter = 0; iter < 4 && n->grid_w > 0; iter++) {
    for (int i = 0; i < n->cap; i++) {
      local_agent *a = &n->agents[i];
      if (!a->alive) continue;
      int cx = (int)((a->pos.x - n->grid_x0) / n->cell), cz = (int)((a->pos.z - n->grid_z0) / n->cell);
      for (int gz = cz - 1; gz <= cz + 1; gz++)
        for (int gx = cx - 1; gx <= cx + 1; gx++) {
          if (gx < 0 || gz < 0 || gx >= n->grid_w || gz >= n->grid_h) continue;
          for (int j = n->cell_head[gz * n->grid_w + gx]; j >= 0; j = n->next[j]) {
            if (j <= i) continue;
            local_agent *b = &n->agents[j];
            float dx = b->pos.x - a->pos.x, dz = b->pos.z - a->pos.z, d = sqrtf(dx * dx + dz * dz), r = a->radius + b->radius;
            if (d >= r) continue;
            if (d < 1e-5f) { float ang = (float)i * 2.399963f; dx = cosf(ang); dz = sinf(ang); d = 1e-5f; }
            else { dx /= d; dz /= d; }
            float h = 0.5f * (r - d);
            a->pos.x -= dx * h; a->pos.z -= dz * h;
            b->pos.x += dx * h; b->pos.z += dz * h;
          }
        }
    }
  }
  for (int i = 0; i < n->cap; i++) {
    local_agent *a = &n->agents[i];
    if (!a->alive) continue;
    for (int o = 0; o < n->obstacle_count; o++) { /* push out of obstacles */
      float nx, nz, d;
      if (!n->obstacles[o].alive) continue;
      d = obstacle_distance(&n->obstacles[o], a->pos.x, a->pos.z, &nx, &nz);
      if (d < a->radius) { a->pos.x += nx * (a->radius - d); a->pos.z += nz * (a->radius - d); }
    }
  }
  free(newv);
}

static adapt_vec3 l_position(const void *self, int slot) { return ((const local_nav *)self)->agents[slot].pos; }
static adapt_vec3 l_velocity(const void *self, int slot) { return ((const local_nav *)self)->agents[slot].vel; }

static bool l_find_path(void *self, adapt_vec3 from, adapt_vec3 to, adapt_vec3 *pts, int cap, int *count, adapt_error *err) {
  local_nav *n = self;
  if (inside_obstacle(n, to.x, to.z, 0) || inside_obstacle(n, from.x, from.z, 0)) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "navigation (local): an end of the path is inside an obstacle");
    return false;
  }
  if (cap < 2) { *count = 0; adapt_error_set(err, ADAPT_ERR_BUFFER, "navigation: the path needs 2 points"); return false; }
  /* the way through the obstacles' corners when the line is blocked (else,
     or with too many obstacles to plan among, the straight line: the
     backend steers around what lies between) */
  adapt_vec3 way[MAX_WAYPOINTS];
  int turns = 0;
  if (!segment_clear(n, from, to, 0.3f) && !plan_way(n, from, to, 0.3f, way, MAX_WAYPOINTS, &turns)) turns = 0;
  if (cap < turns + 2) { *count = 0; adapt_error_set(err, ADAPT_ERR_BUFFER, "navigation: the path has more than %d corners", cap); return false; }
  pts[0] = from;
  for (int k = 0; k < turns; k++) { pts[k + 1] = way[k]; pts[k + 1].y = from.y; }
  pts[turns + 1] = to;
  *count = turns + 2;
  return true;
}

static bool l_nearest(void *self, adapt_vec3 p, adapt_vec3 *out) {
  local_nav *n = self;
  if (inside_obstacle(n, p.x, p.z, 0)) return false;
  *out = p;
  return true;
}

static bool l_random_point(void *self, adapt_vec3 c, float r, double (*u01)(void *), void *rng, adapt_vec3 *out) {
  local_nav *n = self;
  for (int tries = 0; tries < 64; tries++) {
    float ang = (float)(u01(rng) * 2 * ADAPT_PI), rad = r * sqrtf((float)u01(rng));
    adapt_vec3 p = adapt_v3(c.x + rad * cosf(ang), c.y, c.z + rad * sinf(ang));
    if (!inside_obstacle(n, p.x, p.z, 0.3f)) { *out = p; return true; }
  }
  return false;
}

static int add_obstacle(local_nav *n, local_obstacle o, adapt_error *err) {
  n->version++;
  for (int i = 0; i < n->obstacle_count; i++)
    if (!n->obstacles[i].alive) { n->obstacles[i] = o; return i; }
  if (n->obstacle_count == n->obstacle_cap) {
    int cap = n->obstacle_cap ? n->obstacle_cap * 2 : 16;
    local_obstacle *no = realloc(n->obstacles, sizeof(local_obstacle) * (size_t)cap);
    if (!no) { adapt_error_set(err, ADAPT_ERR_NOMEM, "navigation (local): out of memory"); return -1; }
    n->obstacles = no;
    n->obstacle_cap = cap;
  }
  n->obstacles[n->obstacle_count] = o;
  return n->obstacle_count++;
}

static int l_add_box(void *self, adapt_vec3 c, adapt_vec3 half, float yaw, adapt_error *err) {
  local_obstacle o = {true, true, c.x, c.z, sqrtf(half.x * half.x + half.z * half.z), half.x, half.z, cosf(yaw), sinf(yaw)};
  return add_obstacle(self, o, err);
}

static int l_add_cylinder(void *self, adapt_vec3 base, float radius, float height, adapt_error *err) {
  (void)height;
  local_obstacle o = {true, false, base.x, base.z, radius, 0, 0, 1, 0};
  return add_obstacle(self, o, err);
}

static bool l_remove_obstacle(void *self, int id) {
  local_nav *n = self;
  if (id < 0 || id >= n->obstacle_count || !n->obstacles[id].alive) return false;
  n->obstacles[id].alive = false;
  n->version++;
  return true;
}

static void l_debug_draw(const void *self, void (*line)(void *, adapt_vec3, adapt_vec3, adapt_vec3), void *ud) {
  const local_nav *n = self;
  for (int i = 0; i < n->obstacle_count; i++) {
    const local_obstacle *o = &n->obstacles[i];
    if (!o->alive) continue;
    for (int k = 0; k < 16; k++) {
      float a0 = (float)k * ADAPT_PI / 8, a1 = (float)(k + 1) * ADAPT_PI / 8;
      adapt_vec3 p0, p1;
      if (o->box) { /* the box outline, corner by corner */
        if (k >= 4) break;
        static const float cx[5] = {1, -1, -1, 1, 1}, cz[5] = {1, 1, -1, -1, 1};
        float x0 = cx[k] * o->hx, z0 = cz[k] * o->hz, x1 = cx[k + 1] * o->hx, z1 = cz[k + 1] * o->hz;
        p0 = adapt_v3(o->x + o->c * x0 - o->s * z0, 0.05f, o->z + o->s * x0 + o->c * z0);
        p1 = adapt_v3(o->x + o->c * x1 - o->s * z1, 0.05f, o->z + o->s * x1 + o->c * z1);
      } else {
        p0 = adapt_v3(o->x + o->radius * cosf(a0), 0.05f, o->z + o->radius * sinf(a0));
        p1 = adapt_v3(o->x + o->radius * cosf(a1), 0.05f, o->z + o->radius * sinf(a1));
      }
      line(ud, p0, p1, adapt_v3(0.9f, 0.4f, 0.1f));
    }
  }
}

static const adapt_nav_backend_vt local_vt = {
  "local", l_destroy, l_add_agent, l_remove_agent, l_set_goal, l_stop, l_set_speed, l_teleport, l_step,
  l_position, l_velocity, l_find_path, l_nearest, l_random_point, l_add_box, l_add_cylinder, l_remove_obstacle,
  l_debug_draw, l_set_params, NULL, NULL,
};

adapt_nav *adapt_nav_make_local(const adapt_nav_local_desc *desc, adapt_error *err) {
  local_nav *n = calloc(1, sizeof *n);
  if (!n) { adapt_error_set(err, ADAPT_ERR_NOMEM, "navigation (local): out of memory"); return NULL; }
  if (desc) n->desc = *desc;
  if (n->desc.max_agents <= 0) n->desc.max_agents = 1024;
  if (n->desc.time_horizon <= 0) n->desc.time_horizon = 2.0f;
  if (n->desc.obstacle_horizon <= 0) n->desc.obstacle_horizon = 1.0f;
  if (n->desc.neighbour_distance <= 0) n->desc.neighbour_distance = 6.0f;
  n->cap = n->desc.max_agents;
  n->agents = calloc((size_t)n->cap, sizeof(local_agent));
  n->next = calloc((size_t)n->cap, sizeof(int));
  if (!n->agents || !n->next) { l_destroy(n); adapt_error_set(err, ADAPT_ERR_NOMEM, "navigation (local): out of memory"); return NULL; }
  return adapt_nav_wrap(&local_vt, n, n->cap, err);
}
