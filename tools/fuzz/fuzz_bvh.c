/* fuzz_bvh.c -- the BVH reader, and sampling what it accepts. */
#include "fuzz_common.h"
#include "io/adapt_bvh.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const char *path = fuzz_file(data, size, "bvh");
  if (!path) return 0;
  adapt_error err;
  adapt_bvh *b = adapt_bvh_load(path, &err);
  if (b) {
    adapt_xform local[ADAPT_BVH_MAX_JOINTS];
    float d = adapt_bvh_duration(b);
    adapt_bvh_sample(b, 0, false, local);
    adapt_bvh_sample(b, d * 0.5f, true, local);
    adapt_bvh_sample(b, d * 3.7f, true, local);
    adapt_bvh_destroy(b);
  }
  return 0;
}
