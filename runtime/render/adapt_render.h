/*
** adapt_render.h -- the one OpenGL 3.3 core renderer, shared by the GLFW
** window and OSMesa headless output.
**
** Draws a ground grid, environment meshes, skinned characters (GPU skinning:
** joint matrices in a texture buffer) and debug lines and points (skeletons,
** targets), with flat shading and one key light. The caller owns the GL
** context and makes it current before every call; the renderer owns the GL
** objects it creates and frees them in adapt_renderer_destroy (with the same
** context current).
**
** Characters of the built-in humanoid are tinted per character: vertices whose
** colour alpha is below 0.75 (the shirt) take the character's tint, chosen by
** spawn order from a 10-colour palette.
*/
#ifndef ADAPT_RENDER_H
#define ADAPT_RENDER_H

#include <stdbool.h>
#include <stdint.h>

#include "render/adapt_gl.h"
#include "world/adapt_camera.h"
#include "world/adapt_world.h"

typedef struct adapt_render_options {
  bool hide_grid;
  bool skeletons;             /* bone lines over the characters */
  bool navigation;            /* navmesh edges, agent circles, velocities and goals */
  bool contributions;         /* joints coloured by the choreographers that posed them
                                 (needs adapt_world_track_contributions) */
} adapt_render_options;

typedef struct adapt_renderer adapt_renderer;

adapt_renderer *adapt_renderer_make(adapt_gl_getproc getproc, adapt_error *err);
void adapt_renderer_destroy(adapt_renderer *r);

/* Draws the world into the current framebuffer, width x height pixels. Debug
** primitives queued since the last draw are drawn and cleared. */
void adapt_renderer_draw(adapt_renderer *r, const adapt_world *world, const adapt_camera *camera, int width, int height,
                         const adapt_render_options *options);

/* Queues a debug line or point (world space, rgb 0..1) for the next draw. */
void adapt_renderer_line(adapt_renderer *r, adapt_vec3 a, adapt_vec3 b, adapt_vec3 rgb);
void adapt_renderer_point(adapt_renderer *r, adapt_vec3 p, float size, adapt_vec3 rgb);
/* Queues overlay text at pixel (x, y) from the top left; scale 1 is about
** 12 pixels a line; "\n" starts a new line. Drawn over everything. */
void adapt_renderer_text(adapt_renderer *r, float x, float y, float scale, const char *text, adapt_vec3 rgb);

/* Reads the current framebuffer into rgba (width*height*4), top row first. */
void adapt_renderer_read_pixels(adapt_renderer *r, int width, int height, uint8_t *rgba);

/* The colour of the slot-th choreographer of a graph in the contribution
** view (slots in declaration order; filters included). */
adapt_vec3 adapt_contribution_colour(int slot);

/* The tint the renderer gives the index-th character in spawn order. */
adapt_vec3 adapt_character_tint(int index);

/* GL_RENDERER string of the current context (for logs). */
const char *adapt_renderer_name(const adapt_renderer *r);

#endif
