/*
** adapt_nav_backend.h -- what a navigation backend implements (private to
** nav/: adapt_nav.c drives it). Agents are the generic layer's slots;
** a backend keeps whatever it needs per slot.
*/
#ifndef ADAPT_NAV_BACKEND_H
#define ADAPT_NAV_BACKEND_H

#include "nav/adapt_nav.h"

typedef struct adapt_nav_backend_vt {
  const char *name;
  void (*destroy)(void *self);
  bool (*add_agent)(void *self, int slot, const adapt_nav_agent_desc *desc, adapt_error *err);
  void (*remove_agent)(void *self, int slot);
  /* Plans toward goal (snapped when snap); writes the goal actually used. */
  bool (*set_goal)(void *self, int slot, adapt_vec3 goal, bool snap, adapt_vec3 *used, adapt_error *err);
  void (*stop)(void *self, int slot);
  void (*set_speed)(void *self, int slot, float speed);
  void (*teleport)(void *self, int slot, adapt_vec3 position);
  void (*step)(void *self, float dt);
  adapt_vec3 (*position)(const void *self, int slot);
  adapt_vec3 (*velocity)(const void *self, int slot);
  bool (*find_path)(void *self, adapt_vec3 from, adapt_vec3 to, adapt_vec3 *points, int cap, int *count, adapt_error *err);
  bool (*nearest)(void *self, adapt_vec3 p, adapt_vec3 *out);
  bool (*random_point)(void *self, adapt_vec3 center, float radius, double (*u01)(void *), void *rng, adapt_vec3 *out);
  int (*add_box)(void *self, adapt_vec3 center, adapt_vec3 half, float yaw, adapt_error *err);
  int (*add_cylinder)(void *self, adapt_vec3 base, float radius, float height, adapt_error *err);
  bool (*remove_obstacle)(void *self, int id);
  void (*debug_draw)(const void *self, void (*line)(void *ud, adapt_vec3 a, adapt_vec3 b, adapt_vec3 rgb), void *ud);
  /* New settings for an agent (defaults filled in, validated by the layer). */
  bool (*set_params)(void *self, int slot, const adapt_nav_agent_desc *desc, adapt_error *err);
  /* NULL when the backend has no areas. */
  bool (*set_area_cost)(void *self, int filter, int kind, float cost, adapt_error *err);
  /* The link (build index) the agent is crossing, or -1; NULL: no links. */
  int (*link_of)(const void *self, int slot, bool *reversed);
} adapt_nav_backend_vt;

/* Wraps a backend instance (takes ownership of self). */
adapt_nav *adapt_nav_wrap(const adapt_nav_backend_vt *vt, void *self, int max_agents, adapt_error *err);
/* The links a mesh was built with, kept for adapt_nav_link_of (copied). */
bool adapt_nav_keep_links(adapt_nav *nav, const adapt_nav_link *links, int count);
/* The backend instance of nav when its backend is vt, else NULL (for a
** backend's own native accessors, such as nav/adapt_nav_detour.hpp's). */
void *adapt_nav_backend_self(adapt_nav *nav, const adapt_nav_backend_vt *vt);

#endif
