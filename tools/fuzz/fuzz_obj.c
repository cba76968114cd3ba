/* fuzz_obj.c -- the OBJ loader (tinyobjloader and the shim). */
#include "fuzz_common.h"
#include "io/adapt_obj.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const char *path = fuzz_file(data, size, "obj");
  if (!path) return 0;
  adapt_triangles t;
  adapt_error err;
  if (adapt_obj_load(path, &t, &err)) adapt_triangles_free(&t);
  return 0;
}
