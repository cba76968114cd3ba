/*
** adapt_scenario.c -- scenario building and the SteerSuite loader (expat).
*/
#include "io/adapt_scenario.h"

#include <errno.h>
#include <expat.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

adapt_scenario_builder adapt_scenario_builder_make(adapt_steer_scenario *out, uint64_t seed) {
  memset(out, 0, sizeof *out);
  return (adapt_scenario_builder){out, 0, 0, seed * 2654435761u + 1, false, 0, false, NULL};
}

/* ---- the index: a hash grid of 2 m cells ----------------------------------
** Each start is filed under its cell, each obstacle under every cell its
** bounding box covers (one too big for INDEX_SPAN cells goes on a list that
** every query reads). A query reads the cells around a point; a hash
** collision only adds candidates, which are checked exactly, so free_point's
** answers are those of checking everything. */
#define INDEX_CELL 2.0f
#define INDEX_BUCKETS 4096
#define INDEX_SPAN 1024 /* cells: more, and the obstacle is "big" / the query reads everything */

typedef struct index_list { int *item, *next, count, cap; int head[INDEX_BUCKETS]; } index_list;

struct adapt_scenario_index {
  index_list starts, obstacles;
  int *big, big_count, big_cap;
  int *seen, seen_cap, seen_count, stamp; /* per obstacle: the query that last read it */
};

static int cell_of(float v) { return (int)floorf(v / INDEX_CELL); }
static int bucket(int cx, int cz) { return (int)(((unsigned)cx * 73856093u ^ (unsigned)cz * 19349663u) & (INDEX_BUCKETS - 1)); }

static bool grow(int **v, int *cap, int need) {
  if (need <= *cap) return true;
  int n = *cap ? *cap * 2 : 64;
  while (n < need) n *= 2;
  int *nv = realloc(*v, sizeof(int) * (size_t)n);
  if (!nv) return false;
  *v = nv;
  *cap = n;
  return true;
}

static bool list_add(index_list *l, int cx, int cz, int item) {
  int cap = l->cap;
  if (!grow(&l->item, &cap, l->count + 1)) return false;
  int cap2 = l->cap;
  if (!grow(&l->next, &cap2, l->count + 1)) return false;
  l->cap = cap < cap2 ? cap : cap2;
  int b = bucket(cx, cz);
  l->item[l->count] = item;
  l->next[l->count] = l->head[b];
  l->head[b] = l->count++;
  return true;
}

static adapt_scenario_index *index_of(adapt_scenario_builder *b) {
  if (!b->index) {
    b->index = calloc(1, sizeof *b->index);
    if (!b->index) { b->failed = true; return NULL; }
    memset(b->index->starts.head, 0xff, sizeof b->index->starts.head);
    memset(b->index->obstacles.head, 0xff, sizeof b->index->obstacles.head);
  }
  return b->index;
}

static void index_start(adapt_scenario_builder *b, int agent) {
  adapt_scenario_index *x = index_of(b);
  adapt_vec3 p = b->s->agents[agent].start;
  if (x && !list_add(&x->starts, cell_of(p.x), cell_of(p.z), agent)) b->failed = true;
}

static void index_obstacle(adapt_scenario_builder *b, int o) {
  adapt_scenario_index *x = index_of(b);
  if (!x) return;
  const adapt_steer_obstacle *ob = &b->s->obstacles[o];
  float c = fabsf(cosf(ob->yaw)), s = fabsf(sinf(ob->yaw));
  float hx = ob->circle ? ob->radius : c * ob->half.x + s * ob->half.z, hz = ob->circle ? ob->radius : s * ob->half.x + c * ob->half.z;
  int x0 = cell_of(ob->center.x - hx), x1 = cell_of(ob->center.x + hx), z0 = cell_of(ob->center.z - hz), z1 = cell_of(ob->center.z + hz);
  if (!isfinite(hx + hz) || (double)(x1 - x0 + 1) * (double)(z1 - z0 + 1) > INDEX_SPAN) {
    if (!grow(&x->big, &x->big_cap, x->big_count + 1)) { b->failed = true; return; }
    x->big[x->big_count++] = o;
    return;
  }
  for (int cz = z0; cz <= z1; cz++)
    for (int cx = x0; cx <= x1; cx++)
      if (!list_add(&x->obstacles, cx, cz, o)) { b->failed = true; return; }
}

void adapt_scenario_builder_done(adapt_scenario_builder *b) {
  adapt_scenario_index *x = b->index;
  if (!x) return;
  free(x->starts.item); free(x->starts.next);
  free(x->obstacles.item); free(x->obstacles.next);
  free(x->big); free(x->seen);
  free(x);
  b->index = NULL;
}

double adapt_scenario_random(adapt_scenario_builder *b) {
  b->rng = b->rng * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(b->rng >> 11) * 0x1.0p-53;
}

void adapt_scenario_add_agent(adapt_scenario_builder *b, adapt_vec3 start, adapt_vec3 goal, float radius, float speed) {
  if (b->s->agent_count == b->agent_cap) {
    int cap = b->agent_cap ? b->agent_cap * 2 : 16;
    adapt_steer_agent *na = realloc(b->s->agents, sizeof *na * (size_t)cap);
    if (!na) { b->failed = true; return; }
    b->s->agents = na;
    b->agent_cap = cap;
  }
  adapt_steer_agent *a = &b->s->agents[b->s->agent_count++];
  memset(a, 0, sizeof *a);
  a->start = start;
  a->goal = goal;
  a->radius = radius > 0 ? radius : 0.3f;
  a->speed = speed > 0 ? speed : 1.4f;
  a->goal_count = 1;
  a->goals[0] = goal;
  index_start(b, b->s->agent_count - 1);
}

bool adapt_scenario_add_goal(adapt_scenario_builder *b, adapt_vec3 goal) {
  if (b->s->agent_count == 0) return false;
  adapt_steer_agent *a = &b->s->agents[b->s->agent_count - 1];
  if (a->goal_count == ADAPT_STEER_MAX_GOALS) return false;
  a->goals[a->goal_count++] = goal;
  return true;
}

void adapt_scenario_add_box(adapt_scenario_builder *b, float x0, float x1, float z0, float z1, float height, float yaw) {
  if (b->s->obstacle_count == b->obstacle_cap) {
    int cap = b->obstacle_cap ? b->obstacle_cap * 2 : 16;
    adapt_steer_obstacle *no = realloc(b->s->obstacles, sizeof *no * (size_t)cap);
    if (!no) { b->failed = true; return; }
    b->s->obstacles = no;
    b->obstacle_cap = cap;
  }
  adapt_steer_obstacle *o = &b->s->obstacles[b->s->obstacle_count++];
  memset(o, 0, sizeof *o);
  o->center = adapt_v3((x0 + x1) / 2, 0, (z0 + z1) / 2);
  o->half = adapt_v3(fabsf(x1 - x0) / 2, (height > 0 ? height : 1) / 2, fabsf(z1 - z0) / 2);
  o->yaw = yaw;
  o->height = height > 0 ? height : 1;
  index_obstacle(b, b->s->obstacle_count - 1); /* a circle's box covers it: the same cells */
}

void adapt_scenario_add_circle(adapt_scenario_builder *b, adapt_vec3 c, float r, float h) {
  adapt_scenario_add_box(b, c.x - r, c.x + r, c.z - r, c.z + r, h, 0);
  if (b->failed) return;
  adapt_steer_obstacle *o = &b->s->obstacles[b->s->obstacle_count - 1];
  o->circle = true;
  o->radius = r;
}

/* Signed distance from (x, z) to an obstacle's outline. */
float adapt_scenario_obstacle_sdf(const adapt_steer_obstacle *o, float x, float z) {
  float dx = x - o->center.x, dz = z - o->center.z;
  if (o->circle) return sqrtf(dx * dx + dz * dz) - o->radius;
  float c = cosf(o->yaw), s = sinf(o->yaw);
  float lx = c * dx - s * dz, lz = s * dx + c * dz;
  float qx = fabsf(lx) - o->half.x, qz = fabsf(lz) - o->half.z;
  float ox = qx > 0 ? qx : 0, oz = qz > 0 ? qz : 0;
  return sqrtf(ox * ox + oz * oz) + fminf(fmaxf(qx, qz), 0.0f);
}

/* Whether p is clear of every obstacle by gap and (starts) of every start
** by twice gap, reading the index's cells around p (everything when the
** range is wider than INDEX_SPAN cells); counts the checks in b->work. */
static bool clear_at(adapt_scenario_builder *b, adapt_vec3 p, float gap, bool starts) {
  const adapt_steer_scenario *s = b->s;
  adapt_scenario_index *x = b->index;
  float reach = starts ? 2 * gap : gap;
  int x0 = cell_of(p.x - reach), x1 = cell_of(p.x + reach), z0 = cell_of(p.z - reach), z1 = cell_of(p.z + reach);
  bool everything = !x || (double)(x1 - x0 + 1) * (double)(z1 - z0 + 1) > INDEX_SPAN;
  int64_t checks = 1;
  bool ok = true;
  if (everything) {
    for (int i = 0; ok && i < s->obstacle_count; i++, checks += 4) ok = adapt_scenario_obstacle_sdf(&s->obstacles[i], p.x, p.z) > gap;
    for (int k = 0; ok && starts && k < s->agent_count; k++, checks++) {
      adapt_vec3 q = s->agents[k].start;
      ok = (p.x - q.x) * (p.x - q.x) + (p.z - q.z) * (p.z - q.z) > 4 * gap * gap;
    }
    b->work += checks;
    return ok;
  }
  if (!grow(&x->seen, &x->seen_cap, s->obstacle_count + 1)) { b->failed = true; return false; }
  for (; x->seen_count < s->obstacle_count; x->seen_count++) x->seen[x->seen_count] = 0; /* new obstacles: not read yet */
  x->stamp++;
  for (int i = 0; ok && i < x->big_count; i++, checks += 4) ok = adapt_scenario_obstacle_sdf(&s->obstacles[x->big[i]], p.x, p.z) > gap;
  for (int cz = z0; ok && cz <= z1; cz++)
    for (int cx = x0; ok && cx <= x1; cx++) {
      for (int e = x->obstacles.head[bucket(cx, cz)]; ok && e >= 0; e = x->obstacles.next[e]) {
        int o = x->obstacles.item[e];
        if (x->seen[o] == x->stamp) continue;
        x->seen[o] = x->stamp;
        checks += 4;
        ok = adapt_scenario_obstacle_sdf(&s->obstacles[o], p.x, p.z) > gap;
      }
      for (int e = starts ? x->starts.head[bucket(cx, cz)] : -1; ok && e >= 0; e = x->starts.next[e], checks++) {
        adapt_vec3 q = s->agents[x->starts.item[e]].start;
        ok = (p.x - q.x) * (p.x - q.x) + (p.z - q.z) * (p.z - q.z) > 4 * gap * gap;
      }
    }
  b->work += checks;
  return ok;
}

/* A random point in [x0,x1]x[z0,z1] clear of obstacles and of earlier agents'
** starts by `gap`. */
adapt_vec3 adapt_scenario_free_point(adapt_scenario_builder *b, float x0, float x1, float z0, float z1, float gap, bool starts) {
  adapt_vec3 p = adapt_v3(0, 0, 0);
  for (int tries = 0; tries < 200; tries++) {
    p = adapt_v3(x0 + (float)adapt_scenario_random(b) * (x1 - x0), 0, z0 + (float)adapt_scenario_random(b) * (z1 - z0));
    if (b->crowded || b->failed) break;
    bool ok = clear_at(b, p, gap, starts);
    if (b->work > ADAPT_SCENARIO_WORK) { b->crowded = true; break; }
    if (ok) break;
  }
  return p;
}

void adapt_scenario_set_bounds(adapt_steer_scenario *s, float x0, float x1, float z0, float z1) {
  s->bounds_min = adapt_v3(fminf(x0, x1), 0, fminf(z0, z1));
  s->bounds_max = adapt_v3(fmaxf(x0, x1), 0, fmaxf(z0, z1));
}

void adapt_steer_free(adapt_steer_scenario *s) {
  if (!s) return;
  free(s->agents);
  free(s->obstacles);
  memset(s, 0, sizeof *s);
}

/* ---- SteerSuite XML ------------------------------------------------------- */

/* Limits on what a file may ask for (SteerSuite's own cases nest 5 deep and
** hold at most a few thousand agents); past them the file is refused with
** the line and the element, before any of it is built. */
#define MAX_DEPTH 16
#define MAX_REGION_COUNT 20000  /* numAgents / numObstacles of one region */
#define MAX_TOTAL_AGENTS 30000   /* placing n apart costs up to n^2/2 checks */
/* (and placing agents and obstacles in regions has a work budget:
** ADAPT_SCENARIO_WORK in adapt_scenario.h) */

typedef struct xml_state {
  adapt_scenario_builder b;
  XML_Parser parser;
  unsigned long error_line;
  char path[MAX_DEPTH][32];
  int depth;
  char text[128];
  size_t text_len;
  /* the element being read */
  float v[3];                        /* x, y, z of the current vector */
  float xmin, xmax, ymin, ymax, zmin, zmax;
  float radius, speed, height, theta;
  adapt_vec3 position, target, size;
  adapt_vec3 location;               /* the last <targetLocation> read */
  float obstacle_size, obstacle_height; /* an obstacle region's boxes */
  bool random_target, have_target, random_position;
  float duration, durations;         /* this goal's timeDuration; the sequence's so far (< 0: one too long) */
  float region_box[4], goal_box[4];  /* the last <regionBounds> and <goalRegionBounds> (x0, x1, z0, z1) */
  bool target_in_box[ADAPT_STEER_MAX_GOALS];
  float target_box[ADAPT_STEER_MAX_GOALS][4];
  int target_count;                  /* the goal sequence read so far */
  adapt_vec3 targets[ADAPT_STEER_MAX_GOALS];
  bool target_random[ADAPT_STEER_MAX_GOALS];
  int num;
  char error[256];
} xml_state;

/* Stops the parse with a message (the first one wins). */
static void refuse(xml_state *x, const char *fmt, ...) {
  if (x->error[0]) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(x->error, sizeof x->error, fmt, ap);
  va_end(ap);
  x->error_line = (unsigned long)XML_GetCurrentLineNumber(x->parser);
  XML_StopParser(x->parser, XML_FALSE);
}

static bool in(const xml_state *x, const char *name) {
  for (int i = 0; i < x->depth && i < MAX_DEPTH; i++)
    if (!strcmp(x->path[i], name)) return true;
  return false;
}

static void reset_element(xml_state *x) {
  x->xmin = x->xmax = x->ymin = x->ymax = x->zmin = x->zmax = 0;
  x->radius = 0.5f; x->speed = 1.3f; x->height = 1; x->theta = 0;
  x->position = x->target = x->size = x->location = adapt_v3(0, 0, 0);
  x->obstacle_size = x->obstacle_height = 1;
  x->random_target = x->have_target = x->random_position = false;
  x->duration = x->durations = 0;
  memset(x->region_box, 0, sizeof x->region_box);
  memset(x->goal_box, 0, sizeof x->goal_box);
  x->target_count = 0;
  x->num = 0;
}

static void XMLCALL on_start(void *ud, const XML_Char *name, const XML_Char **attrs) {
  (void)attrs;
  xml_state *x = ud;
  const char *local = strrchr(name, ' ') ? strrchr(name, ' ') + 1 : name; /* namespace-free */
  if (x->error[0]) return;
  if (x->depth >= MAX_DEPTH) { refuse(x, "<%.40s> is nested more than %d elements deep", local, MAX_DEPTH); return; }
  snprintf(x->path[x->depth], sizeof x->path[0], "%s", local);
  x->depth++;
  x->text_len = 0;
  x->text[0] = '\0';
  if (!strcmp(local, "agent") || !strcmp(local, "agentEmitter") || !strcmp(local, "agentRegion") || !strcmp(local, "obstacle") || !strcmp(local, "circleObstacle") ||
      !strcmp(local, "orientedBoxObstacle") || !strcmp(local, "obstacleRegion"))
    reset_element(x);
}

static void XMLCALL on_text(void *ud, const XML_Char *s, int len) {
  xml_state *x = ud;
  for (int i = 0; i < len && x->text_len < sizeof x->text - 1; i++) x->text[x->text_len++] = s[i];
  x->text[x->text_len] = '\0';
}

/* An agent at start with the goal sequence read (random goals drawn clear
** of the obstacles anywhere in the world, as SteerSuite does); a file with
** no seekStaticTarget keeps the one target read (a goal region's centre). */
static void add_agent_with_goals(xml_state *x, adapt_vec3 start) {
  adapt_steer_scenario *s = x->b.s;
  if (x->durations < 0 || x->target_count == 0) s->steersuite_limit = -1; /* one agent without: the file has none */
  else if (s->steersuite_limit >= 0 && x->durations > s->steersuite_limit) s->steersuite_limit = x->durations;
  int n = x->target_count ? x->target_count : 1;
  for (int g = 0; g < n; g++) {
    bool random = x->target_count ? x->target_random[g] : x->random_target;
    adapt_vec3 goal = random ? adapt_scenario_free_point(&x->b, s->bounds_min.x, s->bounds_max.x, s->bounds_min.z, s->bounds_max.z, x->radius, false)
                             : x->target_count ? x->targets[g] : x->target;
    if (g == 0) adapt_scenario_add_agent(&x->b, start, goal, x->radius, x->speed);
    else adapt_scenario_add_goal(&x->b, goal);
    if (x->target_count && x->target_in_box[g] && s->agent_count > 0) {
      adapt_steer_agent *a = &s->agents[s->agent_count - 1];
      a->in_box[g] = true;
      memcpy(a->box[g], x->target_box[g], sizeof a->box[g]);
    }
  }
}

static void XMLCALL on_end(void *ud, const XML_Char *name) {
  xml_state *x = ud;
  const char *local = strrchr(name, ' ') ? strrchr(name, ' ') + 1 : name;
  if (x->error[0]) return;
  x->depth--;
  float f = (float)atof(x->text);
  if (!isfinite(f)) { refuse(x, "<%.40s> holds '%.40s', not a finite number", local, x->text); return; }
  bool region = in(x, "regionBounds") || in(x, "worldBounds") || in(x, "goalRegionBounds");
  /* leaves */
  if (!strcmp(local, "x")) x->v[0] = f;
  else if (!strcmp(local, "y")) x->v[1] = f;
  else if (!strcmp(local, "z")) x->v[2] = f;
  else if (!strcmp(local, "xmin")) x->xmin = f;
  else if (!strcmp(local, "xmax")) x->xmax = f;
  else if (!strcmp(local, "ymin")) x->ymin = f;
  else if (!strcmp(local, "ymax")) x->ymax = f;
  else if (!strcmp(local, "zmin")) x->zmin = f;
  else if (!strcmp(local, "zmax")) x->zmax = f;
  else if (!strcmp(local, "radius")) x->radius = f;
  else if (!strcmp(local, "desiredSpeed")) x->speed = f;
  else if (!strcmp(local, "height")) x->height = f;
  else if (!strcmp(local, "thetaY")) x->theta = f * ADAPT_PI / 180.0f;
  else if (!strcmp(local, "numAgents") || !strcmp(local, "numObstacles")) {
    char *end;
    long long v = strtoll(x->text, &end, 10);
    while (*end == ' ' || *end == '\n' || *end == '\t' || *end == '\r') end++;
    if (end == x->text || *end || v < 0 || v > MAX_REGION_COUNT) {
      refuse(x, "<%s> is '%.40s': a count from 0 to %d", local, x->text, MAX_REGION_COUNT);
      return;
    }
    x->num = (int)v;
  }
  else if (!strcmp(local, "random") && in(x, "seekStaticTarget")) x->random_target = !strcmp(x->text, "true");
  else if (!strcmp(local, "random") && in(x, "position") && in(x, "initialConditions")) x->random_position = !strcmp(x->text, "true");
  else if (!strcmp(local, "obstacleSize")) x->obstacle_size = f;
  else if (!strcmp(local, "timeDuration")) x->duration = f;
  else if (!strcmp(local, "obstacleHeight")) x->obstacle_height = f;
  else if (!strcmp(local, "position") && !in(x, "suggestedCameraView")) x->position = adapt_v3(x->v[0], x->v[1], x->v[2]);
  else if (!strcmp(local, "size")) x->size = adapt_v3(x->v[0], x->v[1], x->v[2]);
  else if (!strcmp(local, "targetLocation")) {
    x->location = adapt_v3(x->v[0], x->v[1], x->v[2]);
    if (!x->have_target) { x->target = x->location; x->have_target = true; }
  }
  else if (!strcmp(local, "regionBounds")) {
    x->region_box[0] = fminf(x->xmin, x->xmax); x->region_box[1] = fmaxf(x->xmin, x->xmax);
    x->region_box[2] = fminf(x->zmin, x->zmax); x->region_box[3] = fmaxf(x->zmin, x->zmax);
  }
  else if (!strcmp(local, "seekStaticTarget") || !strcmp(local, "seekAxisAlignedBoxRegion")) { /* one goal of the sequence */
    if (x->target_count == ADAPT_STEER_MAX_GOALS) { refuse(x, "<goalSequence> has more than %d goals", ADAPT_STEER_MAX_GOALS); return; }
    bool box = local[4] == 'A'; /* a box region: reached on entering it, steered to its targetLocation */
    x->target_in_box[x->target_count] = box;
    if (box) memcpy(x->target_box[x->target_count], x->goal_box, sizeof x->goal_box);
    x->targets[x->target_count] = x->location; /* not the last x, y, z: a targetDirection may follow */
    x->target_random[x->target_count++] = x->random_target;
    x->random_target = false;
    if (x->durations >= 0) x->durations = x->duration > 0 && x->duration <= 86400 ? x->durations + x->duration : -1;
    x->duration = 0;
  }
  else if (!strcmp(local, "goalRegionBounds")) {
    x->goal_box[0] = fminf(x->xmin, x->xmax); x->goal_box[1] = fmaxf(x->xmin, x->xmax);
    x->goal_box[2] = fminf(x->zmin, x->zmax); x->goal_box[3] = fmaxf(x->zmin, x->zmax);
    if (!x->have_target) { x->target = adapt_v3((x->xmin + x->xmax) / 2, 0, (x->zmin + x->zmax) / 2); x->have_target = true; }
  }
  else if (!strcmp(local, "worldBounds")) /* in either order: some files give min > max */
    adapt_scenario_set_bounds(x->b.s, x->xmin, x->xmax, x->zmin, x->zmax);
  else if (!strcmp(local, "name") && in(x, "header") && x->depth == 2) snprintf(x->b.s->title, sizeof x->b.s->title, "%.63s", x->text);
  /* whole elements */
  else if (!strcmp(local, "obstacle") && !region) adapt_scenario_add_box(&x->b, x->xmin, x->xmax, x->zmin, x->zmax, x->ymax - x->ymin, 0);
  else if (!strcmp(local, "circleObstacle")) adapt_scenario_add_circle(&x->b, x->position, x->radius, x->height);
  else if (!strcmp(local, "orientedBoxObstacle"))
    adapt_scenario_add_box(&x->b, x->position.x - x->size.x / 2, x->position.x + x->size.x / 2, x->position.z - x->size.z / 2, x->position.z + x->size.z / 2, x->size.y, x->theta);
  else if (!strcmp(local, "obstacleRegion")) {
    float h = x->obstacle_size / 2;
    if (!(x->obstacle_size > 0 && x->obstacle_size < 1000) || !(x->obstacle_height >= 0)) {
      refuse(x, "<obstacleRegion> has obstacles %.3g wide and %.3g high: a size from 0 to 1000 and a height of 0 or more", (double)x->obstacle_size, (double)x->obstacle_height);
      return;
    }
    for (int i = 0; i < x->num; i++) {
      const float *r = x->region_box;
      adapt_vec3 p = adapt_scenario_free_point(&x->b, r[0] + h, r[1] - h, r[2] + h, r[3] - h, 0.1f, false);
      adapt_scenario_add_box(&x->b, p.x - h, p.x + h, p.z - h, p.z + h, x->obstacle_height, 0);
    }
  }
  else if (!strcmp(local, "agent") || !strcmp(local, "agentEmitter")) {
    adapt_steer_scenario *s = x->b.s;
    int before = s->agent_count;
    add_agent_with_goals(x, x->random_position ? adapt_scenario_free_point(&x->b, s->bounds_min.x, s->bounds_max.x, s->bounds_min.z, s->bounds_max.z, x->radius, true) : x->position);
    if (local[5] == 'E' && s->agent_count > before) s->agents[s->agent_count - 1].emitter = true;
  }
  else if (!strcmp(local, "agentRegion") && x->b.s->agent_count + x->num > MAX_TOTAL_AGENTS)
    refuse(x, "<agentRegion> would make %d agents, more than %d", x->b.s->agent_count + x->num, MAX_TOTAL_AGENTS);
  else if (!strcmp(local, "agentRegion")) {
    const float *r = x->region_box; /* its <regionBounds>, not a goal region's read after them */
    for (int i = 0; i < x->num; i++) add_agent_with_goals(x, adapt_scenario_free_point(&x->b, r[0], r[1], r[2], r[3], x->radius, true));
  }
  else if (!strcmp(local, "seekDynamicTarget") || !strcmp(local, "fleeDynamicTarget") || !strcmp(local, "fleeStaticTarget") ||
           !strcmp(local, "flowStaticDirection") || !strcmp(local, "flowDynamicDirection") || !strcmp(local, "idle"))
    /* a goal the runner cannot honour: refused rather than run as something else */
    refuse(x, "<%s>: only <seekStaticTarget> goals are supported (this goal chases, flees, flows or waits)", local);
  x->text_len = 0;
  x->text[0] = '\0';
}

bool adapt_steer_load_steersuite(const char *path, uint64_t seed, adapt_steer_scenario *out, adapt_error *err) {
  memset(out, 0, sizeof *out);
  FILE *f = fopen(path, "rb");
  if (!f) { adapt_error_set(err, ADAPT_ERR_IO, "%s: cannot open: %s", path, strerror(errno)); return false; }
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *text = n >= 0 ? malloc((size_t)n + 1) : NULL;
  if (!text || fread(text, 1, (size_t)n, f) != (size_t)n) { free(text); fclose(f); adapt_error_set(err, ADAPT_ERR_IO, "%s: cannot read", path); return false; }
  fclose(f);
  text[n] = '\0';
  /* tolerate an XML declaration that is not at the very start */
  char *decl = strstr(text, "<?xml");
  if (decl && decl != text) {
    char *end = strstr(decl, "?>");
    if (end) memset(decl, ' ', (size_t)(end + 2 - decl));
  }
  xml_state *x = calloc(1, sizeof *x);
  if (!x) { free(text); adapt_error_set(err, ADAPT_ERR_NOMEM, "%s: out of memory", path); return false; }
  x->b.s = out;
  x->b.rng = seed * 2654435761u + 1;
  const char *base = strrchr(path, '/') ? strrchr(path, '/') + 1 : path;
  snprintf(out->name, sizeof out->name, "%s", base);
  size_t blen = strlen(out->name);
  if (blen > 4 && !strcmp(out->name + blen - 4, ".xml")) out->name[blen - 4] = '\0'; /* results say the file */
  out->bounds_min = adapt_v3(-100, 0, -100);
  out->bounds_max = adapt_v3(100, 0, 100);
  XML_Parser p = XML_ParserCreateNS(NULL, ' ');
  x->parser = p;
  XML_SetUserData(p, x);
  XML_SetElementHandler(p, on_start, on_end);
  XML_SetCharacterDataHandler(p, on_text);
  bool ok = n <= INT_MAX && XML_Parse(p, text, (int)n, 1) == XML_STATUS_OK;
  if (x->error[0]) { ok = false; adapt_error_set(err, ADAPT_ERR_FORMAT, "%s:%lu: %s", path, x->error_line, x->error); }
  else if (!ok)
    adapt_error_set(err, ADAPT_ERR_FORMAT, "%s:%lu: %s", path, (unsigned long)XML_GetCurrentLineNumber(p), XML_ErrorString(XML_GetErrorCode(p)));
  else if (x->b.failed) { ok = false; adapt_error_set(err, ADAPT_ERR_NOMEM, "%s: out of memory", path); }
  else if (x->b.crowded) {
    ok = false;
    adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: its agent and obstacle regions are too full to place everything apart (%d agents, %d obstacles placed)",
                    path, out->agent_count, out->obstacle_count);
  }
  else if (out->agent_count == 0) { ok = false; adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: the test case has no agents", path); }
  XML_ParserFree(p);
  adapt_scenario_builder_done(&x->b);
  free(x);
  free(text);
  /* SteerSuite's limits are per goal and generous (1000 s); a run ends at
  ** 3x the longest walk at the agent's own speed, plus 30 s */
  float longest = 0;
  for (int i = 0; ok && i < out->agent_count; i++) {
    const adapt_steer_agent *a = &out->agents[i];
    float walk = 0;
    adapt_vec3 from = a->start;
    for (int g = 0; g < a->goal_count; g++) {
      walk += sqrtf((a->goals[g].x - from.x) * (a->goals[g].x - from.x) + (a->goals[g].z - from.z) * (a->goals[g].z - from.z));
      from = a->goals[g];
    }
    longest = fmaxf(longest, walk / a->speed);
  }
  out->short_limit = 3 * longest + 30;
  if (out->steersuite_limit < 0) out->steersuite_limit = 0;
  out->time_limit = out->steersuite_limit > 0 ? out->steersuite_limit : out->short_limit;
  if (!ok) adapt_steer_free(out);
  return ok;
}

/* ---- running ------------------------------------------------------------------ */

/* Ground and obstacle prisms as triangles for the navmesh. */
