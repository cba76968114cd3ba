/* fuzz_graph.c -- pose-graph JSON: cJSON, then the graph builder against the
** built-in humanoid (every schema check and the dataflow validation). */
#include <cjson/cJSON.h>

#include "fuzz_common.h"
#include "anim/adapt_graph.h"
#include "io/adapt_gltf.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static adapt_model *humanoid;
  static adapt_registry reg;
  if (!humanoid) {
    adapt_error err;
    humanoid = adapt_model_load(ADAPT_ASSETS_BUILD_DIR "/humanoid.glb", &err);
    if (!humanoid) { fprintf(stderr, "fuzz_graph: %s\n", err.message); abort(); }
    adapt_registry_init(&reg);
  }
  cJSON *doc = cJSON_ParseWithLength((const char *)data, size);
  if (!doc) return 0;
  adapt_error err;
  adapt_graph *g = adapt_graph_build(doc, "fuzz", humanoid, &reg, &err);
  adapt_graph_destroy(g);
  cJSON_Delete(doc);
  return 0;
}
