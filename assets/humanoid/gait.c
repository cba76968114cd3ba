/*
** gait.c -- see gait.h.
*/
#include "gait.h"

#include <math.h>
#include <string.h>

#include "core/adapt_math.h"

#define DEG (ADAPT_PI / 180.0f)

static adapt_quat euler_deg(const float a[3]) { return adapt_q_euler_xyz(a[0] * DEG, a[1] * DEG, a[2] * DEG); }

static void set_rotation(clip_pose *pose, int joint, adapt_quat q) {
  pose->has_rotation[joint] = 1;
  pose->rotation[joint][0] = q.x; pose->rotation[joint][1] = q.y;
  pose->rotation[joint][2] = q.z; pose->rotation[joint][3] = q.w;
}

/* The rotation taking the rest frame (bone down -Y, knee forward +Z) to one
** whose bone points along `down` with the knee toward `fwd_hint`. */
static adapt_quat bone_frame(adapt_vec3 down, adapt_vec3 fwd_hint) {
  adapt_vec3 fwd = adapt_v3_normalize(adapt_v3_sub(fwd_hint, adapt_v3_scale(down, adapt_v3_dot(fwd_hint, down))));
  adapt_vec3 side = adapt_v3_cross(down, fwd);
  /* rest: down0 = (0,-1,0), fwd0 = (0,0,1), side0 = cross(down0, fwd0) = (-1,0,0);
     R maps them to down, fwd, side: R = [down side fwd] [down0 side0 fwd0]^T */
  const float d0[3] = {0, -1, 0}, s0[3] = {-1, 0, 0}, f0[3] = {0, 0, 1};
  const float d1[3] = {down.x, down.y, down.z}, s1[3] = {side.x, side.y, side.z}, f1[3] = {fwd.x, fwd.y, fwd.z};
  float m[16] = {0};
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) m[c * 4 + r] = d1[r] * d0[c] + s1[r] * s0[c] + f1[r] * f0[c];
  m[15] = 1;
  return adapt_m4_rotation(m);
}

void leg_ik(clip_pose *pose, int side, const float hips[3], const float ankle[3]) {
  const int thigh = side == 0 ? THIGH_L : THIGH_R, shin = thigh + 1, foot = thigh + 2;
  const float l1 = -humanoid_joints[shin].offset[1], l2 = -humanoid_joints[foot].offset[1];
  adapt_quat hips_q = euler_deg(pose->angle[HIPS]);
  /* the ankle in the hips' frame, from the thigh joint */
  adapt_vec3 rel = adapt_v3(ankle[0] - hips[0], ankle[1] - hips[1], ankle[2] - hips[2]);
  rel = adapt_q_rotate(adapt_q_conj(hips_q), rel);
  adapt_vec3 o = adapt_v3(humanoid_joints[thigh].offset[0], humanoid_joints[thigh].offset[1], humanoid_joints[thigh].offset[2]);
  adapt_vec3 v = adapt_v3_sub(rel, o);
  float d = adapt_v3_length(v);
  if (d < 0.1f) d = 0.1f;
  if (d > 0.999f * (l1 + l2)) d = 0.999f * (l1 + l2);
  adapt_vec3 dir = adapt_v3_normalize(v);
  float alpha = acosf(fminf(1.0f, fmaxf(-1.0f, (l1 * l1 + d * d - l2 * l2) / (2 * l1 * d))));
  float beta = ADAPT_PI - acosf(fminf(1.0f, fmaxf(-1.0f, (l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2))));
  adapt_quat line = bone_frame(dir, adapt_v3(0, 0, 1));
  adapt_vec3 side_axis = adapt_q_rotate(line, adapt_v3(-1, 0, 0));
  adapt_quat q_thigh = adapt_q_mul(adapt_q_axis_angle(side_axis, alpha), line); /* knee forward */
  adapt_quat q_shin = adapt_q_axis_angle(adapt_v3(1, 0, 0), beta);             /* bends back */
  adapt_quat q_foot = adapt_q_conj(adapt_q_mul(q_thigh, q_shin));               /* sole level with the hips */
  set_rotation(pose, thigh, q_thigh);
  set_rotation(pose, shin, q_shin);
  set_rotation(pose, foot, q_foot);
  pose->angle[thigh][0] = pose->angle[thigh][1] = pose->angle[thigh][2] = 0;
  pose->angle[shin][0] = pose->angle[shin][1] = pose->angle[shin][2] = 0;
}

static float smooth(float u) { return u * u * (3 - 2 * u); }

void gait_pose(const gait *g, float p, clip_pose *pose) {
  const float T = g->cycle;
  float travel_z = g->forward * T * p, travel_x = g->side * T * p;
  float hips[3] = {travel_x, humanoid_joints[HIPS].offset[1] - g->hip_drop + g->bob * cosf(4 * ADAPT_PI * p), travel_z};
  pose->hips[0] += hips[0];
  pose->hips[1] += hips[1] - humanoid_joints[HIPS].offset[1];
  pose->hips[2] += hips[2];
  /* pelvis turns with the legs, chest counter-rotates, arms swing opposite */
  float swing = sinf(2 * ADAPT_PI * (p + 0.25f)); /* +1: left leg forward */
  pose->angle[HIPS][1] += 6 * swing * (g->forward >= 0 ? 1 : -1) * (fabsf(g->forward) > 0.1f);
  pose->angle[CHEST][1] -= 6 * swing * (fabsf(g->forward) > 0.1f);
  pose->angle[SPINE][0] += g->lean * 0.5f;
  pose->angle[CHEST][0] += g->lean * 0.5f;
  pose->angle[HEAD][0] -= g->lean * 0.6f;
  pose->angle[UPPER_ARM_L][0] += g->arm_swing * swing;
  pose->angle[UPPER_ARM_R][0] -= g->arm_swing * swing;
  pose->angle[UPPER_ARM_L][2] += 6;
  pose->angle[UPPER_ARM_R][2] -= 6;
  pose->angle[FOREARM_L][0] -= g->elbow;
  pose->angle[FOREARM_R][0] -= g->elbow;
  for (int side = 0; side < 2; side++) {
    float q = fmodf(p + (side ? 0.5f : 0.0f), 1.0f);
    float az = g->forward * T * g->duty / 2, ax = g->side * T * g->duty / 2;
    float rel, lift = 0;
    if (q < g->duty) rel = 1 - 2 * (q / g->duty); /* planted: from +a to -a under the moving hips */
    else {
      float u = (q - g->duty) / (1 - g->duty);
      rel = -1 + 2 * smooth(u);
      lift = g->step_height * sinf(ADAPT_PI * u);
    }
    float base_x = humanoid_joints[side ? THIGH_R : THIGH_L].offset[0];
    float ankle_h = humanoid_joints[HIPS].offset[1] + humanoid_joints[THIGH_L].offset[1] + humanoid_joints[SHIN_L].offset[1] +
                    humanoid_joints[FOOT_L].offset[1];
    float ankle[3] = {hips[0] + base_x + ax * rel, ankle_h + lift, hips[2] + az * rel};
    leg_ik(pose, side, hips, ankle);
  }
}
