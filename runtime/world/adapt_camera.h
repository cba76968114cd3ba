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

/* A camera that frames every character's body (its model's bounds where it
** stands: a 3 m robot or a 0.3 m fox as well as a person), or the
** environment when there are none, from the front-left, slightly above. */
adapt_camera adapt_camera_frame_world(const adapt_world *world);
/* The box round every character's body, its model's bounds moved and turned
** with it; false when there are no characters. */
bool adapt_camera_character_bounds(const adapt_world *world, adapt_vec3 *lo, adapt_vec3 *hi);
/* Where fog starts and is thickest for a view of the world: beyond the
** characters as seen from the camera (twice their box's radius past its
** target), never nearer than 25 m, and at least 60 m deep. */
void adapt_camera_fog(const adapt_world *world, const adapt_camera *camera, float *near, float *far);
/* The column-major view-projection matrix for a width x height image (near
** 0.05 m, far 300 m). */
void adapt_camera_view_proj(const adapt_camera *camera, int width, int height, float out[16]);
/* Projects a world point to pixel coordinates (origin top-left). False when
** it is behind the camera. */
bool adapt_camera_project(const adapt_camera *camera, int width, int height, adapt_vec3 p, float *px, float *py);

#endif
