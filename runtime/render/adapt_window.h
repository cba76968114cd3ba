/*
** adapt_window.h -- a GLFW window with a GL 3.3 core context, and the input
** the viewer needs: keys as events, mouse drags and wheel as deltas.
*/
#ifndef ADAPT_WINDOW_H
#define ADAPT_WINDOW_H

#include <stdbool.h>

#include "render/adapt_gl.h"

typedef struct adapt_window adapt_window;

typedef enum adapt_key {
  ADAPT_KEY_NONE = 0, ADAPT_KEY_SPACE, ADAPT_KEY_PERIOD, ADAPT_KEY_ESCAPE, ADAPT_KEY_R, ADAPT_KEY_S, ADAPT_KEY_TAB,
  ADAPT_KEY_C, ADAPT_KEY_F, ADAPT_KEY_N, ADAPT_KEY_I,
  ADAPT_KEY_1, ADAPT_KEY_2, ADAPT_KEY_3, ADAPT_KEY_4, ADAPT_KEY_5, ADAPT_KEY_6, ADAPT_KEY_7, ADAPT_KEY_8, ADAPT_KEY_9
} adapt_key;

typedef struct adapt_window_input {
  adapt_key keys[16];   /* pressed since the last poll, in order */
  int key_count;
  float orbit_dx, orbit_dy; /* pixels dragged with the left button */
  float pan_dx, pan_dy;     /* pixels dragged with the right or middle button */
  float zoom;               /* wheel steps, positive = in */
} adapt_window_input;

/* NULL with err when there is no display or no GL 3.3 core context. */
adapt_window *adapt_window_make(int width, int height, const char *title, bool visible, adapt_error *err);
void adapt_window_destroy(adapt_window *w);
/* True when a display can be opened (tries and closes it). */
bool adapt_window_available(void);
adapt_gl_getproc adapt_window_getproc(void);
void adapt_window_poll(adapt_window *w, adapt_window_input *input);
bool adapt_window_should_close(const adapt_window *w);
void adapt_window_framebuffer_size(const adapt_window *w, int *width, int *height);
void adapt_window_swap(adapt_window *w);
void adapt_window_set_title(adapt_window *w, const char *title);

#endif
