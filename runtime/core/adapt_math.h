/*
** adapt_math.h -- vectors, quaternions, rigid transforms and 4x4 matrices.
**
** Conventions (fixed for the whole runtime):
**   - right-handed, Y up, a character faces +Z at heading 0, its left is +X;
**   - units are metres and radians;
**   - quaternions are (x, y, z, w), Hamilton product, unit length unless said;
**   - matrices are column-major float[16] (OpenGL / glTF layout): m[12..14] is
**     the translation.
** All functions are pure; none allocates.
*/
#ifndef ADAPT_MATH_H
#define ADAPT_MATH_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

typedef struct adapt_vec3 { float x, y, z; } adapt_vec3;
typedef struct adapt_quat { float x, y, z, w; } adapt_quat;

/* A rigid transform: rotate by r, then translate by t. 7 floats, the pose
** layout of DESIGN section 3. */
typedef struct adapt_xform { adapt_vec3 t; adapt_quat r; } adapt_xform;

#define ADAPT_PI 3.14159265358979323846f

static inline adapt_vec3 adapt_v3(float x, float y, float z) { adapt_vec3 v = {x, y, z}; return v; }
static inline adapt_vec3 adapt_v3_add(adapt_vec3 a, adapt_vec3 b) { return adapt_v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline adapt_vec3 adapt_v3_sub(adapt_vec3 a, adapt_vec3 b) { return adapt_v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline adapt_vec3 adapt_v3_scale(adapt_vec3 a, float s) { return adapt_v3(a.x * s, a.y * s, a.z * s); }
static inline float adapt_v3_dot(adapt_vec3 a, adapt_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline adapt_vec3 adapt_v3_cross(adapt_vec3 a, adapt_vec3 b) {
  return adapt_v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
static inline adapt_vec3 adapt_v3_lerp(adapt_vec3 a, adapt_vec3 b, float t) {
  return adapt_v3(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t);
}
static inline float adapt_v3_length(adapt_vec3 a) { return sqrtf(adapt_v3_dot(a, a)); }
/* atan2 within 2e-6 rad (a minimax polynomial on [0, 1] and octant
** folding): for solvers that take several a step; atan2(0, 0) is 0. */
static inline float adapt_atan2_fast(float y, float x) {
  float ax = x < 0 ? -x : x, ay = y < 0 ? -y : y, mx = ax > ay ? ax : ay, mn = ax > ay ? ay : ax;
  if (mx == 0) return 0;
  float a = mn / mx, s = a * a;
  float r = a * (0.99997726f + s * (-0.33262347f + s * (0.19354346f + s * (-0.11643287f + s * (0.05265332f + s * -0.01172120f)))));
  if (ay > ax) r = 1.57079633f - r;
  if (x < 0) r = 3.14159265f - r;
  return y < 0 ? -r : r;
}
/* zero vector stays zero */
static inline adapt_vec3 adapt_v3_normalize(adapt_vec3 a) {
  float len = adapt_v3_length(a);
  return len > 0.0f ? adapt_v3_scale(a, 1.0f / len) : a;
}

static inline adapt_quat adapt_q(float x, float y, float z, float w) { adapt_quat q = {x, y, z, w}; return q; }
static inline adapt_quat adapt_q_identity(void) { return adapt_q(0, 0, 0, 1); }
static inline float adapt_q_dot(adapt_quat a, adapt_quat b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
static inline adapt_quat adapt_q_conj(adapt_quat q) { return adapt_q(-q.x, -q.y, -q.z, q.w); }
/* a then... : rotates by b first, then a (inline: the hot loops live on it;
** four lanes at a time where the compiler has vectors, below) */
static inline adapt_quat adapt_q_mul(adapt_quat a, adapt_quat b);
/* zero quaternion becomes identity (inline, as the products: every pose
** kernel ends a joint with it) */
static inline adapt_quat adapt_q_normalize(adapt_quat q) {
  float len2 = adapt_q_dot(q, q);
  if (!(len2 > 0.0f)) return adapt_q_identity();
  float inv = 1.0f / sqrtf(len2);
  return adapt_q(q.x * inv, q.y * inv, q.z * inv, q.w * inv);
}
adapt_quat adapt_q_axis_angle(adapt_vec3 axis, float angle); /* axis need not be unit */
adapt_quat adapt_q_euler_xyz(float x, float y, float z);     /* R = Rz * Ry * Rx (x applied first) */
adapt_quat adapt_q_from_to(adapt_vec3 from, adapt_vec3 to);  /* shortest arc; inputs need not be unit */
static inline adapt_vec3 adapt_q_rotate(adapt_quat q, adapt_vec3 v) {
  /* v' = v + 2w(u x v) + 2 u x (u x v), u = q.xyz */
  adapt_vec3 u = adapt_v3(q.x, q.y, q.z);
  adapt_vec3 t = adapt_v3_scale(adapt_v3_cross(u, v), 2.0f);
  return adapt_v3_add(adapt_v3_add(v, adapt_v3_scale(t, q.w)), adapt_v3_cross(u, t));
}
/* q's own axes: q rotating +X, +Y, +Z (a third of adapt_q_rotate's work) */
static inline adapt_vec3 adapt_q_axis_x(adapt_quat q) {
  return adapt_v3(1.0f - 2.0f * (q.y * q.y + q.z * q.z), 2.0f * (q.x * q.y + q.w * q.z), 2.0f * (q.x * q.z - q.w * q.y));
}
static inline adapt_vec3 adapt_q_axis_y(adapt_quat q) {
  return adapt_v3(2.0f * (q.x * q.y - q.w * q.z), 1.0f - 2.0f * (q.x * q.x + q.z * q.z), 2.0f * (q.y * q.z + q.w * q.x));
}
static inline adapt_vec3 adapt_q_axis_z(adapt_quat q) {
  return adapt_v3(2.0f * (q.x * q.z + q.w * q.y), 2.0f * (q.y * q.z - q.w * q.x), 1.0f - 2.0f * (q.x * q.x + q.y * q.y));
}
/* shortest path, normalized */
static inline adapt_quat adapt_q_nlerp(adapt_quat a, adapt_quat b, float t) {
  if (adapt_q_dot(a, b) < 0.0f) b = adapt_q(-b.x, -b.y, -b.z, -b.w);
  return adapt_q_normalize(adapt_q(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t,
                                   a.z + (b.z - a.z) * t, a.w + (b.w - a.w) * t));
}
adapt_quat adapt_q_slerp(adapt_quat a, adapt_quat b, float t); /* shortest path */
float adapt_q_angle(adapt_quat a, adapt_quat b);             /* angle between rotations, [0, pi] */
float adapt_q_yaw(adapt_quat q);                             /* heading about +Y of q's +Z axis */

/*
** Weighted blend of n unit quaternions (DESIGN section 3): every q[i] whose dot
** with q[0] is negative is flipped, the weighted sum is taken and normalized.
** Weights need not sum to one (normalization makes the scale irrelevant).
** With n == 0 or all weights zero the result is the identity.
*/
adapt_quat adapt_q_blend(const adapt_quat *q, const float *w, int n);

static inline adapt_xform adapt_xform_identity(void) {
  adapt_xform x = {{0, 0, 0}, {0, 0, 0, 1}};
  return x;
}
/* Four lanes of floats in GCC's and Clang's vector extensions (SSE on
** x86-64, NEON on ARM, lowered to scalar code elsewhere; the blend kernel
** uses them too): a quaternion as x y z w, a vector as x y z 0. */
typedef float adapt_f4 __attribute__((vector_size(16)));
typedef int adapt_i4 __attribute__((vector_size(16)));
/* lanes of v in a new order; ADAPT_F4_MERGE picks from u (0..3) and v (4..7) */
#if defined(__clang__)
#define ADAPT_F4_SWIZZLE(v, a, b, c, d) __builtin_shufflevector((v), (v), a, b, c, d)
#define ADAPT_F4_MERGE(u, v, a, b, c, d) __builtin_shufflevector((u), (v), a, b, c, d)
#else
#define ADAPT_F4_SWIZZLE(v, a, b, c, d) __builtin_shuffle((v), (adapt_i4){a, b, c, d})
#define ADAPT_F4_MERGE(u, v, a, b, c, d) __builtin_shuffle((u), (v), (adapt_i4){a, b, c, d})
#endif
static inline adapt_f4 adapt_f4_quat(adapt_quat q) { return (adapt_f4){q.x, q.y, q.z, q.w}; }
static inline adapt_f4 adapt_f4_vec3(adapt_vec3 v) { return (adapt_f4){v.x, v.y, v.z, 0}; }
static inline adapt_quat adapt_f4_as_quat(adapt_f4 v) { return adapt_q(v[0], v[1], v[2], v[3]); }
static inline adapt_vec3 adapt_f4_as_vec3(adapt_f4 v) { adapt_vec3 r = {v[0], v[1], v[2]}; return r; }
static inline adapt_f4 adapt_f4_cross(adapt_f4 a, adapt_f4 b) {
  return ADAPT_F4_SWIZZLE(a, 1, 2, 0, 3) * ADAPT_F4_SWIZZLE(b, 2, 0, 1, 3) - ADAPT_F4_SWIZZLE(a, 2, 0, 1, 3) * ADAPT_F4_SWIZZLE(b, 1, 2, 0, 3);
}
/* the Hamilton product, term by term as the scalar definition adds them */
static inline adapt_f4 adapt_f4_qmul(adapt_f4 pr, adapt_f4 cr) {
  const adapt_i4 s2 = {0, INT32_MIN, 0, INT32_MIN}, s3 = {0, 0, INT32_MIN, INT32_MIN}, s4 = {INT32_MIN, 0, 0, INT32_MIN};
  adapt_f4 q = ADAPT_F4_SWIZZLE(pr, 3, 3, 3, 3) * cr;
  q += (adapt_f4)((adapt_i4)(ADAPT_F4_SWIZZLE(pr, 0, 0, 0, 0) * ADAPT_F4_SWIZZLE(cr, 3, 2, 1, 0)) ^ s2);
  q += (adapt_f4)((adapt_i4)(ADAPT_F4_SWIZZLE(pr, 1, 1, 1, 1) * ADAPT_F4_SWIZZLE(cr, 2, 3, 0, 1)) ^ s3);
  q += (adapt_f4)((adapt_i4)(ADAPT_F4_SWIZZLE(pr, 2, 2, 2, 2) * ADAPT_F4_SWIZZLE(cr, 1, 0, 3, 2)) ^ s4);
  return q;
}
/* a vector's dot product and length (the first three lanes); a quaternion's
** conjugate, and the quaternion normalised as adapt_q_normalize does it */
static inline float adapt_f4_dot3(adapt_f4 a, adapt_f4 b) { adapt_f4 p = a * b; return p[0] + p[1] + p[2]; }
static inline float adapt_f4_length3(adapt_f4 a) { return sqrtf(adapt_f4_dot3(a, a)); }
static inline adapt_f4 adapt_f4_conj(adapt_f4 q) { return q * (adapt_f4){-1, -1, -1, 1}; }
static inline adapt_f4 adapt_f4_unit(adapt_f4 q) {
  float len2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return len2 > 0.0f ? q * (1.0f / sqrtf(len2)) : (adapt_f4){0, 0, 0, 1};
}
/* v (x y z 0) turned by the unit quaternion q: v + w (2 u x v) + u x (2 u x v),
** u = q's vector part, in adapt_q_rotate's order of operations */
static inline adapt_f4 adapt_f4_rotate(adapt_f4 q, adapt_f4 v) {
  adapt_f4 u = q;
  u[3] = 0;
  adapt_f4 t = adapt_f4_cross(u, v) * 2.0f;
  return (v + t * q[3]) + adapt_f4_cross(u, t);
}

/* child expressed in parent: p.t + p.r c.t, p.r c.r. Where the processor
** has four-lane vectors (SSE here, NEON on ARM) in those lanes, in the
** scalar code's order of operations, so the results are the same to the
** bit: every local-to-model walk and IK refresh lives on it. */
#if defined(__SSE2__) || defined(__ARM_NEON)
static inline adapt_quat adapt_q_mul(adapt_quat a, adapt_quat b) {
  return adapt_f4_as_quat(adapt_f4_qmul(adapt_f4_quat(a), adapt_f4_quat(b)));
}
static inline adapt_xform adapt_xform_mul(adapt_xform p, adapt_xform c) {
  adapt_f4 pr = adapt_f4_quat(p.r);
  adapt_f4 moved = adapt_f4_vec3(p.t) + adapt_f4_rotate(pr, adapt_f4_vec3(c.t));
  adapt_f4 q = adapt_f4_qmul(pr, adapt_f4_quat(c.r));
  adapt_xform out = {{moved[0], moved[1], moved[2]}, {q[0], q[1], q[2], q[3]}};
  return out;
}
#else
static inline adapt_quat adapt_q_mul(adapt_quat a, adapt_quat b) {
  return adapt_q(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
                 a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                 a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
                 a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);
}
static inline adapt_xform adapt_xform_mul(adapt_xform p, adapt_xform c) {
  adapt_xform out;
  out.t = adapt_v3_add(p.t, adapt_q_rotate(p.r, c.t));
  out.r = adapt_q_mul(p.r, c.r);
  return out;
}
#endif
adapt_xform adapt_xform_inverse(adapt_xform x);
/* p (in x's frame) where x puts it (inline: the per-step world points use it) */
static inline adapt_vec3 adapt_xform_point(adapt_xform x, adapt_vec3 p) { return adapt_v3_add(x.t, adapt_q_rotate(x.r, p)); }

/* a wrapped to [-pi, pi], the value remainderf(a, 2 pi) gives, for any finite
** a: inside it is itself, up to a lap and a quarter out one exact correction
** (the difference of two angles in [-pi, pi] is), further the library call */
static inline float adapt_wrap_angle(float a) {
  if (a >= -ADAPT_PI && a <= ADAPT_PI) return a;
  if (a > ADAPT_PI && a < 2.5f * ADAPT_PI) return a - 2 * ADAPT_PI;
  if (a < -ADAPT_PI && a > -2.5f * ADAPT_PI) return a + 2 * ADAPT_PI;
  return remainderf(a, 2 * ADAPT_PI);
}

/* 4x4 column-major matrices. */
void adapt_m4_identity(float m[16]);
void adapt_m4_mul(float out[16], const float a[16], const float b[16]); /* out = a*b; out may alias */
void adapt_m4_from_trs(float m[16], adapt_vec3 t, adapt_quat r, adapt_vec3 s);
bool adapt_m4_invert(float out[16], const float m[16]);              /* false when singular */
adapt_vec3 adapt_m4_point(const float m[16], adapt_vec3 p);
adapt_quat adapt_m4_rotation(const float m[16]);   /* rotation of m with scale removed */
/* Splits an affine TRS matrix (no shear) into its parts. */
void adapt_m4_decompose(const float m[16], adapt_vec3 *t, adapt_quat *r, adapt_vec3 *s);
void adapt_m4_perspective(float m[16], float fovy, float aspect, float znear, float zfar);
void adapt_m4_look_at(float m[16], adapt_vec3 eye, adapt_vec3 target, adapt_vec3 up);

#endif
