/*
** adapt_bvh.h -- BVH motion capture: reading, and sampling local poses.
**
** A BVH file is a joint hierarchy (offsets and channel lists) and frames of
** channel values. Rotations compose in the order the channels are listed
** (Zrotation Yrotation Xrotation means R = Rz * Ry * Rx), in degrees; the
** rest pose (all channels zero) has every rotation at identity. Errors name
** the file and the line.
*/
#ifndef ADAPT_BVH_H
#define ADAPT_BVH_H

#include "core/adapt_math.h"
#include "core/adapt_status.h"

#define ADAPT_BVH_MAX_JOINTS 128

typedef struct adapt_bvh {
  int joint_count;
  char names[ADAPT_BVH_MAX_JOINTS][64];
  int parent[ADAPT_BVH_MAX_JOINTS];            /* -1 for the root */
  adapt_vec3 offset[ADAPT_BVH_MAX_JOINTS];     /* from the parent, file units */
  adapt_vec3 end_site[ADAPT_BVH_MAX_JOINTS];   /* End Site offset, or zero */
  int channels[ADAPT_BVH_MAX_JOINTS];          /* 0, 3 or 6 */
  int first[ADAPT_BVH_MAX_JOINTS];             /* index of its first channel in a frame */
  unsigned char order[ADAPT_BVH_MAX_JOINTS][6];/* 0..2 position x y z, 3..5 rotation x y z */
  int frame_count, channel_count;
  float frame_time;                            /* seconds */
  float *frames;                               /* frame_count * channel_count */
} adapt_bvh;

adapt_bvh *adapt_bvh_load(const char *path, adapt_error *err);
void adapt_bvh_destroy(adapt_bvh *bvh);
int adapt_bvh_find(const adapt_bvh *bvh, const char *name);
/* Local transforms (offset + channels) at time t seconds (looping when loop),
** interpolated between frames: local[joint_count]. */
void adapt_bvh_sample(const adapt_bvh *bvh, float t, bool loop, adapt_xform *local);
float adapt_bvh_duration(const adapt_bvh *bvh);

#endif
