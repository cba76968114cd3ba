/*
** bench_nav.c -- `adapt bench nav`: microseconds per agent-step of the
** navigation layer at 10, 100, 500 and 1000 agents, against raw DetourCrowd
** measured side by side in the same process.
**
** The circle scene: a 100 m x 100 m plane with four 4 m x 4 m x 2 m pillars
** centred at (+-10, +-10); agents on a 40 m circle walk to the antipode at
** 1.4 m/s, radius 0.3 m, the High avoidance preset, dt 1/60; the first 600
** steps of the crossing are timed. The random scene: agents at random
** walkable points walking to random goals in the same plane.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nav/adapt_nav.h"
#include "bench.h"

typedef struct scene_mesh { float v[3 * 128]; int t[3 * 128]; int nv, nt; } scene_mesh; /* 21 quads */

static void quad(scene_mesh *m, const float a[3], const float b[3], const float c[3], const float d[3]) {
  const float *p[4] = {a, b, c, d};
  int base = m->nv;
  for (int k = 0; k < 4; k++) { memcpy(&m->v[m->nv * 3], p[k], sizeof(float) * 3); m->nv++; }
  int tri[6] = {0, 1, 2, 0, 2, 3};
  for (int k = 0; k < 6; k++) m->t[m->nt * 3 + k % 3 + (k / 3) * 3] = base + tri[k];
  m->nt += 2;
}

static void circle_scene(scene_mesh *m) {
  memset(m, 0, sizeof *m);
  float g[4][3] = {{-50, 0, -50}, {-50, 0, 50}, {50, 0, 50}, {50, 0, -50}};
  quad(m, g[0], g[1], g[2], g[3]);
  for (int k = 0; k < 4; k++) { /* pillars: top and four sides */
    float cx = k & 1 ? 10.0f : -10.0f, cz = k & 2 ? 10.0f : -10.0f, h = 2.0f, r = 2.0f;
    float x0 = cx - r, x1 = cx + r, z0 = cz - r, z1 = cz + r;
    float t0[3] = {x0, h, z0}, t1[3] = {x0, h, z1}, t2[3] = {x1, h, z1}, t3[3] = {x1, h, z0};
    float b0[3] = {x0, 0, z0}, b1[3] = {x0, 0, z1}, b2[3] = {x1, 0, z1}, b3[3] = {x1, 0, z0};
    quad(m, t0, t1, t2, t3);
    quad(m, b0, b1, t1, t0); quad(m, b1, b2, t2, t1); quad(m, b2, b3, t3, t2); quad(m, b3, b0, t0, t3);
  }
}

static double lcg(void *s) {
  uint64_t *x = s;
  *x = *x * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(*x >> 11) * 0x1.0p-53;
}

/* Seconds per step of the layer (adapt_nav_step) for the given agents. */
static double layer_run(const adapt_nav_build_desc *d, const adapt_vec3 *starts, const adapt_vec3 *goals, int n, int steps) {
  adapt_error err;
  adapt_nav *nav = adapt_nav_make_detour(d, NULL, &err);
  if (!nav) { fprintf(stderr, "bench nav: %s\n", err.message); return -1; }
  for (int i = 0; i < n; i++) {
    adapt_nav_agent_desc a = {0};
    a.position = starts[i];
    a.radius = 0.3f; a.max_speed = 1.4f; a.quality = 4; /* high, as raw DetourCrowd's preset 3 */
    int id = adapt_nav_add_agent(nav, &a, &err);
    if (id < 0 || !adapt_nav_set_goal(nav, id, goals[i], true, &err)) { fprintf(stderr, "bench nav: %s\n", err.message); adapt_nav_destroy(nav); return -1; }
  }
  double t0 = bench_now();
  for (int s = 0; s < steps; s++) adapt_nav_step(nav, 1.0f / 60.0f);
  double secs = (bench_now() - t0) / steps;
  adapt_nav_destroy(nav);
  return secs;
}

int bench_nav(int argc, char **argv) {
  (void)argc; (void)argv;
  static const int counts[] = {10, 100, 500, 1000};
  scene_mesh m;
  circle_scene(&m);
  adapt_nav_build_desc d = {0};
  d.vertices = m.v; d.vertex_count = m.nv; d.triangles = m.t; d.triangle_count = m.nt;
  d.agent_radius = 0.3f;
  d.max_agents = 1024;
  adapt_vec3 *starts = malloc(sizeof(adapt_vec3) * 1000), *goals = malloc(sizeof(adapt_vec3) * 1000);
  if (!starts || !goals) return 1;
  printf("%-12s %7s %16s %16s %10s\n", "scene", "agents", "layer us/agent", "raw us/agent", "overhead");
  for (int scene = 0; scene < 2; scene++) {
    for (size_t c = 0; c < sizeof counts / sizeof counts[0]; c++) {
      int n = counts[c];
      uint64_t rng = 7;
      for (int i = 0; i < n; i++) {
        if (scene == 0) {
          float ang = (float)i / (float)n * 2 * ADAPT_PI;
          starts[i] = adapt_v3(40 * cosf(ang), 0, 40 * sinf(ang));
          goals[i] = adapt_v3(-40 * cosf(ang), 0, -40 * sinf(ang));
        } else { /* random points away from the pillars */
          for (int k = 0; k < 2; k++) {
            adapt_vec3 p;
            do p = adapt_v3((float)(lcg(&rng) * 80 - 40), 0, (float)(lcg(&rng) * 80 - 40));
            while (fabsf(fabsf(p.x) - 10) < 2.6f && fabsf(fabsf(p.z) - 10) < 2.6f);
            if (k == 0) starts[i] = p; else goals[i] = p;
          }
        }
      }
      int steps = 600;
      /* alternate layer and raw three times; medians */
      double lt[3], rt[3];
      adapt_error err;
      for (int r = 0; r < 3; r++) {
        lt[r] = layer_run(&d, starts, goals, n, steps);
        rt[r] = bench_detour_raw(&d, starts, goals, n, steps, 1.0f / 60.0f, &err);
        if (lt[r] < 0 || rt[r] < 0) { fprintf(stderr, "bench nav: %s\n", err.message); free(starts); free(goals); return 1; }
        if (n >= 500) { lt[1] = lt[2] = lt[0]; rt[1] = rt[2] = rt[0]; break; } /* 600 steps is long enough */
      }
      double l = bench_median(lt, 3) * 1e6 / n, raw = bench_median(rt, 3) * 1e6 / n;
      const char *name = scene == 0 ? "nav_circle" : "nav_random";
      printf("%-12s %7d %16.3f %16.3f %9.1f%%\n", name, n, l, raw, (l / raw - 1) * 100);
      printf("bench %s agents=%d us_per_agent_step=%.4f raw_us_per_agent_step=%.4f overhead_pct=%.1f\n", name, n, l, raw, (l / raw - 1) * 100);
      fflush(stdout);
    }
  }
  free(starts);
  free(goals);
  return 0;
}
