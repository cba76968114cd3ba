/*
** adapt_blend.c -- the blend kernel.
**
** Written as two passes per joint over a handful of inputs: find the
** participants and their weight sum, then accumulate. Inputs are few (2..5
** in practice), so the inner loops are short and branch-predictable.
*/
#include "adapt_blend.h"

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

bool adapt_blend_run(const adapt_blend_job *job) {
  if (!adapt_blend_validate(job)) return false;
  const int n = job->input_count, joints = job->joint_count;
  const adapt_blend_input *in = job->inputs;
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
    float px = 0, py = 0, pz = 0, qx = 0, qy = 0, qz = 0, qw = 0;
    for (int i = first; i < n; i++) {
      if ((in[i].covers && !in[i].covers[j]) || !(in[i].weight > ADAPT_WEIGHT_EPSILON)) continue;
      const adapt_xform *x = &in[i].pose[j];
      float w = in[i].weight * inv;
      if (job->out_weights) job->out_weights[j * n + i] = w;
      px += w * x->t.x; py += w * x->t.y; pz += w * x->t.z;
      float wq = (x->r.x * ref.x + x->r.y * ref.y + x->r.z * ref.z + x->r.w * ref.w) < 0.0f ? -w : w;
      qx += wq * x->r.x; qy += wq * x->r.y; qz += wq * x->r.z; qw += wq * x->r.w;
    }
    float len2 = qx * qx + qy * qy + qz * qz + qw * qw, s = len2 > 0.0f ? 1.0f / sqrtf(len2) : 0.0f;
    adapt_xform *o = &job->out[j];
    o->t.x = px; o->t.y = py; o->t.z = pz;
    if (s > 0.0f) { o->r.x = qx * s; o->r.y = qy * s; o->r.z = qz * s; o->r.w = qw * s; }
    else o->r = ref; /* opposite rotations cancelled exactly: keep the first */
  }
  return true;
}
