/*
** test_nav.c -- navigation: navmesh builds on the Recast demo meshes, paths
** between known points, unreachable goals fail at once, oncoming agents pass,
** a circle of 50 arrives without deep overlaps, a dropped obstacle is routed
** around, and the mesh-free backend passes the basic scenarios.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nav/adapt_nav.h"
#include "io/adapt_obj.h"
#include "test_util.h"

#define DT (1.0f / 60.0f)

/* A flat floor (optionally two islands, a gap of `gap` metres between them). */
static adapt_nav *floor_nav(float sx, float sz, float gap, adapt_nav_build_report *rep) {
  float v[24];
  int t[12], nv = 0, nt = 0;
  int pieces = gap > 0 ? 2 : 1;
  for (int p = 0; p < pieces; p++) {
    float x0 = pieces == 1 ? -sx / 2 : (p == 0 ? -sx / 2 : gap / 2), x1 = pieces == 1 ? sx / 2 : (p == 0 ? -gap / 2 : sx / 2);
    float q[4][3] = {{x0, 0, -sz / 2}, {x0, 0, sz / 2}, {x1, 0, sz / 2}, {x1, 0, -sz / 2}};
    for (int k = 0; k < 4; k++) { v[nv * 3] = q[k][0]; v[nv * 3 + 1] = q[k][1]; v[nv * 3 + 2] = q[k][2]; nv++; }
    int b = nv - 4;
    t[nt * 3] = b; t[nt * 3 + 1] = b + 1; t[nt * 3 + 2] = b + 2; nt++;
    t[nt * 3] = b; t[nt * 3 + 1] = b + 2; t[nt * 3 + 2] = b + 3; nt++;
  }
  adapt_nav_build_desc d = {0};
  d.vertices = v; d.vertex_count = nv; d.triangles = t; d.triangle_count = nt;
  adapt_error err;
  adapt_nav *n = adapt_nav_make_detour(&d, rep, &err);
  if (!n) fail_msg("%s", err.message);
  return n;
}

static int agent(adapt_nav *n, float x, float z) {
  adapt_nav_agent_desc d = {0};
  d.position = adapt_v3(x, 0, z);
  adapt_error err;
  int a = adapt_nav_add_agent(n, &d, &err);
  if (a < 0) fail_msg("%s", err.message);
  return a;
}

static float flat(adapt_vec3 a, adapt_vec3 b) { return sqrtf((a.x - b.x) * (a.x - b.x) + (a.z - b.z) * (a.z - b.z)); }

static void demo_meshes_build(void **state) {
  (void)state;
  const char *files[] = {ADAPT_THIRDPARTY_DIR "/recast-meshes/nav_test.obj", ADAPT_THIRDPARTY_DIR "/recast-meshes/dungeon.obj"};
  if (access(files[0], R_OK) != 0) { skip(); return; }
  for (int i = 0; i < 2; i++) {
    adapt_triangles tris;
    adapt_error err;
    if (!adapt_obj_load(files[i], &tris, &err)) fail_msg("%s", err.message);
    adapt_nav_build_desc d = {0};
    d.vertices = tris.vertices; d.vertex_count = tris.vertex_count; d.triangles = tris.indices; d.triangle_count = tris.triangle_count;
    adapt_nav_build_report rep;
    adapt_nav *n = adapt_nav_make_detour(&d, &rep, &err);
    if (!n) fail_msg("%s: %s", files[i], err.message);
    print_message("%s: %d triangles -> %d polygons in %d tiles, %.3f s\n", strrchr(files[i], '/') + 1, tris.triangle_count, rep.polygons,
                  rep.tiles, rep.seconds);
    assert_true(rep.polygons > 0);
    adapt_nav_destroy(n);
    adapt_triangles_free(&tris);
  }
  adapt_triangles t;
  adapt_error err;
  assert_false(adapt_obj_load("/nonexistent.obj", &t, &err));
  assert_non_null(strstr(err.message, "/nonexistent.obj"));
}

/* RecastDemo's own path-finding test cases against nav_test.obj. */
static void recast_demo_paths(void **state) {
  (void)state;
  const char *script = ADAPT_THIRDPARTY_DIR "/recast-meshes/nav_mesh_test.txt";
  FILE *f = fopen(script, "r");
  if (!f) { skip(); return; }
  adapt_triangles tris;
  adapt_error err;
  assert_true(adapt_obj_load(ADAPT_THIRDPARTY_DIR "/recast-meshes/nav_test.obj", &tris, &err));
  adapt_nav_build_desc d = {0};
  d.vertices = tris.vertices; d.vertex_count = tris.vertex_count; d.triangles = tris.indices; d.triangle_count = tris.triangle_count;
  adapt_nav *n = adapt_nav_make_detour(&d, NULL, &err);
  assert_non_null(n);
  char line[256];
  int queries = 0, found = 0;
  while (fgets(line, sizeof line, f)) {
    float a[3], b[3];
    if (sscanf(line, "pf %f %f %f %f %f %f", &a[0], &a[1], &a[2], &b[0], &b[1], &b[2]) != 6) continue;
    queries++;
    adapt_vec3 pts[256];
    int count;
    if (adapt_nav_find_path(n, adapt_v3(a[0], a[1], a[2]), adapt_v3(b[0], b[1], b[2]), pts, 256, &count, &err)) {
      found++;
      assert_true(count >= 2);
      assert_true(flat(pts[count - 1], adapt_v3(b[0], b[1], b[2])) < 0.5f);
    }
  }
  fclose(f);
  print_message("%d of %d RecastDemo path queries found a complete path\n", found, queries);
  assert_true(queries > 10);
  assert_true(found == queries);
  adapt_nav_destroy(n);
  adapt_triangles_free(&tris);
}

static void unreachable_fails_at_once(void **state) {
  (void)state;
  adapt_nav *n = floor_nav(20, 6, 2, NULL); /* two islands, 2 m apart */
  int a = agent(n, -6, 0);
  adapt_error err;
  assert_true(adapt_nav_reachable(n, adapt_v3(-6, 0, 0), adapt_v3(-2, 0, 1)));
  assert_false(adapt_nav_reachable(n, adapt_v3(-6, 0, 0), adapt_v3(6, 0, 0)));
  assert_false(adapt_nav_set_goal(n, a, adapt_v3(6, 0, 0), true, &err));
  assert_int_equal(err.status, ADAPT_ERR_NOT_FOUND);
  const char *why;
  assert_int_equal(adapt_nav_status_of(n, a, &why), ADAPT_NAV_FAILED);
  assert_string_equal(why, "no path to the goal");
  /* far off the mesh: fails without snapping, and also with (nothing near) */
  assert_false(adapt_nav_set_goal(n, a, adapt_v3(-6, 0, 30), false, &err));
  assert_false(adapt_nav_set_goal(n, a, adapt_v3(-6, 0, 30), true, &err));
  /* slightly off the mesh: snapping finds the edge */
  assert_true(adapt_nav_set_goal(n, a, adapt_v3(-6, 0, 3.5f), true, &err));
  assert_false(adapt_nav_set_goal(n, a, adapt_v3(-6, 0, 3.5f), false, &err));
  adapt_nav_destroy(n);
}

/* Runs until every agent arrived or t_max; returns the smallest distance
** between two agents' centres seen. */
static float run(adapt_nav *n, const int *agents, int count, float t_max, float *t_done) {
  float closest = INFINITY;
  float t = 0;
  for (; t < t_max; t += DT) {
    adapt_nav_step(n, DT);
    bool all = true;
    for (int i = 0; i < count; i++) {
      if (adapt_nav_status_of(n, agents[i], NULL) != ADAPT_NAV_ARRIVED) all = false;
      for (int j = i + 1; j < count; j++) {
        float d = flat(adapt_nav_position(n, agents[i]), adapt_nav_position(n, agents[j]));
        if (d < closest) closest = d;
      }
    }
    if (all) break;
  }
  *t_done = t;
  return closest;
}

static void oncoming_agents_pass(void **state) {
  (void)state;
  adapt_nav *navs[2] = {floor_nav(24, 6, 0, NULL), adapt_nav_make_local(NULL, NULL)};
  for (int k = 0; k < 2; k++) {
    adapt_nav *n = navs[k];
    int a[2] = {agent(n, -8, 0), agent(n, 8, 0.05f)};
    adapt_error err;
    assert_true(adapt_nav_set_goal(n, a[0], adapt_v3(8, 0, 0), true, &err));
    assert_true(adapt_nav_set_goal(n, a[1], adapt_v3(-8, 0, 0), true, &err));
    float t;
    float closest = run(n, a, 2, 30, &t);
    print_message("%s: oncoming pair arrived after %.2f s, closest %.3f m (touching at 0.6)\n", adapt_nav_backend(n), (double)t, (double)closest);
    assert_int_equal(adapt_nav_status_of(n, a[0], NULL), ADAPT_NAV_ARRIVED);
    assert_int_equal(adapt_nav_status_of(n, a[1], NULL), ADAPT_NAV_ARRIVED);
    assert_true(closest > 0.6f - 0.02f);
    assert_true(t < 20);
    adapt_nav_destroy(n);
  }
}

static void circle_of_50_arrives(void **state) {
  (void)state;
  adapt_nav *navs[2] = {floor_nav(30, 30, 0, NULL), adapt_nav_make_local(NULL, NULL)};
  for (int k = 0; k < 2; k++) {
    adapt_nav *n = navs[k];
    int a[50];
    adapt_error err;
    for (int i = 0; i < 50; i++) {
      float ang = (float)i / 50.0f * 2 * ADAPT_PI;
      a[i] = agent(n, 10 * cosf(ang), 10 * sinf(ang));
    }
    for (int i = 0; i < 50; i++) {
      float ang = (float)i / 50.0f * 2 * ADAPT_PI + ADAPT_PI;
      assert_true(adapt_nav_set_goal(n, a[i], adapt_v3(10 * cosf(ang), 0, 10 * sinf(ang)), true, &err));
    }
    float t;
    float closest = run(n, a, 50, 90, &t);
    int arrived = 0;
    for (int i = 0; i < 50; i++) arrived += adapt_nav_status_of(n, a[i], NULL) == ADAPT_NAV_ARRIVED;
    print_message("%s: circle of 50: %d arrived after %.1f s, deepest overlap %.3f m\n", adapt_nav_backend(n), arrived, (double)t,
                  (double)fmaxf(0, 0.6f - closest));
    assert_int_equal(arrived, 50);
    assert_true(t < 60);
    assert_true(closest > 0.6f - 0.05f); /* overlaps no deeper than 5 cm */
    adapt_nav_destroy(n);
  }
}

static void dropped_obstacle_is_routed_around(void **state) {
  (void)state;
  adapt_nav *navs[2] = {floor_nav(24, 8, 0, NULL), adapt_nav_make_local(NULL, NULL)};
  for (int k = 0; k < 2; k++) {
    adapt_nav *n = navs[k];
    int a = agent(n, -9, 0);
    adapt_error err;
    assert_true(adapt_nav_set_goal(n, a, adapt_v3(9, 0, 0), true, &err));
    for (int i = 0; i < 30; i++) adapt_nav_step(n, DT);
    adapt_obstacle_id ob = adapt_nav_add_box(n, adapt_v3(0, 0.5f, 0), adapt_v3(1, 1, 1.5f), 0, &err);
    assert_true(ob != 0);
    float t = 0, clearance = 1e9f; /* of the body (radius 0.3 m) from the box */
    for (; t < 30 && adapt_nav_status_of(n, a, NULL) == ADAPT_NAV_MOVING; t += DT) {
      adapt_nav_step(n, DT);
      adapt_vec3 p = adapt_nav_position(n, a);
      float ox = fmaxf(fabsf(p.x) - 1.0f, 0), oz = fmaxf(fabsf(p.z) - 1.5f, 0);
      clearance = fminf(clearance, sqrtf(ox * ox + oz * oz));
    }
    print_message("%s: around the dropped box in %.2f s, its centre %.3f m from it\n", adapt_nav_backend(n), (double)t, (double)clearance);
    /* Detour's tile cache carves an obstacle as given: unless it is grown by
       the agents' radius, agents brush it with their centres (0.0 m) */
    assert_true(clearance >= 0.3f - 0.03f);
    assert_int_equal(adapt_nav_status_of(n, a, NULL), ADAPT_NAV_ARRIVED);
    assert_true(adapt_nav_remove_obstacle(n, ob));
    assert_false(adapt_nav_remove_obstacle(n, ob));
    /* a new obstacle may reuse the slot, but the old handle stays dead */
    adapt_obstacle_id again = adapt_nav_add_box(n, adapt_v3(5, 0.5f, 5), adapt_v3(0.5f, 0.5f, 0.5f), 0, &err);
    assert_true(again != 0 && again != ob);
    assert_false(adapt_nav_remove_obstacle(n, ob));
    assert_true(adapt_nav_remove_obstacle(n, again));
    adapt_nav_destroy(n);
  }
}

static void follow_a_moving_target(void **state) {
  (void)state;
  adapt_nav *n = floor_nav(30, 30, 0, NULL);
  int leader = agent(n, 0, 0), chaser = agent(n, -8, -8);
  adapt_error err;
  assert_true(adapt_nav_set_goal(n, leader, adapt_v3(10, 0, 10), true, &err));
  assert_true(adapt_nav_follow(n, chaser, leader, 1.5f, &err));
  adapt_nav_set_speed(n, chaser, 3.0f); /* a chase: faster than the leader */
  for (int i = 0; i < 60 * 25; i++) adapt_nav_step(n, DT);
  float d = flat(adapt_nav_position(n, leader), adapt_nav_position(n, chaser));
  print_message("chaser ends %.2f m from the leader\n", (double)d);
  assert_true(d < 2.2f);
  assert_int_equal(adapt_nav_status_of(n, chaser, NULL), ADAPT_NAV_ARRIVED);
  adapt_nav_destroy(n);
}

static double lcg(void *s) {
  uint64_t *x = s;
  *x = *x * 6364136223846793005ull + 1442695040888963407ull;
  return (double)(*x >> 11) * 0x1.0p-53;
}

/* The walkable area keeps the agent's radius from a box's corner in every
** direction: Recast's chamfer erosion reads 6 % long at 45 degrees and left
** it 2-3 cm short there (agents pressed on corners touched them). The
** nearest walkable point to points all round the corner is measured. */
static void corners_keep_the_radius(void **state) {
  (void)state;
  const float r = 0.5f, hb = 1.0f; /* a 2 m box, 1 m high, on a 20 m floor */
  float v[3 * 12];
  int t[3 * 12], nv = 0, nt = 0;
  float ground[4][3] = {{-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10}};
  for (int k = 0; k < 4; k++) { v[nv * 3] = ground[k][0]; v[nv * 3 + 1] = 0; v[nv * 3 + 2] = ground[k][2]; nv++; }
  t[0] = 0; t[1] = 1; t[2] = 2; t[3] = 0; t[4] = 2; t[5] = 3; nt = 2;
  static const float cx[4] = {-1, -1, 1, 1}, cz[4] = {-1, 1, 1, -1};
  for (int k = 0; k < 4; k++) {
    v[nv * 3] = cx[k] * hb; v[nv * 3 + 1] = 0; v[nv * 3 + 2] = cz[k] * hb; nv++;
    v[nv * 3] = cx[k] * hb; v[nv * 3 + 1] = 1; v[nv * 3 + 2] = cz[k] * hb; nv++;
  }
  for (int k = 0; k < 4; k++) { /* sides (4 + 2k bottom, 5 + 2k top) and the top */
    int a = 4 + k * 2, b = 4 + ((k + 1) % 4) * 2;
    t[nt * 3] = a; t[nt * 3 + 1] = a + 1; t[nt * 3 + 2] = b + 1; nt++;
    t[nt * 3] = a; t[nt * 3 + 1] = b + 1; t[nt * 3 + 2] = b; nt++;
  }
  t[nt * 3] = 5; t[nt * 3 + 1] = 7; t[nt * 3 + 2] = 9; nt++;
  t[nt * 3] = 5; t[nt * 3 + 1] = 9; t[nt * 3 + 2] = 11; nt++;
  adapt_nav_build_desc d = {0};
  d.vertices = v; d.vertex_count = nv; d.triangles = t; d.triangle_count = nt;
  d.agent_radius = r;
  d.cell_size = 0.1f;
  adapt_error err;
  adapt_nav *n = adapt_nav_make_detour(&d, NULL, &err);
  if (!n) fail_msg("%s", err.message);
  float worst = 1e9f, worst_side = 1e9f;
  for (int c = 0; c < 4; c++)
    for (int k = 0; k <= 18; k++) { /* round each corner, 0 to 90 degrees outward */
      float base = atan2f(cz[c], cx[c]) - ADAPT_PI / 4, a = base + (float)k / 18.0f * ADAPT_PI / 2;
      adapt_vec3 p = adapt_v3(cx[c] * hb + 0.2f * cosf(a), 0, cz[c] * hb + 0.2f * sinf(a)), q;
      assert_true(adapt_nav_nearest(n, p, &q));
      float ox = fmaxf(fabsf(q.x) - hb, 0), oz = fmaxf(fabsf(q.z) - hb, 0), dist = sqrtf(ox * ox + oz * oz);
      if (dist < worst) worst = dist;
    }
  for (int k = -8; k <= 8; k++) { /* and along a side */
    adapt_vec3 q;
    assert_true(adapt_nav_nearest(n, adapt_v3(hb + 0.1f, 0, (float)k * 0.1f), &q));
    if (q.x - hb < worst_side) worst_side = q.x - hb;
  }
  print_message("nearest walkable point to a box: %.3f m from a corner, %.3f m from a side (radius %.2f)\n", (double)worst, (double)worst_side, (double)r);
  assert_true(worst >= r - 0.012f);
  assert_true(worst_side >= r - 0.012f && worst_side <= r + 0.11f); /* not eroded more than a cell past the radius either */
  adapt_nav_destroy(n);
}

static void queries(void **state) {
  (void)state;
  adapt_nav *n = floor_nav(10, 10, 0, NULL);
  adapt_vec3 p;
  assert_true(adapt_nav_nearest(n, adapt_v3(0, 1, 0), &p));
  assert_near(p.y, 0, 0.2);
  assert_false(adapt_nav_nearest(n, adapt_v3(40, 0, 0), &p));
  uint64_t rng = 1;
  for (int i = 0; i < 20; i++) {
    assert_true(adapt_nav_random_point(n, adapt_v3(0, 0, 0), 3, lcg, &rng, &p));
    assert_true(flat(p, adapt_v3(0, 0, 0)) < 5.0f);
  }
  adapt_vec3 pts[2];
  int count;
  adapt_error err;
  /* an L-free straight path has 2 corners; a too-small buffer reports it */
  adapt_vec3 many[64];
  if (!adapt_nav_find_path(n, adapt_v3(-3, 0, 0), adapt_v3(3, 0, -2), many, 64, &count, &err)) fail_msg("%s", err.message);
  assert_int_equal(count, 2); /* open floor: straight from start to end */
  assert_vec3_near(many[1], 3, 0, -2, 0.15); /* the mesh sits within a cell height of the floor */
  assert_true(adapt_nav_find_path(n, adapt_v3(-3, 0, 0), adapt_v3(3, 0, -2), pts, 2, &count, &err));
  /* one corner of room: the buffer-too-small detail */
  assert_false(adapt_nav_find_path(n, adapt_v3(-3, 0, 0), adapt_v3(3, 0, -2), pts, 1, &count, &err));
  assert_int_equal(err.status, ADAPT_ERR_BUFFER);
  adapt_nav_destroy(n);
  adapt_nav_build_desc empty = {0};
  assert_null(adapt_nav_make_detour(&empty, NULL, &err));
  assert_non_null(strstr(err.message, "no triangles"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(demo_meshes_build),
    cmocka_unit_test(recast_demo_paths),
    cmocka_unit_test(unreachable_fails_at_once),
    cmocka_unit_test(oncoming_agents_pass),
    cmocka_unit_test(circle_of_50_arrives),
    cmocka_unit_test(dropped_obstacle_is_routed_around),
    cmocka_unit_test(follow_a_moving_target),
    cmocka_unit_test(corners_keep_the_radius),
    cmocka_unit_test(queries),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
