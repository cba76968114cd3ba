/*
** adapt_nav.c -- the generic navigation layer over a backend: goal status,
** moving targets, arrival and stuck detection.
*/
#include "nav/adapt_nav.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "nav/adapt_nav_backend.h"

#define STUCK_SECONDS 15.0f    /* no progress for this long fails the goal (crowds are slow, not stuck) */
#define STUCK_DISTANCE 0.1f    /* ... progress means getting this much closer */
#define FOLLOW_REPLAN 0.25f    /* seconds between re-targetings of a moving target */
#define FOLLOW_TOLERANCE 0.25f /* a follower within its distance + this has arrived */
#define STALL_SECONDS 2.0f     /* this long under STALL_SPEED of its top speed: a standoff */
#define STALL_SPEED 0.15f
#define YIELD_SECONDS 1.5f     /* ... then one of the pair slows down this long */
#define YIELD_SPEED 0.2f
#define HEADON_RANGE 2.5f      /* a stalled agent heading the other way this near is a head-on standoff */
#define BACKOFF_DISTANCE 1.2f  /* ... and the one without right of way steps back this far */
#define BACKOFF_SECONDS 3.0f   /* ... and waits there this long before it goes on */

typedef struct nav_agent {
  bool alive;
  adapt_nav_agent_desc settings; /* as given, defaults filled in */
  adapt_nav_status status;
  const char *reason;
  adapt_vec3 goal;
  float arrival_radius;
  int follow;                  /* target agent, -1 none */
  float follow_distance, replan_timer;
  float best_distance, stuck_timer;
  float max_speed, radius, stall_timer, yield_timer; /* standoff breaking */
  int yields;
  float backoff_timer;         /* > 0: stepping back out of a head-on standoff */
  adapt_vec3 mark;             /* a follower: where its target was when it last gained on it */
  adapt_vec3 last_pos;         /* where it was at the last step */
} nav_agent;

typedef struct nav_obstacle {
  uint16_t generation;
  bool alive;
  int backend;                 /* the backend's id */
} nav_obstacle;

struct adapt_nav {
  const adapt_nav_backend_vt *vt;
  void *self;
  int cap, count;
  int high;                    /* one past the highest slot ever used: loops stop there */
  nav_agent *agents;
  nav_obstacle *obstacles;     /* handle slots -> backend ids */
  int obstacle_count, obstacle_cap;
  adapt_nav_link *links;       /* as built (the backend knows them by index) */
  int link_count;
};

bool adapt_nav_keep_links(adapt_nav *n, const adapt_nav_link *links, int count) {
  if (count <= 0) return true;
  n->links = malloc(sizeof *links * (size_t)count);
  if (!n->links) return false;
  memcpy(n->links, links, sizeof *links * (size_t)count);
  n->link_count = count;
  return true;
}

int adapt_nav_link_of(const adapt_nav *n, int agent, adapt_vec3 *from, adapt_vec3 *to, int *kind) {
  if (agent < 0 || agent >= n->cap || !n->agents[agent].alive || !n->vt->link_of) return -1;
  bool reversed = false;
  int l = n->vt->link_of(n->self, agent, &reversed);
  if (l < 0 || l >= n->link_count) return -1;
  if (from) *from = reversed ? n->links[l].to : n->links[l].from;
  if (to) *to = reversed ? n->links[l].from : n->links[l].to;
  if (kind) *kind = n->links[l].kind;
  return l;
}

void adapt_nav_hold(adapt_nav *n, int agent, bool hold) {
  nav_agent *a = agent >= 0 && agent < n->cap && n->agents[agent].alive ? &n->agents[agent] : NULL;
  if (!a) return;
  n->vt->set_speed(n->self, agent, hold ? 0.0f : a->max_speed);
  a->stall_timer = 0;
  a->stuck_timer = 0;
}

void adapt_nav_place(adapt_nav *n, int agent, adapt_vec3 p) {
  nav_agent *a = agent >= 0 && agent < n->cap && n->agents[agent].alive ? &n->agents[agent] : NULL;
  if (!a) return;
  adapt_nav_status was = a->status;
  n->vt->teleport(n->self, agent, p);
  if (was == ADAPT_NAV_MOVING && n->vt->set_goal(n->self, agent, a->goal, true, &a->goal, NULL)) return;
  a->status = was == ADAPT_NAV_MOVING ? ADAPT_NAV_IDLE : was;
}

void *adapt_nav_backend_self(adapt_nav *nav, const adapt_nav_backend_vt *vt) {
  return nav && nav->vt == vt ? nav->self : NULL;
}

adapt_nav *adapt_nav_wrap(const adapt_nav_backend_vt *vt, void *self, int max_agents, adapt_error *err) {
  adapt_nav *n = calloc(1, sizeof *n);
  if (n) n->agents = calloc((size_t)max_agents, sizeof(nav_agent));
  if (!n || !n->agents) {
    if (n) free(n);
    vt->destroy(self);
    adapt_error_set(err, ADAPT_ERR_NOMEM, "navigation: out of memory");
    return NULL;
  }
  n->vt = vt;
  n->self = self;
  n->cap = max_agents;
  return n;
}

void adapt_nav_destroy(adapt_nav *n) {
  if (n) free(n->links);
  if (!n) return;
  n->vt->destroy(n->self);
  free(n->agents);
  free(n->obstacles);
  free(n);
}

const char *adapt_nav_backend(const adapt_nav *n) { return n->vt->name; }

static nav_agent *agent_of(const adapt_nav *n, int a) {
  return a >= 0 && a < n->cap && n->agents[a].alive ? &n->agents[a] : NULL;
}

static bool settled(const adapt_nav_agent_desc *desc, adapt_nav_agent_desc *out, adapt_error *err);

int adapt_nav_add_agent(adapt_nav *n, const adapt_nav_agent_desc *desc, adapt_error *err) {
  int slot = -1;
  for (int i = 0; i < n->cap && slot < 0; i++)
    if (!n->agents[i].alive) slot = i;
  if (slot < 0) { adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: more than %d agents", n->cap); return -1; }
  adapt_nav_agent_desc d;
  if (!settled(desc, &d, err)) return -1;
  if (!isfinite(d.position.x) || !isfinite(d.position.y) || !isfinite(d.position.z)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: agent position must be finite");
    return -1;
  }
  if (!n->vt->add_agent(n->self, slot, &d, err)) return -1;
  nav_agent *a = &n->agents[slot];
  memset(a, 0, sizeof *a);
  a->settings = d;
  a->alive = true;
  if (slot + 1 > n->high) n->high = slot + 1;
  a->follow = -1;
  a->arrival_radius = d.arrival_radius;
  a->max_speed = d.max_speed;
  a->radius = d.radius;
  n->count++;
  return slot;
}

/* desc with its defaults filled in, each field checked against its range. */
static bool settled(const adapt_nav_agent_desc *desc, adapt_nav_agent_desc *out, adapt_error *err) {
  adapt_nav_agent_desc d = *desc;
  const struct { const char *name; float *v, fallback, lo, hi; } f[] = {
    {"radius", &d.radius, 0.3f, 0.05f, 5}, {"height", &d.height, 1.8f, 0.2f, 10}, {"max_speed", &d.max_speed, 1.4f, 0.01f, 50},
    {"max_accel", &d.max_accel, 8.0f, 0.1f, 200}, {"arrival_radius", &d.arrival_radius, 0.35f, 0.01f, 50}};
  for (size_t i = 0; i < sizeof f / sizeof f[0]; i++) {
    if (*f[i].v == 0) *f[i].v = f[i].fallback;
    if (!(*f[i].v >= f[i].lo && *f[i].v <= f[i].hi)) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: agent %s %g is outside %g..%g", f[i].name, (double)*f[i].v, (double)f[i].lo, (double)f[i].hi);
      return false;
    }
  }
  if (d.quality == 0) d.quality = 4;
  if (d.quality < 1 || d.quality > 4) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: avoidance quality %d is outside 1 (low) .. 4 (high)", d.quality);
    return false;
  }
  if (d.filter < 0 || d.filter >= ADAPT_NAV_MAX_FILTERS) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: cost table %d is outside 0..%d", d.filter, ADAPT_NAV_MAX_FILTERS - 1);
    return false;
  }
  if (d.on_arrival == 0) d.on_arrival = ADAPT_NAV_STAY;
  if (d.on_arrival != ADAPT_NAV_STAY && d.on_arrival != ADAPT_NAV_MAKE_ROOM && d.on_arrival != ADAPT_NAV_REMOVE) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: on_arrival %d is not stay, make_room or remove", d.on_arrival);
    return false;
  }
  if (d.separation_set && !(d.separation >= 0 && d.separation <= 20)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: separation %g is outside 0..20", (double)d.separation);
    return false;
  }
  *out = d;
  return true;
}

bool adapt_nav_set_agent(adapt_nav *n, int agent, const adapt_nav_agent_desc *desc, adapt_error *err) {
  nav_agent *a = agent_of(n, agent);
  if (!a) { adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: no agent %d", agent); return false; }
  adapt_nav_agent_desc d;
  if (!settled(desc, &d, err)) return false;
  d.position = n->vt->position(n->self, agent);
  d.arrival_radius = a->arrival_radius;
  if (!n->vt->set_params(n->self, agent, &d, err)) return false;
  a->settings = d;
  a->max_speed = d.max_speed;
  a->radius = d.radius;
  a->yield_timer = 0;
  return true;
}

bool adapt_nav_set_area_cost(adapt_nav *n, int filter, int kind, float cost, adapt_error *err) {
  if (filter < 0 || filter >= ADAPT_NAV_MAX_FILTERS || kind < 1 || kind > ADAPT_NAV_MAX_AREAS || !(cost > 0) || !isfinite(cost)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: an area cost needs a table 0..%d, a kind 1..%d and a cost > 0", ADAPT_NAV_MAX_FILTERS - 1, ADAPT_NAV_MAX_AREAS);
    return false;
  }
  if (!n->vt->set_area_cost) {
    adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "navigation: the %s backend has no areas (it steers without paths); build a navmesh", n->vt->name);
    return false;
  }
  return n->vt->set_area_cost(n->self, filter, kind, cost, err);
}

bool adapt_nav_agent_settings(const adapt_nav *n, int agent, adapt_nav_agent_desc *out) {
  const nav_agent *a = agent >= 0 && agent < n->cap && n->agents[agent].alive ? &n->agents[agent] : NULL;
  if (!a) return false;
  *out = a->settings;
  out->max_speed = a->max_speed; /* set_speed changes it */
  return true;
}

void adapt_nav_remove_agent(adapt_nav *n, int agent) {
  nav_agent *a = agent_of(n, agent);
  if (!a) return;
  n->vt->remove_agent(n->self, agent);
  a->alive = false;
  n->count--;
  for (int i = 0; i < n->cap; i++) /* nobody follows a removed agent */
    if (n->agents[i].alive && n->agents[i].follow == agent) {
      n->agents[i].follow = -1;
      n->agents[i].status = ADAPT_NAV_FAILED;
      n->agents[i].reason = "the followed agent was removed";
      n->vt->stop(n->self, i);
    }
}

static float flat_distance(adapt_vec3 a, adapt_vec3 b) {
  float dx = a.x - b.x, dz = a.z - b.z;
  return sqrtf(dx * dx + dz * dz);
}

static bool start_goal(adapt_nav *n, int agent, nav_agent *a, adapt_vec3 goal, bool snap, adapt_error *err) {
  adapt_vec3 used = goal;
  adapt_error e2;
  if (!n->vt->set_goal(n->self, agent, goal, snap, &used, &e2)) {
    a->status = ADAPT_NAV_FAILED;
    a->reason = e2.status == ADAPT_ERR_NOT_FOUND ? "no path to the goal" : "the goal is not on the walkable area";
    adapt_error_set(err, e2.status, "%s", e2.message);
    n->vt->stop(n->self, agent);
    return false;
  }
  a->goal = used;
  if (a->status != ADAPT_NAV_MOVING) a->last_pos = n->vt->position(n->self, agent);
  a->status = ADAPT_NAV_MOVING;
  a->reason = NULL;
  a->best_distance = flat_distance(n->vt->position(n->self, agent), used);
  a->stuck_timer = 0;
  return true;
}

bool adapt_nav_set_goal(adapt_nav *n, int agent, adapt_vec3 goal, bool snap, adapt_error *err) {
  nav_agent *a = agent_of(n, agent);
  if (!a) { adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: no agent %d", agent); return false; }
  if (!isfinite(goal.x) || !isfinite(goal.y) || !isfinite(goal.z)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: the goal must be finite");
    return false;
  }
  a->follow = -1;
  return start_goal(n, agent, a, goal, snap, err);
}

bool adapt_nav_follow(adapt_nav *n, int agent, int target, float distance, adapt_error *err) {
  nav_agent *a = agent_of(n, agent);
  if (!a || !agent_of(n, target) || agent == target) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: follow needs two different agents");
    return false;
  }
  a->follow = target;
  a->mark = n->vt->position(n->self, target);
  a->follow_distance = distance > 0 ? distance : 1.0f;
  a->replan_timer = 0;
  return start_goal(n, agent, a, n->vt->position(n->self, target), true, err);
}

void adapt_nav_stop(adapt_nav *n, int agent) {
  nav_agent *a = agent_of(n, agent);
  if (!a) return;
  a->follow = -1;
  a->status = ADAPT_NAV_IDLE;
  n->vt->stop(n->self, agent);
}

void adapt_nav_set_speed(adapt_nav *n, int agent, float speed) {
  nav_agent *a = agent_of(n, agent);
  if (!a || !(speed > 0) || !isfinite(speed)) return;
  a->max_speed = speed;
  if (a->yield_timer <= 0) n->vt->set_speed(n->self, agent, speed);
}

void adapt_nav_teleport(adapt_nav *n, int agent, adapt_vec3 p) {
  nav_agent *a = agent_of(n, agent);
  if (!a) return;
  n->vt->teleport(n->self, agent, p);
  a->status = ADAPT_NAV_IDLE;
  a->follow = -1;
}

static void make_room(adapt_nav *n);

/*
** Head-on standoffs (two streams meeting in a door or a corridor too narrow
** to pass, each waiting for the other, which courtesy by slowing down does
** not undo) are broken by giving way: a stalled agent with an agent ahead of
** it, within HEADON_RANGE, heading the other way and having right of way,
** steps back BACKOFF_DISTANCE the way it came and waits BACKOFF_SECONDS,
** then goes on. Right of way: fewer times given way first, then the lower
** slot, so the side that gave way goes first the next time. True when i
** stepped back.
*/
static bool give_way(adapt_nav *n, int i, nav_agent *a, adapt_vec3 p) {
  float gx = a->goal.x - p.x, gz = a->goal.z - p.z, gl = sqrtf(gx * gx + gz * gz);
  if (gl < 1e-3f) return false;
  gx /= gl; gz /= gl;
  for (int j = 0; j < n->high; j++) {
    nav_agent *b = &n->agents[j];
    if (j == i || !b->alive || b->status != ADAPT_NAV_MOVING || b->backoff_timer > 0) continue;
    adapt_vec3 q = n->vt->position(n->self, j);
    float dx = q.x - p.x, dz = q.z - p.z;
    if (dx * dx + dz * dz > HEADON_RANGE * HEADON_RANGE || dx * gx + dz * gz <= 0) continue; /* near, and ahead */
    float hx = b->goal.x - q.x, hz = b->goal.z - q.z, hl = sqrtf(hx * hx + hz * hz);
    if (hl < 1e-3f || (hx * gx + hz * gz) / hl > -0.5f) continue;                         /* heading the other way */
    if (b->yields > a->yields || (b->yields == a->yields && j > i)) continue;              /* it gives way, not i */
    adapt_vec3 back = adapt_v3(p.x - gx * BACKOFF_DISTANCE, p.y, p.z - gz * BACKOFF_DISTANCE), used;
    if (!n->vt->set_goal(n->self, i, back, true, &used, NULL)) return false;
    a->backoff_timer = BACKOFF_SECONDS;
    a->yields++;
    return true;
  }
  return false;
}

void adapt_nav_step(adapt_nav *n, float dt) {
  /* moving targets: re-target every FOLLOW_REPLAN seconds. The goal is the
     point just outside the target's body on the follower's side, not the
     target itself: that point is free, where the target's own body
     holds every planner and avoidance off (Detour stalled 2 m short of a
     standing character). Replanning does not reset the stuck rule: no
     progress means neither closing in nor moving, for STUCK_SECONDS. */
  for (int i = 0; i < n->high; i++) {
    nav_agent *a = &n->agents[i];
    if (!a->alive || a->follow < 0) continue;
    a->replan_timer -= dt;
    adapt_vec3 target = n->vt->position(n->self, a->follow), me = n->vt->position(n->self, i);
    float d = flat_distance(me, target);
    float contact = a->radius + n->agents[a->follow].radius + 0.05f; /* no nearer than the two bodies allow */
    if (d <= fmaxf(a->follow_distance, contact) + FOLLOW_TOLERANCE) {
      if (a->status == ADAPT_NAV_MOVING) n->vt->stop(n->self, i);
      a->status = ADAPT_NAV_ARRIVED;
      a->best_distance = d;
      a->stuck_timer = 0;
      continue;
    }
    if (a->replan_timer <= 0 || a->status != ADAPT_NAV_MOVING) {
      a->replan_timer = FOLLOW_REPLAN;
      int follow = a->follow;
      bool fresh = a->status != ADAPT_NAV_MOVING;
      float best = a->best_distance, stuck = a->stuck_timer;
      adapt_vec3 aim = target;
      /* just outside the target's body (or the stated distance, if nearer):
         the approach passes through the stated distance at walking speed */
      if (d > 1e-3f) {
        float k = fminf(a->follow_distance, contact) / d;
        aim = adapt_v3(target.x + (me.x - target.x) * k, target.y, target.z + (me.z - target.z) * k);
      }
      if (start_goal(n, i, a, aim, true, NULL) || start_goal(n, i, a, target, true, NULL)) a->follow = follow;
      else a->follow = -1;
      if (!fresh) { a->best_distance = best; a->stuck_timer = stuck; }
      if (fresh) a->best_distance = d;
    }
  }
  n->vt->step(n->self, dt);
  for (int i = 0; i < n->high; i++) {
    nav_agent *a = &n->agents[i];
    if (!a->alive || a->status != ADAPT_NAV_MOVING) continue;
    adapt_vec3 p = n->vt->position(n->self, i);
    float d = flat_distance(p, a->goal);
    if (a->follow < 0 && d <= a->arrival_radius) {
      a->status = ADAPT_NAV_ARRIVED;
      n->vt->stop(n->self, i);
      continue;
    }
    /* standoffs (two agents meeting in a door, each giving way to the other)
       are broken by courtesy: a stalled agent whose turn it is slows down
       for a moment; turns alternate by slot and by how often it yielded */
    if (a->yield_timer > 0 && (a->yield_timer -= dt) <= 0) n->vt->set_speed(n->self, i, a->max_speed);
    /* stalled: by how far it really went this step, not the backend's
       velocity (an agent pressing on a crowd keeps a velocity while the
       crowd's contact pass puts it back where it was) */
    float went = flat_distance(p, a->last_pos) / dt;
    a->last_pos = p;
    if (went < STALL_SPEED * a->max_speed && a->yield_timer <= 0) a->stall_timer += dt;
    else a->stall_timer = 0;
    /* close to a goal that others stand on: as near as it gets is arrival
       (stalled there a second, or 3 s without getting nearer: two sent to one
       point from either side circled each other round it for ever) */
    if (a->follow < 0 && (a->stall_timer > 1.0f || a->stuck_timer > 3.0f) && d <= a->arrival_radius + 2.0f * a->radius + 0.5f) {
      a->status = ADAPT_NAV_ARRIVED;
      n->vt->stop(n->self, i);
      if (a->yield_timer > 0) { a->yield_timer = 0; n->vt->set_speed(n->self, i, a->max_speed); }
      continue;
    }
    if (a->backoff_timer > 0 && (a->backoff_timer -= dt) <= 0) { /* waited: on again */
      n->vt->set_goal(n->self, i, a->goal, true, &a->goal, NULL);
      a->stuck_timer = 0;
      a->stall_timer = 0;
    }
    if (a->stall_timer > STALL_SECONDS && a->backoff_timer <= 0) {
      a->stall_timer = 0;
      if (give_way(n, i, a, p)) continue;
      if ((i + a->yields) % 2 == 0) {
        a->yield_timer = YIELD_SECONDS;
        n->vt->set_speed(n->self, i, a->max_speed * YIELD_SPEED);
      }
      a->yields++;
    }
    /* progress: closer to the goal (for a follower: to the target; a target
       that walked a metre away from where the follower last gained on it
       starts a new measure, so keeping up with one is not being stuck, and
       shuffling in place behind someone in a door is) */
    float dp = d;
    bool chase = false;
    if (a->follow >= 0) {
      adapt_vec3 tp = n->vt->position(n->self, a->follow);
      dp = flat_distance(p, tp);
      chase = flat_distance(tp, a->mark) > 1.0f;
      if (chase) a->mark = tp;
    }
    if (dp < a->best_distance - STUCK_DISTANCE || chase) {
      a->best_distance = dp;
      if (a->follow >= 0) a->mark = n->vt->position(n->self, a->follow);
      a->stuck_timer = 0;
    }
    else if ((a->stuck_timer += dt) > STUCK_SECONDS) {
      a->status = ADAPT_NAV_FAILED;
      a->reason = a->follow >= 0 ? "stuck: no progress toward the followed character" : "stuck: no progress toward the goal";
      a->follow = -1;
      n->vt->stop(n->self, i);
    }
  }
  make_room(n);
}

/*
** Making room: an agent still coming to its goal (moving, within 2.5 m of
** it, stalled half a second) finds whoever arrived and stands within
** reach of that goal with on_arrival = make_room, and that one steps aside
** -- across the line the other comes in on, far enough for both bodies and
** one more -- and stands there. Only stalled agents look, so a crowd pays for this
** only where someone waits.
*/
static void make_room(adapt_nav *n) {
  for (int j = 0; j < n->high; j++) {
    nav_agent *b = &n->agents[j];
    if (!b->alive || b->status != ADAPT_NAV_MOVING || b->follow >= 0 || b->stall_timer < 0.5f) continue;
    adapt_vec3 q = n->vt->position(n->self, j);
    if (flat_distance(q, b->goal) > 2.5f) continue;
    for (int i = 0; i < n->high; i++) {
      nav_agent *a = &n->agents[i];
      if (i == j || !a->alive || a->status != ADAPT_NAV_ARRIVED || a->follow >= 0 || a->settings.on_arrival != ADAPT_NAV_MAKE_ROOM) continue;
      adapt_vec3 p = n->vt->position(n->self, i);
      float reach = a->radius + b->radius + 0.3f, d = flat_distance(p, b->goal);
      if (d > reach) continue;
      /* aside: across the line the other comes in on, on the side it
         already stands, clear of both bodies and one more */
      float ux = b->goal.x - q.x, uz = b->goal.z - q.z, ul = sqrtf(ux * ux + uz * uz);
      if (ul < 1e-4f) { ux = 1; uz = 0; ul = 1; }
      ux /= ul; uz /= ul;
      float side = (p.x - b->goal.x) * -uz + (p.z - b->goal.z) * ux >= 0 ? 1.0f : -1.0f;
      float step = reach + 2 * a->radius;
      adapt_vec3 aside = adapt_v3(b->goal.x - uz * side * step + ux * 0.3f, p.y, b->goal.z + ux * side * step + uz * 0.3f);
      start_goal(n, i, a, aside, true, NULL);
    }
  }
}

adapt_vec3 adapt_nav_position(const adapt_nav *n, int agent) {
  return agent_of(n, agent) ? n->vt->position(n->self, agent) : adapt_v3(0, 0, 0);
}
adapt_vec3 adapt_nav_velocity(const adapt_nav *n, int agent) {
  return agent_of(n, agent) ? n->vt->velocity(n->self, agent) : adapt_v3(0, 0, 0);
}
adapt_vec3 adapt_nav_goal(const adapt_nav *n, int agent) {
  const nav_agent *a = agent_of(n, agent);
  return a ? a->goal : adapt_v3(0, 0, 0);
}

adapt_nav_status adapt_nav_status_of(const adapt_nav *n, int agent, const char **reason) {
  const nav_agent *a = agent_of(n, agent);
  if (reason) *reason = a && a->status == ADAPT_NAV_FAILED ? a->reason : NULL;
  return a ? a->status : ADAPT_NAV_IDLE;
}

const char *adapt_nav_status_name(adapt_nav_status s) {
  switch (s) {
    case ADAPT_NAV_IDLE: return "idle";
    case ADAPT_NAV_MOVING: return "moving";
    case ADAPT_NAV_ARRIVED: return "arrived";
    case ADAPT_NAV_FAILED: return "failed";
  }
  return "?";
}

int adapt_nav_agent_count(const adapt_nav *n) { return n->count; }

bool adapt_nav_find_path(adapt_nav *n, adapt_vec3 from, adapt_vec3 to, adapt_vec3 *points, int cap, int *count, adapt_error *err) {
  *count = 0;
  return n->vt->find_path(n->self, from, to, points, cap, count, err);
}

bool adapt_nav_reachable(adapt_nav *n, adapt_vec3 from, adapt_vec3 to) {
  adapt_vec3 pts[256];
  int count = 0;
  adapt_error err;
  bool ok = n->vt->find_path(n->self, from, to, pts, 256, &count, &err);
  return ok || err.status == ADAPT_ERR_BUFFER;
}

bool adapt_nav_nearest(adapt_nav *n, adapt_vec3 p, adapt_vec3 *out) { return n->vt->nearest(n->self, p, out); }

bool adapt_nav_random_point(adapt_nav *n, adapt_vec3 center, float radius, double (*u01)(void *), void *rng, adapt_vec3 *out) {
  return n->vt->random_point(n->self, center, radius, u01, rng, out);
}

/* Wraps a backend obstacle id (or -1: its failure) in a handle. */
static adapt_obstacle_id obstacle_handle(adapt_nav *n, int backend, adapt_error *err) {
  if (backend < 0) return 0;
  int i = 0;
  while (i < n->obstacle_count && (n->obstacles[i].alive || !adapt_handle_slot_reusable(n->obstacles[i].generation))) i++;
  if (i == n->obstacle_count) {
    if (n->obstacle_count == ADAPT_HANDLE_MAX_INDEX) goto full;
    if (n->obstacle_count == n->obstacle_cap) {
      int cap = n->obstacle_cap ? n->obstacle_cap * 2 : 16;
      nav_obstacle *no = realloc(n->obstacles, sizeof *no * (size_t)cap);
      if (!no) goto full;
      n->obstacles = no;
      n->obstacle_cap = cap;
    }
    n->obstacles[n->obstacle_count++] = (nav_obstacle){0, false, -1};
  }
  nav_obstacle *o = &n->obstacles[i];
  o->generation = adapt_handle_next_generation(o->generation);
  o->alive = true;
  o->backend = backend;
  return adapt_handle_make(i, o->generation);
full:
  n->vt->remove_obstacle(n->self, backend);
  adapt_error_set(err, ADAPT_ERR_NOMEM, "navigation: out of memory for obstacles");
  return 0;
}

static nav_obstacle *obstacle_of(const adapt_nav *n, adapt_obstacle_id id) {
  int i = adapt_handle_index(id);
  if (i < 0 || i >= n->obstacle_count) return NULL;
  nav_obstacle *o = &n->obstacles[i];
  return o->alive && o->generation == adapt_handle_generation(id) ? o : NULL;
}

adapt_obstacle_id adapt_nav_add_box(adapt_nav *n, adapt_vec3 c, adapt_vec3 half, float yaw, adapt_error *err) {
  return obstacle_handle(n, n->vt->add_box(n->self, c, half, yaw, err), err);
}

adapt_obstacle_id adapt_nav_add_cylinder(adapt_nav *n, adapt_vec3 base, float r, float h, adapt_error *err) {
  return obstacle_handle(n, n->vt->add_cylinder(n->self, base, r, h, err), err);
}

bool adapt_nav_remove_obstacle(adapt_nav *n, adapt_obstacle_id id) {
  nav_obstacle *o = obstacle_of(n, id);
  if (!o) return false;
  o->alive = false;
  return n->vt->remove_obstacle(n->self, o->backend);
}

void adapt_nav_debug_draw(const adapt_nav *n, void (*line)(void *, adapt_vec3, adapt_vec3, adapt_vec3), void *ud) {
  n->vt->debug_draw(n->self, line, ud);
  for (int i = 0; i < n->cap; i++) {
    const nav_agent *a = &n->agents[i];
    if (!a->alive) continue;
    adapt_vec3 p = n->vt->position(n->self, i), v = n->vt->velocity(n->self, i);
    p.y += 0.05f;
    line(ud, p, adapt_v3_add(p, v), adapt_v3(1, 0.9f, 0.1f));
    if (a->status == ADAPT_NAV_MOVING) line(ud, p, adapt_v3_add(a->goal, adapt_v3(0, 0.05f, 0)), adapt_v3(0.2f, 0.8f, 1));
    /* the agent's circle */
    for (int k = 0; k < 12; k++) {
      float t0 = (float)k * ADAPT_PI / 6, t1 = (float)(k + 1) * ADAPT_PI / 6, r = 0.3f;
      line(ud, adapt_v3(p.x + r * cosf(t0), p.y, p.z + r * sinf(t0)), adapt_v3(p.x + r * cosf(t1), p.y, p.z + r * sinf(t1)),
           a->status == ADAPT_NAV_FAILED ? adapt_v3(1, 0.2f, 0.2f) : adapt_v3(0.2f, 1, 0.3f));
    }
  }
}
