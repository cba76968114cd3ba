/*
** rig.c -- the humanoid skeleton.
*/
#include "rig.h"

const joint_def humanoid_joints[JOINT_COUNT] = {
  [HIPS]        = {"hips", -1, {0, 0.95f, 0}},
  [SPINE]       = {"spine", HIPS, {0, 0.10f, 0}},
  [SPINE1]      = {"spine1", SPINE, {0, 0.12f, 0}},
  [CHEST]       = {"chest", SPINE1, {0, 0.13f, 0}},
  [NECK]        = {"neck", CHEST, {0, 0.20f, 0}},
  [HEAD]        = {"head", NECK, {0, 0.09f, 0.01f}},
  [CLAVICLE_L]  = {"clavicle_l", CHEST, {0.03f, 0.16f, 0}},
  [UPPER_ARM_L] = {"upper_arm_l", CLAVICLE_L, {0.15f, 0.0f, 0}},
  [FOREARM_L]   = {"forearm_l", UPPER_ARM_L, {0, -0.28f, 0}},
  [HAND_L]      = {"hand_l", FOREARM_L, {0, -0.25f, 0}},
  [FINGERS_L]   = {"fingers_l", HAND_L, {0, -0.09f, 0}},
  [THUMB_L]     = {"thumb_l", HAND_L, {0, -0.03f, 0.03f}},
  [CLAVICLE_R]  = {"clavicle_r", CHEST, {-0.03f, 0.16f, 0}},
  [UPPER_ARM_R] = {"upper_arm_r", CLAVICLE_R, {-0.15f, 0.0f, 0}},
  [FOREARM_R]   = {"forearm_r", UPPER_ARM_R, {0, -0.28f, 0}},
  [HAND_R]      = {"hand_r", FOREARM_R, {0, -0.25f, 0}},
  [FINGERS_R]   = {"fingers_r", HAND_R, {0, -0.09f, 0}},
  [THUMB_R]     = {"thumb_r", HAND_R, {0, -0.03f, 0.03f}},
  [THIGH_L]     = {"thigh_l", HIPS, {0.09f, -0.05f, 0}},
  [SHIN_L]      = {"shin_l", THIGH_L, {0, -0.42f, 0}},
  [FOOT_L]      = {"foot_l", SHIN_L, {0, -0.40f, 0}},
  [TOES_L]      = {"toes_l", FOOT_L, {0, -0.06f, 0.13f}},
  [THIGH_R]     = {"thigh_r", HIPS, {-0.09f, -0.05f, 0}},
  [SHIN_R]      = {"shin_r", THIGH_R, {0, -0.42f, 0}},
  [FOOT_R]      = {"foot_r", SHIN_R, {0, -0.40f, 0}},
  [TOES_R]      = {"toes_r", FOOT_R, {0, -0.06f, 0.13f}},
};
