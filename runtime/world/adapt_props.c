/*
** adapt_props.c -- thrown, placed and held props (see adapt_props.h).
*/
#include "world/world_state.h"

#include <math.h>

static world_prop *prop_of(const adapt_world *w, adapt_prop_id id) {
  int i = adapt_handle_index(id);
  if (i < 0 || i >= ADAPT_MAX_PROPS) return NULL;
  world_prop *p = (world_prop *)&w->props[i];
  return p->alive && p->generation == adapt_handle_generation(id) ? p : NULL;
}

adapt_prop_id adapt_world_throw(adapt_world *w, adapt_vec3 from, adapt_vec3 velocity, float radius, float mass, adapt_error *err) {
  return adapt_world_throw_by(w, from, velocity, radius, mass, 0, err);
}

adapt_prop_id adapt_world_throw_by(adapt_world *w, adapt_vec3 from, adapt_vec3 velocity, float radius, float mass,
                                   adapt_character_id thrower, adapt_error *err) {
  if (!isfinite(from.x + from.y + from.z + velocity.x + velocity.y + velocity.z) || !(radius > 0) || !(mass > 0) ||
      !isfinite(radius) || !isfinite(mass)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "throw: position and velocity must be finite, radius and mass positive");
    return 0;
  }
  for (int i = 0; i < ADAPT_MAX_PROPS; i++) {
    world_prop *p = &w->props[i];
    if (p->alive || !adapt_handle_slot_reusable(p->generation)) continue;
    p->alive = true;
    w->props_alive++;
    p->generation = adapt_handle_next_generation(p->generation);
    p->p = (adapt_prop){from, velocity, radius, mass, 5.0f, 0, -1, thrower};
    return adapt_handle_make(i, p->generation);
  }
  adapt_error_set(err, ADAPT_ERR_INVALID, "throw: more than %d props in flight (or every free slot used 65535 times)", ADAPT_MAX_PROPS);
  return 0;
}

#define GRAVITY 9.81f

adapt_prop_id adapt_world_throw_at(adapt_world *w, adapt_vec3 from, adapt_vec3 target, adapt_vec3 tv, float speed, float radius, float mass,
                                   adapt_character_id thrower, adapt_vec3 *velocity, adapt_error *err) {
  if (!isfinite(from.x + from.y + from.z + target.x + target.y + target.z + tv.x + tv.y + tv.z) || !(speed > 0) || !isfinite(speed)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "throw_at: positions must be finite and the speed positive");
    return 0;
  }
  adapt_vec3 aim = target, v = {0, 0, 0};
  for (int pass = 0; pass < 4; pass++) { /* aim where the target will be when the prop gets there */
    float dx = aim.x - from.x, dz = aim.z - from.z, h = sqrtf(dx * dx + dz * dz), dy = aim.y - from.y;
    float v2 = speed * speed, disc = v2 * v2 - GRAVITY * (GRAVITY * h * h + 2 * dy * v2);
    if (disc < 0) {
      /* the least speed that reaches it: v^2 = g (dy + sqrt(dy^2 + h^2)) */
      adapt_error_set(err, ADAPT_ERR_INVALID, "throw_at: out of reach at %.1f m/s (%.1f m away, %.1f m up: it needs %.1f m/s)", speed, h, dy,
                      sqrtf(GRAVITY * (dy + sqrtf(dy * dy + h * h))));
      return 0;
    }
    float angle = h > 1e-4f ? atanf((v2 - sqrtf(disc)) / (GRAVITY * h)) : (dy >= 0 ? ADAPT_PI / 2 : -ADAPT_PI / 2); /* the lower arc */
    float horizontal = speed * cosf(angle);
    v = adapt_v3(h > 1e-4f ? dx / h * horizontal : 0, speed * sinf(angle), h > 1e-4f ? dz / h * horizontal : 0);
    float flight = h > 1e-4f ? h / horizontal : 0;
    aim = adapt_v3_add(target, adapt_v3_scale(tv, flight));
  }
  if (velocity) *velocity = v;
  return adapt_world_throw_by(w, from, v, radius, mass, thrower, err);
}

int adapt_world_hits(const adapt_world *w, int since, adapt_hit *out, int cap, int *count) {
  int first = since > w->hit_total - ADAPT_MAX_HITS ? since : w->hit_total - ADAPT_MAX_HITS;
  if (first < 0) first = 0;
  int n = 0;
  for (int k = first; k < w->hit_total && n < cap; k++) out[n++] = w->hits[k % ADAPT_MAX_HITS];
  if (count) *count = n;
  return w->hit_total;
}

adapt_prop_id adapt_world_place(adapt_world *w, adapt_vec3 at, float radius, float mass, adapt_error *err) {
  adapt_prop_id id = adapt_world_throw(w, at, adapt_v3(0, 0, 0), radius, mass, err);
  if (id) prop_of(w, id)->p.life = INFINITY;
  return id;
}

bool adapt_world_remove_prop(adapt_world *w, adapt_prop_id id) {
  world_prop *p = prop_of(w, id);
  if (!p) return false;
  p->alive = false;
  w->props_alive--;
  return true;
}

const adapt_prop *adapt_world_prop(const adapt_world *w, adapt_prop_id id) {
  world_prop *p = prop_of(w, id);
  return p ? &p->p : NULL;
}

int adapt_world_props(const adapt_world *w, adapt_prop_id *ids, int cap) {
  int n = 0;
  for (int i = 0; i < ADAPT_MAX_PROPS; i++)
    if (w->props[i].alive) {
      if (n < cap) ids[n] = adapt_handle_make(i, w->props[i].generation);
      n++;
    }
  return n;
}

adapt_prop_id adapt_world_prop_held_by(const adapt_world *w, adapt_character_id holder) {
  for (int i = 0; holder && i < ADAPT_MAX_PROPS; i++)
    if (w->props[i].alive && w->props[i].p.holder == holder) return adapt_handle_make(i, w->props[i].generation);
  return 0;
}

bool adapt_world_prop_attach(adapt_world *w, adapt_prop_id id, adapt_character_id holder, int joint) {
  world_prop *p = prop_of(w, id);
  adapt_vec3 at;
  if (!p || !adapt_character_joint_world(w, holder, joint, &at)) return false;
  p->p.holder = holder;
  p->p.joint = joint;
  p->p.life = INFINITY;
  p->p.position = at;
  p->p.velocity = adapt_v3(0, 0, 0);
  return true;
}

bool adapt_world_prop_release(adapt_world *w, adapt_prop_id id) {
  world_prop *p = prop_of(w, id);
  if (!p) return false;
  p->p.holder = 0;
  p->p.velocity = adapt_v3(0, 0, 0);
  return true;
}

/* Held props follow their holder's joint (after the poses of this step). */
void world_props_follow(adapt_world *w) {
  for (int i = 0; w->props_alive > 0 && i < ADAPT_MAX_PROPS; i++) {
    adapt_prop *p = &w->props[i].p;
    if (!w->props[i].alive || !p->holder) continue;
    adapt_vec3 at;
    if (adapt_character_joint_world(w, p->holder, p->joint, &at)) {
      p->velocity = adapt_v3_scale(adapt_v3_sub(at, p->position), 1.0f / (float)w->dt);
      p->position = at;
    } else {
      p->holder = 0; /* its holder is gone: it falls */
    }
  }
}

/* A free prop meeting a character's capsule: the hit goes to the nodes that
** take "hit", and the prop bounces off. */
static void strike(adapt_world *w, adapt_prop_id id, adapt_prop *p) {
  for (int k = 0; k < w->slot_count; k++) {
    adapt_character *c = &w->slots[k].c;
    if (!w->slots[k].alive) continue;
    if (p->thrower && adapt_world_character(w, p->thrower) == c) continue; /* it leaves its thrower's hand */
    /* the capsule's axis: a vertical segment over the root */
    float y = fminf(fmaxf(p->position.y, c->position.y + 0.3f), c->position.y + 1.6f);
    adapt_vec3 axis = adapt_v3(c->position.x, y, c->position.z), d = adapt_v3_sub(p->position, axis);
    float dist = adapt_v3_length(d), reach = 0.25f + p->radius;
    adapt_vec3 rel = adapt_v3_sub(p->velocity, c->velocity);
    if (dist >= reach || dist < 1e-6f || adapt_v3_dot(rel, d) >= 0) continue; /* apart, or already leaving */
    adapt_vec3 n = adapt_v3_scale(d, 1.0f / dist);
    adapt_vec3 point = adapt_v3_sub(p->position, adapt_v3_scale(n, p->radius));
    adapt_vec3 impulse = adapt_v3_scale(rel, p->mass);
    adapt_value args[2] = {{ADAPT_VALUE_VEC3, {.vec3 = point}}, {ADAPT_VALUE_VEC3, {.vec3 = impulse}}};
    adapt_message m = {"hit", 2, args};
    adapt_coord_send(c->coord, NULL, &m, NULL); /* characters with no node taking hits just stop the ball */
    adapt_coord_raise_event(c->coord, "prop_hit", NULL);
    w->hits[w->hit_total % ADAPT_MAX_HITS] = (adapt_hit){id, world_id_of(w, &w->slots[k]), p->thrower, w->time};
    w->hit_total++;
    /* bounce off: reflect the approach, lose half */
    float vn = adapt_v3_dot(rel, n);
    p->velocity = adapt_v3_add(p->velocity, adapt_v3_scale(n, -1.5f * vn));
    p->position = adapt_v3_add(axis, adapt_v3_scale(n, reach + 1e-3f));
  }
}

void world_props_fly(adapt_world *w) {
  const float dt = (float)w->dt;
  for (int i = 0; w->props_alive > 0 && i < ADAPT_MAX_PROPS; i++) {
    adapt_prop *p = &w->props[i].p;
    if (!w->props[i].alive || p->holder) continue;
    if ((p->life -= dt) <= 0) { w->props[i].alive = false; w->props_alive--; continue; }
    p->velocity.y -= 9.81f * dt;
    p->position = adapt_v3_add(p->position, adapt_v3_scale(p->velocity, dt));
    float g = 0;
    if (!adapt_world_ground_height(w, p->position.x, p->position.z, p->position.y, &g)) g = 0;
    if (p->position.y - p->radius < g) {
      p->position.y = g + p->radius;
      if (p->velocity.y < 0) p->velocity.y *= -0.5f;
      p->velocity.x *= 0.8f;
      p->velocity.z *= 0.8f;
    }
    if (adapt_v3_length(p->velocity) >= 2.0f) strike(w, adapt_handle_make(i, w->props[i].generation), p); /* a prop at rest or rolling strikes nobody */
  }
}
