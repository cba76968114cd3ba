/*
** adapt_blend.c -- the blend kernel.
**
** Written as two passes per joint over a handful of inputs: find the
** participants and their weight sum, then accumulate. Inputs are few (2..5
** in practice), so the inner loops are short and branch-predictable.
*/
#include "core/adapt_blend.h"

#include <math.h>
#include <string.h>

bool adapt_blend_validate(const adapt_blend_job *job) {
  if (!job || job->joint_count < 0 || job->input_count < 1 || job->input_count > ADAPT_MAX_BLEND_INPUTS ||
      !job->inputs || !job->out || !job->fallback)
    return false;
  for (int i = 0; i < job->input_count; i++)
    if (!job->inputs[i].pose || !(job->inputs[i].weight >= 0)) return false;
  return true;
}

/*
** Fast path: every input covers every joint (covers == NULL) with a weight
** above epsilon, so the normalized weights are the same for all joints. Each
** joint's 7 floats are handled as two 4-wide vectors (t.xyz + q.x, and q),
** loaded unaligned from the packed pose, with a branch-free hemisphere sign.
** GCC/Clang vector extensions: SSE on x86-64, NEON on ARM, scalar elsewhere.
*/
typedef float v4 __attribute__((vector_size(16)));
typedef int32_t v4i __attribute__((vector_size(16)));

static inline v4 load4(const float *p) { v4 v; memcpy(&v, p, sizeof v); return v; }
/* the sum of the lanes, in every lane */
#if defined(__clang__) /* the same lanes, in Clang's spelling */
#define SHUFFLE4(v, a, b, c, d) __builtin_shufflevector((v), (v), a, b, c, d)
#else
#define SHUFFLE4(v, a, b, c, d) __builtin_shuffle((v), (v4i){a, b, c, d})
#endif
static inline v4 splat_sum(v4 v) {
  v += SHUFFLE4(v, 2, 3, 0, 1);
  return v + SHUFFLE4(v, 1, 0, 3, 2);
}

/* The kernel body; with N a compile-time constant the input loop unrolls. */
static inline __attribute__((always_inline)) void blend_uniform_body(const adapt_blend_input *in, int N, const v4 *wv,
                                                                     int joints, adapt_xform *out) {
  const v4i sign_bit = {INT32_MIN, INT32_MIN, INT32_MIN, INT32_MIN};
  const float *pose[ADAPT_MAX_BLEND_INPUTS] = {NULL}; /* the inputs' poses in hand (not read back from in[] each joint) */
  for (int i = 0; i < N; i++) pose[i] = &in[i].pose[0].t.x;
  for (int j = 0; j < joints; j++) {
    const float *p0 = pose[0] + 7 * j;
    v4 q0 = load4(p0 + 3);
    v4 t = load4(p0) * wv[0], q = q0 * wv[0];
    for (int i = 1; i < N; i++) {
      const float *p = pose[i] + 7 * j;
      v4 qi = load4(p + 3);
      /* the sign bit of dot(qi, q0) flips the weight: no branch */
      v4 ws = (v4)((v4i)wv[i] ^ ((v4i)splat_sum(qi * q0) & sign_bit));
      t += load4(p) * wv[i];
      q += qi * ws;
    }
    v4 len2 = splat_sum(q * q);
    float *o = &out[j].t.x;
    if (len2[0] > 0.0f) q *= 1.0f / sqrtf(len2[0]);
    else q = q0;
    /* two overlapping 16-byte stores write the 7 floats: t.xyz (+ a lane
       the second store overwrites), then the quaternion */
    memcpy(o, &t, sizeof t);
    memcpy(o + 3, &q, sizeof q);
  }
}

/*
** Where the processor has AVX2 and FMA (asked once, at run time), two
** joints at a time in eight lanes: joint j's quaternion in lanes 0-3 and
** j+1's in 4-7 (and their translations likewise), each half's dot product
** and length within its own lanes, the weighted sums fused. The same
** arithmetic as the four-lane body but for the fused multiply-adds, which
** round once instead of twice, the hemisphere picked by the dot's sign bit
** (vblendvps: one instruction for the mask-and-flip), and the sum divided by
** its length rather than multiplied by its inverse (so the two paths may
** differ in the last bit; one machine always takes the same one).
*/
#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
typedef float v8 __attribute__((vector_size(32)));
typedef int32_t v8i __attribute__((vector_size(32)));
#if defined(__clang__)
#define SHUFFLE8(v, a, b, c, d, e, f, g, h) __builtin_shufflevector((v), (v), a, b, c, d, e, f, g, h)
#else
#define SHUFFLE8(v, a, b, c, d, e, f, g, h) __builtin_shuffle((v), (v8i){a, b, c, d, e, f, g, h})
#endif
#define ADAPT_BLEND_WIDE 1

__attribute__((target("avx2,fma"))) static inline v8 load2(const float *lo, const float *hi) {
  return (v8)_mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(lo)), _mm_loadu_ps(hi), 1);
}
/* the sum of each half's four lanes, in every lane of that half */
__attribute__((target("avx2,fma"))) static inline v8 half_sums(v8 v) {
  v += SHUFFLE8(v, 2, 3, 0, 1, 6, 7, 4, 5);
  return v + SHUFFLE8(v, 1, 0, 3, 2, 5, 4, 7, 6);
}

__attribute__((target("avx2,fma"), always_inline)) static inline void wide_body(const adapt_blend_input *in, int n, const v8 *wv, int joints,
                                                                                 adapt_xform *out) {
  v8 nwv[ADAPT_MAX_BLEND_INPUTS]; /* the weights negated: what a rotation in the other hemisphere is summed with */
  const float *pose[ADAPT_MAX_BLEND_INPUTS]; /* the inputs' poses in hand (not read back from in[] each joint) */
  for (int i = 0; i < n; i++) nwv[i] = -wv[i], pose[i] = &in[i].pose[0].t.x;
  for (int j = 0; j + 1 < joints; j += 2) {
    const float *p0 = pose[0] + 7 * j;
    v8 q0 = load2(p0 + 3, p0 + 10);
    v8 t = load2(p0, p0 + 7) * wv[0], q = q0 * wv[0];
    for (int i = 1; i < n; i++) {
      const float *p = pose[i] + 7 * j;
      v8 qi = load2(p + 3, p + 10);
      v8 ws = (v8)_mm256_blendv_ps((__m256)wv[i], (__m256)nwv[i], (__m256)half_sums(qi * q0)); /* the hemisphere, per joint: the dot's sign picks */
      t = (v8)_mm256_fmadd_ps((__m256)load2(p, p + 7), (__m256)wv[i], (__m256)t);
      q = (v8)_mm256_fmadd_ps((__m256)qi, (__m256)ws, (__m256)q);
    }
    v8 len2 = half_sums(q * q);
    v8i ok = (v8i)(len2 > (v8){0, 0, 0, 0, 0, 0, 0, 0});
    /* divided by the length (a square root and a division, not rsqrt's estimate: that costs more here) */
    v8 unit = q / (v8)_mm256_sqrt_ps((__m256)len2);
    q = (v8)(((v8i)unit & ok) | ((v8i)q0 & ~ok));
    float *o = &out[j].t.x; /* t of j, its quaternion, then j+1's: each 16-byte store overwrites the lane the one before it spilled */
    memcpy(o, &t, 16);
    memcpy(o + 3, &q, 16);
    memcpy(o + 7, (const char *)&t + 16, 16);
    memcpy(o + 10, (const char *)&q + 16, 16);
  }
}

/* With n a constant in each case the input loop unrolls (as the four-lane body's). */
__attribute__((target("avx2,fma"))) static void blend_uniform_wide(const adapt_blend_input *in, int n, const float *w, int joints,
                                                                    adapt_xform *out) {
  v8 wv[ADAPT_MAX_BLEND_INPUTS];
  for (int i = 0; i < n; i++) wv[i] = (v8){w[i], w[i], w[i], w[i], w[i], w[i], w[i], w[i]};
  switch (n) {
    case 2: wide_body(in, 2, wv, joints, out); break;
    case 3: wide_body(in, 3, wv, joints, out); break;
    case 4: wide_body(in, 4, wv, joints, out); break;
    case 5: wide_body(in, 5, wv, joints, out); break;
    default: wide_body(in, n, wv, joints, out); break;
  }
}

static bool wide_kernel(void) {
  static int have = -1; /* asked once; a second thread asking too finds the same answer */
  if (have < 0) {
    __builtin_cpu_init();
    have = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }
  return have == 1;
}
#endif

static void blend_uniform(const adapt_blend_job *job, const float *w) {
  const int n = job->input_count, joints = job->joint_count;
  const adapt_blend_input *in = job->inputs;
  if (joints <= 0) return;
  v4 wv[ADAPT_MAX_BLEND_INPUTS] = {{0}};
  for (int i = 0; i < n; i++) wv[i] = (v4){w[i], w[i], w[i], w[i]};
#ifdef ADAPT_BLEND_WIDE
  if (joints >= 2 && wide_kernel()) {
    blend_uniform_wide(in, n, w, joints, job->out);
    if (joints & 1) { /* the last joint alone, four lanes */
      adapt_blend_input last[ADAPT_MAX_BLEND_INPUTS] = {{0}};
      for (int i = 0; i < n; i++) { last[i] = in[i]; last[i].pose = in[i].pose + (joints - 1); }
      blend_uniform_body(last, n, wv, 1, job->out + (joints - 1));
    }
  } else
#endif
  switch (n) { /* every load and store stays inside its joint's 28 bytes */
    case 2: blend_uniform_body(in, 2, wv, joints, job->out); break;
    case 3: blend_uniform_body(in, 3, wv, joints, job->out); break;
    case 4: blend_uniform_body(in, 4, wv, joints, job->out); break;
    case 5: blend_uniform_body(in, 5, wv, joints, job->out); break;
    default: blend_uniform_body(in, n, wv, joints, job->out); break;
  }
  if (job->out_covers) memset(job->out_covers, 1, (size_t)joints);
  if (job->out_weights)
    for (int j = 0; j < joints; j++) memcpy(job->out_weights + (size_t)j * n, w, sizeof(float) * (size_t)n);
}

/* The general path's sums at one joint: each weighted input added in the
** hemisphere of ref (the first weighted input's rotation), then stored
** normalised (a sum cancelled to zero keeps ref). */
typedef struct joint_sum { float px, py, pz, qx, qy, qz, qw; } joint_sum;
static inline void sum_add(joint_sum *a, const adapt_xform *x, float w, adapt_quat ref) {
  a->px += w * x->t.x; a->py += w * x->t.y; a->pz += w * x->t.z;
  float wq = (x->r.x * ref.x + x->r.y * ref.y + x->r.z * ref.z + x->r.w * ref.w) < 0.0f ? -w : w;
  a->qx += wq * x->r.x; a->qy += wq * x->r.y; a->qz += wq * x->r.z; a->qw += wq * x->r.w;
}
static inline void sum_store(const joint_sum *a, adapt_quat ref, adapt_xform *o) {
  float len2 = a->qx * a->qx + a->qy * a->qy + a->qz * a->qz + a->qw * a->qw, s = len2 > 0.0f ? 1.0f / sqrtf(len2) : 0.0f;
  o->t.x = a->px; o->t.y = a->py; o->t.z = a->pz;
  if (s > 0.0f) { o->r.x = a->qx * s; o->r.y = a->qy * s; o->r.z = a->qz * s; o->r.w = a->qw * s; }
  else o->r = ref; /* opposite rotations cancelled exactly: keep the first */
}

/*
** A layer over a body: two inputs, the first covering every joint, the
** second some (a gaze, a reach, a gesture over the whole body). The body
** is copied whole and only the layer's joints blended, with the general
** path's arithmetic for them (so the result is the general path's to the
** bit): both weighted, their weighted sum in the body's hemisphere; the body
** faded out, the layer's own. A blend with a per-joint debug view takes the
** general path.
*/
static void blend_layer(const adapt_blend_job *job) {
  const adapt_blend_input *body = &job->inputs[0], *layer = &job->inputs[1];
  const int joints = job->joint_count;
  memcpy(job->out, body->pose, sizeof(adapt_xform) * (size_t)joints);
  if (job->out_covers) memset(job->out_covers, 1, (size_t)joints);
  const uint8_t *cv = layer->covers;
  if (!(body->weight > ADAPT_WEIGHT_EPSILON)) {
    for (int j = 0; j < joints; j++)
      if (cv[j]) job->out[j] = layer->pose[j];
    return;
  }
  const float inv = 1.0f / (body->weight + layer->weight), w0 = body->weight * inv, w1 = layer->weight * inv;
  for (int j = 0; j < joints; j++) {
    if (!cv[j]) continue;
    const adapt_quat ref = body->pose[j].r;
    joint_sum a = {0, 0, 0, 0, 0, 0, 0};
    sum_add(&a, &body->pose[j], w0, ref);
    sum_add(&a, &layer->pose[j], w1, ref);
    sum_store(&a, ref, &job->out[j]);
  }
}

bool adapt_blend_run(const adapt_blend_job *job) {
  if (!adapt_blend_validate(job)) return false;
  const int n = job->input_count, joints = job->joint_count;
  const adapt_blend_input *in = job->inputs;
  bool uniform = true;
  float wsum_all = 0.0f;
  for (int i = 0; i < n && uniform; i++) {
    uniform = !in[i].covers && in[i].weight > ADAPT_WEIGHT_EPSILON;
    wsum_all += in[i].weight;
  }
  if (n == 1) { /* one input: its pose where it covers, the fallback elsewhere (a layer whose choreographer is off) */
    const adapt_xform *p = in[0].pose;
    const uint8_t *cv = in[0].covers;
    if (!cv) memcpy(job->out, p, sizeof(adapt_xform) * (size_t)joints);
    else for (int j = 0; j < joints; j++) job->out[j] = cv[j] ? p[j] : job->fallback[j];
    if (job->out_covers) {
      if (!cv) memset(job->out_covers, 1, (size_t)joints);
      else for (int j = 0; j < joints; j++) job->out_covers[j] = cv[j] != 0;
    }
    if (job->out_weights)
      for (int j = 0; j < joints; j++) job->out_weights[j] = !cv || cv[j] ? 1.0f : 0.0f;
    return true;
  }
  if (n == 2 && !in[0].covers && in[1].covers && in[1].weight > ADAPT_WEIGHT_EPSILON && !job->out_weights) {
    blend_layer(job);
    return true;
  }
  if (uniform) {
    float w[ADAPT_MAX_BLEND_INPUTS];
    for (int i = 0; i < n; i++) w[i] = in[i].weight / wsum_all;
    blend_uniform(job, w);
    return true;
  }
  for (int j = 0; j < joints; j++) {
    float wsum = 0.0f;
    int first = -1, count = 0, any = -1;
    for (int i = 0; i < n; i++) {
      if (in[i].covers && !in[i].covers[j]) continue;
      if (any < 0) any = i;
      if (in[i].weight > ADAPT_WEIGHT_EPSILON) {
        if (first < 0) first = i;
        wsum += in[i].weight;
        count++;
      }
    }
    if (job->out_weights)
      for (int i = 0; i < n; i++) job->out_weights[j * n + i] = 0.0f;
    if (first < 0) { /* no weighted participant: first covering input, else rest */
      job->out[j] = any >= 0 ? in[any].pose[j] : job->fallback[j];
      if (job->out_covers) job->out_covers[j] = any >= 0;
      if (job->out_weights && any >= 0) job->out_weights[j * n + any] = 1.0f;
      continue;
    }
    if (job->out_covers) job->out_covers[j] = 1;
    if (count == 1) {
      job->out[j] = in[first].pose[j];
      if (job->out_weights) job->out_weights[j * n + first] = 1.0f;
      continue;
    }
    const float inv = 1.0f / wsum;
    const adapt_quat ref = in[first].pose[j].r;
    joint_sum a = {0, 0, 0, 0, 0, 0, 0};
    for (int i = first; i < n; i++) {
      if ((in[i].covers && !in[i].covers[j]) || !(in[i].weight > ADAPT_WEIGHT_EPSILON)) continue;
      float w = in[i].weight * inv;
      if (job->out_weights) job->out_weights[j * n + i] = w;
      sum_add(&a, &in[i].pose[j], w, ref);
    }
    sum_store(&a, ref, &job->out[j]);
  }
  return true;
}
