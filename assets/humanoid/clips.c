/*
** clips.c -- the humanoid's clip library, one small function per clip.
**
** How to add a clip: write a function of the phase p (0..1) that bends joints
** with bend(), moves the hips with hips(), and list it in humanoid_clips with
** its duration. Angles are degrees. Useful signs, for a limb hanging down:
**   bend(THIGH_L, -20, 0, 0)   swings the left leg forward
**   bend(SHIN_L, 30, 0, 0)     bends the left knee
**   bend(UPPER_ARM_L, 0,0,10)  lifts the left arm sideways (right arm: -10)
**   bend(FOREARM_L, -30, 0, 0) bends the left elbow forward
**   bend(HEAD, 0, 20, 0)       turns the head to its left
*/
#include <math.h>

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
static float positive(float x) { return x > 0 ? x : 0; }

/* Arms relaxed at the sides: a little away from the body, elbows soft. */
static void relaxed_arms(clip_pose *p) {
  bend(p, UPPER_ARM_L, 0, 0, 6);
  bend(p, UPPER_ARM_R, 0, 0, -6);
  bend(p, FOREARM_L, -10, 0, 0);
  bend(p, FOREARM_R, -10, 0, 0);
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
}

/* idle_look: standing and looking around, left then right. 6 s loop. */
static void idle_look(float p, clip_pose *pose) {
  relaxed_arms(pose);
  bend(pose, SPINE1, 1.5f * wave(p, 3, 0), 0, 0);
  bend(pose, NECK, 0, 15 * wave(p, 1, 0), 0);
  bend(pose, HEAD, -3 + 3 * wave(p, 2, 0.25f), 25 * wave(p, 1, 0), 0);
  bend(pose, CHEST, 0, 5 * wave(p, 1, 0), 0);
}

/* walk: 1.4 m/s, one stride (two steps) per 1.0 s cycle. The left foot
** strikes at p = 0, the right at p = 0.5. */
static const float walk_speed = 1.4f, walk_cycle = 1.0f;
static void walk(float p, clip_pose *pose) {
  for (int side = 0; side < 2; side++) {
    float s = side == 0 ? 0.0f : 0.5f;        /* phase offset of this leg */
    int thigh = side == 0 ? THIGH_L : THIGH_R, shin = thigh + 1, foot = thigh + 2;
    int arm = side == 0 ? UPPER_ARM_L : UPPER_ARM_R, forearm = arm + 1;
    float swing = wave(p, 1, s + 0.25f);      /* +1 leg forward at strike */
    bend(pose, thigh, -24 * swing, 0, 0);
    bend(pose, shin, 5 + 45 * positive(wave(p, 1, s + 0.6f)), 0, 0); /* knee folds in swing */
    bend(pose, foot, 14 * swing - 10 * positive(wave(p, 1, s + 0.5f)), 0, 0);
    bend(pose, arm, 18 * swing, 0, side == 0 ? 5 : -5); /* arm opposite its leg */
    bend(pose, forearm, -15 - 10 * positive(-swing), 0, 0);
  }
  hips(pose, 0, 0.025f * wave(p, 2, 0.25f) - 0.02f, walk_speed * walk_cycle * p); /* bob + travel */
  bend(pose, HIPS, 0, 6 * wave(p, 1, 0.25f), 0);    /* pelvis turns with the legs */
  bend(pose, CHEST, 3, -6 * wave(p, 1, 0.25f), 0);  /* shoulders counter-rotate */
  bend(pose, HEAD, -3, 0, 0);
}

const clip_def humanoid_clips[] = {
  {"idle", 4.0f, 1, idle},
  {"idle_look", 6.0f, 1, idle_look},
  {"walk", 1.0f, 1, walk},
};
const int humanoid_clip_count = (int)(sizeof humanoid_clips / sizeof humanoid_clips[0]);
