/*
** adapt_math.c -- see adapt_math.h for conventions.
*/
#include "core/adapt_math.h"

#include <math.h>
#include <string.h>

adapt_quat adapt_q_axis_angle(adapt_vec3 axis, float angle) {
  adapt_vec3 n = adapt_v3_normalize(axis);
  float s = sinf(angle * 0.5f);
  return adapt_q(n.x * s, n.y * s, n.z * s, cosf(angle * 0.5f));
}

adapt_quat adapt_q_euler_xyz(float x, float y, float z) {
  adapt_quat qx = adapt_q_axis_angle(adapt_v3(1, 0, 0), x);
  adapt_quat qy = adapt_q_axis_angle(adapt_v3(0, 1, 0), y);
  adapt_quat qz = adapt_q_axis_angle(adapt_v3(0, 0, 1), z);
  return adapt_q_mul(qz, adapt_q_mul(qy, qx));
}

adapt_quat adapt_q_from_to(adapt_vec3 from, adapt_vec3 to) {
  adapt_vec3 a = adapt_v3_normalize(from), b = adapt_v3_normalize(to);
  float d = adapt_v3_dot(a, b);
  if (d < -0.999999f) { /* opposite: any perpendicular axis */
    adapt_vec3 axis = adapt_v3_cross(adapt_v3(1, 0, 0), a);
    if (adapt_v3_dot(axis, axis) < 1e-6f) axis = adapt_v3_cross(adapt_v3(0, 1, 0), a);
    return adapt_q_axis_angle(axis, ADAPT_PI);
  }
  adapt_vec3 c = adapt_v3_cross(a, b);
  return adapt_q_normalize(adapt_q(c.x, c.y, c.z, 1.0f + d));
}

adapt_quat adapt_q_slerp(adapt_quat a, adapt_quat b, float t) {
  float d = adapt_q_dot(a, b);
  if (d < 0.0f) { b = adapt_q(-b.x, -b.y, -b.z, -b.w); d = -d; }
  if (d > 0.9995f) return adapt_q_nlerp(a, b, t);
  float th = acosf(d), s = sinf(th);
  float wa = sinf((1.0f - t) * th) / s, wb = sinf(t * th) / s;
  return adapt_q(a.x * wa + b.x * wb, a.y * wa + b.y * wb, a.z * wa + b.z * wb, a.w * wa + b.w * wb);
}

float adapt_q_angle(adapt_quat a, adapt_quat b) {
  float d = fabsf(adapt_q_dot(a, b));
  if (d > 1.0f) d = 1.0f;
  return 2.0f * acosf(d);
}

float adapt_q_yaw(adapt_quat q) {
  adapt_vec3 f = adapt_q_rotate(q, adapt_v3(0, 0, 1));
  return atan2f(f.x, f.z);
}

adapt_quat adapt_q_blend(const adapt_quat *q, const float *w, int n) {
  if (n <= 0) return adapt_q_identity();
  adapt_quat ref = q[0], sum = {0, 0, 0, 0};
  for (int i = 0; i < n; i++) {
    float wi = adapt_q_dot(q[i], ref) < 0.0f ? -w[i] : w[i];
    sum.x += wi * q[i].x; sum.y += wi * q[i].y; sum.z += wi * q[i].z; sum.w += wi * q[i].w;
  }
  return adapt_q_normalize(sum);
}

adapt_xform adapt_xform_inverse(adapt_xform x) {
  adapt_xform out;
  out.r = adapt_q_conj(x.r);
  out.t = adapt_v3_scale(adapt_q_rotate(out.r, x.t), -1.0f);
  return out;
}


void adapt_m4_identity(float m[16]) {
  memset(m, 0, 16 * sizeof(float));
  m[0] = m[5] = m[10] = m[15] = 1.0f;
}

void adapt_m4_mul(float out[16], const float a[16], const float b[16]) {
  float r[16];
  for (int c = 0; c < 4; c++)
    for (int row = 0; row < 4; row++)
      r[c * 4 + row] = a[0 * 4 + row] * b[c * 4 + 0] + a[1 * 4 + row] * b[c * 4 + 1] +
                       a[2 * 4 + row] * b[c * 4 + 2] + a[3 * 4 + row] * b[c * 4 + 3];
  memcpy(out, r, sizeof r);
}

void adapt_m4_from_trs(float m[16], adapt_vec3 t, adapt_quat q, adapt_vec3 s) {
  float x = q.x, y = q.y, z = q.z, w = q.w;
  m[0] = (1 - 2 * (y * y + z * z)) * s.x; m[1] = 2 * (x * y + z * w) * s.x;       m[2] = 2 * (x * z - y * w) * s.x;       m[3] = 0;
  m[4] = 2 * (x * y - z * w) * s.y;       m[5] = (1 - 2 * (x * x + z * z)) * s.y; m[6] = 2 * (y * z + x * w) * s.y;       m[7] = 0;
  m[8] = 2 * (x * z + y * w) * s.z;       m[9] = 2 * (y * z - x * w) * s.z;       m[10] = (1 - 2 * (x * x + y * y)) * s.z; m[11] = 0;
  m[12] = t.x; m[13] = t.y; m[14] = t.z; m[15] = 1;
}

bool adapt_m4_invert(float out[16], const float m[16]) {
  float inv[16];
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  float det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  if (fabsf(det) < 1e-30f) return false;
  det = 1.0f / det;
  for (int i = 0; i < 16; i++) out[i] = inv[i] * det;
  return true;
}

adapt_vec3 adapt_m4_point(const float m[16], adapt_vec3 p) {
  return adapt_v3(m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12],
                  m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
                  m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]);
}

void adapt_m4_perspective(float m[16], float fovy, float aspect, float zn, float zf) {
  float f = 1.0f / tanf(fovy * 0.5f);
  memset(m, 0, 16 * sizeof(float));
  m[0] = f / aspect; m[5] = f;
  m[10] = (zf + zn) / (zn - zf); m[11] = -1.0f;
  m[14] = 2.0f * zf * zn / (zn - zf);
}

void adapt_m4_look_at(float m[16], adapt_vec3 eye, adapt_vec3 target, adapt_vec3 up) {
  adapt_vec3 f = adapt_v3_normalize(adapt_v3_sub(target, eye));
  adapt_vec3 s = adapt_v3_normalize(adapt_v3_cross(f, up));
  adapt_vec3 u = adapt_v3_cross(s, f);
  m[0] = s.x; m[4] = s.y; m[8] = s.z;  m[12] = -adapt_v3_dot(s, eye);
  m[1] = u.x; m[5] = u.y; m[9] = u.z;  m[13] = -adapt_v3_dot(u, eye);
  m[2] = -f.x; m[6] = -f.y; m[10] = -f.z; m[14] = adapt_v3_dot(f, eye);
  m[3] = 0; m[7] = 0; m[11] = 0; m[15] = 1;
}

void adapt_m4_decompose(const float m[16], adapt_vec3 *t, adapt_quat *r, adapt_vec3 *s) {
  adapt_vec3 sc;
  sc.x = sqrtf(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  sc.y = sqrtf(m[4] * m[4] + m[5] * m[5] + m[6] * m[6]);
  sc.z = sqrtf(m[8] * m[8] + m[9] * m[9] + m[10] * m[10]);
  /* a negative determinant means a mirror: put it on x */
  adapt_vec3 c0 = adapt_v3(m[0], m[1], m[2]), c1 = adapt_v3(m[4], m[5], m[6]), c2 = adapt_v3(m[8], m[9], m[10]);
  if (adapt_v3_dot(adapt_v3_cross(c0, c1), c2) < 0) sc.x = -sc.x;
  float n[9];
  float ix = sc.x != 0 ? 1 / sc.x : 0, iy = sc.y != 0 ? 1 / sc.y : 0, iz = sc.z != 0 ? 1 / sc.z : 0;
  n[0] = m[0] * ix; n[1] = m[1] * ix; n[2] = m[2] * ix;
  n[3] = m[4] * iy; n[4] = m[5] * iy; n[5] = m[6] * iy;
  n[6] = m[8] * iz; n[7] = m[9] * iz; n[8] = m[10] * iz;
  float tr = n[0] + n[4] + n[8];
  adapt_quat q;
  if (tr > 0) { float k = 0.5f / sqrtf(tr + 1.0f); q = adapt_q((n[5] - n[7]) * k, (n[6] - n[2]) * k, (n[1] - n[3]) * k, 0.25f / k); }
  else if (n[0] > n[4] && n[0] > n[8]) { float k = 2.0f * sqrtf(1.0f + n[0] - n[4] - n[8]); q = adapt_q(0.25f * k, (n[3] + n[1]) / k, (n[6] + n[2]) / k, (n[5] - n[7]) / k); }
  else if (n[4] > n[8]) { float k = 2.0f * sqrtf(1.0f + n[4] - n[0] - n[8]); q = adapt_q((n[3] + n[1]) / k, 0.25f * k, (n[7] + n[5]) / k, (n[6] - n[2]) / k); }
  else { float k = 2.0f * sqrtf(1.0f + n[8] - n[0] - n[4]); q = adapt_q((n[6] + n[2]) / k, (n[7] + n[5]) / k, 0.25f * k, (n[1] - n[3]) / k); }
  if (t) *t = adapt_v3(m[12], m[13], m[14]);
  if (r) *r = adapt_q_normalize(q);
  if (s) *s = sc;
}

adapt_quat adapt_m4_rotation(const float m[16]) {
  adapt_quat r;
  adapt_m4_decompose(m, NULL, &r, NULL);
  return r;
}
