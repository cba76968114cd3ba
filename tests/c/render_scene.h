/*
** render_scene.h -- the fixed scene the render tests draw (header-only,
** shared by test_render.c and test_window.c).
*/
#ifndef ADAPT_RENDER_SCENE_H
#define ADAPT_RENDER_SCENE_H

#include "render/adapt_render.h"
#include "world/adapt_body.h"
#include "world/adapt_world.h"

#define SCENE_W 320
#define SCENE_H 240

static adapt_world *scene_make(bool with_character) {
  adapt_world_desc d = {0};
  d.asset_paths[0] = ADAPT_ASSETS_BUILD_DIR;
  adapt_world *w = adapt_world_make(&d, NULL);
  adapt_world_add_environment(w, "plaza", adapt_xform_identity(), NULL);
  if (with_character) {
    adapt_character_desc c = {.name = "subject", .model = "humanoid", .position = {0, 0, 0}, .heading = 0.4f};
    adapt_character_id id = adapt_world_spawn(w, &c, NULL);
    adapt_body_play(w, id, "walk", true, 1.0f, NULL);
    for (int i = 0; i < 20; i++) adapt_world_step(w);
  }
  return w;
}

static adapt_camera scene_camera(void) {
  adapt_camera cam = {{1.5f, 1.6f, 4.0f}, {0.3f, 0.9f, 0.6f}, 50.0f * ADAPT_PI / 180.0f};
  return cam;
}

#endif
