/* fuzz_steersuite.c -- the SteerSuite XML reader (expat and the builder). */
#include "fuzz_common.h"
#include "io/adapt_scenario.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const char *path = fuzz_file(data, size, "xml");
  if (!path) return 0;
  adapt_steer_scenario s;
  adapt_error err;
  if (adapt_steer_load_steersuite(path, 1, &s, &err)) adapt_steer_free(&s);
  return 0;
}
