/*
** adapt_transitions.c -- planted-foot slide through starts, stops and turns
** (see adapt_transitions.h).
*/
#include "adapt_transitions.h"

#include <math.h>
#include <string.h>

const char *const adapt_transition_names[ADAPT_TRANSITION_COUNT] = {"start", "stop", "turn90", "turn180"};

typedef struct foot_track {
  int joint;
  float rest_height;      /* the ankle above the floor at rest */
  bool down;
  int frames;             /* frames since it came down */
  adapt_vec3 first, last; /* where it came down; last frame */
  float pending;          /* the last frame's speed, counted once the foot is still down after it (-1: none) */
} foot_track;

static float flat(adapt_vec3 a, adapt_vec3 b) { return sqrtf((a.x - b.x) * (a.x - b.x) + (a.z - b.z) * (a.z - b.z)); }

static void track(foot_track *f, adapt_vec3 p, float dt, bool measure, adapt_transition_slide *out) {
  bool down = p.y <= f->rest_height + 0.025f;
  if (down && f->down) {
    f->frames++;
    if (measure && f->pending >= 0) out->max_speed = fmaxf(out->max_speed, f->pending); /* not the lift-off frame */
    f->pending = f->frames >= 2 ? flat(p, f->last) / dt : -1.0f;                    /* nor the touch-down one */
    if (measure) out->slide = fmaxf(out->slide, flat(p, f->first));
  } else if (down) {
    f->first = p;
    f->frames = 0;
    f->pending = -1;
    if (measure) out->planted++;
  } else {
    f->pending = -1;
  }
  f->down = down;
  f->last = p;
}

/* The drive at time t of transition tr: velocity (world) and facing heading. */
static void drive_at(adapt_transition tr, float t, float *speed, float *heading, float *window_start, float *window_end) {
  const float accel = 8.0f, walk = 1.4f;
  *speed = 0;
  *heading = 0;
  switch (tr) {
    case ADAPT_START:
      *window_start = 1.0f; *window_end = 2.2f;
      *speed = t < 1.0f ? 0 : fminf(walk, (t - 1.0f) * accel);
      break;
    case ADAPT_STOP:
      *window_start = 3.0f; *window_end = 4.5f;
      *speed = t < 3.0f ? fminf(walk, t * accel) : fmaxf(0, walk - (t - 3.0f) * accel);
      break;
    case ADAPT_TURN90:
    case ADAPT_TURN180:
      *window_start = 1.0f; *window_end = tr == ADAPT_TURN90 ? 2.5f : 3.2f;
      *heading = t < 1.0f ? 0 : (tr == ADAPT_TURN90 ? 0.5f : 1.0f) * ADAPT_PI;
      break;
    default: break;
  }
}

bool adapt_transition_measure(const adapt_world_desc *desc, const char *graph, adapt_transition tr, adapt_transition_slide *out,
                              adapt_error *err) {
  memset(out, 0, sizeof *out);
  adapt_world *w = adapt_world_make(desc, err);
  if (!w) return false;
  adapt_character_desc cd = {.name = "walker", .model = "humanoid", .graph = graph};
  adapt_character_id id = adapt_world_spawn(w, &cd, err);
  if (!id) { adapt_world_destroy(w); return false; }
  const adapt_character *c = adapt_world_character(w, id);
  const adapt_skeleton *s = c->model->skeleton;
  foot_track feet[2] = {{.joint = -1, .pending = -1}, {.joint = -1, .pending = -1}};
  for (int j = 0; j < s->joint_count; j++) {
    int side = s->parts[j] == ADAPT_PART_FOOT_L ? 0 : s->parts[j] == ADAPT_PART_FOOT_R ? 1 : -1;
    if (side >= 0 && feet[side].joint < 0) feet[side].joint = j;
  }
  adapt_xform rest[ADAPT_MAX_JOINTS];
  adapt_l2m_job l2m = {s, s->rest, rest, NULL};
  adapt_l2m_run(&l2m);
  for (int k = 0; k < 2; k++) feet[k].rest_height = feet[k].joint >= 0 ? rest[feet[k].joint].t.y : 0;
  const float dt = (float)adapt_world_dt(w);
  float t = 0, start = 0, end = 1;
  for (int i = 0; t <= end; i++, t = (float)i * dt) {
    float speed, heading;
    drive_at(tr, t, &speed, &heading, &start, &end);
    adapt_vec3 v = adapt_v3(0, 0, speed); /* walking along +Z */
    adapt_character_drive(w, id, &v);
    adapt_character_face(w, id, ADAPT_FACE_FIXED, adapt_v3(0, 0, 0), 0, heading);
    adapt_world_step(w);
    for (int k = 0; k < 2; k++) {
      adapt_vec3 p;
      if (feet[k].joint >= 0 && adapt_character_joint_world(w, id, feet[k].joint, &p)) track(&feet[k], p, dt, t >= start, out);
    }
  }
  adapt_world_destroy(w);
  return true;
}
