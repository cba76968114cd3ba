/*
** adapt_nav_detour.cpp -- the Recast/Detour backend of adapt_nav (the thin
** C++ shim; everything C++ stays in this file).
**
** Build: the scene's triangles are rasterized tile by tile into heightfield
** layers (Recast), stored uncompressed in a DetourTileCache, and turned into
** a tiled dtNavMesh; the tile cache later carves dynamic obstacles and
** rebuilds the tiles they touch. Steering is DetourCrowd with the RecastDemo
** avoidance presets (0 low .. 3 high: adaptive divs/rings/depth 5/2/1,
** 5/2/2, 7/2/3, 7/3/3, velocity bias 0.5).
**
** Every extern "C" entry point catches all exceptions (only allocation can
** throw here) and turns them into errors; no exception crosses into C.
*/
#include <DetourCommon.h>
#include <DetourCrowd.h>
#include <DetourNavMesh.h>
#include <DetourNavMeshBuilder.h>
#include <DetourNavMeshQuery.h>
#include <DetourTileCache.h>
#include <DetourTileCacheBuilder.h>
#include <Recast.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <vector>

extern "C" {
#include "nav/adapt_nav_backend.h"
}
#include "core/adapt_edge.hpp"
#include "nav/adapt_nav_detour.hpp"

namespace {

const int MAX_LAYERS = 32;
const int EXPECTED_LAYERS_PER_TILE = 4;
const float HALF_EXTENTS[3] = {2.0f, 4.0f, 2.0f}; /* search box for nearest-poly queries */

/* Tiles are kept uncompressed: memory is cheap at these sizes. */
struct copy_compressor : public dtTileCacheCompressor {
  int maxCompressedSize(const int size) override { return size; }
  dtStatus compress(const unsigned char *in, const int n, unsigned char *out, const int cap, int *written) override {
    if (n > cap) return DT_FAILURE | DT_BUFFER_TOO_SMALL;
    std::memcpy(out, in, (size_t)n);
    *written = n;
    return DT_SUCCESS;
  }
  dtStatus decompress(const unsigned char *in, const int n, unsigned char *out, const int cap, int *written) override {
    if (n > cap) return DT_FAILURE | DT_BUFFER_TOO_SMALL;
    std::memcpy(out, in, (size_t)n);
    *written = n;
    return DT_SUCCESS;
  }
};

/* Every tile built (at first and when obstacles change) gets the links:
** Detour keeps those whose start lies in the tile. */
struct mesh_process : public dtTileCacheMeshProcess {
  std::vector<float> verts, radii;
  std::vector<unsigned short> flags_;
  std::vector<unsigned int> ids;
  std::vector<unsigned char> dirs, areas_;
  void process(dtNavMeshCreateParams *params, unsigned char *areas, unsigned short *flags) override {
    for (int i = 0; i < params->polyCount; i++) {
      if (areas[i] == DT_TILECACHE_WALKABLE_AREA) areas[i] = 0;
      flags[i] = 1;
    }
    params->offMeshConCount = (int)radii.size();
    if (radii.empty()) return;
    params->offMeshConVerts = verts.data();
    params->offMeshConRad = radii.data();
    params->offMeshConFlags = flags_.data();
    params->offMeshConAreas = areas_.data();
    params->offMeshConDir = dirs.data();
    params->offMeshConUserID = ids.data();
  }
};

/* The agents by cell for the contact passes (a hash of the cell: any
** extent), refilled each pass. */
struct agent_grid {
  std::vector<int> head, next;
  float cell = 1;
  void size(int n, float c) {
    size_t b = 64;
    while (b < 2 * (size_t)n) b *= 2;
    head.resize(b);
    next.resize((size_t)n);
    cell = c;
  }
  int cell_of(float v) const { return (int)std::floor(v / cell); }
  int first(int cx, int cz) const { return head[((unsigned)cx * 73856093u ^ (unsigned)cz * 19349663u) & (unsigned)(head.size() - 1)]; }
  void fill(dtCrowd *crowd) {
    std::fill(head.begin(), head.end(), -1);
    for (int i = 0; i < crowd->getAgentCount(); i++) {
      const dtCrowdAgent *a = crowd->getAgent(i);
      if (!a->active) continue;
      int &h = head[((unsigned)cell_of(a->npos[0]) * 73856093u ^ (unsigned)cell_of(a->npos[2]) * 19349663u) & (unsigned)(head.size() - 1)];
      next[(size_t)i] = h;
      h = i;
    }
  }
};

struct detour {
  copy_compressor comp;
  mesh_process proc;
  dtTileCacheAlloc alloc;
  dtTileCache *cache = nullptr;
  dtNavMesh *mesh = nullptr;
  dtNavMeshQuery *query = nullptr;
  dtCrowd *crowd = nullptr;
  dtQueryFilter filter;
  std::vector<int> agent_idx;          /* slot -> crowd index, -1 */
  std::vector<dtObstacleRef> obstacles; /* id -> ref, 0 free */
  float agent_radius = 0.3f;
  bool costly = false;                  /* some area costs other than 1: see vt_set_area_cost */
  agent_grid grid;                      /* separate()'s and hold_back()'s, kept between steps */
  std::vector<float> sep_pos;
  std::vector<unsigned char> sep_moved;
  std::vector<float> before;            /* positions before the crowd's update (hold_back) */
  std::vector<unsigned char> had;       /* ... of agents active then */
  std::vector<unsigned char> holds;     /* how often hold_back took each back this step */
  ~detour() {
    dtFreeCrowd(crowd);
    dtFreeNavMeshQuery(query);
    dtFreeNavMesh(mesh);
    dtFreeTileCache(cache);
  }
};

inline void set3(float *d, adapt_vec3 v) { d[0] = v.x; d[1] = v.y; d[2] = v.z; }
inline adapt_vec3 get3(const float *s) { return adapt_v3(s[0], s[1], s[2]); }

/*
** Erodes the walkable area by radius cells, measured as straight lines.
** Recast's own erosion measures with a 2-3 chamfer, which at 45 degrees
** reads 6 % long, so it left cells 2-3 cm nearer a box's corner than the
** agent's radius (and agents pressed against corners touched them). Same
** boundary as Recast (a span whose four neighbours are not all connected
** walkable spans; unwalkable spans), then every span takes the nearest
** boundary span its neighbours know of (vector propagation over the span
** graph, forward and backward sweeps until nothing changes), and a span
** nearer than radius cells to it is made unwalkable.
*/
bool erode_exact(int radius, rcCompactHeightfield &chf) {
  const int w = chf.width, h = chf.height, n = chf.spanCount;
  std::vector<int> sx((size_t)n), sz((size_t)n), cx((size_t)n), cz((size_t)n);
  std::vector<int> d2((size_t)n);
  const int far = 0x3fffffff;
  for (int z = 0; z < h; z++)
    for (int x = 0; x < w; x++) {
      const rcCompactCell &c = chf.cells[x + z * w];
      for (int i = (int)c.index, ni = (int)(c.index + c.count); i < ni; i++) {
        cx[(size_t)i] = x; cz[(size_t)i] = z;
        bool edge = chf.areas[i] == RC_NULL_AREA;
        for (int dir = 0; dir < 4 && !edge; dir++) {
          const rcCompactSpan &sp = chf.spans[i];
          if (rcGetCon(sp, dir) == RC_NOT_CONNECTED) { edge = true; break; }
          int ax = x + rcGetDirOffsetX(dir), az = z + rcGetDirOffsetY(dir);
          int ai = (int)chf.cells[ax + az * w].index + rcGetCon(sp, dir);
          if (chf.areas[ai] == RC_NULL_AREA) edge = true;
        }
        d2[(size_t)i] = edge ? 0 : far;
        sx[(size_t)i] = edge ? x : 0; sz[(size_t)i] = edge ? z : 0;
      }
    }
  /* relax: a span looks at its neighbours' nearest sites, straight and
     diagonal (through a straight neighbour, as Recast steps) */
  auto relax = [&](int i) {
    const rcCompactSpan &sp = chf.spans[i];
    bool changed = false;
    for (int dir = 0; dir < 4; dir++) {
      if (rcGetCon(sp, dir) == RC_NOT_CONNECTED) continue;
      int ax = cx[(size_t)i] + rcGetDirOffsetX(dir), az = cz[(size_t)i] + rcGetDirOffsetY(dir);
      int ai = (int)chf.cells[ax + az * w].index + rcGetCon(sp, dir);
      int cand[2] = {ai, -1};
      const rcCompactSpan &as = chf.spans[ai];
      int d1 = (dir + 1) & 3;
      if (rcGetCon(as, d1) != RC_NOT_CONNECTED) {
        int bx = ax + rcGetDirOffsetX(d1), bz = az + rcGetDirOffsetY(d1);
        cand[1] = (int)chf.cells[bx + bz * w].index + rcGetCon(as, d1);
      }
      for (int k = 0; k < 2; k++) {
        int j = cand[k];
        if (j < 0 || d2[(size_t)j] == far) continue;
        int dx = cx[(size_t)i] - sx[(size_t)j], dz = cz[(size_t)i] - sz[(size_t)j], dd = dx * dx + dz * dz;
        if (dd < d2[(size_t)i]) { d2[(size_t)i] = dd; sx[(size_t)i] = sx[(size_t)j]; sz[(size_t)i] = sz[(size_t)j]; changed = true; }
      }
    }
    return changed;
  };
  const int limit = radius * radius;
  for (int pass = 0; pass < 4 * radius + 8; pass++) {
    bool changed = false;
    if (pass % 2 == 0) { for (int i = 0; i < n; i++) if (d2[(size_t)i] > 0) changed |= relax(i); }
    else { for (int i = n - 1; i >= 0; i--) if (d2[(size_t)i] > 0) changed |= relax(i); }
    if (!changed && pass > 0) break;
  }
  for (int i = 0; i < n; i++)
    if (d2[(size_t)i] < limit) chf.areas[i] = RC_NULL_AREA;
  return true;
}

/* Rasterizes one tile into layers and adds them to the cache. */
bool build_tile(detour &d, const rcConfig &cfg, const adapt_nav_build_desc &b, const std::vector<unsigned char> &areas, int tx,
                int ty, int *layers, adapt_error *err) {
  rcContext ctx(false);
  rcConfig t = cfg;
  const float tcs = cfg.tileSize * cfg.cs;
  t.bmin[0] = cfg.bmin[0] + tx * tcs - cfg.borderSize * cfg.cs;
  t.bmin[2] = cfg.bmin[2] + ty * tcs - cfg.borderSize * cfg.cs;
  t.bmax[0] = cfg.bmin[0] + (tx + 1) * tcs + cfg.borderSize * cfg.cs;
  t.bmax[2] = cfg.bmin[2] + (ty + 1) * tcs + cfg.borderSize * cfg.cs;
  bool ok = false;
  rcHeightfield *solid = rcAllocHeightfield();
  rcCompactHeightfield *chf = nullptr;
  rcHeightfieldLayerSet *lset = nullptr;
  if (!solid || !rcCreateHeightfield(&ctx, *solid, t.width, t.height, t.bmin, t.bmax, t.cs, t.ch)) goto done;
  if (!rcRasterizeTriangles(&ctx, b.vertices, b.vertex_count, b.triangles, areas.data(), b.triangle_count, *solid, t.walkableClimb))
    goto done;
  rcFilterLowHangingWalkableObstacles(&ctx, t.walkableClimb, *solid);
  rcFilterLedgeSpans(&ctx, t.walkableHeight, t.walkableClimb, *solid);
  rcFilterWalkableLowHeightSpans(&ctx, t.walkableHeight, *solid);
  chf = rcAllocCompactHeightfield();
  if (!chf || !rcBuildCompactHeightfield(&ctx, t.walkableHeight, t.walkableClimb, *solid, *chf)) goto done;
  if (!erode_exact(t.walkableRadius, *chf)) goto done;
  for (int k = 0; k < b.area_count; k++) { /* marked areas: their kind on the walkable spans inside */
    float bmin[3], bmax[3];
    set3(bmin, b.areas[k].min);
    set3(bmax, b.areas[k].max);
    rcMarkBoxArea(&ctx, bmin, bmax, (unsigned char)b.areas[k].kind, *chf);
  }
  lset = rcAllocHeightfieldLayerSet();
  if (!lset || !rcBuildHeightfieldLayers(&ctx, *chf, t.borderSize, t.walkableHeight, *lset)) goto done;
  for (int i = 0; i < rcMin(lset->nlayers, MAX_LAYERS); i++) {
    const rcHeightfieldLayer *layer = &lset->layers[i];
    dtTileCacheLayerHeader h;
    std::memset(&h, 0, sizeof h);
    h.magic = DT_TILECACHE_MAGIC;
    h.version = DT_TILECACHE_VERSION;
    h.tx = tx; h.ty = ty; h.tlayer = i;
    dtVcopy(h.bmin, layer->bmin);
    dtVcopy(h.bmax, layer->bmax);
    h.width = (unsigned char)layer->width; h.height = (unsigned char)layer->height;
    h.minx = (unsigned char)layer->minx; h.maxx = (unsigned char)layer->maxx;
    h.miny = (unsigned char)layer->miny; h.maxy = (unsigned char)layer->maxy;
    h.hmin = (unsigned short)layer->hmin; h.hmax = (unsigned short)layer->hmax;
    unsigned char *data = nullptr;
    int size = 0;
    if (dtStatusFailed(dtBuildTileCacheLayer(&d.comp, &h, layer->heights, layer->areas, layer->cons, &data, &size))) goto done;
    if (dtStatusFailed(d.cache->addTile(data, size, DT_COMPRESSEDTILE_FREE_DATA, 0))) { dtFree(data); goto done; }
    (*layers)++;
  }
  ok = true;
done:
  rcFreeHeightfieldLayerSet(lset);
  rcFreeCompactHeightfield(chf);
  rcFreeHeightField(solid);
  if (!ok) adapt_error_set(err, ADAPT_ERR_INVALID, "navmesh: building tile %d,%d failed (out of memory or bad input)", tx, ty);
  return ok;
}

/* ---- the vtable ---------------------------------------------------------- */

void vt_destroy(void *self) {
  ADAPT_EDGE_TRY
  delete static_cast<detour *>(self);
  ADAPT_EDGE_CATCH_VOID(nullptr, "navigation")
}

void agent_params(dtCrowdAgentParams &ap, const adapt_nav_agent_desc *a) {
  std::memset(&ap, 0, sizeof ap);
  ap.radius = a->radius;
  ap.height = a->height;
  ap.maxAcceleration = a->max_accel;
  ap.maxSpeed = a->max_speed;
  ap.collisionQueryRange = a->radius * 12.0f;
  ap.pathOptimizationRange = a->radius * 30.0f;
  ap.updateFlags = DT_CROWD_ANTICIPATE_TURNS | DT_CROWD_OPTIMIZE_VIS | DT_CROWD_OPTIMIZE_TOPO | DT_CROWD_OBSTACLE_AVOIDANCE | DT_CROWD_SEPARATION;
  ap.obstacleAvoidanceType = (unsigned char)(a->quality >= 1 && a->quality <= 4 ? a->quality - 1 : 3); /* the presets, low..high */
  ap.queryFilterType = (unsigned char)(a->filter >= 0 && a->filter < DT_CROWD_MAX_QUERY_FILTER_TYPE ? a->filter : 0);
  ap.separationWeight = a->separation_set ? a->separation : 0.5f;
}

/* An agent no wider than twice the radius the navmesh was eroded by. */
bool radius_fits(const detour &d, const adapt_nav_agent_desc *a, adapt_error *err) {
  if (a->radius <= d.agent_radius * 2.0f + 1e-3f) return true;
  adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: agent radius %.2f m is larger than the navmesh allows (%.2f m)", (double)a->radius, (double)(d.agent_radius * 2));
  return false;
}

bool vt_add_agent(void *self, int slot, const adapt_nav_agent_desc *a, adapt_error *err) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  if (!radius_fits(d, a, err)) return false;
  float pos[3], nearest[3];
  set3(pos, a->position);
  dtPolyRef ref = 0;
  d.query->findNearestPoly(pos, HALF_EXTENTS, &d.filter, &ref, nearest);
  if (!ref) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "navigation: (%.2f, %.2f, %.2f) is not near the walkable area", (double)pos[0], (double)pos[1], (double)pos[2]);
    return false;
  }
  dtCrowdAgentParams ap;
  agent_params(ap, a);
  if (d.costly) ap.updateFlags &= (unsigned char)~DT_CROWD_OPTIMIZE_VIS;
  int idx = d.crowd->addAgent(nearest, &ap);
  if (idx < 0) { adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: the crowd is full"); return false; }
  if ((int)d.agent_idx.size() <= slot) d.agent_idx.resize((size_t)slot + 1, -1);
  d.agent_idx[(size_t)slot] = idx;
  return true;
  ADAPT_EDGE_CATCH(err, "navigation", false)
}

bool vt_set_params(void *self, int slot, const adapt_nav_agent_desc *a, adapt_error *err) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  if (!radius_fits(d, a, err)) return false;
  dtCrowdAgentParams ap;
  agent_params(ap, a);
  if (d.costly) ap.updateFlags &= (unsigned char)~DT_CROWD_OPTIMIZE_VIS;
  d.crowd->updateAgentParameters(d.agent_idx[(size_t)slot], &ap);
  return true;
  ADAPT_EDGE_CATCH(err, "navigation", false)
}

/* Cost table `filter` is the crowd's query filter of that index; table 0
** is also the one paths, nearest points and random points are asked with. */
/* DetourCrowd shortens a corridor by raycasts (DT_CROWD_OPTIMIZE_VIS), and
** a raycast weighs no costs: it cut straight through a costly area the path
** had gone round. Once any area costs other than 1, corridors are only
** shortened by the cost-aware topology pass. */
bool vt_set_area_cost(void *self, int filter, int kind, float cost, adapt_error *err) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  if (filter >= DT_CROWD_MAX_QUERY_FILTER_TYPE) { adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: cost table %d is past DetourCrowd's %d", filter, DT_CROWD_MAX_QUERY_FILTER_TYPE); return false; }
  d.crowd->getEditableFilter(filter)->setAreaCost(kind, cost);
  if (filter == 0) d.filter.setAreaCost(kind, cost);
  if (cost != 1.0f && !d.costly) {
    d.costly = true;
    for (int i = 0; i < d.crowd->getAgentCount(); i++) {
      dtCrowdAgent *a = d.crowd->getEditableAgent(i);
      if (a->active) a->params.updateFlags &= (unsigned char)~DT_CROWD_OPTIMIZE_VIS;
    }
  }
  return true;
  ADAPT_EDGE_CATCH(err, "navigation", false)
}

/* An agent crossing an off-mesh connection: which link (the one whose end
** it started from, nearest its position as it set off), and which way. */
int vt_link_of(const void *self, int slot, bool *reversed) {
  ADAPT_EDGE_TRY
  const detour &d = *static_cast<const detour *>(self);
  if ((size_t)slot >= d.agent_idx.size() || d.agent_idx[(size_t)slot] < 0 || d.proc.radii.empty()) return -1;
  const dtCrowdAgent *a = const_cast<dtCrowd *>(d.crowd)->getAgent(d.agent_idx[(size_t)slot]);
  if (!a->active || a->state != DT_CROWDAGENT_STATE_OFFMESH) return -1;
  /* the crowd does not say which connection: the link nearest the agent
  ** (as a segment); the way it goes, from the end it is nearer (asked as it
  ** sets off, the agent is at its start) */
  int best = -1;
  float best_d = 1e30f;
  for (size_t k = 0; k < d.proc.radii.size(); k++) {
    const float *p = &d.proc.verts[k * 6], *q = p + 3;
    float ux = q[0] - p[0], uz = q[2] - p[2], len2 = ux * ux + uz * uz;
    float t = len2 > 1e-6f ? ((a->npos[0] - p[0]) * ux + (a->npos[2] - p[2]) * uz) / len2 : 0;
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    float sx = p[0] + t * ux - a->npos[0], sz = p[2] + t * uz - a->npos[2], dd = sx * sx + sz * sz;
    if (dd < best_d) { best_d = dd; best = (int)k; if (reversed) *reversed = d.proc.dirs[k] && t > 0.5f; }
  }
  return best;
  ADAPT_EDGE_CATCH(nullptr, "navigation", -1)
}

void vt_remove_agent(void *self, int slot) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  d.crowd->removeAgent(d.agent_idx[(size_t)slot]);
  d.agent_idx[(size_t)slot] = -1;
  ADAPT_EDGE_CATCH_VOID(nullptr, "navigation")
}

/* Nearest poly and point to p; false when none within the search box. */
bool nearest_poly(detour &d, const float *p, dtPolyRef *ref, float *out) {
  *ref = 0;
  d.query->findNearestPoly(p, HALF_EXTENTS, &d.filter, ref, out);
  return *ref != 0;
}

/* A complete path from a to b? (partial paths are failures) */
bool complete_path(detour &d, dtPolyRef a, const float *pa, dtPolyRef b, const float *pb, std::vector<dtPolyRef> &path) {
  path.resize(4096);
  int n = 0;
  dtStatus st = d.query->findPath(a, b, pa, pb, &d.filter, path.data(), &n, (int)path.size());
  path.resize((size_t)n);
  return dtStatusSucceed(st) && !(st & DT_PARTIAL_RESULT) && n > 0 && path[(size_t)n - 1] == b;
}

bool vt_set_goal(void *self, int slot, adapt_vec3 goal, bool snap, adapt_vec3 *used, adapt_error *err) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  int idx = d.agent_idx[(size_t)slot];
  const dtCrowdAgent *ag = d.crowd->getAgent(idx);
  float g[3], gn[3];
  set3(g, goal);
  dtPolyRef gref;
  if (!nearest_poly(d, g, &gref, gn)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: the goal (%.2f, %.2f, %.2f) is not near the walkable area", (double)g[0], (double)g[1], (double)g[2]);
    return false;
  }
  float dx = gn[0] - g[0], dz = gn[2] - g[2];
  if (!snap && std::sqrt(dx * dx + dz * dz) > 0.1f) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: the goal is off the walkable area (nearest walkable point %.2f m away)", (double)std::sqrt(dx * dx + dz * dz));
    return false;
  }
  std::vector<dtPolyRef> path;
  if (!complete_path(d, ag->corridor.getFirstPoly(), ag->npos, gref, gn, path)) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "navigation: no path to (%.2f, %.2f, %.2f)", (double)gn[0], (double)gn[1], (double)gn[2]);
    return false;
  }
  if (!d.crowd->requestMoveTarget(idx, gref, gn)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: the crowd refused the move request");
    return false;
  }
  *used = get3(gn);
  return true;
  ADAPT_EDGE_CATCH(err, "navigation", false)
}

void vt_stop(void *self, int slot) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  d.crowd->resetMoveTarget(d.agent_idx[(size_t)slot]);
  ADAPT_EDGE_CATCH_VOID(nullptr, "navigation")
}

void vt_set_speed(void *self, int slot, float speed) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  int idx = d.agent_idx[(size_t)slot];
  dtCrowdAgentParams ap = d.crowd->getAgent(idx)->params;
  ap.maxSpeed = speed;
  d.crowd->updateAgentParameters(idx, &ap);
  ADAPT_EDGE_CATCH_VOID(nullptr, "navigation")
}

void vt_teleport(void *self, int slot, adapt_vec3 p) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  int idx = d.agent_idx[(size_t)slot];
  dtCrowdAgentParams ap = d.crowd->getAgent(idx)->params;
  float pos[3], near[3];
  set3(pos, p);
  dtPolyRef ref;
  if (!nearest_poly(d, pos, &ref, near)) return;
  d.crowd->removeAgent(idx);
  d.agent_idx[(size_t)slot] = d.crowd->addAgent(near, &ap);
  ADAPT_EDGE_CATCH_VOID(nullptr, "navigation")
}

/*
** DetourCrowd resolves collisions softly and sees at most 6 neighbours, so
** dense crowds (an antipodal circle meeting in its centre, a crowd at a
** door) end up with agents inside each other. After its update, passes push
** overlapping pairs apart to their radii plus a 5 mm skin, one pair at a time
** (each push seen by the next), then move each agent there along the navmesh
** through its path corridor, as the crowd itself does (walls clamp it), until
** no overlap deeper than 3 mm is left or SEPARATE_PASSES ran (false: some
** overlap may be left, for hold_back). Of two walkers
** the one farther from its goal gives most of the way (85 %): those pressing
** on from behind queue instead of squeezing the agents ahead of them into
** each other (a crowd converging on one exit packed itself 0.5-1 m deep
** when both gave half); a standing agent (off the mesh) is not pushed.
*/
/* The widest active agent's radius (0: none). */
float widest(dtCrowd *crowd) {
  float r = 0;
  for (int i = 0; i < crowd->getAgentCount(); i++) {
    const dtCrowdAgent *a = crowd->getAgent(i);
    if (a->active && a->params.radius > r) r = a->params.radius;
  }
  return r;
}

/* How far an agent still has to go (0 without a goal: it is where it wants). */
float to_go(const dtCrowdAgent *a) {
  if (a->targetState == DT_CROWDAGENT_TARGET_NONE || a->targetState == DT_CROWDAGENT_TARGET_FAILED) return 0;
  float dx = a->targetPos[0] - a->npos[0], dz = a->targetPos[2] - a->npos[2];
  return std::sqrt(dx * dx + dz * dz);
}

#define SEPARATE_PASSES 64 /* 24 left 1-3 cm in a door jam 1,700 steps out of 12,000 */
bool separate(detour &d) {
  /* a hash grid of the agents, refilled each pass (agents moved by the pass
     before; the crowd's own grid is from before its update and returns at
     most what the caller's buffer holds, which in a packed crowd left out
     agents standing on top of each other) */
  const int n = d.crowd->getAgentCount();
  const float skin = 0.005f, rmax = widest(d.crowd);
  if (rmax <= 0) return true;
  agent_grid &grid = d.grid;
  grid.size(n, 2 * rmax + skin);
  std::vector<float> &pos = d.sep_pos;
  std::vector<unsigned char> &moved = d.sep_moved;
  pos.resize((size_t)n * 3);
  moved.assign((size_t)n, 0);
  for (int iter = 0; iter < SEPARATE_PASSES; iter++) {
    grid.fill(d.crowd);
    /* pairs are pushed apart one at a time (each push seen by the next),
       in free space; then every agent moved goes there along the navmesh
       (its corridor clamps it at walls), and the next pass sees that */
    float deepest = 0, pushed = 0; /* the deepest overlap met, the longest push made */
    for (int i = 0; i < n; i++) {
      dtCrowdAgent *a = d.crowd->getEditableAgent(i);
      if (!a->active) continue;
      dtVcopy(&pos[(size_t)i * 3], a->npos);
      moved[(size_t)i] = 0;
    }
    for (int i = 0; i < n; i++) {
      const dtCrowdAgent *a = d.crowd->getAgent(i);
      if (!a->active) continue;
      bool awalk = a->state == DT_CROWDAGENT_STATE_WALKING;
      float ago = to_go(a), *pa = &pos[(size_t)i * 3];
      int cx = grid.cell_of(a->npos[0]), cz = grid.cell_of(a->npos[2]);
      for (int gz = cz - 1; gz <= cz + 1; gz++)
        for (int gx = cx - 1; gx <= cx + 1; gx++)
          for (int j = grid.first(gx, gz); j >= 0; j = grid.next[(size_t)j]) {
            if (j <= i) continue; /* each pair once */
            const dtCrowdAgent *b = d.crowd->getAgent(j);
            bool bwalk = b->state == DT_CROWDAGENT_STATE_WALKING;
            if (!awalk && !bwalk) continue;
            float *pb = &pos[(size_t)j * 3];
            float dx = pa[0] - pb[0], dz = pa[2] - pb[2];
            float r = a->params.radius + b->params.radius + skin, d2 = dx * dx + dz * dz;
            if (d2 >= r * r) continue;
            float dist = std::sqrt(d2);
            if (r - skin - dist > deepest) deepest = r - skin - dist;
            if (dist < 1e-4f) { /* exactly on top: split along a direction fixed by the indices */
              float ang = (float)i * 2.399963f;
              dx = std::cos(ang); dz = std::sin(ang); dist = 0;
            } else { dx /= dist; dz /= dist; }
            /* a's part of the way: the one farther behind gives most */
            float give = !bwalk ? 1.0f : !awalk ? 0.0f : 0.5f;
            if (awalk && bwalk) {
              float bgo = to_go(b);
              give = ago > bgo + 0.25f ? 0.85f : bgo > ago + 0.25f ? 0.15f : 0.5f;
            }
            float o = r - dist;
            pushed = std::max(pushed, std::max(give, 1 - give) * o);
            pa[0] += dx * give * o; pa[2] += dz * give * o;
            pb[0] -= dx * (1 - give) * o; pb[2] -= dz * (1 - give) * o;
            if (give > 0) moved[(size_t)i] = 1;
            if (give < 1) moved[(size_t)j] = 1;
          }
    }
    bool clamped = false; /* a wall stopped someone short of where the pass put it */
    for (int i = 0; i < n; i++) {
      if (!moved[(size_t)i]) continue;
      dtCrowdAgent *a = d.crowd->getEditableAgent(i);
      const float *want = &pos[(size_t)i * 3];
      a->corridor.movePosition(want, d.query, &d.filter);
      dtVcopy(a->npos, a->corridor.getPos());
      float ex = a->npos[0] - want[0], ez = a->npos[2] - want[2];
      clamped = clamped || ex * ex + ez * ez > 1e-6f;
    }
    /* done when no overlap was deeper than 3 mm and nobody was pushed far
       enough to make a new one (pushes reach the skin: with a 2 cm skin, a
       2 cm push with no overlap deeper than 3 mm left pairs met earlier in
       the pass 1-2 cm in; and a skin two bodies cannot have -- side by side
       in a corridor just two wide -- kept every pass pushing, and the two
       shuffled there for 1000 s) */
    if (deepest <= 0.003f && pushed <= skin + 0.003f) return !clamped;
  }
  return false;
}

/* Where every agent stood before this step's update. */
void remember_positions(detour &d) {
  const int n = d.crowd->getAgentCount();
  d.before.resize((size_t)n * 3);
  d.had.assign((size_t)n, 0);
  for (int i = 0; i < n; i++) {
    const dtCrowdAgent *a = d.crowd->getAgent(i);
    if (!a->active) continue;
    dtVcopy(&d.before[(size_t)i * 3], a->npos);
    d.had[(size_t)i] = 1;
  }
}

/*
** What the contact pass could not resolve (a crowd pressed into a corner
** with no room left: 500 of 12,000 steps of a door evacuation ended with
** pairs up to 12 cm deep) is not allowed to happen: an agent still more
** than 4 mm inside another is taken back -- the first time only the part of
** its move that went into the other (it may slide along it), then all of
** it, and it stops -- and so on for whoever that leaves in an overlap (32
** rounds at most; 6 ran out in a 1000-agent squeeze). The step before was
** resolved, so holding everyone back would be too.
*/
void hold_back(detour &d) {
  const int n = d.crowd->getAgentCount();
  agent_grid &grid = d.grid; /* sized by separate() this step */
  if ((int)grid.next.size() < n) return;
  d.holds.assign((size_t)n, 0);
  for (int round = 0; round < 32; round++) {
    grid.fill(d.crowd);
    int held = 0;
    for (int i = 0; i < n; i++) {
      dtCrowdAgent *a = d.crowd->getEditableAgent(i);
      if (!a->active || !d.had[(size_t)i] || a->state != DT_CROWDAGENT_STATE_WALKING) continue;
      const float *was = &d.before[(size_t)i * 3];
      float mx = a->npos[0] - was[0], mz = a->npos[2] - was[2];
      if (mx * mx + mz * mz < 1e-8f) continue; /* did not move: nothing to take back */
      bool deep = false;
      float nx = 0, nz = 0; /* from the one it is inside, toward it */
      int cx = grid.cell_of(a->npos[0]), cz = grid.cell_of(a->npos[2]);
      for (int gz = cz - 1; gz <= cz + 1 && !deep; gz++)
        for (int gx = cx - 1; gx <= cx + 1 && !deep; gx++)
          for (int j = grid.first(gx, gz); j >= 0 && !deep; j = grid.next[(size_t)j]) {
            if (j == i) continue;
            const dtCrowdAgent *b = d.crowd->getAgent(j);
            float dx = a->npos[0] - b->npos[0], dz = a->npos[2] - b->npos[2], r = a->params.radius + b->params.radius - 0.004f;
            deep = r > 0 && dx * dx + dz * dz < r * r;
            if (deep) { float l = std::sqrt(dx * dx + dz * dz); nx = l > 1e-6f ? dx / l : 0; nz = l > 1e-6f ? dz / l : 0; }
          }
      if (!deep) continue;
      /* first time: keep the part of its move along the other (two walking
         side by side in a corridor, touching, would else freeze for good);
         again: all of it */
      float target[3] = {was[0], a->npos[1], was[2]};
      if (d.holds[(size_t)i]++ == 0) {
        float into = mx * nx + mz * nz;
        if (into < 0) { mx -= into * nx; mz -= into * nz; }
        target[0] += mx; target[2] += mz;
      } else target[1] = was[1];
      a->corridor.movePosition(target, d.query, &d.filter);
      dtVcopy(a->npos, a->corridor.getPos());
      if (d.holds[(size_t)i] > 1) dtVset(a->vel, 0, 0, 0);
      held++;
    }
    if (!held) break;
  }
}

/*
** DetourCrowd's separation pushes an agent away from every neighbour within
** its collision query range (12 radii), at up to separationWeight m/s, while
** the crowd slows the agent down as it nears its goal: near anyone standing
** at or beside the goal (a followed character, agents already arrived) the
** push wins and the agent stops 2-4 m short for good. People close in on
** where they are going: separation is switched off within that range of an
** agent's goal (avoidance still steers, and separate() below still resolves
** contact), and back on farther out.
*/
void arrival_separation(detour &d) {
  const int n = d.crowd->getAgentCount();
  for (int i = 0; i < n; i++) {
    dtCrowdAgent *a = d.crowd->getEditableAgent(i);
    if (!a->active || a->targetState != DT_CROWDAGENT_TARGET_VALID) continue;
    float dx = a->targetPos[0] - a->npos[0], dz = a->targetPos[2] - a->npos[2];
    bool near_goal = dx * dx + dz * dz < a->params.collisionQueryRange * a->params.collisionQueryRange;
    if (near_goal) a->params.updateFlags &= (unsigned char)~DT_CROWD_SEPARATION;
    else a->params.updateFlags |= DT_CROWD_SEPARATION;
  }
}

void vt_step(void *self, float dt) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  d.cache->update(dt, d.mesh);
  arrival_separation(d);
  remember_positions(d);
  d.crowd->update(dt, nullptr);
  if (!separate(d)) hold_back(d); /* (resolved: nothing to hold back) */
  ADAPT_EDGE_CATCH_VOID(nullptr, "navigation")
}

adapt_vec3 vt_position(const void *self, int slot) {
  ADAPT_EDGE_TRY
  const detour &d = *static_cast<const detour *>(self);
  return get3(d.crowd->getAgent(d.agent_idx[(size_t)slot])->npos);
  ADAPT_EDGE_CATCH(nullptr, "navigation", adapt_v3(0, 0, 0))
}

adapt_vec3 vt_velocity(const void *self, int slot) {
  ADAPT_EDGE_TRY
  const detour &d = *static_cast<const detour *>(self);
  return get3(d.crowd->getAgent(d.agent_idx[(size_t)slot])->vel);
  ADAPT_EDGE_CATCH(nullptr, "navigation", adapt_v3(0, 0, 0))
}

bool vt_find_path(void *self, adapt_vec3 from, adapt_vec3 to, adapt_vec3 *pts, int cap, int *count, adapt_error *err) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  float a[3], b[3], an[3], bn[3];
  set3(a, from);
  set3(b, to);
  dtPolyRef ar, br;
  if (!nearest_poly(d, a, &ar, an) || !nearest_poly(d, b, &br, bn)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: an end of the path is not near the walkable area");
    return false;
  }
  std::vector<dtPolyRef> path;
  if (!complete_path(d, ar, an, br, bn, path)) {
    adapt_error_set(err, ADAPT_ERR_NOT_FOUND, "navigation: no path from (%.2f, %.2f, %.2f) to (%.2f, %.2f, %.2f)", (double)a[0], (double)a[1], (double)a[2], (double)b[0], (double)b[1], (double)b[2]);
    return false;
  }
  /* one spare slot: Detour reports "too small" when the path exactly fills the buffer */
  std::vector<float> straight((size_t)cap * 3 + 6);
  int n = 0;
  dtStatus st = d.query->findStraightPath(an, bn, path.data(), (int)path.size(), straight.data(), nullptr, nullptr, &n, cap + 1);
  for (int i = 0; i < n && i < cap; i++) pts[i] = get3(&straight[(size_t)i * 3]);
  *count = n < cap ? n : cap;
  if (n > cap || (st & DT_BUFFER_TOO_SMALL)) {
    adapt_error_set(err, ADAPT_ERR_BUFFER, "navigation: the path has more than %d corners", cap);
    return false;
  }
  return dtStatusSucceed(st);
  ADAPT_EDGE_CATCH(err, "navigation", false)
}

bool vt_nearest(void *self, adapt_vec3 p, adapt_vec3 *out) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  float a[3], n[3];
  set3(a, p);
  dtPolyRef r;
  if (!nearest_poly(d, a, &r, n)) return false;
  *out = get3(n);
  return true;
  ADAPT_EDGE_CATCH(nullptr, "navigation", false)
}

/* Detour's random queries take a bare float(*)(): the caller's generator is
** passed through this thread-local for the duration of one call. */
thread_local double (*tl_u01)(void *) = nullptr;
thread_local void *tl_rng = nullptr;
float tl_frand() { return (float)tl_u01(tl_rng); }

bool vt_random_point(void *self, adapt_vec3 center, float radius, double (*u01)(void *), void *rng, adapt_vec3 *out) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  float c[3], cn[3], pt[3];
  set3(c, center);
  dtPolyRef cref, ref = 0;
  if (!nearest_poly(d, c, &cref, cn)) return false;
  /* Detour picks a polygon within the circle and a point on it, which can
     lie outside the circle on large polygons: draw again until inside */
  tl_u01 = u01;
  tl_rng = rng;
  for (int tries = 0; tries < 32; tries++) {
    dtStatus st = d.query->findRandomPointAroundCircle(cref, cn, radius, &d.filter, tl_frand, &ref, pt);
    if (dtStatusFailed(st) || !ref) break;
    float dx = pt[0] - cn[0], dz = pt[2] - cn[2];
    if (dx * dx + dz * dz <= radius * radius) { tl_u01 = nullptr; *out = get3(pt); return true; }
  }
  tl_u01 = nullptr;
  return false;
  ADAPT_EDGE_CATCH(nullptr, "navigation", false)
}

int store_obstacle(detour &d, dtObstacleRef ref) {
  for (size_t i = 0; i < d.obstacles.size(); i++)
    if (!d.obstacles[i]) { d.obstacles[i] = ref; return (int)i; }
  d.obstacles.push_back(ref);
  return (int)d.obstacles.size() - 1;
}

int vt_add_box(void *self, adapt_vec3 c, adapt_vec3 half, float yaw, adapt_error *err) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  float cc[3], hh[3];
  set3(cc, c);
  set3(hh, half);
  /* the tile cache carves what it is given and erodes nothing afterwards:
     grown by the agents' radius, or they walk along it with their centres
     (a box's rounded corners become square: a little room lost there) */
  hh[0] += d.agent_radius;
  hh[2] += d.agent_radius;
  dtObstacleRef ref = 0;
  dtStatus st = d.cache->addBoxObstacle(cc, hh, yaw, &ref);
  if (dtStatusFailed(st)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: cannot add the obstacle (%s)", (st & DT_BUFFER_TOO_SMALL) ? "too many pending changes: step first" : "the obstacle table is full");
    return -1;
  }
  return store_obstacle(d, ref);
  ADAPT_EDGE_CATCH(err, "navigation", -1)
}

int vt_add_cylinder(void *self, adapt_vec3 base, float radius, float height, adapt_error *err) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  float p[3];
  set3(p, base);
  dtObstacleRef ref = 0;
  dtStatus st = d.cache->addObstacle(p, radius + d.agent_radius, height, &ref); /* grown, as boxes are */
  if (dtStatusFailed(st)) { adapt_error_set(err, ADAPT_ERR_INVALID, "navigation: cannot add the obstacle"); return -1; }
  return store_obstacle(d, ref);
  ADAPT_EDGE_CATCH(err, "navigation", -1)
}

bool vt_remove_obstacle(void *self, int id) {
  ADAPT_EDGE_TRY
  detour &d = *static_cast<detour *>(self);
  if (id < 0 || id >= (int)d.obstacles.size() || !d.obstacles[(size_t)id]) return false;
  bool ok = dtStatusSucceed(d.cache->removeObstacle(d.obstacles[(size_t)id]));
  if (ok) d.obstacles[(size_t)id] = 0;
  return ok;
  ADAPT_EDGE_CATCH(nullptr, "navigation", false)
}

void vt_debug_draw(const void *self, void (*line)(void *, adapt_vec3, adapt_vec3, adapt_vec3), void *ud) {
  ADAPT_EDGE_TRY
  const detour &d = *static_cast<const detour *>(self);
  const dtNavMesh *m = d.mesh;
  for (int t = 0; t < m->getMaxTiles(); t++) {
    const dtMeshTile *tile = m->getTile(t);
    if (!tile || !tile->header) continue;
    for (int p = 0; p < tile->header->polyCount; p++) {
      const dtPoly &poly = tile->polys[p];
      for (int k = 0; k < poly.vertCount; k++) {
        const float *a = &tile->verts[poly.verts[k] * 3], *b = &tile->verts[poly.verts[(k + 1) % poly.vertCount] * 3];
        bool border = poly.neis[k] == 0;
        adapt_vec3 pa = get3(a), pb = get3(b);
        pa.y += 0.03f;
        pb.y += 0.03f;
        line(ud, pa, pb, border ? adapt_v3(0.05f, 0.35f, 0.55f) : adapt_v3(0.35f, 0.6f, 0.75f));
      }
    }
  }
  ADAPT_EDGE_CATCH_VOID(nullptr, "navigation")
}

const adapt_nav_backend_vt detour_vt = {
  "detour", vt_destroy, vt_add_agent, vt_remove_agent, vt_set_goal, vt_stop, vt_set_speed, vt_teleport, vt_step,
  vt_position, vt_velocity, vt_find_path, vt_nearest, vt_random_point, vt_add_box, vt_add_cylinder, vt_remove_obstacle,
  vt_debug_draw, vt_set_params, vt_set_area_cost, vt_link_of,
};

detour *build(const adapt_nav_build_desc *in, adapt_nav_build_report *report, adapt_error *err) {
  auto t0 = std::chrono::steady_clock::now();
  if (!in || !in->vertices || !in->triangles || in->vertex_count < 3 || in->triangle_count < 1) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "navmesh: no triangles to build from");
    return nullptr;
  }
  for (int i = 0; i < in->triangle_count * 3; i++)
    if (in->triangles[i] < 0 || in->triangles[i] >= in->vertex_count) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "navmesh: triangle %d uses vertex %d of %d", i / 3, in->triangles[i], in->vertex_count);
      return nullptr;
    }
  for (int i = 0; i < in->vertex_count * 3; i++)
    if (!std::isfinite(in->vertices[i])) { adapt_error_set(err, ADAPT_ERR_INVALID, "navmesh: vertex %d is not finite", i / 3); return nullptr; }
  adapt_nav_build_desc b = *in;
  if (b.agent_radius <= 0) b.agent_radius = 0.3f;
  if (b.agent_height <= 0) b.agent_height = 1.8f;
  if (b.agent_climb <= 0) b.agent_climb = 0.4f;
  if (b.max_slope <= 0) b.max_slope = 45.0f;
  if (b.cell_size <= 0) b.cell_size = b.agent_radius / 3.0f;
  if (b.cell_height <= 0) b.cell_height = 0.1f;
  if (b.tile_size <= 0) b.tile_size = 64;
  if (b.max_obstacles <= 0) b.max_obstacles = 256;
  if (b.max_agents <= 0) b.max_agents = 1024;
  detour *d = new detour();
  d->agent_radius = b.agent_radius;
  for (int k = 0; k < b.link_count && k < ADAPT_NAV_MAX_LINKS; k++) {
    const adapt_nav_link &l = b.links[k];
    float v[6] = {l.from.x, l.from.y, l.from.z, l.to.x, l.to.y, l.to.z};
    d->proc.verts.insert(d->proc.verts.end(), v, v + 6);
    d->proc.radii.push_back(l.radius > 0 ? l.radius : 0.6f);
    d->proc.flags_.push_back(1);
    d->proc.areas_.push_back(0);
    d->proc.dirs.push_back(l.both_ways ? DT_OFFMESH_CON_BIDIR : 0);
    d->proc.ids.push_back((unsigned int)k);
  }
  rcConfig cfg;
  std::memset(&cfg, 0, sizeof cfg);
  cfg.cs = b.cell_size;
  cfg.ch = b.cell_height;
  cfg.walkableSlopeAngle = b.max_slope;
  cfg.walkableHeight = (int)std::ceil(b.agent_height / cfg.ch);
  cfg.walkableClimb = (int)std::floor(b.agent_climb / cfg.ch);
  cfg.walkableRadius = (int)std::ceil(b.agent_radius / cfg.cs);
  cfg.maxEdgeLen = (int)(12.0f / cfg.cs);
  cfg.maxSimplificationError = 1.3f;
  cfg.minRegionArea = 8 * 8;
  cfg.mergeRegionArea = 20 * 20;
  cfg.maxVertsPerPoly = DT_VERTS_PER_POLYGON;
  cfg.tileSize = b.tile_size;
  cfg.borderSize = cfg.walkableRadius + 3;
  cfg.width = cfg.tileSize + cfg.borderSize * 2;
  cfg.height = cfg.tileSize + cfg.borderSize * 2;
  if (cfg.width > 255) { delete d; adapt_error_set(err, ADAPT_ERR_INVALID, "navmesh: tile_size %d is too large (at most %d)", b.tile_size, 255 - cfg.borderSize * 2); return nullptr; }
  rcCalcBounds(b.vertices, b.vertex_count, cfg.bmin, cfg.bmax);
  int gw = 0, gh = 0;
  rcCalcGridSize(cfg.bmin, cfg.bmax, cfg.cs, &gw, &gh);
  const int tw = (gw + cfg.tileSize - 1) / cfg.tileSize, th = (gh + cfg.tileSize - 1) / cfg.tileSize;
  if ((long)tw * th > 65536) { delete d; adapt_error_set(err, ADAPT_ERR_INVALID, "navmesh: %d x %d tiles is too many; raise cell_size or tile_size", tw, th); return nullptr; }

  dtTileCacheParams tcp;
  std::memset(&tcp, 0, sizeof tcp);
  rcVcopy(tcp.orig, cfg.bmin);
  tcp.cs = cfg.cs;
  tcp.ch = cfg.ch;
  tcp.width = cfg.tileSize;
  tcp.height = cfg.tileSize;
  tcp.walkableHeight = b.agent_height;
  tcp.walkableRadius = b.agent_radius;
  tcp.walkableClimb = b.agent_climb;
  tcp.maxSimplificationError = cfg.maxSimplificationError;
  tcp.maxTiles = tw * th * EXPECTED_LAYERS_PER_TILE;
  tcp.maxObstacles = b.max_obstacles;
  d->cache = dtAllocTileCache();
  if (!d->cache || dtStatusFailed(d->cache->init(&tcp, &d->alloc, &d->comp, &d->proc))) {
    delete d;
    adapt_error_set(err, ADAPT_ERR_NOMEM, "navmesh: cannot create the tile cache");
    return nullptr;
  }
  int tile_bits = rcMin((int)dtIlog2(dtNextPow2((unsigned)(tw * th * EXPECTED_LAYERS_PER_TILE))), 14);
  int poly_bits = 22 - tile_bits;
  dtNavMeshParams np;
  std::memset(&np, 0, sizeof np);
  rcVcopy(np.orig, cfg.bmin);
  np.tileWidth = cfg.tileSize * cfg.cs;
  np.tileHeight = cfg.tileSize * cfg.cs;
  np.maxTiles = 1 << tile_bits;
  np.maxPolys = 1 << poly_bits;
  d->mesh = dtAllocNavMesh();
  d->query = dtAllocNavMeshQuery();
  if (!d->mesh || dtStatusFailed(d->mesh->init(&np)) || !d->query || dtStatusFailed(d->query->init(d->mesh, 4096))) {
    delete d;
    adapt_error_set(err, ADAPT_ERR_NOMEM, "navmesh: cannot create the navigation mesh");
    return nullptr;
  }
  std::vector<unsigned char> areas((size_t)b.triangle_count, 0);
  {
    rcContext ctx(false);
    rcMarkWalkableTriangles(&ctx, cfg.walkableSlopeAngle, b.vertices, b.vertex_count, b.triangles, b.triangle_count, areas.data());
  }
  int layers = 0;
  for (int y = 0; y < th; y++)
    for (int x = 0; x < tw; x++)
      if (!build_tile(*d, cfg, b, areas, x, y, &layers, err)) { delete d; return nullptr; }
  for (int y = 0; y < th; y++)
    for (int x = 0; x < tw; x++) d->cache->buildNavMeshTilesAt(x, y, d->mesh);
  int polys = 0, tiles = 0;
  const dtNavMesh *cm = d->mesh;
  for (int t = 0; t < cm->getMaxTiles(); t++) {
    const dtMeshTile *tile = cm->getTile(t);
    if (tile && tile->header) { polys += tile->header->polyCount; tiles++; }
  }
  if (polys == 0) { delete d; adapt_error_set(err, ADAPT_ERR_INVALID, "navmesh: nothing is walkable (check the agent size, slope and climb)"); return nullptr; }
  d->crowd = dtAllocCrowd();
  if (!d->crowd || !d->crowd->init(b.max_agents, b.agent_radius * 2.0f, d->mesh)) {
    delete d;
    adapt_error_set(err, ADAPT_ERR_NOMEM, "navmesh: cannot create the crowd");
    return nullptr;
  }
  static const unsigned char presets[4][3] = {{5, 2, 1}, {5, 2, 2}, {7, 2, 3}, {7, 3, 3}};
  for (int q = 0; q < 4; q++) {
    dtObstacleAvoidanceParams p = *d->crowd->getObstacleAvoidanceParams(0);
    p.velBias = 0.5f;
    p.adaptiveDivs = presets[q][0];
    p.adaptiveRings = presets[q][1];
    p.adaptiveDepth = presets[q][2];
    d->crowd->setObstacleAvoidanceParams(q, &p);
  }
  if (report) {
    report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report->polygons = polys;
    report->tiles = tiles;
    report->layers = layers;
    report->bounds_min = get3(cfg.bmin);
    report->bounds_max = get3(cfg.bmax);
  }
  return d;
}

adapt_nav *make(const adapt_nav_build_desc *in, adapt_nav_build_report *report, adapt_error *err) {
  if (in && in->link_count > ADAPT_NAV_MAX_LINKS) { adapt_error_set(err, ADAPT_ERR_INVALID, "navmesh: more than %d links", ADAPT_NAV_MAX_LINKS); return nullptr; }
  detour *d = build(in, report, err);
  if (!d) return nullptr;
  adapt_nav *nav = adapt_nav_wrap(&detour_vt, d, in->max_agents > 0 ? in->max_agents : 1024, err);
  if (nav && !adapt_nav_keep_links(nav, in->links, in->link_count)) {
    adapt_nav_destroy(nav);
    adapt_error_set(err, ADAPT_ERR_NOMEM, "navmesh: out of memory");
    return nullptr;
  }
  return nav;
}

} // namespace

extern "C" adapt_nav *adapt_nav_make_detour(const adapt_nav_build_desc *desc, adapt_nav_build_report *report, adapt_error *err) {
  ADAPT_EDGE_TRY
  return make(desc, report, err);
  ADAPT_EDGE_CATCH(err, "navmesh", nullptr)
}

bool adapt_nav_detour_native(adapt_nav *nav, adapt_detour_native *out) {
  detour *d = static_cast<detour *>(adapt_nav_backend_self(nav, &detour_vt));
  if (!d) return false;
  out->crowd = d->crowd;
  out->query = d->query;
  out->filter = &d->filter;
  out->half_extents = HALF_EXTENTS;
  return true;
}

void adapt_nav_detour_agent_params(dtCrowdAgentParams *ap, const adapt_nav_agent_desc *desc) { agent_params(*ap, desc); }
