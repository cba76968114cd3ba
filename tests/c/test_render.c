/*
** test_render.c -- headless rendering through OSMesa: the frame is not
** blank, the sky and ground are where they should be, and the character is
** drawn where its joints project.
*/
#include <stdlib.h>
#include <string.h>

#include "render/adapt_image.h"
#include "render/adapt_offscreen.h"
#include "render_scene.h"
#include "test_util.h"

static adapt_offscreen *ctx;
static adapt_renderer *renderer;

static int setup(void **state) {
  (void)state;
  adapt_error err;
  ctx = adapt_offscreen_make(SCENE_W, SCENE_H, &err);
  if (!ctx) { print_error("%s\n", err.message); return -1; }
  renderer = adapt_renderer_make(adapt_offscreen_getproc(), &err);
  if (!renderer) { print_error("%s\n", err.message); return -1; }
  return 0;
}

static int teardown(void **state) {
  (void)state;
  adapt_renderer_destroy(renderer);
  adapt_offscreen_destroy(ctx);
  return 0;
}

static uint8_t *render(adapt_world *w) {
  adapt_camera cam = scene_camera();
  adapt_renderer_draw(renderer, w, &cam, SCENE_W, SCENE_H, NULL);
  uint8_t *px = malloc(SCENE_W * SCENE_H * 4);
  adapt_renderer_read_pixels(renderer, SCENE_W, SCENE_H, px);
  return px;
}

static const uint8_t *at(const uint8_t *px, int x, int y) { return px + ((size_t)y * SCENE_W + (size_t)x) * 4; }

static void frame_is_not_blank(void **state) {
  (void)state;
  adapt_world *w = scene_make(true);
  uint8_t *px = render(w);
  /* many distinct colours, not one flat fill */
  int distinct = 0;
  uint32_t seen[64] = {0};
  for (int i = 0; i < SCENE_W * SCENE_H; i += 7) {
    uint32_t c = (uint32_t)px[i * 4] << 16 | (uint32_t)px[i * 4 + 1] << 8 | px[i * 4 + 2];
    int found = 0;
    for (int k = 0; k < distinct && !found; k++) found = seen[k] == c;
    if (!found && distinct < 64) seen[distinct++] = c;
  }
  assert_true(distinct >= 20);
  /* top row is sky (blue-ish grey), bottom row is ground (green-grey, darker) */
  const uint8_t *sky = at(px, SCENE_W / 2, 2), *ground = at(px, SCENE_W / 2, SCENE_H - 3);
  assert_true(sky[2] > sky[0]);
  assert_true(ground[0] + ground[1] + ground[2] < sky[0] + sky[1] + sky[2]);
  if (getenv("ADAPT_TEST_PNG")) adapt_image_write_png(getenv("ADAPT_TEST_PNG"), px, SCENE_W, SCENE_H, NULL);
  free(px);
  adapt_world_destroy(w);
}

/* Pixels around the projected head, chest and feet change when the character
** is added; far corners do not. */
static void character_is_where_its_joints_project(void **state) {
  (void)state;
  adapt_world *with = scene_make(true), *without = scene_make(false);
  uint8_t *a = render(with), *b = render(without);
  adapt_camera cam = scene_camera();
  adapt_character_id id = adapt_world_find(with, "subject");
  const adapt_character *c = adapt_world_character(with, id);
  const char *joints[] = {"head", "chest", "hips"};
  for (int k = 0; k < 3; k++) {
    adapt_vec3 p;
    assert_true(adapt_character_joint_world(with, id, adapt_skeleton_find(c->model->skeleton, joints[k]), &p));
    float sx, sy;
    assert_true(adapt_camera_project(&cam, SCENE_W, SCENE_H, p, &sx, &sy));
    assert_true(sx > 5 && sx < SCENE_W - 5 && sy > 5 && sy < SCENE_H - 5);
    int changed = 0;
    for (int dy = -2; dy <= 2; dy++)
      for (int dx = -2; dx <= 2; dx++) {
        const uint8_t *pa = at(a, (int)sx + dx, (int)sy + dy), *pb = at(b, (int)sx + dx, (int)sy + dy);
        changed += abs(pa[0] - pb[0]) + abs(pa[1] - pb[1]) + abs(pa[2] - pb[2]) > 30;
      }
    if (changed < 15) fail_msg("joint %s at (%.0f, %.0f): only %d of 25 pixels changed", joints[k], sx, sy, changed);
  }
  const int corners[4][2] = {{2, 2}, {SCENE_W - 3, 2}, {2, SCENE_H - 3}, {SCENE_W - 3, SCENE_H - 3}};
  for (int k = 0; k < 4; k++) assert_memory_equal(at(a, corners[k][0], corners[k][1]), at(b, corners[k][0], corners[k][1]), 3);
  free(a); free(b);
  adapt_world_destroy(with);
  adapt_world_destroy(without);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(frame_is_not_blank),
    cmocka_unit_test(character_is_where_its_joints_project),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
