/*
** adapt_clip.c -- clip builder and sampling.
*/
#include "core/adapt_clip.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

static int channel_comps(int channel) { return channel == ADAPT_CHANNEL_ROTATION ? 4 : 3; }

/* One lane of a clip's batch: track tr's keys into lane `lane` of the
** groups at float `base` of each key (comps floats a lane). */
static void batch_lane(adapt_clip *clip, float *keys, int base, int comps, int lane, const adapt_track *tr) {
  int g = lane / 4, l = lane % 4;
  for (int k = 0; k < tr->key_count; k++)
    for (int c = 0; c < comps; c++) keys[(size_t)k * (size_t)clip->key_stride + (size_t)(base + g * comps * 4 + c * 4 + l)] = tr->values[k * comps + c];
}

/* Fills a shared_keys clip's batch (adapt_clip.h): the rotation tracks,
** then the translation tracks, in track order, four to a group. */
static void batch(adapt_clip *clip, float *keys, int16_t *joints, int rot_groups, int trans_groups) {
  clip->batched = keys;
  clip->batch_joints = joints;
  clip->rot_groups = rot_groups;
  clip->trans_groups = trans_groups;
  clip->key_stride = rot_groups * 16 + trans_groups * 12;
  for (int pass = 0; pass < 2; pass++) {
    int channel = pass == 0 ? ADAPT_CHANNEL_ROTATION : ADAPT_CHANNEL_TRANSLATION, comps = channel_comps(channel);
    int base = pass == 0 ? 0 : rot_groups * 16, lane = 0;
    int16_t *lanes = joints + (pass == 0 ? 0 : rot_groups * 4);
    const adapt_track *first = NULL; /* of the group being filled */
    for (int i = 0; i < clip->track_count; i++) {
      const adapt_track *tr = &clip->tracks[i];
      if (tr->channel != channel) continue;
      if (lane % 4 == 0) first = tr;
      lanes[lane] = tr->joint;
      batch_lane(clip, keys, base, comps, lane++, tr);
    }
    for (; lane % 4; lane++) { /* the last group's spare lanes: its first track again, stored nowhere */
      lanes[lane] = -1;
      batch_lane(clip, keys, base, comps, lane, first);
    }
  }
}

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
  /* baked clips key every channel at the same times: then one search serves
     all, and the keys are batched four tracks at a time for sampling */
  bool shared = d->track_count > 0;
  int rots = 0, trans = 0;
  for (int i = 0; shared && i < d->track_count; i++) {
    const adapt_track_desc *a = &d->tracks[0], *b = &d->tracks[i];
    shared = b->interp == ADAPT_INTERP_LINEAR && b->key_count == a->key_count && !memcmp(b->times, a->times, sizeof(float) * (size_t)a->key_count);
    if (b->channel == ADAPT_CHANNEL_ROTATION) rots++; else trans++;
  }
  int rot_groups = shared ? (rots + 3) / 4 : 0, trans_groups = shared ? (trans + 3) / 4 : 0;
  int stride = rot_groups * 16 + trans_groups * 12, keys = shared ? d->tracks[0].key_count : 0;
  size_t head = sizeof(adapt_clip) + sizeof(adapt_track) * (size_t)d->track_count + sizeof(float) * floats;
  head = (head + 15) & ~(size_t)15; /* the batch on a 16-byte boundary */
  size_t sz = head + sizeof(float) * (size_t)keys * (size_t)stride + sizeof(int16_t) * (size_t)(rot_groups + trans_groups) * 4;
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
  clip->shared_keys = shared;
  if (shared) batch(clip, (float *)(mem + head), (int16_t *)(mem + head + sizeof(float) * (size_t)keys * (size_t)stride), rot_groups,
                    trans_groups);
  return clip;
}

void adapt_clip_destroy(adapt_clip *clip) { free(clip); }

float adapt_clip_local_time(const adapt_clip *clip, float t, bool loop) {
  float d = clip->duration;
  if (!(d > 0)) return 0.0f;
  if (loop) {
    if (t >= 0 && t < d) return t; /* already inside (fmodf would return it unchanged) */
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

static inline adapt_f4 load4(const float *p) { adapt_f4 v; memcpy(&v, p, sizeof v); return v; }

/* 1 / sqrt per lane, as adapt_q_normalize has it (a square root and a
   division, not an estimate) */
static inline adapt_f4 inv_sqrt4(adapt_f4 v) {
#if defined(__SSE__)
  return (adapt_f4){1, 1, 1, 1} / (adapt_f4)_mm_sqrt_ps((__m128)v);
#else
  return (adapt_f4){1.0f / sqrtf(v[0]), 1.0f / sqrtf(v[1]), 1.0f / sqrtf(v[2]), 1.0f / sqrtf(v[3])};
#endif
}

/* One group of four rotation tracks at keys a and b (the group's 16 floats
** in each) and fraction u, into lanes q[0..3] = x, y, z, w: each lane does
** linear_value's arithmetic in its order (the hemisphere flip, the lerp,
** the normalisation with a zero length giving the identity); hold: a as
** stored. So the results are adapt_track_eval's to the bit. */
static inline void rot_lanes(const float *a, const float *b, float u, bool hold, adapt_f4 q[4]) {
  const adapt_i4 sign = {INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN};
  adapt_f4 x = load4(a), y = load4(a + 4), z = load4(a + 8), w = load4(a + 12);
  if (!hold) {
    adapt_f4 bx = load4(b), by = load4(b + 4), bz = load4(b + 8), bw = load4(b + 12);
    adapt_i4 flip = (x * bx + y * by + z * bz + w * bw < 0) & sign;
    bx = (adapt_f4)((adapt_i4)bx ^ flip), by = (adapt_f4)((adapt_i4)by ^ flip);
    bz = (adapt_f4)((adapt_i4)bz ^ flip), bw = (adapt_f4)((adapt_i4)bw ^ flip);
    x = x + (bx - x) * u, y = y + (by - y) * u, z = z + (bz - z) * u, w = w + (bw - w) * u;
    adapt_f4 len2 = x * x + y * y + z * z + w * w;
    adapt_i4 ok = len2 > 0;
    adapt_f4 inv = inv_sqrt4(len2);
    x = (adapt_f4)((adapt_i4)(x * inv) & ok), y = (adapt_f4)((adapt_i4)(y * inv) & ok), z = (adapt_f4)((adapt_i4)(z * inv) & ok);
    w = (adapt_f4)(((adapt_i4)(w * inv) & ok) | ((adapt_i4)(adapt_f4){1, 1, 1, 1} & ~ok));
  }
  q[0] = x, q[1] = y, q[2] = z, q[3] = w;
}

/* The four quaternions out of lanes q into out by joint (-1: stored nowhere). */
static inline void store_rot_lanes(const adapt_f4 q[4], const int16_t *joint, adapt_xform *out) {
  adapt_f4 xy_lo = ADAPT_F4_MERGE(q[0], q[1], 0, 4, 1, 5), zw_lo = ADAPT_F4_MERGE(q[2], q[3], 0, 4, 1, 5);
  adapt_f4 xy_hi = ADAPT_F4_MERGE(q[0], q[1], 2, 6, 3, 7), zw_hi = ADAPT_F4_MERGE(q[2], q[3], 2, 6, 3, 7);
  adapt_f4 r[4] = {ADAPT_F4_MERGE(xy_lo, zw_lo, 0, 1, 4, 5), ADAPT_F4_MERGE(xy_lo, zw_lo, 2, 3, 6, 7),
                   ADAPT_F4_MERGE(xy_hi, zw_hi, 0, 1, 4, 5), ADAPT_F4_MERGE(xy_hi, zw_hi, 2, 3, 6, 7)};
  for (int l = 0; l < 4; l++)
    if (joint[l] >= 0) memcpy(&out[joint[l]].r, &r[l], sizeof(adapt_quat));
}

/* One group of four translation tracks, lerped (hold: a as stored). */
static inline void trans_lanes(const float *a, const float *b, float u, bool hold, adapt_f4 t[3]) {
  adapt_f4 x = load4(a), y = load4(a + 4), z = load4(a + 8);
  if (!hold) x = x + (load4(b) - x) * u, y = y + (load4(b + 4) - y) * u, z = z + (load4(b + 8) - z) * u;
  t[0] = x, t[1] = y, t[2] = z;
}

static inline void store_trans_lanes(const adapt_f4 t[3], const int16_t *joint, adapt_xform *out) {
  for (int l = 0; l < 4; l++)
    if (joint[l] >= 0) out[joint[l]].t = adapt_v3(t[0][l], t[1][l], t[2][l]);
}

/* A shared_keys clip at key k and fraction u (hold: key k as stored) into
** out, by joint, from the batch (test_clip batched_matches_tracks). */
static void sample_batched(const adapt_clip *clip, int k, float u, bool hold, adapt_xform *out) {
  const float *a = clip->batched + (size_t)k * (size_t)clip->key_stride, *b = hold ? a : a + clip->key_stride;
  const int16_t *joint = clip->batch_joints;
  for (int g = 0; g < clip->rot_groups; g++, a += 16, b += 16, joint += 4) {
    adapt_f4 q[4];
    rot_lanes(a, b, u, hold, q);
    store_rot_lanes(q, joint, out);
  }
  for (int g = 0; g < clip->trans_groups; g++, a += 12, b += 12, joint += 4) {
    adapt_f4 t[3];
    trans_lanes(a, b, u, hold, t);
    store_trans_lanes(t, joint, out);
  }
}

bool adapt_sample_run(const adapt_sample_job *job) {
  if (!adapt_sample_validate(job)) return false;
  const adapt_clip *clip = job->clip;
  memcpy(job->out, job->skeleton->rest, sizeof(adapt_xform) * (size_t)job->skeleton->joint_count);
  float t = adapt_clip_local_time(clip, job->time, job->loop);
  if (clip->shared_keys) { /* the same interval and fraction for every track (as track_eval would find each) */
    float u;
    int k = find_key(&clip->tracks[0], t, &u);
    sample_batched(clip, k, u, clip->tracks[0].key_count == 1 || u <= 0.0f, job->out);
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
