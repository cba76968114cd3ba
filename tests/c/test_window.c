/*
** test_window.c -- the GLFW window renders the same frame as the headless
** path: one scene drawn in a window (under Xvfb in CI) and through OSMesa,
** both read back and compared with a small tolerance. Skips (exit 77) when
** there is no display.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render/adapt_image.h"
#include "render/adapt_offscreen.h"
#include "render/adapt_window.h"
#include "render_scene.h"
#include "test_util.h"

static uint8_t *draw(adapt_gl_getproc getproc, adapt_world *w, char *renderer_name, size_t cap) {
  adapt_error err;
  adapt_renderer *r = adapt_renderer_make(getproc, &err);
  if (!r) fail_msg("%s", err.message);
  snprintf(renderer_name, cap, "%s", adapt_renderer_name(r));
  adapt_camera cam = scene_camera();
  adapt_renderer_draw(r, w, &cam, SCENE_W, SCENE_H, NULL);
  uint8_t *px = malloc(SCENE_W * SCENE_H * 4);
  adapt_renderer_read_pixels(r, SCENE_W, SCENE_H, px);
  adapt_renderer_destroy(r);
  return px;
}

static void window_matches_headless(void **state) {
  (void)state;
  adapt_world *w = scene_make(true);
  adapt_error err;
  adapt_window *win = adapt_window_make(SCENE_W, SCENE_H, "adapt test", true, &err);
  if (!win) fail_msg("%s", err.message);
  int fw, fh;
  adapt_window_framebuffer_size(win, &fw, &fh);
  assert_int_equal(fw, SCENE_W);
  assert_int_equal(fh, SCENE_H);
  char wname[128], oname[128];
  uint8_t *a = draw(adapt_window_getproc(), w, wname, sizeof wname);
  adapt_window_swap(win);
  adapt_window_destroy(win);
  adapt_offscreen *o = adapt_offscreen_make(SCENE_W, SCENE_H, &err);
  if (!o) fail_msg("%s", err.message);
  uint8_t *b = draw(adapt_offscreen_getproc(), w, oname, sizeof oname);
  adapt_offscreen_destroy(o);
  print_message("window renderer: %s; headless renderer: %s\n", wname, oname);
  long total = 0;
  int differing = 0;
  for (int i = 0; i < SCENE_W * SCENE_H; i++) {
    int d = abs(a[i * 4] - b[i * 4]) + abs(a[i * 4 + 1] - b[i * 4 + 1]) + abs(a[i * 4 + 2] - b[i * 4 + 2]);
    total += d;
    differing += d > 24;
  }
  double mean = (double)total / (SCENE_W * SCENE_H * 3);
  print_message("mean channel difference %.3f, %d of %d pixels differ by more than 24\n", mean, differing, SCENE_W * SCENE_H);
  if (getenv("ADAPT_TEST_PNG")) {
    adapt_image_write_png("window.png", a, SCENE_W, SCENE_H, NULL);
    adapt_image_write_png("headless.png", b, SCENE_W, SCENE_H, NULL);
  }
  assert_true(mean < 1.0);
  assert_true(differing < SCENE_W * SCENE_H / 200); /* under 0.5% */
  free(a); free(b);
  adapt_world_destroy(w);
}

int main(void) {
  if (!adapt_window_available()) {
    fprintf(stderr, "test_window: no display; run under xvfb-run\n");
    return 77;
  }
  const struct CMUnitTest tests[] = {cmocka_unit_test(window_matches_headless)};
  return cmocka_run_group_tests(tests, NULL, NULL);
}
