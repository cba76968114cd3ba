/*
** bench_detour.cpp -- the raw DetourCrowd baseline of `adapt bench nav`:
** the same mesh and agent settings as the navigation layer, but agents added
** to the dtCrowd directly and only dtCrowd::update timed.
*/
#include <chrono>
#include <cstring>
#include <vector>

#include "core/adapt_edge.hpp"
#include "nav/adapt_nav_detour.hpp"

extern "C" {
#include "bench.h"
}

extern "C" double bench_detour_raw(const adapt_nav_build_desc *desc, const adapt_vec3 *starts, const adapt_vec3 *goals, int n,
                                   int steps, float dt, adapt_error *err) {
  ADAPT_EDGE_TRY
  adapt_nav *nav = adapt_nav_make_detour(desc, nullptr, err);
  if (!nav) return -1;
  adapt_detour_native d;
  if (!adapt_nav_detour_native(nav, &d)) { adapt_nav_destroy(nav); return -1; }
  adapt_nav_agent_desc a;
  std::memset(&a, 0, sizeof a);
  a.radius = 0.3f; a.height = 1.8f; a.max_speed = 1.4f; a.max_accel = 8.0f; a.quality = 4; /* high */
  dtCrowdAgentParams ap;
  adapt_nav_detour_agent_params(&ap, &a);
  for (int i = 0; i < n; i++) {
    float p[3] = {starts[i].x, starts[i].y, starts[i].z}, g[3] = {goals[i].x, goals[i].y, goals[i].z}, q[3], gq[3];
    dtPolyRef ref = 0;
    d.query->findNearestPoly(p, d.half_extents, d.filter, &ref, q);
    int idx = d.crowd->addAgent(q, &ap);
    d.query->findNearestPoly(g, d.half_extents, d.filter, &ref, gq);
    if (idx >= 0) d.crowd->requestMoveTarget(idx, ref, gq);
  }
  auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; s++) d.crowd->update(dt, nullptr);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  adapt_nav_destroy(nav);
  return secs / steps;
  ADAPT_EDGE_CATCH(err, "bench nav", -1.0)
}
