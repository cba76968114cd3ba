/*
** adapt_offscreen.h -- a headless GL 3.3 core context through OSMesa
** (Mesa's software rasterizer): no display, no GPU needed.
*/
#ifndef ADAPT_OFFSCREEN_H
#define ADAPT_OFFSCREEN_H

#include "render/adapt_gl.h"

typedef struct adapt_offscreen adapt_offscreen;

/* Creates a width x height RGBA + depth context and makes it current. */
adapt_offscreen *adapt_offscreen_make(int width, int height, adapt_error *err);
void adapt_offscreen_destroy(adapt_offscreen *o);
bool adapt_offscreen_make_current(adapt_offscreen *o);
adapt_gl_getproc adapt_offscreen_getproc(void);

#endif
