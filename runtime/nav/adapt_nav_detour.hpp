/*
** adapt_nav_detour.hpp -- C++ only: the Detour objects behind a navigation
** made by adapt_nav_make_detour, for tools that measure DetourCrowd itself
** (the raw baseline of `adapt bench nav`). Not for scene code: the objects
** belong to the navigation and die with it.
*/
#ifndef ADAPT_NAV_DETOUR_HPP
#define ADAPT_NAV_DETOUR_HPP

#include <DetourCrowd.h>
#include <DetourNavMeshQuery.h>

extern "C" {
#include "nav/adapt_nav.h"
}

struct adapt_detour_native {
  dtCrowd *crowd;
  dtNavMeshQuery *query;
  const dtQueryFilter *filter;
  const float *half_extents; /* the nearest-poly search box the layer uses */
};

/* False when nav is not a Detour navigation. */
bool adapt_nav_detour_native(adapt_nav *nav, adapt_detour_native *out);
/* The crowd parameters the layer gives an agent of desc. */
void adapt_nav_detour_agent_params(dtCrowdAgentParams *ap, const adapt_nav_agent_desc *desc);

#endif
