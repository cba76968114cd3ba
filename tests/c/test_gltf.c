/*
** test_gltf.c -- loading the built-in humanoid, the third-party rigs under
** ../shared/thirdparty, and malformed files (each must fail with a message
** naming the file and the problem, and leak nothing under ASan).
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "core/adapt_model.h"
#include "io/adapt_gltf.h"
#include "core/adapt_pose.h"
#include "test_util.h"

static adapt_model *load(const char *path) {
  adapt_error err;
  adapt_model *m = adapt_model_load(path, &err);
  if (!m) fail_msg("%s", err.message);
  return m;
}

static void expect_clip(const adapt_model *m, const char *name, double duration) {
  const adapt_clip *c = adapt_model_find_clip(m, name);
  if (!c) fail_msg("%s: no clip '%s'", m->path, name);
  assert_near(c->duration, duration, 0.001);
}

static void builtin_humanoid(void **state) {
  (void)state;
  adapt_model *m = load(ADAPT_ASSETS_BUILD_DIR "/humanoid.glb");
  assert_int_equal(m->skeleton->joint_count, 26);
  assert_int_equal(m->skin_count, 1);
  assert_int_equal(m->mesh_count, 1);
  assert_true(adapt_model_triangle_count(m) > 100);
  static const char *expected[] = {"hips", "spine", "spine1", "chest", "neck", "head", "clavicle_l", "upper_arm_l",
                                   "forearm_l", "hand_l", "thigh_r", "shin_r", "foot_r", "toes_r"};
  for (size_t i = 0; i < sizeof expected / sizeof expected[0]; i++)
    if (adapt_skeleton_find(m->skeleton, expected[i]) < 0) fail_msg("humanoid lacks joint %s", expected[i]);
  expect_clip(m, "idle", 4.0);
  expect_clip(m, "walk", 1.0);
  /* walk has root motion: 1.4 m forward (+Z) per cycle; idle sways in place */
  const adapt_clip *walk = adapt_model_find_clip(m, "walk");
  assert_int_equal(walk->root_joint, 0);
  assert_true(walk->has_root_motion);
  assert_vec3_near(walk->root_velocity, 0, 0, 1.4, 1e-4);
  assert_false(adapt_model_find_clip(m, "idle")->has_root_motion);
  assert_vec3_near(adapt_clip_root_delta(adapt_model_find_clip(m, "idle"), 0, 1, true), 0, 0, 0, 0);
  adapt_vec3 d = adapt_clip_root_delta(walk, 0, 1, true);
  assert_vec3_near(d, 0, 0, 1.4, 1e-4);
  /* standing height: head top about 1.8 m, feet on the ground */
  assert_near(m->bounds_min.y, 0, 0.01);
  assert_near(m->bounds_max.y, 1.8, 0.05);
  /* the rest pose puts the head joint where the generator says (1.59 m) */
  adapt_xform model[ADAPT_MAX_JOINTS];
  adapt_l2m_job job = {m->skeleton, m->skeleton->rest, model, NULL};
  adapt_l2m_run(&job);
  assert_near(model[adapt_skeleton_find(m->skeleton, "head")].t.y, 1.59, 1e-4);
  adapt_model_destroy(m);
}

static void builtin_plaza_is_static(void **state) {
  (void)state;
  adapt_model *m = load(ADAPT_ASSETS_BUILD_DIR "/plaza.glb");
  assert_null(m->skeleton);
  assert_true(m->mesh_count >= 10);
  assert_int_equal(adapt_model_triangle_count(m), m->mesh_count * 12);
  assert_near(m->bounds_min.x, -15, 1e-4);
  assert_near(m->bounds_max.y, 3, 1e-4);
  adapt_model_destroy(m);
}

static int have_thirdparty(void) {
  if (access(ADAPT_THIRDPARTY_DIR "/README.md", R_OK) == 0) return 1;
  print_message("third-party data not found at %s\n", ADAPT_THIRDPARTY_DIR);
  return 0;
}

/* Joint counts, clip names and durations as the files' own JSON gives them
** (see ../shared/thirdparty/README.md). */
static void thirdparty_rigs(void **state) {
  (void)state;
  if (!have_thirdparty()) { skip(); return; }
  adapt_model *m = load(ADAPT_THIRDPARTY_DIR "/gltf-khronos/RiggedFigure.glb");
  assert_int_equal(m->skeleton->joint_count, 19);
  assert_int_equal(m->clip_count, 1);
  expect_clip(m, "animation0", 1.25); /* unnamed in the file */
  assert_int_equal(adapt_model_triangle_count(m), 256);
  adapt_model_destroy(m);

  m = load(ADAPT_THIRDPARTY_DIR "/gltf-khronos/Fox.glb");
  assert_int_equal(m->skeleton->joint_count, 24);
  assert_int_equal(m->clip_count, 3);
  expect_clip(m, "Survey", 3.417);
  expect_clip(m, "Walk", 0.708);
  expect_clip(m, "Run", 1.158);
  assert_int_equal(adapt_model_triangle_count(m), 576);
  adapt_model_destroy(m);

  m = load(ADAPT_THIRDPARTY_DIR "/gltf-cc0-characters/RobotExpressive.glb");
  assert_int_equal(m->skeleton->joint_count, 43);
  assert_int_equal(m->skin_count, 2);
  assert_int_equal(m->clip_count, 14);
  static const struct { const char *n; double d; } robot[] = {
    {"Dance", 3.333}, {"Death", 0.958}, {"Idle", 3.333}, {"Jump", 0.708}, {"No", 1.667}, {"Punch", 0.833},
    {"Running", 0.958}, {"Sitting", 0.417}, {"Standing", 0.417}, {"ThumbsUp", 1.583}, {"Walking", 0.958},
    {"WalkJump", 0.833}, {"Wave", 1.833}, {"Yes", 1.667}};
  for (size_t i = 0; i < sizeof robot / sizeof robot[0]; i++) expect_clip(m, robot[i].n, robot[i].d);
  assert_int_equal(adapt_model_triangle_count(m), 3237);
  adapt_model_destroy(m);

  m = load(ADAPT_THIRDPARTY_DIR "/gltf-cc0-characters/girl.glb");
  assert_int_equal(m->skeleton->joint_count, 23);
  expect_clip(m, "IdleTrack", 1.667);
  expect_clip(m, "RunTrack", 1.0);
  adapt_model_destroy(m);

  m = load(ADAPT_THIRDPARTY_DIR "/gltf-cc0-characters/greenman.glb");
  assert_int_equal(m->skeleton->joint_count, 12);
  expect_clip(m, "0_pose", 0.167);
  expect_clip(m, "1_idle", 2.5);
  expect_clip(m, "2_move", 1.25);
  expect_clip(m, "3_attack", 0.833);
  adapt_model_destroy(m);

  m = load(ADAPT_THIRDPARTY_DIR "/gltf-cc0-characters/greenman_sword.glb");
  assert_null(m->skeleton);
  assert_int_equal(adapt_model_triangle_count(m), 74);
  adapt_model_destroy(m);
}

/* SimpleSkin (text glTF, embedded buffers): the second joint's rotation keys
** are in the file; sampling at a key time must return that key. */
static void simple_skin_keys(void **state) {
  (void)state;
  if (!have_thirdparty()) { skip(); return; }
  adapt_model *m = load(ADAPT_THIRDPARTY_DIR "/gltf-khronos/SimpleSkin.gltf");
  assert_int_equal(m->skeleton->joint_count, 2);
  assert_int_equal(m->clip_count, 1);
  const adapt_clip *c = m->clips[0];
  assert_near(c->duration, 5.5, 1e-4);
  assert_int_equal(c->track_count, 1);
  const adapt_track *tr = &c->tracks[0];
  assert_int_equal(tr->channel, ADAPT_CHANNEL_ROTATION);
  assert_int_equal(tr->joint, 1);
  for (int k = 0; k < tr->key_count; k++) {
    adapt_xform out[2];
    adapt_sample_job job = {c, m->skeleton, tr->times[k], false, false, out};
    assert_true(adapt_sample_run(&job));
    const float *v = tr->values + k * 4;
    assert_quat_near(out[1].r, adapt_q(v[0], v[1], v[2], v[3]), 1e-6);
  }
  adapt_model_destroy(m);
}

/* ---- malformed files ------------------------------------------------------ */


static const char *write_tmp(const char *name, const void *data, size_t len) {
  static char path[512];
  snprintf(path, sizeof path, "%s/%s", test_tmpdir, name);
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  fwrite(data, 1, len, f);
  fclose(f);
  return path;
}

static void expect_failure(const char *path, const char *needle) {
  adapt_error err;
  adapt_model *m = adapt_model_load(path, &err);
  if (m) { adapt_model_destroy(m); fail_msg("%s loaded but should not have", path); }
  if (!strstr(err.message, path)) fail_msg("message does not name the file: %s", err.message);
  if (needle && !strstr(err.message, needle)) fail_msg("message lacks '%s': %s", needle, err.message);
}

/* A minimal skinned glTF with one node and one joint; pieces are swapped in. */
static const char *gltf_with(const char *accessor_count, const char *interp, const char *children) {
  static char doc[4096];
  /* buffer: 8 floats (0, 1, 0, ...): times 0 and 1, then quaternions (0,1,0,0) and (0,0,0,0) */
  snprintf(doc, sizeof doc,
           "{\"asset\":{\"version\":\"2.0\"},"
           "\"buffers\":[{\"byteLength\":32,\"uri\":\"data:application/octet-stream;base64,AAAAAAAAgD8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA=\"}],"
           "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":32}],"
           "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":%s,\"type\":\"SCALAR\"},"
           "{\"bufferView\":0,\"componentType\":5126,\"count\":2,\"type\":\"VEC4\"}],"
           "\"nodes\":[{\"name\":\"j0\"%s},{\"name\":\"j1\"}],"
           "\"skins\":[{\"joints\":[0,1]}],"
           "\"animations\":[{\"name\":\"a\",\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"rotation\"}}],"
           "\"samplers\":[{\"input\":0,\"output\":1,\"interpolation\":\"%s\"}]}]}",
           accessor_count, children, interp);
  return doc;
}

static void malformed_files_fail_cleanly(void **state) {
  (void)state;
  adapt_error err;
  assert_null(adapt_model_load("/nonexistent/dir/model.glb", &err));
  assert_int_equal(err.status, ADAPT_ERR_IO);
  assert_non_null(strstr(err.message, "/nonexistent/dir/model.glb"));

  /* sanity: the template itself loads */
  const char *ok = gltf_with("2", "LINEAR", ",\"children\":[1]");
  adapt_model *m = adapt_model_load(write_tmp("ok.gltf", ok, strlen(ok)), &err);
  if (!m) fail_msg("template should load: %s", err.message);
  assert_int_equal(m->skeleton->joint_count, 2);
  adapt_model_destroy(m);

  expect_failure(write_tmp("wrong.obj", "v 0 0 0\n", 8), "not a .gltf or .glb");
  expect_failure(write_tmp("garbage.gltf", "{ this is not json", 18), NULL);
  expect_failure(write_tmp("empty.glb", "", 0), NULL);
  const char trunc[] = "glTF\x02\x00\x00\x00\xff\xff\x00\x00";
  expect_failure(write_tmp("truncated.glb", trunc, sizeof trunc - 1), NULL);
  /* accessor reads past its buffer */
  const char *oob = gltf_with("1000", "LINEAR", ",\"children\":[1]");
  expect_failure(write_tmp("oob.gltf", oob, strlen(oob)), "past the end");
  /* CUBICSPLINE needs three outputs per key: 2 keys, 2 outputs */
  const char *cubic = gltf_with("2", "CUBICSPLINE", ",\"children\":[1]");
  expect_failure(write_tmp("cubic.gltf", cubic, strlen(cubic)), "CUBICSPLINE");
  const char *interp = gltf_with("2", "BOUNCY", ",\"children\":[1]");
  expect_failure(write_tmp("interp.gltf", interp, strlen(interp)), NULL);
  /* a node that is its own child */
  const char *cycle = gltf_with("2", "LINEAR", ",\"children\":[0]");
  expect_failure(write_tmp("cycle.gltf", cycle, strlen(cycle)), NULL);
  /* child index out of range */
  const char *range = gltf_with("2", "LINEAR", ",\"children\":[9]");
  expect_failure(write_tmp("range.gltf", range, strlen(range)), NULL);
}

/* A triangle whose material's base colour is a 2x2 PNG (red, green / blue,
** white), the image's uri given (a data URI or a file beside the model; an
** image inside a .glb is test_render's girl.glb). */
static const char *textured_triangle(const char *image) {
  static char doc[4096];
  snprintf(doc, sizeof doc,
           "{\"asset\":{\"version\":\"2.0\"},"
           "\"buffers\":[{\"byteLength\":60,\"uri\":\"data:application/octet-stream;base64,"
           "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAACAPgAAgD4AAEA/AACAPgAAgD4AAEA/\"}],"
           "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,\"byteLength\":24}],"
           "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[1,1,0]},"
           "{\"bufferView\":1,\"componentType\":5126,\"count\":3,\"type\":\"VEC2\"}],"
           "\"images\":[{\"uri\":\"%s\"}],\"textures\":[{\"source\":0}],"
           "\"materials\":[{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0},\"baseColorFactor\":[1,0.5,1,1]}}],"
           "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"TEXCOORD_0\":1},\"material\":0}]}],"
           "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]}",
           image);
  return doc;
}

#define PNG_2X2 "iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAEklEQVR4nGP4z8DwHwyBNBgAAEnICff5q7YNAAAAAElFTkSuQmCC"

/* Base-colour textures: decoded from a data URI and from a file beside the
** model, pixels as in the image (top row first), the primitive's UVs and the
** factor kept; an image that does not decode leaves the mesh untextured and
** says so in the model's warning, and the model still loads. */
static void base_colour_textures(void **state) {
  (void)state;
  static const uint8_t want[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  /* the PNG's bytes, for the file form */
  static const char b64[] = PNG_2X2;
  uint8_t png[128];
  size_t n = 0;
  unsigned acc = 0;
  int bits = 0;
  for (const char *c = b64; *c && *c != '='; c++) {
    const char *table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    acc = acc << 6 | (unsigned)(strchr(table, *c) - table);
    if ((bits += 6) >= 8) { bits -= 8; png[n++] = (uint8_t)(acc >> bits); }
  }
  write_tmp("tex.png", png, n);
  const char *forms[2] = {"data:image/png;base64," PNG_2X2, "tex.png"};
  for (int f = 0; f < 2; f++) {
    const char *doc = textured_triangle(forms[f]);
    adapt_error err;
    adapt_model *m = adapt_model_load(write_tmp("tri.gltf", doc, strlen(doc)), &err);
    if (!m) fail_msg("%s: %s", forms[f], err.message);
    assert_int_equal(m->texture_count, 1);
    assert_int_equal(m->textures[0].width, 2);
    assert_int_equal(m->textures[0].height, 2);
    assert_memory_equal(m->textures[0].rgba, want, 16);
    assert_int_equal(m->mesh_count, 1);
    assert_int_equal(m->meshes[0].texture, 0);
    assert_near(m->meshes[0].vertices[1].uv[0], 0.75, 1e-6);
    assert_near(m->meshes[0].vertices[2].uv[1], 0.75, 1e-6);
    assert_near(m->meshes[0].vertices[0].color[1], 0.5, 1e-6); /* the factor */
    assert_string_equal(m->warning, "");
    adapt_model_destroy(m);
  }
  write_tmp("bad.png", "not a png at all", 16);
  const char *doc = textured_triangle("bad.png");
  adapt_error err;
  adapt_model *m = adapt_model_load(write_tmp("tri.gltf", doc, strlen(doc)), &err);
  if (!m) fail_msg("an undecodable image should not stop the load: %s", err.message);
  assert_int_equal(m->texture_count, 0);
  assert_true(m->meshes[0].texture < 0);
  if (!strstr(m->warning, "image 0 left out")) fail_msg("warning: '%s'", m->warning);
  adapt_model_destroy(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(builtin_humanoid),
    cmocka_unit_test(builtin_plaza_is_static),
    cmocka_unit_test(thirdparty_rigs),
    cmocka_unit_test(simple_skin_keys),
    cmocka_unit_test_setup_teardown(malformed_files_fail_cleanly, test_tmpdir_setup, test_tmpdir_teardown),
    cmocka_unit_test_setup_teardown(base_colour_textures, test_tmpdir_setup, test_tmpdir_teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
