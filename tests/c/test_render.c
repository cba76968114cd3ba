/*
** test_render.c -- headless rendering through OSMesa: the frame is not
** blank, the sky and ground are where they should be, and the character is
** drawn where its joints project.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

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

/* The mean colour of the pixels inside [x0,x1]x[y0,y1] that differ from
** the empty frame's (the character's own), in out[3]; returns their count. */
static int mean_inside(const uint8_t *px, const uint8_t *empty, int x0, int y0, int x1, int y1, double out[3]) {
  int n = 0;
  out[0] = out[1] = out[2] = 0;
  for (int y = y0 < 0 ? 0 : y0; y <= y1 && y < SCENE_H; y++)
    for (int x = x0 < 0 ? 0 : x0; x <= x1 && x < SCENE_W; x++) {
      const uint8_t *p = at(px, x, y), *e = at(empty, x, y);
      if (abs(p[0] - e[0]) + abs(p[1] - e[1]) + abs(p[2] - e[2]) < 24) continue;
      for (int k = 0; k < 3; k++) out[k] += p[k];
      n++;
    }
  for (int k = 0; k < 3 && n; k++) out[k] /= n;
  return n;
}

/* A textured rig (girl.glb: a base-colour PNG inside the file) is drawn
** with its texture: inside its box on screen its mean colour is far from
** the same rig drawn with the texture dropped (plain white before textures
** were loaded), and it is the pink and red of the image, not grey. */
static void textured_rig_shows_its_texture(void **state) {
  (void)state;
  const char *girl = ADAPT_THIRDPARTY_DIR "/gltf-cc0-characters/girl.glb";
  if (access(girl, R_OK) != 0) { skip(); return; }
  adapt_world *w[3];
  uint8_t *px[3];
  adapt_camera cam = {{0, 1.0f, 2.6f}, {0, 0.7f, 0}, 50.0f * ADAPT_PI / 180.0f};
  int box[4] = {SCENE_W, SCENE_H, 0, 0};
  for (int k = 0; k < 3; k++) { /* textured, texture dropped, empty */
    adapt_world_desc d = {0};
    d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
    w[k] = adapt_world_make(&d, NULL);
    adapt_world_add_environment(w[k], "plaza", adapt_xform_identity(), NULL);
    if (k < 2) {
      adapt_character_desc c = {.name = "girl", .model = girl, .position = {0, 0, 0}, .heading = 0};
      adapt_error err;
      adapt_character_id id = adapt_world_spawn(w[k], &c, &err);
      if (!id) fail_msg("%s", err.message);
      adapt_model *m = (adapt_model *)adapt_world_character(w[k], id)->model;
      assert_true(m->texture_count >= 1);
      assert_string_equal(m->warning, "");
      for (int q = 0; k == 1 && q < m->mesh_count; q++) m->meshes[q].texture = -1; /* this world's copy only: drawn with its colours alone */
      adapt_world_step(w[k]);
      if (k == 0) /* the box: the model's bounds projected */
        for (int corner = 0; corner < 8; corner++) {
          adapt_vec3 p = adapt_v3(corner & 1 ? m->bounds_max.x : m->bounds_min.x, corner & 2 ? m->bounds_max.y : m->bounds_min.y,
                                  corner & 4 ? m->bounds_max.z : m->bounds_min.z);
          float sx, sy;
          if (!adapt_camera_project(&cam, SCENE_W, SCENE_H, p, &sx, &sy)) continue;
          box[0] = (int)fminf((float)box[0], sx); box[1] = (int)fminf((float)box[1], sy);
          box[2] = (int)fmaxf((float)box[2], sx); box[3] = (int)fmaxf((float)box[3], sy);
        }
    }
    adapt_renderer_draw(renderer, w[k], &cam, SCENE_W, SCENE_H, NULL);
    px[k] = malloc(SCENE_W * SCENE_H * 4);
    adapt_renderer_read_pixels(renderer, SCENE_W, SCENE_H, px[k]);
  }
  if (getenv("ADAPT_TEST_PNG")) adapt_image_write_png(getenv("ADAPT_TEST_PNG"), px[0], SCENE_W, SCENE_H, NULL);
  double tex[3], plain[3];
  int nt = mean_inside(px[0], px[2], box[0], box[1], box[2], box[3], tex), np = mean_inside(px[1], px[2], box[0], box[1], box[2], box[3], plain);
  print_message("girl.glb in box (%d,%d)-(%d,%d): textured %d px mean (%.0f, %.0f, %.0f), without the texture %d px mean (%.0f, %.0f, %.0f)\n", box[0], box[1],
                box[2], box[3], nt, tex[0], tex[1], tex[2], np, plain[0], plain[1], plain[2]);
  assert_true(nt > 400 && np > 400);
  double d = fabs(tex[0] - plain[0]) + fabs(tex[1] - plain[1]) + fabs(tex[2] - plain[2]);
  if (d < 60) fail_msg("the textured rig's mean colour is %.0f from the untextured one's (want 60 or more)", d);
  assert_true(tex[0] > tex[2] + 20); /* pink dress, red hair */
  assert_true(fabs(plain[0] - plain[2]) < 15); /* white under grey light */
  for (int k = 0; k < 3; k++) { free(px[k]); adapt_world_destroy(w[k]); }
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(frame_is_not_blank),
    cmocka_unit_test(character_is_where_its_joints_project),
    cmocka_unit_test(textured_rig_shows_its_texture),
  };
  return cmocka_run_group_tests(tests, setup, teardown);
}
