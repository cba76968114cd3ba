/*
** clips.c -- the humanoid's clip library, one small function per clip.
**
** How to add a clip: write a function of the phase p (0..1) that bends joints
** with bend(), moves the hips with hips(), or steps with a gait (gait.h: feet
** planted during stance, legs by IK), and list it in humanoid_clips with its
** duration. Angles are degrees. Useful signs, for a limb hanging down:
**   bend(THIGH_L, -20, 0, 0)   swings the left leg forward
**   bend(SHIN_L, 30, 0, 0)     bends the left knee
**   bend(UPPER_ARM_L, 0,0,10)  lifts the left arm sideways (right arm: -10)
**   bend(FOREARM_L, -30, 0, 0) bends the left elbow forward
**   bend(HEAD, 0, 20, 0)       turns the head to its left
*/
#include <math.h>

#include "core/adapt_math.h"
#include "gait.h"
#include "rig.h"

#define TAU 6.28318530718f

static void bend(clip_pose *p, int joint, float x, float y, float z) {
  p->angle[joint][0] += x;
  p->angle[joint][1] += y;
  p->angle[joint][2] += z;
}

static void hips(clip_pose *p, float x, float y, float z) {
  p->hips[0] += x;
  p->hips[1] += y;
  p->hips[2] += z;
}

static float wave(float p, float cycles, float shift) { return sinf(TAU * (p * cycles + shift)); }
static float smooth(float u) { u = u < 0 ? 0 : u > 1 ? 1 : u; return u * u * (3 - 2 * u); }
/* 0 -> 1 over [a, b] */
static float ramp(float p, float a, float b) { return smooth((p - a) / (b - a)); }
/* in over the first `in`, out over the last `out` of a one-shot clip */
static float envelope(float p, float in, float out) { return ramp(p, 0, in) * (1 - ramp(p, 1 - out, 1)); }

/* Arms relaxed at the sides: a little away from the body, elbows soft. */
static void relaxed_arms(clip_pose *p) {
  bend(p, UPPER_ARM_L, 0, 0, 6);
  bend(p, UPPER_ARM_R, 0, 0, -6);
  bend(p, FOREARM_L, -10, 0, 0);
  bend(p, FOREARM_R, -10, 0, 0);
}

/* ---- standing ---------------------------------------------------------- */

/* Both feet planted where they stand, whatever the hips do. */
static void planted_feet(clip_pose *pose) {
  float h[3] = {pose->hips[0], humanoid_joints[HIPS].offset[1] + pose->hips[1], pose->hips[2]};
  float ankle_h = humanoid_joints[HIPS].offset[1] + humanoid_joints[THIGH_L].offset[1] + humanoid_joints[SHIN_L].offset[1] +
                  humanoid_joints[FOOT_L].offset[1];
  for (int side = 0; side < 2; side++) {
    float ankle[3] = {humanoid_joints[side ? THIGH_R : THIGH_L].offset[0], ankle_h, 0};
    leg_ik(pose, side, h, ankle);
  }
}

/* idle: standing, breathing, weight shifting slowly. 4 s loop. */
static void idle(float p, clip_pose *pose) {
  relaxed_arms(pose);
  bend(pose, SPINE1, 1.5f * wave(p, 2, 0), 0, 0);   /* breathing */
  bend(pose, CHEST, 1.0f * wave(p, 2, 0.1f), 0, 0);
  hips(pose, 0.012f * wave(p, 1, 0), 0, 0);        /* weight shift */
  bend(pose, HIPS, 0, 0, 1.2f * wave(p, 1, 0));
  bend(pose, SPINE, 0, 0, -1.2f * wave(p, 1, 0));
  bend(pose, HEAD, 2 * wave(p, 1, 0.25f), 6 * wave(p, 1, 0.1f), 0);
  hips(pose, 0, -0.01f, 0); /* knees soft */
  planted_feet(pose);
}

/* idle_look: standing and looking around, left then right. 6 s loop. */
static void idle_look(float p, clip_pose *pose) {
  relaxed_arms(pose);
  bend(pose, SPINE1, 1.5f * wave(p, 3, 0), 0, 0);
  bend(pose, NECK, 0, 15 * wave(p, 1, 0), 0);
  bend(pose, HEAD, -3 + 3 * wave(p, 2, 0.25f), 25 * wave(p, 1, 0), 0);
  bend(pose, CHEST, 0, 5 * wave(p, 1, 0), 0);
  hips(pose, 0, -0.01f, 0);
  planted_feet(pose);
}

/* ---- locomotion: gaits ------------------------------------------------- */
/*                 forward  side  cycle duty  step  drop  bob   arms  lean elbow */
static const gait walk_g     = {1.4f,  0,    1.0f, 0.52f, 0.10f, 0.085f, 0.012f, 18, 3, 15};
static const gait jog_g      = {2.5f,  0,    0.72f, 0.40f, 0.14f, 0.09f, 0.020f, 28, 8, 60};
static const gait run_g      = {4.0f,  0,    0.62f, 0.31f, 0.18f, 0.10f, 0.025f, 38, 14, 80};
static const gait back_g     = {-1.0f, 0,    1.0f, 0.55f, 0.08f, 0.06f, 0.012f, 10, -2, 15};
static const gait strafe_l_g = {0,     1.0f, 0.9f, 0.55f, 0.08f, 0.06f, 0.010f, 4, 0, 15};
static const gait strafe_r_g = {0,    -1.0f, 0.9f, 0.55f, 0.08f, 0.06f, 0.010f, 4, 0, 15};
static const gait turn_g     = {0,     0,    0.9f, 0.55f, 0.06f, 0.04f, 0.008f, 4, 0, 12};

static void walk(float p, clip_pose *pose) { gait_pose(&walk_g, p, pose); }
static void jog(float p, clip_pose *pose) { gait_pose(&jog_g, p, pose); }
static void run(float p, clip_pose *pose) { gait_pose(&run_g, p, pose); }
static void walk_backward(float p, clip_pose *pose) { gait_pose(&back_g, p, pose); }
static void strafe_left(float p, clip_pose *pose) { gait_pose(&strafe_l_g, p, pose); }
static void strafe_right(float p, clip_pose *pose) { gait_pose(&strafe_r_g, p, pose); }
/* turning in place: stepping on the spot, the body leaning into the turn
** (the heading itself turns with the character's root) */
static void turn_left(float p, clip_pose *pose) { gait_pose(&turn_g, p, pose); bend(pose, CHEST, 0, 8, 0); bend(pose, HEAD, 0, 14, 0); }
static void turn_right(float p, clip_pose *pose) { gait_pose(&turn_g, p, pose); bend(pose, CHEST, 0, -8, 0); bend(pose, HEAD, 0, -14, 0); }

/* ---- conversational gestures (upper body, played once) ------------------- */

/* beat: the right hand keeps time, three small downbeats. 2 s. */
static void beat(float p, clip_pose *pose) {
  float e = envelope(p, 0.2f, 0.25f);
  relaxed_arms(pose);
  bend(pose, UPPER_ARM_R, -25 * e, 0, -10 * e);
  bend(pose, FOREARM_R, (-55 - 12 * wave(p, 3, 0)) * e, 20 * e, 0);
  bend(pose, HAND_R, 10 * wave(p, 3, 0.1f) * e, 0, 0);
  bend(pose, HEAD, 3 * wave(p, 3, 0) * e, 0, 0);
}

/* point: the right arm points ahead, the head looks along it. 2.5 s. */
static void point(float p, clip_pose *pose) {
  float e = envelope(p, 0.25f, 0.25f);
  relaxed_arms(pose);
  bend(pose, UPPER_ARM_R, -80 * e, 0, 5 * e);
  bend(pose, FOREARM_R, 5 * e, 0, 0);
  bend(pose, FINGERS_R, -20 * e, 0, 0);
  bend(pose, CHEST, 0, -10 * e, 0);
  bend(pose, HEAD, 0, -15 * e, 0);
}

/* shrug: shoulders up, forearms out, palms up, head tilted. 1.8 s. */
static void shrug(float p, clip_pose *pose) {
  float e = envelope(p, 0.3f, 0.35f);
  relaxed_arms(pose);
  bend(pose, CLAVICLE_L, 0, 0, 12 * e);
  bend(pose, CLAVICLE_R, 0, 0, -12 * e);
  bend(pose, UPPER_ARM_L, -10 * e, 0, 10 * e);
  bend(pose, UPPER_ARM_R, -10 * e, 0, -10 * e);
  bend(pose, FOREARM_L, -60 * e, -40 * e, 0);
  bend(pose, FOREARM_R, -60 * e, 40 * e, 0);
  bend(pose, HEAD, 0, 0, 10 * e);
}

/* wave: the right arm up, the hand waving side to side. 2.5 s. */
static void wave_hand(float p, clip_pose *pose) {
  float e = envelope(p, 0.2f, 0.2f);
  relaxed_arms(pose);
  bend(pose, UPPER_ARM_R, -20 * e, 0, -130 * e);
  bend(pose, FOREARM_R, 0, 0, (-30 + 25 * wave(p, 4, 0)) * e);
  bend(pose, HEAD, 0, -5 * e, 0);
}

/* G1: both hands forward, opening and closing as if explaining. 2.2 s. */
static void g1(float p, clip_pose *pose) {
  float e = envelope(p, 0.2f, 0.25f);
  relaxed_arms(pose);
  bend(pose, UPPER_ARM_L, -25 * e, 0, 8 * e);
  bend(pose, UPPER_ARM_R, -25 * e, 0, -8 * e);
  bend(pose, FOREARM_L, -60 * e, (-20 - 20 * wave(p, 2, 0)) * e, 0);
  bend(pose, FOREARM_R, -60 * e, (20 + 20 * wave(p, 2, 0)) * e, 0);
  bend(pose, CHEST, 2 * wave(p, 2, 0) * e, 0, 0);
}

/* G2: the left hand sweeps out, palm up, offering a point. 2.4 s. */
static void g2(float p, clip_pose *pose) {
  float e = envelope(p, 0.25f, 0.25f);
  relaxed_arms(pose);
  float sweep = ramp(p, 0.2f, 0.6f);
  bend(pose, UPPER_ARM_L, -35 * e, 0, (10 + 25 * sweep) * e);
  bend(pose, FOREARM_L, -45 * e, -60 * e, 0);
  bend(pose, CHEST, 0, 8 * sweep * e, 0);
  bend(pose, HEAD, 0, 10 * sweep * e, 5 * e);
}

/* phone_at_ear: the right hand holds a phone to the ear. 4 s loop. */
static void phone_at_ear(float p, clip_pose *pose) {
  relaxed_arms(pose);
  bend(pose, UPPER_ARM_R, -35, 0, -25);
  bend(pose, FOREARM_R, -135, 25, 0);
  bend(pose, HAND_R, -20, 0, 0);
  bend(pose, HEAD, 2 * wave(p, 1, 0), 0, -8);
}

/* ---- sitting --------------------------------------------------------------- */
/* The feet stay where they stand (leg IK) while the hips go down and back
** onto a seat 0.45 m high, the torso leaning forward on the way. */

static const float seat_back = -0.32f, seat_hips = 0.50f;

static void seated(clip_pose *pose, float s /* 0 standing .. 1 seated */, float lean) {
  float h[3] = {0, humanoid_joints[HIPS].offset[1] + (seat_hips - humanoid_joints[HIPS].offset[1]) * s, seat_back * s};
  hips(pose, h[0], h[1] - humanoid_joints[HIPS].offset[1], h[2]);
  bend(pose, SPINE, 20 * lean, 0, 0);
  bend(pose, CHEST, 12 * lean, 0, 0);
  bend(pose, HEAD, -15 * lean, 0, 0);
  float ankle_h = humanoid_joints[HIPS].offset[1] + humanoid_joints[THIGH_L].offset[1] + humanoid_joints[SHIN_L].offset[1] +
                  humanoid_joints[FOOT_L].offset[1];
  for (int side = 0; side < 2; side++) {
    float ankle[3] = {humanoid_joints[side ? THIGH_R : THIGH_L].offset[0], ankle_h, 0.0f};
    leg_ik(pose, side, h, ankle);
  }
  relaxed_arms(pose);
  bend(pose, UPPER_ARM_L, -25 * s, 0, 0);
  bend(pose, UPPER_ARM_R, -25 * s, 0, 0);
  bend(pose, FOREARM_L, -35 * s, 0, 0);
  bend(pose, FOREARM_R, -35 * s, 0, 0);
}

static void sit_down(float p, clip_pose *pose) { float s = smooth(p); seated(pose, s, sinf(ADAPT_PI * s)); }
static void sit_idle(float p, clip_pose *pose) { seated(pose, 1, 0.05f * wave(p, 1, 0)); bend(pose, HEAD, 0, 10 * wave(p, 1, 0.2f), 0); }
static void stand_up(float p, clip_pose *pose) { float s = 1 - smooth(p); seated(pose, s, sinf(ADAPT_PI * s) * 1.3f); }

/* ---- jump --------------------------------------------------------------------- */
/* A standing long jump of 1.2 m: crouch, take off, fly (hips on a ballistic
** arc, legs tucked), land and absorb. 1.3 s. */
static void jump(float p, clip_pose *pose) {
  const float length = 1.2f, t0 = 0.30f, t1 = 0.72f; /* take-off and landing phases */
  float crouch = ramp(p, 0.0f, 0.22f) * (1 - ramp(p, 0.22f, t0)) + ramp(p, t1, t1 + 0.08f) * (1 - ramp(p, t1 + 0.1f, 1.0f));
  float u = (p - t0) / (t1 - t0), fly = u > 0 && u < 1 ? 1.0f : 0.0f;
  float z = length * (u <= 0 ? 0 : u >= 1 ? 1 : u);
  float y = humanoid_joints[HIPS].offset[1] - 0.22f * crouch + fly * 0.35f * 4 * u * (1 - u);
  float h[3] = {0, y, z};
  hips(pose, 0, y - humanoid_joints[HIPS].offset[1], z);
  float ankle_h = humanoid_joints[HIPS].offset[1] + humanoid_joints[THIGH_L].offset[1] + humanoid_joints[SHIN_L].offset[1] +
                  humanoid_joints[FOOT_L].offset[1];
  for (int side = 0; side < 2; side++) {
    float fx = humanoid_joints[side ? THIGH_R : THIGH_L].offset[0];
    float ankle[3] = {fx, ankle_h, u <= 0 ? 0 : length};
    if (fly > 0) { ankle[1] = y - 0.62f; ankle[2] = z + 0.1f; } /* tucked under the hips */
    leg_ik(pose, side, h, ankle);
  }
  float arms = -60 * ramp(p, 0.1f, t0) * (1 - ramp(p, t1, 1.0f)) + 30 * crouch;
  bend(pose, UPPER_ARM_L, arms, 0, 8);
  bend(pose, UPPER_ARM_R, arms, 0, -8);
  bend(pose, FOREARM_L, -20, 0, 0);
  bend(pose, FOREARM_R, -20, 0, 0);
  bend(pose, SPINE, 25 * crouch, 0, 0);
  bend(pose, HEAD, -15 * crouch, 0, 0);
}

const clip_def humanoid_clips[] = {
  {"idle", 4.0f, 1, idle, 0},
  {"idle_look", 6.0f, 1, idle_look, 0},
  {"walk", 1.0f, 1, walk, 0},
  {"jog", 0.72f, 1, jog, 0},
  {"run", 0.62f, 1, run, 0},
  {"walk_backward", 1.0f, 1, walk_backward, 0},
  {"strafe_left", 0.9f, 1, strafe_left, 0},
  {"strafe_right", 0.9f, 1, strafe_right, 0},
  {"turn_left", 0.9f, 1, turn_left, 0},
  {"turn_right", 0.9f, 1, turn_right, 0},
  {"beat", 2.0f, 0, beat, 1},
  {"point", 2.5f, 0, point, 1},
  {"shrug", 1.8f, 0, shrug, 1},
  {"wave", 2.5f, 0, wave_hand, 1},
  {"G1", 2.2f, 0, g1, 1},
  {"G2", 2.4f, 0, g2, 1},
  {"phone_at_ear", 4.0f, 1, phone_at_ear, 1},
  {"sit_down", 1.4f, 0, sit_down, 1},
  {"sit_idle", 4.0f, 1, sit_idle, 1},
  {"stand_up", 1.4f, 0, stand_up, 1},
  {"jump", 1.3f, 0, jump, 0},
};
const int humanoid_clip_count = (int)(sizeof humanoid_clips / sizeof humanoid_clips[0]);
