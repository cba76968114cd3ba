/*
** adapt_steer.c -- standard scenarios, the SteerSuite loader (expat), and
** the metric-taking runner.
*/
#include "adapt_steer.h"

#include <errno.h>
#include <expat.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "adapt_nav.h"

const char *const adapt_steer_builtin_names[] = {
  "oncoming", "crossing", "overtaking", "doorway", "doorway_two_way", "bottleneck", "hallway", "circle", "random", NULL,
};

/* ---- building scenarios ------------------------------------------------- */

typedef struct builder {
  adapt_steer_scenario *s;
  int agent_cap, obstacle_cap;
  uint64_t rng;
  bool failed;
} builder;

static double rnd(builder *b) {
  b->rng = b->rng * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(b->rng >> 11) * 0x1.0p-53;
}

static void add_agent(builder *b, adapt_vec3 start, adapt_vec3 goal, float radius, float speed) {
  if (b->s->agent_count == b->agent_cap) {
    int cap = b->agent_cap ? b->agent_cap * 2 : 16;
    adapt_steer_agent *na = realloc(b->s->agents, sizeof *na * (size_t)cap);
    if (!na) { b->failed = true; return; }
    b->s->agents = na;
    b->agent_cap = cap;
  }
  adapt_steer_agent *a = &b->s->agents[b->s->agent_count++];
  a->start = start;
  a->goal = goal;
  a->radius = radius > 0 ? radius : 0.3f;
  a->speed = speed > 0 ? speed : 1.4f;
}

static void add_box(builder *b, float x0, float x1, float z0, float z1, float height, float yaw) {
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
}

static void add_circle(builder *b, adapt_vec3 c, float r, float h) {
  add_box(b, c.x - r, c.x + r, c.z - r, c.z + r, h, 0);
  if (b->failed) return;
  adapt_steer_obstacle *o = &b->s->obstacles[b->s->obstacle_count - 1];
  o->circle = true;
  o->radius = r;
}

/* Signed distance from (x, z) to an obstacle's outline. */
static float obstacle_sdf(const adapt_steer_obstacle *o, float x, float z) {
  float dx = x - o->center.x, dz = z - o->center.z;
  if (o->circle) return sqrtf(dx * dx + dz * dz) - o->radius;
  float c = cosf(o->yaw), s = sinf(o->yaw);
  float lx = c * dx - s * dz, lz = s * dx + c * dz;
  float qx = fabsf(lx) - o->half.x, qz = fabsf(lz) - o->half.z;
  float ox = qx > 0 ? qx : 0, oz = qz > 0 ? qz : 0;
  return sqrtf(ox * ox + oz * oz) + fminf(fmaxf(qx, qz), 0.0f);
}

/* A random point in [x0,x1]x[z0,z1] clear of obstacles and of earlier agents'
** starts by `gap`. */
static adapt_vec3 free_point(builder *b, float x0, float x1, float z0, float z1, float gap, bool starts) {
  adapt_vec3 p = adapt_v3(0, 0, 0);
  for (int tries = 0; tries < 200; tries++) {
    p = adapt_v3(x0 + (float)rnd(b) * (x1 - x0), 0, z0 + (float)rnd(b) * (z1 - z0));
    bool ok = true;
    for (int i = 0; ok && i < b->s->obstacle_count; i++) ok = obstacle_sdf(&b->s->obstacles[i], p.x, p.z) > gap;
    for (int i = 0; ok && starts && i < b->s->agent_count; i++) {
      adapt_vec3 q = b->s->agents[i].start;
      ok = (p.x - q.x) * (p.x - q.x) + (p.z - q.z) * (p.z - q.z) > 4 * gap * gap;
    }
    if (ok) break;
  }
  return p;
}

static void set_bounds(adapt_steer_scenario *s, float x0, float x1, float z0, float z1) {
  s->bounds_min = adapt_v3(x0, 0, z0);
  s->bounds_max = adapt_v3(x1, 0, z1);
}

bool adapt_steer_builtin(const char *name, int n, uint64_t seed, adapt_steer_scenario *out, adapt_error *err) {
  memset(out, 0, sizeof *out);
  builder b = {out, 0, 0, seed * 2654435761u + 1, false};
  snprintf(out->name, sizeof out->name, "%s", name ? name : "");
  out->time_limit = 60;
  const float r = 0.3f;
  if (!name) name = "";
  if (!strcmp(name, "oncoming")) {
    set_bounds(out, -12, 12, -4, 4);
    add_agent(&b, adapt_v3(-8, 0, 0), adapt_v3(8, 0, 0), r, 1.4f);
    add_agent(&b, adapt_v3(8, 0, 0.1f), adapt_v3(-8, 0, 0.1f), r, 1.4f);
  } else if (!strcmp(name, "crossing")) {
    set_bounds(out, -12, 12, -12, 12);
    add_agent(&b, adapt_v3(-8, 0, 0), adapt_v3(8, 0, 0), r, 1.4f);
    add_agent(&b, adapt_v3(0, 0, -8), adapt_v3(0, 0, 8), r, 1.4f);
  } else if (!strcmp(name, "overtaking")) {
    set_bounds(out, -12, 12, -3, 3);
    add_agent(&b, adapt_v3(-9, 0, 0), adapt_v3(9, 0, 0), r, 1.8f);
    add_agent(&b, adapt_v3(-6, 0, 0.05f), adapt_v3(9, 0, 1.2f), r, 0.7f);
  } else if (!strcmp(name, "doorway") || !strcmp(name, "doorway_two_way")) {
    set_bounds(out, -10, 10, -8, 8);
    add_box(&b, -0.2f, 0.2f, -8, -0.6f, 2, 0); /* a wall with a 1.2 m door */
    add_box(&b, -0.2f, 0.2f, 0.6f, 8, 2, 0);
    add_agent(&b, adapt_v3(-6, 0, 1.5f), adapt_v3(6, 0, 1.5f), r, 1.4f);
    add_agent(&b, adapt_v3(-6, 0, -1.5f), adapt_v3(6, 0, -1.5f), r, 1.4f);
    if (!strcmp(name, "doorway_two_way")) {
      add_agent(&b, adapt_v3(6, 0, 0.5f), adapt_v3(-6, 0, 0.5f), r, 1.4f);
      add_agent(&b, adapt_v3(6, 0, -0.5f), adapt_v3(-6, 0, -0.5f), r, 1.4f);
    }
  } else if (!strcmp(name, "bottleneck")) {
    if (n <= 0) n = 20;
    set_bounds(out, -12, 12, -8, 8);
    add_box(&b, -0.2f, 0.2f, -8, -0.6f, 2, 0);
    add_box(&b, -0.2f, 0.2f, 0.6f, 8, 2, 0);
    for (int i = 0; i < n; i++) add_agent(&b, free_point(&b, -10, -2, -6, 6, r + 0.1f, true), adapt_v3(8, 0, 0), r, 1.4f);
    /* all to one exit point would crowd the goal: spread the goals */
    for (int i = 0; i < out->agent_count; i++) out->agents[i].goal = adapt_v3(6 + (float)(i % 4), 0, -3 + 2 * (float)(i / 4 % 4));
    out->time_limit = 120;
  } else if (!strcmp(name, "hallway")) {
    if (n <= 0) n = 10;
    set_bounds(out, -16, 16, -4, 4);
    add_box(&b, -15, 15, 2, 2.4f, 2, 0);
    add_box(&b, -15, 15, -2.4f, -2, 2, 0);
    for (int i = 0; i < n; i++) {
      bool east = i % 2 == 0;
      float z = -1.4f + 2.8f * (float)((i / 2) % 5) / 4.0f;
      add_agent(&b, adapt_v3(east ? -13.0f - (float)(i / 10) : 13.0f + (float)(i / 10), 0, z), adapt_v3(east ? 13.0f : -13.0f, 0, -z), r, 1.4f);
    }
  } else if (!strcmp(name, "circle")) {
    if (n <= 0) n = 20;
    float radius = fmaxf(8.0f, (float)n * 0.9f / (2 * ADAPT_PI));
    set_bounds(out, -radius - 3, radius + 3, -radius - 3, radius + 3);
    for (int i = 0; i < n; i++) {
      float a = (float)i / (float)n * 2 * ADAPT_PI;
      add_agent(&b, adapt_v3(radius * cosf(a), 0, radius * sinf(a)), adapt_v3(-radius * cosf(a), 0, -radius * sinf(a)), r, 1.4f);
    }
    out->time_limit = 60 + radius * 2;
  } else if (!strcmp(name, "random")) {
    if (n <= 0) n = 50;
    set_bounds(out, -16, 16, -16, 16);
    for (int k = 0; k < 4; k++) add_circle(&b, adapt_v3(k & 1 ? 6.0f : -6.0f, 0, k & 2 ? 6.0f : -6.0f), 1.0f, 2);
    for (int i = 0; i < n; i++) {
      adapt_vec3 s0 = free_point(&b, -14, 14, -14, 14, r + 0.15f, true);
      add_agent(&b, s0, free_point(&b, -14, 14, -14, 14, r + 0.15f, false), r, 1.4f);
    }
    out->time_limit = 90;
  } else {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "steer: no standard scenario named '%s' (oncoming, crossing, overtaking, doorway, doorway_two_way, bottleneck, hallway, circle, random)", name);
    return false;
  }
  if (b.failed) { adapt_steer_free(out); adapt_error_set(err, ADAPT_ERR_NOMEM, "steer: out of memory"); return false; }
  return true;
}

void adapt_steer_free(adapt_steer_scenario *s) {
  if (!s) return;
  free(s->agents);
  free(s->obstacles);
  memset(s, 0, sizeof *s);
}

/* ---- SteerSuite XML ------------------------------------------------------- */

#define MAX_DEPTH 16

typedef struct xml_state {
  builder b;
  char path[MAX_DEPTH][32];
  int depth;
  char text[128];
  size_t text_len;
  /* the element being read */
  float v[3];                        /* x, y, z of the current vector */
  float xmin, xmax, ymin, ymax, zmin, zmax;
  float radius, speed, height, theta;
  adapt_vec3 position, target, size;
  bool random_target, have_target;
  int num;
  char error[256];
} xml_state;

static bool in(const xml_state *x, const char *name) {
  for (int i = 0; i < x->depth; i++)
    if (!strcmp(x->path[i], name)) return true;
  return false;
}

static void reset_element(xml_state *x) {
  x->xmin = x->xmax = x->ymin = x->ymax = x->zmin = x->zmax = 0;
  x->radius = 0.5f; x->speed = 1.3f; x->height = 1; x->theta = 0;
  x->position = x->target = x->size = adapt_v3(0, 0, 0);
  x->random_target = x->have_target = false;
  x->num = 0;
}

static void XMLCALL on_start(void *ud, const XML_Char *name, const XML_Char **attrs) {
  (void)attrs;
  xml_state *x = ud;
  const char *local = strrchr(name, ' ') ? strrchr(name, ' ') + 1 : name; /* namespace-free */
  if (x->depth < MAX_DEPTH) snprintf(x->path[x->depth], sizeof x->path[0], "%s", local);
  x->depth++;
  x->text_len = 0;
  x->text[0] = '\0';
  if (!strcmp(local, "agent") || !strcmp(local, "agentRegion") || !strcmp(local, "obstacle") || !strcmp(local, "circleObstacle") ||
      !strcmp(local, "orientedBoxObstacle") || !strcmp(local, "obstacleRegion"))
    reset_element(x);
}

static void XMLCALL on_text(void *ud, const XML_Char *s, int len) {
  xml_state *x = ud;
  for (int i = 0; i < len && x->text_len < sizeof x->text - 1; i++) x->text[x->text_len++] = s[i];
  x->text[x->text_len] = '\0';
}

static void XMLCALL on_end(void *ud, const XML_Char *name) {
  xml_state *x = ud;
  const char *local = strrchr(name, ' ') ? strrchr(name, ' ') + 1 : name;
  x->depth--;
  float f = (float)atof(x->text);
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
  else if (!strcmp(local, "numAgents") || !strcmp(local, "numObstacles")) x->num = atoi(x->text);
  else if (!strcmp(local, "random") && in(x, "targetLocation")) x->random_target = !strcmp(x->text, "true");
  else if (!strcmp(local, "position") && !in(x, "suggestedCameraView")) x->position = adapt_v3(x->v[0], x->v[1], x->v[2]);
  else if (!strcmp(local, "size")) x->size = adapt_v3(x->v[0], x->v[1], x->v[2]);
  else if (!strcmp(local, "targetLocation") && !x->have_target) { x->target = adapt_v3(x->v[0], x->v[1], x->v[2]); x->have_target = !x->random_target || true; }
  else if (!strcmp(local, "goalRegionBounds") && !x->have_target) {
    x->target = adapt_v3((x->xmin + x->xmax) / 2, 0, (x->zmin + x->zmax) / 2);
    x->have_target = true;
  }
  else if (!strcmp(local, "worldBounds")) {
    x->b.s->bounds_min = adapt_v3(x->xmin, 0, x->zmin);
    x->b.s->bounds_max = adapt_v3(x->xmax, 0, x->zmax);
  }
  else if (!strcmp(local, "name") && in(x, "header") && x->depth == 2) snprintf(x->b.s->name, sizeof x->b.s->name, "%.63s", x->text);
  /* whole elements */
  else if (!strcmp(local, "obstacle") && !region) add_box(&x->b, x->xmin, x->xmax, x->zmin, x->zmax, x->ymax - x->ymin, 0);
  else if (!strcmp(local, "circleObstacle")) add_circle(&x->b, x->position, x->radius, x->height);
  else if (!strcmp(local, "orientedBoxObstacle"))
    add_box(&x->b, x->position.x - x->size.x / 2, x->position.x + x->size.x / 2, x->position.z - x->size.z / 2, x->position.z + x->size.z / 2, x->size.y, x->theta);
  else if (!strcmp(local, "obstacleRegion")) {
    for (int i = 0; i < x->num; i++) {
      adapt_vec3 p = free_point(&x->b, x->xmin, x->xmax, x->zmin, x->zmax, 0.1f, false);
      add_box(&x->b, p.x - 0.5f, p.x + 0.5f, p.z - 0.5f, p.z + 0.5f, 1, 0);
    }
  }
  else if (!strcmp(local, "agent")) {
    const adapt_steer_scenario *s = x->b.s;
    adapt_vec3 goal = x->random_target ? free_point(&x->b, s->bounds_min.x, s->bounds_max.x, s->bounds_min.z, s->bounds_max.z, x->radius, false) : x->target;
    add_agent(&x->b, x->position, goal, x->radius, x->speed);
  }
  else if (!strcmp(local, "agentRegion")) {
    float rx0 = x->xmin, rx1 = x->xmax, rz0 = x->zmin, rz1 = x->zmax; /* the region's own bounds were read last */
    adapt_vec3 target = x->target;
    bool random = x->random_target;
    const adapt_steer_scenario *s = x->b.s;
    for (int i = 0; i < x->num; i++) {
      adapt_vec3 p = free_point(&x->b, rx0, rx1, rz0, rz1, x->radius, true);
      adapt_vec3 goal = random ? free_point(&x->b, s->bounds_min.x, s->bounds_max.x, s->bounds_min.z, s->bounds_max.z, x->radius, false) : target;
      add_agent(&x->b, p, goal, x->radius, x->speed);
    }
  }
  else if (!strcmp(local, "agentEmitter") || !strcmp(local, "seekDynamicTarget") || !strcmp(local, "flowType")) x->b.s->ignored++;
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
  out->bounds_min = adapt_v3(-100, 0, -100);
  out->bounds_max = adapt_v3(100, 0, 100);
  XML_Parser p = XML_ParserCreateNS(NULL, ' ');
  XML_SetUserData(p, x);
  XML_SetElementHandler(p, on_start, on_end);
  XML_SetCharacterDataHandler(p, on_text);
  bool ok = XML_Parse(p, text, (int)n, 1) == XML_STATUS_OK;
  if (!ok)
    adapt_error_set(err, ADAPT_ERR_FORMAT, "%s:%lu: %s", path, (unsigned long)XML_GetCurrentLineNumber(p), XML_ErrorString(XML_GetErrorCode(p)));
  else if (x->b.failed) { ok = false; adapt_error_set(err, ADAPT_ERR_NOMEM, "%s: out of memory", path); }
  else if (out->agent_count == 0 && out->ignored) { ok = false; adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "%s: the test case only has agent emitters, which are not supported", path); }
  else if (out->agent_count == 0) { ok = false; adapt_error_set(err, ADAPT_ERR_FORMAT, "%s: the test case has no agents", path); }
  XML_ParserFree(p);
  free(x);
  free(text);
  out->time_limit = 120;
  if (!ok) adapt_steer_free(out);
  return ok;
}

/* ---- running ------------------------------------------------------------------ */

/* Ground and obstacle prisms as triangles for the navmesh. */
static bool scenario_triangles(const adapt_steer_scenario *s, float **verts, int *nv, int **tris, int *nt) {
  int maxv = 4 + s->obstacle_count * 24, maxt = 2 + s->obstacle_count * 32; /* 10-sided circles: 20 side + 8 top triangles */
  *verts = malloc(sizeof(float) * 3 * (size_t)maxv);
  *tris = malloc(sizeof(int) * 3 * (size_t)maxt);
  if (!*verts || !*tris) { free(*verts); free(*tris); return false; }
  int v = 0, t = 0;
#define V(X, Y, Z) ((*verts)[v * 3] = (X), (*verts)[v * 3 + 1] = (Y), (*verts)[v * 3 + 2] = (Z), v++)
#define T(A, B, C) ((*tris)[t * 3] = (A), (*tris)[t * 3 + 1] = (B), (*tris)[t * 3 + 2] = (C), t++)
  float x0 = s->bounds_min.x - 2, x1 = s->bounds_max.x + 2, z0 = s->bounds_min.z - 2, z1 = s->bounds_max.z + 2;
  V(x0, 0, z0); V(x0, 0, z1); V(x1, 0, z1); V(x1, 0, z0);
  T(0, 1, 2); T(0, 2, 3);
  for (int i = 0; i < s->obstacle_count; i++) {
    const adapt_steer_obstacle *o = &s->obstacles[i];
    int sides = o->circle ? 10 : 4, base = v;
    float h = fmaxf(o->height, 1.0f);
    for (int k = 0; k < sides; k++) {
      float px, pz;
      if (o->circle) { float a = (float)k / (float)sides * 2 * ADAPT_PI; px = o->center.x + o->radius * cosf(a); pz = o->center.z + o->radius * sinf(a); }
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
    d.cell_size = fminf(max_r / 3.0f, 0.2f);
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
  bool *touching = calloc((size_t)n, sizeof(bool));
  adapt_vec3 *last = malloc(sizeof(adapt_vec3) * (size_t)n);
  if (!id || !arrive || !len || !energy || !hits || !touching || !last) {
    adapt_error_set(err, ADAPT_ERR_NOMEM, "steer: out of memory");
    free(id); free(arrive); free(len); free(energy); free(hits); free(touching); free(last);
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
  }
  float t = 0;
  int arrived = 0;
  for (; t < s->time_limit && arrived < n; t += dt) {
    adapt_nav_step(nav, dt);
    for (int i = 0; i < n; i++) {
      if (id[i] < 0) continue;
      adapt_vec3 p = adapt_nav_position(nav, id[i]), v = adapt_nav_velocity(nav, id[i]);
      if (arrive[i] < 0) {
        len[i] += sqrtf((p.x - last[i].x) * (p.x - last[i].x) + (p.z - last[i].z) * (p.z - last[i].z));
        energy[i] += (v.x * v.x + v.z * v.z) * dt;
        if (adapt_nav_status_of(nav, id[i], NULL) == ADAPT_NAV_ARRIVED) { arrive[i] = t + dt; arrived++; }
      }
      last[i] = p;
    }
    /* contacts (quadratic; scenarios here are at most a few hundred agents) */
    for (int i = 0; i < n; i++) {
      if (id[i] < 0) continue;
      bool now = false;
      for (int j = 0; j < n && !now; j++) {
        if (j == i || id[j] < 0) continue;
        float dx = last[i].x - last[j].x, dz = last[i].z - last[j].z, r = s->agents[i].radius + s->agents[j].radius - 0.01f;
        now = dx * dx + dz * dz < r * r;
      }
      for (int o = 0; o < s->obstacle_count && !now; o++) now = obstacle_sdf(&s->obstacles[o], last[i].x, last[i].z) < s->agents[i].radius - 0.01f;
      if (now && !touching[i]) hits[i]++;
      if (now) m->collision_time += dt;
      touching[i] = now;
    }
  }
  clock_gettime(CLOCK_MONOTONIC, &w1);
  if (getenv("ADAPT_STEER_DEBUG"))
    for (int i = 0; i < n; i++) {
      const char *why = NULL;
      adapt_nav_status st = id[i] >= 0 ? adapt_nav_status_of(nav, id[i], &why) : ADAPT_NAV_FAILED;
      fprintf(stderr, "agent %d: %s %s at (%.2f, %.2f) goal (%.2f, %.2f)\n", i, adapt_nav_status_name(st), why ? why : "", last[i].x, last[i].z, s->agents[i].goal.x, s->agents[i].goal.z);
    }
  m->agents = n;
  m->arrived = arrived;
  m->completion_time = t;
  double score = 0;
  for (int i = 0; i < n; i++) {
    m->collisions += hits[i];
    m->path_length += len[i];
    m->energy += energy[i];
    score += 50.0 * hits[i] + (arrive[i] >= 0 ? arrive[i] : t) + energy[i];
  }
  m->composite = n ? (float)(score / n) : 0;
  m->wall_seconds = (double)(w1.tv_sec - w0.tv_sec) + (double)(w1.tv_nsec - w0.tv_nsec) * 1e-9;
  free(id); free(arrive); free(len); free(energy); free(hits); free(touching); free(last);
  adapt_nav_destroy(nav);
  return true;
}
