/*
** adapt_camera.h -- a view of the world: where it is seen from, as plain data
** (no GL), so scripts, traces and tests can set and check views without the
** renderer. The renderer (render/adapt_render.h) draws through one.
*/
#ifndef ADAPT_CAMERA_H
#define ADAPT_CAMERA_H

#include <stdbool.h>

#include "world/adapt_world.h"

typedef struct adapt_camera {
  adapt_vec3 eye, target;     /* world, metres */
  float fovy;                 /* vertical field of view, radians; 0: 50 degrees */
} adapt_camera;

/* A camera that frames every character (or the environment when there are
** none) from the front-left, slightly above. */
adapt_camera adapt_camera_frame_world(const adapt_world *world);
/* The column-major view-projection matrix for a width x height image (near
** 0.05 m, far 300 m). */
void adapt_camera_view_proj(const adapt_camera *camera, int width, int height, float out[16]);
/* Projects a world point to pixel coordinates (origin top-left). False when
** it is behind the camera. */
bool adapt_camera_project(const adapt_camera *camera, int width, int height, adapt_vec3 p, float *px, float *py);

#endif
