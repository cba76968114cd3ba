/*
** adapt_clip.c -- clip builder and sampling.
*/
#include "core/adapt_clip.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static int channel_comps(int channel) { return channel == ADAPT_CHANNEL_ROTATION ? 4 : 3; }

adapt_clip *adapt_clip_make(const adapt_clip_desc *d, adapt_error *err) {
  if (!d || !d->skeleton) { adapt_error_set(err, ADAPT_ERR_INVALID, "clip: no skeleton given"); return NULL; }
  const char *name = d->name && d->name[0] ? d->name : NULL;
  if (!name) { adapt_error_set(err, ADAPT_ERR_INVALID, "clip: a clip needs a name"); return NULL; }
  if (d->track_count < 0 || (d->track_count > 0 && !d->tracks)) {
    adapt_error_set(err, ADAPT_ERR_INVALID, "clip '%s': bad track list", name);
    return NULL;
  }
  size_t floats = 0;
  float last = 0.0f;
  for (int i = 0; i < d->track_count; i++) {
    const adapt_track_desc *t = &d->tracks[i];
    if (t->joint < 0 || t->joint >= d->skeleton->joint_count) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "clip '%s': track %d targets joint %d, outside the skeleton", name, i, t->joint);
      return NULL;
    }
    if (t->channel != ADAPT_CHANNEL_TRANSLATION && t->channel != ADAPT_CHANNEL_ROTATION) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "clip '%s': track %d has an unknown channel", name, i);
      return NULL;
    }
    if (t->interp != ADAPT_INTERP_LINEAR && t->interp != ADAPT_INTERP_STEP && t->interp != ADAPT_INTERP_CUBIC) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "clip '%s': track %d has an unknown interpolation", name, i);
      return NULL;
    }
    if (t->key_count < 1 || !t->times || !t->values) {
      adapt_error_set(err, ADAPT_ERR_INVALID, "clip '%s': track %d (joint %s) has no keys", name, i, d->skeleton->names[t->joint]);
      return NULL;
    }
    int per_key = channel_comps(t->channel) * (t->interp == ADAPT_INTERP_CUBIC ? 3 : 1);
    for (int k = 0; k < t->key_count; k++) {
      if (!isfinite(t->times[k]) || t->times[k] < 0 || (k > 0 && !(t->times[k] > t->times[k - 1]))) {
        adapt_error_set(err, ADAPT_ERR_INVALID,
                        "clip '%s': track %d (joint %s) key %d: times must be finite, >= 0 and strictly increasing",
                        name, i, d->skeleton->names[t->joint], k);
        return NULL;
      }
      for (int c = 0; c < per_key; c++)
        if (!isfinite(t->values[k * per_key + c])) {
          adapt_error_set(err, ADAPT_ERR_INVALID, "clip '%s': track %d (joint %s) key %d holds a non-finite value",
                          name, i, d->skeleton->names[t->joint], k);
          return NULL;
        }
    }
    if (t->times[t->key_count - 1] > last) last = t->times[t->key_count - 1];
    floats += (size_t)t->key_count * (1 + per_key);
  }
  size_t sz = sizeof(adapt_clip) + sizeof(adapt_track) * (size_t)d->track_count + sizeof(float) * floats;
  char *mem = calloc(1, sz);
  if (!mem) { adapt_error_set(err, ADAPT_ERR_NOMEM, "clip '%s': out of memory", name); return NULL; }
  adapt_clip *clip = (adapt_clip *)mem;
  adapt_track *tracks = (adapt_track *)(mem + sizeof(adapt_clip));
  float *f = (float *)(tracks + d->track_count);
  strncpy(clip->name, name, ADAPT_NAME_MAX - 1);
  clip->duration = d->duration > 0 ? d->duration : last;
  clip->joint_count = d->skeleton->joint_count;
  clip->track_count = d->track_count;
  clip->tracks = tracks;
  clip->root_joint = -1;
  for (int i = 0; i < d->track_count; i++) {
    const adapt_track_desc *t = &d->tracks[i];
    int comps = channel_comps(t->channel), per_key = comps * (t->interp == ADAPT_INTERP_CUBIC ? 3 : 1);
    adapt_track *o = &tracks[i];
    o->joint = (int16_t)t->joint; o->channel = (uint8_t)t->channel; o->interp = (uint8_t)t->interp;
    o->key_count = t->key_count;
    memcpy(f, t->times, sizeof(float) * (size_t)t->key_count);
    o->times = f; f += t->key_count;
    memcpy(f, t->values, sizeof(float) * (size_t)t->key_count * per_key);
    if (t->channel == ADAPT_CHANNEL_ROTATION) /* normalize stored value quaternions */
      for (int k = 0; k < t->key_count; k++) {
        float *q = f + k * per_key + (t->interp == ADAPT_INTERP_CUBIC ? 4 : 0);
        adapt_quat n = adapt_q_normalize(adapt_q(q[0], q[1], q[2], q[3]));
        q[0] = n.x; q[1] = n.y; q[2] = n.z; q[3] = n.w;
      }
    o->values = f; f += (size_t)t->key_count * per_key;
    /* evenly spaced keys get O(1) lookup */
    o->uniform_dt = 0.0f;
    if (t->key_count >= 2) {
      float dt = (t->times[t->key_count - 1] - t->times[0]) / (float)(t->key_count - 1);
      bool even = dt > 0;
      for (int k = 1; even && k < t->key_count; k++)
        if (fabsf(t->times[k] - (t->times[0] + dt * (float)k)) > dt * 1e-3f) even = false;
      if (even) o->uniform_dt = dt;
    }
    if (t->channel == ADAPT_CHANNEL_TRANSLATION && d->skeleton->parents[t->joint] < 0 && clip->root_joint < 0)
      clip->root_joint = t->joint;
  }
  if (clip->root_joint >= 0) {
    for (int i = 0; i < clip->track_count; i++)
      if (tracks[i].joint == clip->root_joint && tracks[i].channel == ADAPT_CHANNEL_TRANSLATION) {
        float v[3];
        adapt_track_eval(&tracks[i], 0.0f, v); clip->root_start = adapt_v3(v[0], v[1], v[2]);
        adapt_track_eval(&tracks[i], clip->duration, v); clip->root_end = adapt_v3(v[0], v[1], v[2]);
        break;
      }
    adapt_vec3 travel = adapt_v3_sub(clip->root_end, clip->root_start);
    travel.y = 0;
    clip->has_root_motion = !d->in_place && adapt_v3_length(travel) > 0.01f && clip->duration > 0;
    if (clip->has_root_motion) clip->root_velocity = adapt_v3_scale(travel, 1.0f / clip->duration);
  }
  /* baked clips key every channel at the same times: then one search serves all */
  clip->shared_keys = clip->track_count > 0;
  for (int i = 0; clip->shared_keys && i < clip->track_count; i++) {
    const adapt_track *a = &tracks[0], *b = &tracks[i];
    clip->shared_keys = b->interp == ADAPT_INTERP_LINEAR && b->key_count == a->key_count && b->uniform_dt == a->uniform_dt &&
                        !memcmp(b->times, a->times, sizeof(float) * (size_t)a->key_count);
  }
  return clip;
}

void adapt_clip_destroy(adapt_clip *clip) { free(clip); }

float adapt_clip_local_time(const adapt_clip *clip, float t, bool loop) {
  float d = clip->duration;
  if (!(d > 0)) return 0.0f;
  if (loop) {
    t = fmodf(t, d);
    if (t < 0) t += d;
    return t;
  }
  return t < 0 ? 0 : (t > d ? d : t);
}

/* Index k of the key interval [times[k], times[k+1]] holding t, and the
** fraction u in it. t is within the clip. */
static int find_key(const adapt_track *tr, float t, float *u) {
  int n = tr->key_count;
  if (n == 1 || t <= tr->times[0]) { *u = 0.0f; return 0; }
  if (t >= tr->times[n - 1]) { *u = 1.0f; return n - 2; }
  int k;
  if (tr->uniform_dt > 0) {
    k = (int)((t - tr->times[0]) / tr->uniform_dt);
    if (k > n - 2) k = n - 2;
    /* guard against rounding at interval edges */
    while (k > 0 && t < tr->times[k]) k--;
    while (k < n - 2 && t >= tr->times[k + 1]) k++;
  } else {
    int lo = 0, hi = n - 1; /* times[lo] <= t < times[hi] */
    while (hi - lo > 1) {
      int mid = (lo + hi) / 2;
      if (tr->times[mid] <= t) lo = mid; else hi = mid;
    }
    k = lo;
  }
  *u = (t - tr->times[k]) / (tr->times[k + 1] - tr->times[k]);
  return k;
}

/* Key a's value (hold), or a to the next key by u: translations lerped,
** rotations nlerped. a points at key k's comps floats. */
static inline void linear_value(const float *a, int comps, float u, bool hold, float *out) {
  if (hold) { memcpy(out, a, sizeof(float) * (size_t)comps); return; }
  const float *b = a + comps;
  if (comps == 3) {
    for (int c = 0; c < 3; c++) out[c] = a[c] + (b[c] - a[c]) * u;
  } else {
    adapt_quat q = adapt_q_nlerp(adapt_q(a[0], a[1], a[2], a[3]), adapt_q(b[0], b[1], b[2], b[3]), u);
    out[0] = q.x; out[1] = q.y; out[2] = q.z; out[3] = q.w;
  }
}

void adapt_track_eval(const adapt_track *tr, float t, float *out) {
  int comps = channel_comps(tr->channel);
  float u;
  int k = find_key(tr, t, &u);
  if (tr->interp == ADAPT_INTERP_CUBIC) {
    int stride = comps * 3;
    const float *a = tr->values + k * stride, *b = tr->values + (tr->key_count > 1 ? k + 1 : k) * stride;
    float dt = tr->key_count > 1 ? tr->times[k + 1] - tr->times[k] : 0.0f;
    float u2 = u * u, u3 = u2 * u;
    float h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    for (int c = 0; c < comps; c++) /* a: [in, value, out]; b likewise */
      out[c] = h00 * a[comps + c] + h10 * dt * a[2 * comps + c] + h01 * b[comps + c] + h11 * dt * b[c];
    if (comps == 4) {
      adapt_quat q = adapt_q_normalize(adapt_q(out[0], out[1], out[2], out[3]));
      out[0] = q.x; out[1] = q.y; out[2] = q.z; out[3] = q.w;
    }
    return;
  }
  const float *a = tr->values + k * comps;
  if (tr->key_count == 1 || tr->interp == ADAPT_INTERP_STEP || u <= 0.0f) {
    /* STEP holds key k until the next key time; u == 1 only at the last key */
    const float *v = (u >= 1.0f && tr->key_count > 1) ? a + comps : a;
    linear_value(v, comps, u, true, out);
    return;
  }
  linear_value(a, comps, u, false, out);
}

bool adapt_sample_validate(const adapt_sample_job *job) {
  return job && job->clip && job->skeleton && job->out && job->clip->joint_count == job->skeleton->joint_count &&
         isfinite(job->time);
}

bool adapt_sample_run(const adapt_sample_job *job) {
  if (!adapt_sample_validate(job)) return false;
  const adapt_clip *clip = job->clip;
  memcpy(job->out, job->skeleton->rest, sizeof(adapt_xform) * (size_t)job->skeleton->joint_count);
  float t = adapt_clip_local_time(clip, job->time, job->loop);
  if (clip->shared_keys) { /* the same interval and fraction for every track (as track_eval would find each) */
    float u;
    int k = find_key(&clip->tracks[0], t, &u);
    bool hold = clip->tracks[0].key_count == 1 || u <= 0.0f;
    for (int i = 0; i < clip->track_count; i++) {
      const adapt_track *tr = &clip->tracks[i];
      adapt_xform *x = &job->out[tr->joint];
      if (tr->channel == ADAPT_CHANNEL_TRANSLATION) linear_value(tr->values + k * 3, 3, u, hold, &x->t.x);
      else linear_value(tr->values + k * 4, 4, u, hold, &x->r.x);
    }
  } else {
    for (int i = 0; i < clip->track_count; i++) {
      const adapt_track *tr = &clip->tracks[i];
      adapt_xform *x = &job->out[tr->joint];
      if (tr->channel == ADAPT_CHANNEL_TRANSLATION) adapt_track_eval(tr, t, &x->t.x);
      else adapt_track_eval(tr, t, &x->r.x);
    }
  }
  if (job->extract_root_motion && clip->has_root_motion) {
    adapt_xform *r = &job->out[clip->root_joint];
    if (job->loop) { /* remove the average travel, keep the sway */
      r->t.x -= clip->root_velocity.x * t;
      r->t.z -= clip->root_velocity.z * t;
    } else {
      r->t.x = clip->root_start.x;
      r->t.z = clip->root_start.z;
    }
  }
  return true;
}

static adapt_vec3 root_at(const adapt_clip *clip, float t) {
  for (int i = 0; i < clip->track_count; i++)
    if (clip->tracks[i].joint == clip->root_joint && clip->tracks[i].channel == ADAPT_CHANNEL_TRANSLATION) {
      float v[3];
      adapt_track_eval(&clip->tracks[i], t, v);
      return adapt_v3(v[0], v[1], v[2]);
    }
  return clip->root_start;
}

adapt_vec3 adapt_clip_root_delta(const adapt_clip *clip, float t0, float t1, bool loop) {
  if (!clip->has_root_motion || t1 <= t0) return adapt_v3(0, 0, 0);
  adapt_vec3 d;
  if (loop) {
    d = adapt_v3_scale(clip->root_velocity, t1 - t0);
  } else {
    d = adapt_v3_sub(root_at(clip, adapt_clip_local_time(clip, t1, false)), root_at(clip, adapt_clip_local_time(clip, t0, false)));
  }
  d.y = 0.0f;
  return d;
}

adapt_clip *adapt_clip_edited(const adapt_clip *c, const adapt_skeleton *s, adapt_track_edit edit, void *ud, bool in_place, adapt_error *err) {
  int n = c->track_count ? c->track_count : 1;
  adapt_track_desc *tracks = calloc((size_t)n, sizeof *tracks);
  float **values = calloc((size_t)n, sizeof *values);
  adapt_clip *out = NULL;
  if (!tracks || !values) { adapt_error_set(err, ADAPT_ERR_NOMEM, "clip '%s': out of memory", c->name); goto done; }
  for (int i = 0; i < c->track_count; i++) {
    const adapt_track *t = &c->tracks[i];
    int comps = t->channel == ADAPT_CHANNEL_TRANSLATION ? 3 : 4, per_key = comps * (t->interp == ADAPT_INTERP_CUBIC ? 3 : 1);
    size_t count = (size_t)t->key_count * (size_t)per_key;
    if (!(values[i] = malloc(sizeof(float) * (count ? count : 1)))) { adapt_error_set(err, ADAPT_ERR_NOMEM, "clip '%s': out of memory", c->name); goto done; }
    memcpy(values[i], t->values, sizeof(float) * count);
    if (edit) edit(t, values[i], count, ud);
    tracks[i] = (adapt_track_desc){t->joint, (adapt_channel)t->channel, (adapt_interp)t->interp, t->key_count, t->times, values[i]};
  }
  adapt_clip_desc d = {c->name, s, c->track_count, tracks, c->duration, in_place};
  out = adapt_clip_make(&d, err);
done:
  for (int i = 0; values && i < c->track_count; i++) free(values[i]);
  free(values);
  free(tracks);
  return out;
}
