/*
** loaders.c -- hostile files for every loader, made by generators: each case
** must end in a clear error that names the problem (or load, where the file
** is valid but large), with no crash, no sanitizer report, and bounded time
** and memory. Classes: glTF arithmetic (counts and offsets that overflow),
** unchecked indices, empty skins, deep and long hierarchies, zero-filled
** accessors larger than the file, URIs outside the model's folder, FIFOs;
** BVH times and counts; SteerSuite depth, counts and numbers; graph JSON
** depth; OBJ indices.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "anim/adapt_graph.h"
#include "io/adapt_bvh.h"
#include "io/adapt_gltf.h"
#include "io/adapt_obj.h"
#include "io/adapt_scenario.h"
#include "test_util.h"

/* Bounds every case must stay within: far above what a sound loader needs
** (each case takes milliseconds), far below what the old faults took (a
** quadratic cycle check took 60 s, a zero-filled accessor 11.8 GB). */
#define MAX_SECONDS 20.0
#define MAX_GROWTH_MB 400


static const char *tmp_path(const char *name) {
  static char path[4][512];
  static int next;
  char *p = path[next++ % 4];
  snprintf(p, sizeof path[0], "%s/%s", test_tmpdir, name);
  return p;
}

static const char *write_file(const char *name, const char *text) {
  const char *path = tmp_path(name);
  FILE *f = fopen(path, "wb");
  assert_non_null(f);
  fwrite(text, 1, strlen(text), f);
  fclose(f);
  return path;
}

/* ---- bounds on time and memory ---------------------------------------- */

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static long peak_mb(void) {
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

typedef struct bound {
  const char *what;
  double start;
  long peak;
} bound;

static bound begin(const char *what) { return (bound){what, now(), peak_mb()}; }

static void end(bound b) {
  double s = now() - b.start;
  long grew = peak_mb() - b.peak;
  if (s > MAX_SECONDS) fail_msg("%s took %.1f s (bound %.0f s)", b.what, s, MAX_SECONDS);
  if (grew > MAX_GROWTH_MB) fail_msg("%s grew the peak memory by %ld MB (bound %d MB)", b.what, grew, MAX_GROWTH_MB);
}

/* ---- glTF ---------------------------------------------------------------- */

/* One triangle: 3 VEC3 floats (36 bytes) in a base64 data URI, followed by
** whatever accessors, nodes and skins the case asks for. */
#define TRIANGLE_B64 "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAAAAAAIA/"

static char *gltf_doc(const char *accessors, const char *attributes, const char *nodes, const char *extra) {
  size_t cap = strlen(accessors) + strlen(attributes) + strlen(nodes) + strlen(extra) + 1024;
  char *doc = malloc(cap);
  assert_non_null(doc);
  snprintf(doc, cap,
           "{\"asset\":{\"version\":\"2.0\"},"
           "\"buffers\":[{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64," TRIANGLE_B64 "\"}],"
           "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":36}],"
           "\"accessors\":[%s],"
           "\"meshes\":[{\"primitives\":[{\"attributes\":{%s}}]}],"
           "\"nodes\":[%s]%s}",
           accessors, attributes, nodes, extra);
  return doc;
}

#define POSITION_ACCESSOR "{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}"

static void gltf_refused(const char *name, char *doc, const char *needle) {
  bound b = begin(name);
  const char *path = write_file(name, doc);
  free(doc);
  adapt_error err;
  adapt_model *m = adapt_model_load(path, &err);
  if (m) { adapt_model_destroy(m); fail_msg("%s loaded but should have been refused", name); }
  if (!strstr(err.message, name)) fail_msg("%s: the message does not name the file: %s", name, err.message);
  if (needle && !strstr(err.message, needle)) fail_msg("%s: expected '%s' in: %s", name, needle, err.message);
  end(b);
}

static void gltf_arithmetic(void **state) {
  (void)state;
  /* the template loads */
  char *ok = gltf_doc(POSITION_ACCESSOR, "\"POSITION\":0", "{\"mesh\":0}", "");
  adapt_error err;
  const char *path = write_file("ok.gltf", ok);
  free(ok);
  adapt_model *m = adapt_model_load(path, &err);
  if (!m) fail_msg("the template should load: %s", err.message);
  assert_int_equal(m->meshes[0].vertex_count, 3);
  adapt_model_destroy(m);

  /* count near 2^62: count x stride overflows size_t */
  gltf_refused("count62.gltf", gltf_doc("{\"bufferView\":0,\"componentType\":5126,\"count\":4611686018427387904,\"type\":\"VEC3\"}",
                                       "\"POSITION\":0", "{\"mesh\":0}", ""), "elements");
  /* a count whose last element lands past the buffer after wrapping */
  gltf_refused("countwrap.gltf", gltf_doc("{\"bufferView\":0,\"componentType\":5126,\"count\":1537228672809129302,\"type\":\"VEC3\"}",
                                         "\"POSITION\":0", "{\"mesh\":0}", ""), NULL);
  /* byteOffset near 2^64: offset + size wraps */
  gltf_refused("offset64.gltf", gltf_doc("{\"bufferView\":0,\"byteOffset\":18446744073709551600,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}",
                                        "\"POSITION\":0", "{\"mesh\":0}", ""), NULL);
  /* a 2 KB file asking for 10^9 and 10^7 zero-filled elements */
  gltf_refused("zeros9.gltf", gltf_doc("{\"componentType\":5126,\"count\":1000000000,\"type\":\"VEC3\"}",
                                      "\"POSITION\":0", "{\"mesh\":0}", ""), "elements");
  gltf_refused("zeros7.gltf", gltf_doc("{\"componentType\":5126,\"count\":10000000,\"type\":\"VEC3\"}",
                                      "\"POSITION\":0", "{\"mesh\":0}", ""), "no data");
  /* an index above 2^24 is reported exactly (it was read through a float) */
  const char *big =
      "{\"asset\":{\"version\":\"2.0\"},"
      "\"buffers\":[{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64," TRIANGLE_B64 "\"},"
      "{\"byteLength\":12,\"uri\":\"data:application/octet-stream;base64,AAAAAAEAAAABAAAB\"}],"
      "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36},{\"buffer\":1,\"byteLength\":12}],"
      "\"accessors\":[" POSITION_ACCESSOR ",{\"bufferView\":1,\"componentType\":5125,\"count\":3,\"type\":\"SCALAR\"}],"
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1}]}],\"nodes\":[{\"mesh\":0}]}";
  gltf_refused("bigindex.gltf", strdup(big), "index 16777217");
}

static void gltf_indices(void **state) {
  (void)state;
  /* an attribute accessor index that is never checked */
  gltf_refused("color.gltf", gltf_doc(POSITION_ACCESSOR, "\"POSITION\":0,\"COLOR_0\":99", "{\"mesh\":0}", ""), "accessor 99 is out of range");
  gltf_refused("normal.gltf", gltf_doc(POSITION_ACCESSOR, "\"POSITION\":0,\"NORMAL\":-7", "{\"mesh\":0}", ""), NULL);
  /* a skin with no joints */
  gltf_refused("nojoints.gltf", gltf_doc(POSITION_ACCESSOR, "\"POSITION\":0", "{\"mesh\":0}", ",\"skins\":[{\"joints\":[]}]"), "no joints");
  /* a skin naming a node that is not there */
  gltf_refused("farjoint.gltf", gltf_doc(POSITION_ACCESSOR, "\"POSITION\":0", "{\"mesh\":0}", ",\"skins\":[{\"joints\":[5]}]"), "out of range");
  /* a two-node cycle */
  gltf_refused("cycle.gltf", gltf_doc(POSITION_ACCESSOR, "\"POSITION\":0", "{\"mesh\":0,\"children\":[1]},{\"children\":[0]}", ""), "cycle");
}

/* A chain of n nodes, the mesh on the deepest; joints (if any) name the top
** and the bottom, so the skeleton takes the whole chain. */
static char *chain_doc(int n, bool skinned) {
  size_t cap = (size_t)n * 64 + 64;
  char *nodes = malloc(cap);
  assert_non_null(nodes);
  size_t len = 0;
  for (int i = 0; i < n; i++) {
    len += (size_t)snprintf(nodes + len, cap - len, "%s{\"translation\":[0,0.001,0]", i ? "," : "");
    if (i + 1 < n) len += (size_t)snprintf(nodes + len, cap - len, ",\"children\":[%d]}", i + 1);
    else len += (size_t)snprintf(nodes + len, cap - len, ",\"mesh\":0}");
  }
  char skin[64] = "";
  if (skinned) snprintf(skin, sizeof skin, ",\"skins\":[{\"joints\":[0,%d]}]", n - 1);
  char *doc = gltf_doc(POSITION_ACCESSOR, "\"POSITION\":0", nodes, skin);
  free(nodes);
  return doc;
}

static void gltf_hierarchies(void **state) {
  (void)state;
  /* 100k nodes deep: walks used to recurse and overflow the stack */
  bound b = begin("a 100k-node chain");
  char *doc = chain_doc(100000, false);
  const char *path = write_file("chain.gltf", doc);
  free(doc);
  adapt_error err;
  adapt_model *m = adapt_model_load(path, &err);
  if (!m) fail_msg("a deep chain is a valid file: %s", err.message);
  /* the mesh sits under 100k translations of 1 mm */
  assert_float_equal(m->bounds_min.y, 100.0f, 0.5f);
  adapt_model_destroy(m);
  end(b);
  /* 200k nodes in a skeleton: the cycle check was quadratic (60 s) */
  b = begin("a 200k-node skeleton");
  doc = chain_doc(200000, true);
  path = write_file("skeleton.gltf", doc);
  free(doc);
  m = adapt_model_load(path, &err);
  assert_null(m);
  if (!strstr(err.message, "joints, more than")) fail_msg("expected the joint limit: %s", err.message);
  end(b);
}

static void gltf_files_outside(void **state) {
  (void)state;
  char dir[600];
  snprintf(dir, sizeof dir, "%s/model", test_tmpdir);
  assert_int_equal(mkdir(dir, 0700), 0);
  const char *secret = write_file("secret.bin", "0123456789abcdef0123456789abcdef0123");
  (void)secret;
  const char *doc =
      "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":36,\"uri\":\"../secret.bin\"}],"
      "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
      "\"accessors\":[" POSITION_ACCESSOR "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],"
      "\"nodes\":[{\"mesh\":0}]}";
  const char *path = write_file("model/up.gltf", doc);
  adapt_error err;
  adapt_model *m = adapt_model_load(path, &err);
  if (m) { adapt_model_destroy(m); fail_msg("a buffer outside the model's folder was read"); }
  if (!strstr(err.message, "outside the model's folder")) fail_msg("expected the refusal to say why: %s", err.message);
  /* absolute paths are no way round it */
  char abs_doc[1024];
  snprintf(abs_doc, sizeof abs_doc,
           "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":36,\"uri\":\"%s/secret.bin\"}],"
           "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
           "\"accessors\":[" POSITION_ACCESSOR "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],"
           "\"nodes\":[{\"mesh\":0}]}", test_tmpdir);
  path = write_file("model/abs.gltf", abs_doc);
  assert_null(adapt_model_load(path, &err));
  if (!strstr(err.message, "secret.bin")) fail_msg("expected the refusal to name the URI: %s", err.message);
  /* a folder the user allows */
  const char *roots[1] = {test_tmpdir};
  path = tmp_path("model/up.gltf");
  m = adapt_model_load_within(path, roots, 1, &err);
  if (!m) fail_msg("a buffer in an allowed folder should load: %s", err.message);
  adapt_model_destroy(m);
  /* FIFOs: as the model and as its buffer; neither may block */
  bound b = begin("FIFOs");
  const char *fifo = tmp_path("model/pipe.gltf");
  assert_int_equal(mkfifo(fifo, 0600), 0);
  assert_null(adapt_model_load(fifo, &err));
  if (!strstr(err.message, "not a regular file")) fail_msg("a FIFO model: %s", err.message);
  assert_int_equal(mkfifo(tmp_path("model/pipe.bin"), 0600), 0);
  path = write_file("model/piped.gltf",
                    "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":36,\"uri\":\"pipe.bin\"}],"
                    "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
                    "\"accessors\":[" POSITION_ACCESSOR "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],"
                    "\"nodes\":[{\"mesh\":0}]}");
  assert_null(adapt_model_load(path, &err));
  if (!strstr(err.message, "not a regular file")) fail_msg("a FIFO buffer: %s", err.message);
  end(b);
}

/* ---- BVH ----------------------------------------------------------------- */

static void bvh_refused(const char *name, const char *motion, const char *needle) {
  bound b = begin(name);
  char doc[1024];
  snprintf(doc, sizeof doc,
           "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
           " End Site\n {\n OFFSET 0 1 0\n }\n}\nMOTION\n%s", motion);
  adapt_error err;
  adapt_bvh *bvh = adapt_bvh_load(write_file(name, doc), &err);
  if (bvh) { adapt_bvh_destroy(bvh); fail_msg("%s loaded but should have been refused", name); }
  if (!strstr(err.message, name) || !strstr(err.message, needle)) fail_msg("%s: expected '%s' in: %s", name, needle, err.message);
  end(b);
}

static void bvh_numbers(void **state) {
  (void)state;
  adapt_error err;
  adapt_bvh *ok = adapt_bvh_load(write_file("ok.bvh",
      "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n End Site\n {\n OFFSET 0 1 0\n }\n}\n"
      "MOTION\nFrames: 2\nFrame Time: 0.0333\n0 0 0\n1 1 1\n"), &err);
  if (!ok) fail_msg("the template should load: %s", err.message);
  adapt_bvh_destroy(ok);
  bvh_refused("time.bvh", "Frames: 1\nFrame Time: 3e38\n0 0 0 0 0 0\n", "Frame Time");
  bvh_refused("frames.bvh", "Frames: 1000000000\nFrame Time: 0.01\n0 0 0 0 0 0\n", "Frames");
  bvh_refused("hugeframes.bvh", "Frames: 3e38\nFrame Time: 0.01\n0 0 0 0 0 0\n", "Frames");
  bvh_refused("halfframe.bvh", "Frames: 1.5\nFrame Time: 0.01\n0 0 0 0 0 0\n", "Frames");
  bvh_refused("nan.bvh", "Frames: 1\nFrame Time: 0.01\n0 0 nan 0 0 0\n", "number");
}

/* ---- SteerSuite ---------------------------------------------------------- */

static void steer_refused(const char *name, const char *body, const char *needle) {
  bound b = begin(name);
  char doc[8192];
  snprintf(doc, sizeof doc, "<SteerBenchTestCase xmlns=\"http://www.magix.ucla.edu/steerbench\">%s</SteerBenchTestCase>", body);
  adapt_error err;
  adapt_steer_scenario s;
  if (adapt_steer_load_steersuite(write_file(name, doc), 1, &s, &err)) {
    adapt_steer_free(&s);
    fail_msg("%s loaded but should have been refused", name);
  }
  if (!strstr(err.message, name) || !strstr(err.message, needle)) fail_msg("%s: expected '%s' in: %s", name, needle, err.message);
  end(b);
}

#define AGENT "<agent><initialConditions><radius>0.5</radius><position><x>%s</x><y>0</y><z>0</z></position></initialConditions>" \
              "<goalSequence><seekStaticTarget><targetLocation><x>5</x><y>0</y><z>0</z></targetLocation></seekStaticTarget></goalSequence></agent>"

static void steersuite_limits(void **state) {
  (void)state;
  char body[4096];
  snprintf(body, sizeof body, AGENT, "0");
  adapt_error err;
  adapt_steer_scenario s;
  char doc[8192];
  snprintf(doc, sizeof doc, "<SteerBenchTestCase xmlns=\"http://www.magix.ucla.edu/steerbench\">%s</SteerBenchTestCase>", body);
  if (!adapt_steer_load_steersuite(write_file("ok.xml", doc), 1, &s, &err)) fail_msg("the template should load: %s", err.message);
  assert_int_equal(s.agent_count, 1);
  adapt_steer_free(&s);
  /* nested past 16 levels (the element path array had 16 slots) */
  char deep[4096] = "";
  for (int i = 0; i < 40; i++) strcat(deep, "<a>");
  for (int i = 0; i < 40; i++) strcat(deep, "</a>");
  strcat(deep, body);
  steer_refused("deep.xml", deep, "nested more than 16");
  /* a region of two billion agents (it never finished) */
  steer_refused("count.xml",
                "<agentRegion><numAgents>2000000000</numAgents><regionBounds><xmin>0</xmin><xmax>10</xmax><ymin>0</ymin><ymax>0</ymax>"
                "<zmin>0</zmin><zmax>10</zmax></regionBounds><initialConditions><radius>0.5</radius></initialConditions></agentRegion>",
                "numAgents");
  steer_refused("negative.xml", "<obstacleRegion><numObstacles>-4</numObstacles></obstacleRegion>", "numObstacles");
  /* big regions load, in bounded time: each placement used to check every
  ** agent and obstacle before it (20,000 of each were refused as too full) */
  bound big = begin("20,000 agents and obstacles");
  const char *crowded =
      "<SteerBenchTestCase xmlns=\"http://www.magix.ucla.edu/steerbench\"><obstacleRegion><numObstacles>20000</numObstacles>"
      "<regionBounds><xmin>-150</xmin><xmax>150</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-150</zmin><zmax>0</zmax></regionBounds></obstacleRegion>"
      "<agentRegion><numAgents>20000</numAgents><regionBounds><xmin>-150</xmin><xmax>150</xmax><ymin>0</ymin><ymax>0</ymax><zmin>0</zmin><zmax>150</zmax></regionBounds>"
      "<initialConditions><radius>0.4</radius></initialConditions><goalSequence><seekStaticTarget><targetLocation><random>true</random></targetLocation>"
      "</seekStaticTarget></goalSequence></agentRegion></SteerBenchTestCase>";
  if (!adapt_steer_load_steersuite(write_file("crowded.xml", crowded), 1, &s, &err)) fail_msg("crowded regions: %s", err.message);
  assert_int_equal(s.agent_count, 20000);
  assert_int_equal(s.obstacle_count, 20000);
  for (int i = 0; i < s.agent_count; i += 97) /* placed apart: clear of the obstacles */
    for (int o = 0; o < s.obstacle_count; o++)
      if (adapt_scenario_obstacle_sdf(&s.obstacles[o], s.agents[i].start.x, s.agents[i].start.z) <= 0.4f) fail_msg("agent %d starts inside obstacle %d", i, o);
  adapt_steer_free(&s);
  end(big);
  /* numbers that are not numbers */
  snprintf(body, sizeof body, AGENT, "1e39");
  steer_refused("inf.xml", body, "not a finite number");
}

/* ---- graph JSON and OBJ -------------------------------------------------- */

static void graph_depth(void **state) {
  (void)state;
  adapt_model *humanoid = adapt_model_load(ADAPT_ASSETS_BUILD_DIR "/humanoid.glb", NULL);
  assert_non_null(humanoid);
  adapt_registry reg;
  adapt_registry_init(&reg);
  bound b = begin("deep graph JSON");
  size_t n = 100000;
  char *doc = malloc(n * 2 + 64);
  assert_non_null(doc);
  strcpy(doc, "{\"nodes\":");
  size_t len = strlen(doc);
  for (size_t i = 0; i < n; i++) doc[len++] = '[';
  for (size_t i = 0; i < n; i++) doc[len++] = ']';
  strcpy(doc + len, "}");
  const char *path = write_file("deep.graph.json", doc);
  free(doc);
  adapt_error err;
  adapt_graph *g = adapt_graph_load(path, humanoid, &reg, &err);
  assert_null(g);
  if (!strstr(err.message, "deep.graph.json")) fail_msg("the message does not name the file: %s", err.message);
  end(b);
  adapt_model_destroy(humanoid);
}

static void obj_indices(void **state) {
  (void)state;
  adapt_triangles t;
  adapt_error err;
  assert_false(adapt_obj_load(write_file("far.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 99\n"), &t, &err));
  if (!strstr(err.message, "far.obj")) fail_msg("the message does not name the file: %s", err.message);
  assert_false(adapt_obj_load(write_file("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 -9\n"), &t, &err));
  assert_true(adapt_obj_load(write_file("ok.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n"), &t, &err));
  assert_int_equal(t.triangle_count, 1);
  adapt_triangles_free(&t);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test_setup_teardown(gltf_arithmetic, test_tmpdir_setup, test_tmpdir_teardown),
    cmocka_unit_test_setup_teardown(gltf_indices, test_tmpdir_setup, test_tmpdir_teardown),
    cmocka_unit_test_setup_teardown(gltf_hierarchies, test_tmpdir_setup, test_tmpdir_teardown),
    cmocka_unit_test_setup_teardown(gltf_files_outside, test_tmpdir_setup, test_tmpdir_teardown),
    cmocka_unit_test_setup_teardown(bvh_numbers, test_tmpdir_setup, test_tmpdir_teardown),
    cmocka_unit_test_setup_teardown(steersuite_limits, test_tmpdir_setup, test_tmpdir_teardown),
    cmocka_unit_test_setup_teardown(graph_depth, test_tmpdir_setup, test_tmpdir_teardown),
    cmocka_unit_test_setup_teardown(obj_indices, test_tmpdir_setup, test_tmpdir_teardown),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
