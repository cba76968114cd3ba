/*
** adapt_clip.h -- animation clips and the sampling job.
**
** A clip holds per-joint keyframe tracks (translation or rotation) for one
** skeleton. It is built from a description that is copied, validated once and
** then immutable. Times are seconds; a clip's duration is its last key time.
**
** Interpolation: LINEAR (lerp / shortest-path nlerp), STEP (hold the previous
** key), CUBICSPLINE (glTF Hermite: each key stores in-tangent, value,
** out-tangent; rotations are normalized after interpolation).
**
** Root motion: the clip's root joint (the first root of the skeleton) may carry
** horizontal travel (x, z in the root's parent space). A clip has root motion
** when that travel from start to end exceeds 1 cm; an in-place clip's sway
** stays in the pose and never moves the character. For a looping clip the
** travel is its average velocity (so the character moves smoothly and the
** sway of the hips stays in the pose); for a clip played once it is the
** sampled track itself. adapt_clip_root_delta gives the travel between two
** times; sampling with extract_root_motion removes it from the root joint.
*/
#ifndef ADAPT_CLIP_H
#define ADAPT_CLIP_H

#include <stdbool.h>

#include "core/adapt_skeleton.h"

typedef enum adapt_interp { ADAPT_INTERP_LINEAR = 0, ADAPT_INTERP_STEP, ADAPT_INTERP_CUBIC } adapt_interp;
typedef enum adapt_channel { ADAPT_CHANNEL_TRANSLATION = 0, ADAPT_CHANNEL_ROTATION } adapt_channel;

typedef struct adapt_track_desc {
  int joint;               /* skeleton joint index */
  adapt_channel channel;
  adapt_interp interp;
  int key_count;           /* >= 1 */
  const float *times;      /* key_count, strictly increasing, >= 0 */
  const float *values;     /* key_count * comps (3 or 4), times 3 for CUBIC */
} adapt_track_desc;

typedef struct adapt_clip_desc {
  const char *name;        /* non-empty; truncated to 63 bytes */
  const adapt_skeleton *skeleton;
  int track_count;
  const adapt_track_desc *tracks;
  float duration;          /* 0: the last key time of any track */
  bool in_place;           /* the root's travel belongs to the pose (sitting down): no root motion */
} adapt_clip_desc;

typedef struct adapt_track {
  int16_t joint;
  uint8_t channel, interp;
  int key_count;
  float uniform_dt;        /* > 0 when keys are evenly spaced from times[0] (O(1) lookup) */
  const float *times;
  const float *values;
} adapt_track;

typedef struct adapt_clip {
  char name[ADAPT_NAME_MAX];
  float duration;
  int joint_count;         /* of the skeleton it was built for */
  int track_count;
  const adapt_track *tracks;
  int root_joint;          /* joint whose translation is root motion, -1 if none */
  adapt_vec3 root_start, root_end; /* root translation at t = 0 and t = duration */
  bool has_root_motion;    /* horizontal travel over the clip above 1 cm */
  adapt_vec3 root_velocity;/* average horizontal travel per second (y = 0) */
  bool shared_keys;        /* every track linear on the same key times: one key search per sample */
  /* A shared_keys clip's keys again, batched for sampling: per key, the
     rotation tracks four at a time (16 floats: the four x, then y, z, w),
     then the translation tracks four at a time (12 floats: x, y, z); lanes
     past the last track repeat the group's first. NULL when not shared_keys. */
  const float *batched;    /* key_count * key_stride floats */
  int key_stride;          /* rot_groups * 16 + trans_groups * 12 */
  int rot_groups, trans_groups;
  const int16_t *batch_joints; /* (rot_groups + trans_groups) * 4: each lane's joint, -1 past the tracks */
} adapt_clip;

adapt_clip *adapt_clip_make(const adapt_clip_desc *desc, adapt_error *err);
void adapt_clip_destroy(adapt_clip *clip);

/* A copy of clip on skeleton (the same joints), each track's keys first
** handed to edit(track, values, count, ud) to rewrite in place (count
** floats: comps per key, times 3 for cubic: in, value, out); in_place as in
** adapt_clip_desc. NULL with err when out of memory or the copy is refused. */
typedef void (*adapt_track_edit)(const adapt_track *track, float *values, size_t count, void *ud);
adapt_clip *adapt_clip_edited(const adapt_clip *clip, const adapt_skeleton *skeleton, adapt_track_edit edit, void *ud, bool in_place,
                              adapt_error *err);

/* Travel of the root joint, horizontal (y = 0), between t0 and t1 (t1 >= t0).
** With loop, times past the end wrap and each full cycle adds root_end -
** root_start; without, times clamp to [0, duration]. */
adapt_vec3 adapt_clip_root_delta(const adapt_clip *clip, float t0, float t1, bool loop);

/* Wraps or clamps a time as sampling does. */
float adapt_clip_local_time(const adapt_clip *clip, float t, bool loop);

typedef struct adapt_sample_job {
  const adapt_clip *clip;
  const adapt_skeleton *skeleton; /* the clip's; joints without tracks get rest */
  float time;
  bool loop;
  bool extract_root_motion;
  adapt_xform *out;               /* joint_count local transforms */
} adapt_sample_job;

bool adapt_sample_validate(const adapt_sample_job *job);
bool adapt_sample_run(const adapt_sample_job *job);

/* One track's value at time t (already wrapped/clamped), into out[3 or 4]. */
void adapt_track_eval(const adapt_track *track, float t, float *out);

#endif
