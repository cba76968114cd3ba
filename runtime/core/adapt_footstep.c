/*
** adapt_footstep.c -- footprints and the gait's reach (see adapt_footstep.h).
*/
#include <math.h>
#include <stdio.h>

#include "core/adapt_footstep.h"
#include "core/adapt_pose.h"


bool adapt_gait_limits_of(const adapt_skeleton *s, adapt_gait_limits *out) {
  adapt_legs legs;
  if (!adapt_legs_of(s, &legs)) return false;
  const int *foot = legs.foot;
  float leg = 0.5f * (legs.length[0] + legs.length[1]);
  adapt_xform rest[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {s, s->rest, rest, NULL};
  adapt_l2m_run(&l2m);
  adapt_vec3 a = rest[foot[0]].t, b = rest[foot[1]].t; /* model space: the character's frame */
  float toe = 0; /* how far ahead of the ankle the toes are at rest */
  for (int j = foot[0] + 1; j < s->joint_count; j++)
    if (s->parents[j] == foot[0]) { toe = rest[j].t.z - a.z; break; }
  if (!(toe > 0.02f * leg)) toe = 0.16f * leg;
  out->leg = leg;
  out->hip_width = fabsf(a.x - b.x);
  out->max_length = 0.85f * leg;
  out->max_back = 0.40f * leg;
  out->min_width = -0.07f * leg;
  out->max_width = 0.60f * leg;
  out->max_reach = 0.90f * leg;
  out->max_turn_out = 50.0f * ADAPT_PI / 180.0f;
  out->max_turn_in = 25.0f * ADAPT_PI / 180.0f;
  out->max_rise = 0.35f * leg;
  out->foot_front = 1.3f * toe;
  out->foot_back = 0.45f * toe;
  out->foot_half_width = 0.35f * toe;
  return true;
}

adapt_step_shape adapt_footstep_shape(const adapt_footprint *support, const adapt_footprint *next) {
  float dx = next->x - support->x, dz = next->z - support->z;
  float fx = sinf(support->heading), fz = cosf(support->heading); /* forward */
  float lx = fz, lz = -fx;                                        /* the support's left */
  float side = next->foot == ADAPT_FOOT_LEFT ? 1.0f : -1.0f;      /* toward the stepping foot's side */
  adapt_step_shape s;
  s.length = dx * fx + dz * fz;
  s.width = side * (dx * lx + dz * lz);
  s.turn = side * adapt_wrap_angle(next->heading - support->heading);
  s.rise = next->y - support->y;
  return s;
}

bool adapt_footstep_reachable(const adapt_gait_limits *g, const adapt_footprint *support, const adapt_footprint *next, char *why,
                              int why_size) {
  char none[2];
  if (!why) { why = none; why_size = (int)sizeof none; }
  if (next->foot == support->foot) {
    snprintf(why, (size_t)why_size, "the %s foot steps twice in a row (footsteps alternate feet)", next->foot == ADAPT_FOOT_LEFT ? "left" : "right");
    return false;
  }
  adapt_step_shape s = adapt_footstep_shape(support, next);
  const float deg = 180.0f / ADAPT_PI;
  if (s.length > g->max_length) snprintf(why, (size_t)why_size, "a step %.2f m long is beyond the gait's %.2f m", s.length, g->max_length);
  else if (-s.length > g->max_back) snprintf(why, (size_t)why_size, "a step %.2f m back is beyond the gait's %.2f m", -s.length, g->max_back);
  else if (s.width > g->max_width) snprintf(why, (size_t)why_size, "a step %.2f m to the side is beyond the gait's %.2f m", s.width, g->max_width);
  else if (s.width < g->min_width) snprintf(why, (size_t)why_size, "a step crossing %.2f m over the other foot is beyond the gait's %.2f m", -s.width, -g->min_width);
  else if (sqrtf(s.length * s.length + s.width * s.width) > g->max_reach)
    snprintf(why, (size_t)why_size, "a step %.2f m away is beyond the gait's reach of %.2f m", sqrtf(s.length * s.length + s.width * s.width), g->max_reach);
  else if (s.turn > g->max_turn_out) snprintf(why, (size_t)why_size, "a turn of %.0f degrees outward is beyond the gait's %.0f", s.turn * deg, g->max_turn_out * deg);
  else if (-s.turn > g->max_turn_in) snprintf(why, (size_t)why_size, "a turn of %.0f degrees inward is beyond the gait's %.0f", -s.turn * deg, g->max_turn_in * deg);
  else if (fabsf(s.rise) > g->max_rise)
    snprintf(why, (size_t)why_size, "a step %.2f m %s is beyond the gait's %.2f m", fabsf(s.rise), s.rise > 0 ? "up" : "down", g->max_rise);
  else return true;
  return false;
}

void adapt_footprint_sole(const adapt_gait_limits *g, const adapt_footprint *p, float c[4][2]) {
  float fx = sinf(p->heading), fz = cosf(p->heading), lx = fz, lz = -fx;
  float f = g->foot_front, b = -g->foot_back, w = g->foot_half_width;
  float along[4] = {f, f, b, b}, side[4] = {w, -w, -w, w};
  for (int i = 0; i < 4; i++) {
    c[i][0] = p->x + along[i] * fx + side[i] * lx;
    c[i][1] = p->z + along[i] * fz + side[i] * lz;
  }
}
