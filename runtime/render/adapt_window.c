/*
** adapt_window.c -- GLFW window. GLFW is process-global, so windows are
** reference-counted around glfwInit/glfwTerminate.
*/
#include "render/adapt_window.h"

#include <GLFW/glfw3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct adapt_window {
  GLFWwindow *handle;
  adapt_window_input pending;
  double last_x, last_y;
  bool have_last;
};

static int glfw_users;
static char glfw_error[256];

static void on_error(int code, const char *msg) {
  (void)code;
  snprintf(glfw_error, sizeof glfw_error, "%s", msg);
}

static bool glfw_acquire(adapt_error *err) {
  if (glfw_users++ > 0) return true;
  glfwSetErrorCallback(on_error);
  glfw_error[0] = '\0';
  if (!glfwInit()) {
    glfw_users = 0;
    adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "window: no display (%s)", glfw_error[0] ? glfw_error : "glfwInit failed");
    return false;
  }
  return true;
}

static void glfw_release(void) {
  if (glfw_users > 0 && --glfw_users == 0) glfwTerminate();
}

static adapt_gl_proc window_getproc(const char *name) { return (adapt_gl_proc)glfwGetProcAddress(name); }
adapt_gl_getproc adapt_window_getproc(void) { return window_getproc; }

bool adapt_window_available(void) {
  if (!getenv("DISPLAY") && !getenv("WAYLAND_DISPLAY")) return false;
  if (!glfw_acquire(NULL)) return false;
  glfw_release();
  return true;
}

static void push_key(adapt_window *w, adapt_key k) {
  if (w->pending.key_count < 16) w->pending.keys[w->pending.key_count++] = k;
}

static void on_key(GLFWwindow *h, int key, int scancode, int action, int mods) {
  (void)scancode; (void)mods;
  adapt_window *w = glfwGetWindowUserPointer(h);
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  switch (key) {
    case GLFW_KEY_SPACE: push_key(w, ADAPT_KEY_SPACE); break;
    case GLFW_KEY_PERIOD: push_key(w, ADAPT_KEY_PERIOD); break;
    case GLFW_KEY_ESCAPE: push_key(w, ADAPT_KEY_ESCAPE); break;
    case GLFW_KEY_R: push_key(w, ADAPT_KEY_R); break;
    case GLFW_KEY_S: push_key(w, ADAPT_KEY_S); break;
    case GLFW_KEY_C: push_key(w, ADAPT_KEY_C); break;
    case GLFW_KEY_F: push_key(w, ADAPT_KEY_F); break;
    case GLFW_KEY_N: push_key(w, ADAPT_KEY_N); break;
    case GLFW_KEY_TAB: push_key(w, ADAPT_KEY_TAB); break;
    case GLFW_KEY_I: push_key(w, ADAPT_KEY_I); break;
    case GLFW_KEY_1: case GLFW_KEY_2: case GLFW_KEY_3: case GLFW_KEY_4: case GLFW_KEY_5:
    case GLFW_KEY_6: case GLFW_KEY_7: case GLFW_KEY_8: case GLFW_KEY_9:
      push_key(w, (adapt_key)(ADAPT_KEY_1 + (key - GLFW_KEY_1))); break;
    default: break;
  }
}

static void on_cursor(GLFWwindow *h, double x, double y) {
  adapt_window *w = glfwGetWindowUserPointer(h);
  if (w->have_last) {
    float dx = (float)(x - w->last_x), dy = (float)(y - w->last_y);
    if (glfwGetMouseButton(h, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) { w->pending.orbit_dx += dx; w->pending.orbit_dy += dy; }
    else if (glfwGetMouseButton(h, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
             glfwGetMouseButton(h, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS) { w->pending.pan_dx += dx; w->pending.pan_dy += dy; }
  }
  w->last_x = x; w->last_y = y; w->have_last = true;
}

static void on_scroll(GLFWwindow *h, double dx, double dy) {
  (void)dx;
  adapt_window *w = glfwGetWindowUserPointer(h);
  w->pending.zoom += (float)dy;
}

adapt_window *adapt_window_make(int width, int height, const char *title, bool visible, adapt_error *err) {
  if (!glfw_acquire(err)) return NULL;
  adapt_window *w = calloc(1, sizeof *w);
  if (!w) { glfw_release(); adapt_error_set(err, ADAPT_ERR_NOMEM, "window: out of memory"); return NULL; }
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RED_BITS, 8); glfwWindowHint(GLFW_GREEN_BITS, 8); glfwWindowHint(GLFW_BLUE_BITS, 8);
  glfwWindowHint(GLFW_ALPHA_BITS, 8); glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  glfw_error[0] = '\0';
  w->handle = glfwCreateWindow(width, height, title ? title : "ADAPT", NULL, NULL);
  if (!w->handle) {
    adapt_error_set(err, ADAPT_ERR_UNSUPPORTED, "window: cannot open a GL 3.3 core window (%s)", glfw_error[0] ? glfw_error : "unknown reason");
    free(w);
    glfw_release();
    return NULL;
  }
  glfwSetWindowUserPointer(w->handle, w);
  glfwSetKeyCallback(w->handle, on_key);
  glfwSetCursorPosCallback(w->handle, on_cursor);
  glfwSetScrollCallback(w->handle, on_scroll);
  glfwMakeContextCurrent(w->handle);
  glfwSwapInterval(1);
  return w;
}

void adapt_window_destroy(adapt_window *w) {
  if (!w) return;
  glfwDestroyWindow(w->handle);
  free(w);
  glfw_release();
}

void adapt_window_poll(adapt_window *w, adapt_window_input *input) {
  glfwPollEvents();
  *input = w->pending;
  memset(&w->pending, 0, sizeof w->pending);
}

bool adapt_window_should_close(const adapt_window *w) { return glfwWindowShouldClose(w->handle); }
void adapt_window_framebuffer_size(const adapt_window *w, int *width, int *height) { glfwGetFramebufferSize(w->handle, width, height); }
void adapt_window_swap(adapt_window *w) { glfwSwapBuffers(w->handle); }
void adapt_window_set_title(adapt_window *w, const char *title) { glfwSetWindowTitle(w->handle, title); }
