/* fuzz_gltf.c -- the glTF loader (tinygltf and the shim), .gltf and .glb. */
#include "fuzz_common.h"
#include "io/adapt_gltf.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  /* binary files start with their magic; anything else is read as JSON */
  const char *ext = size >= 4 && memcmp(data, "glTF", 4) == 0 ? "glb" : "gltf";
  const char *path = fuzz_file(data, size, ext);
  if (!path) return 0;
  adapt_error err;
  adapt_model *m = adapt_model_load(path, &err);
  adapt_model_destroy(m);
  return 0;
}
