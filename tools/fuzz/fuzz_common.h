/*
** fuzz_common.h -- what the libFuzzer harnesses share: the loaders read
** paths, so an input is written to a file of its own in a private folder
** (on /dev/shm when there is one) before it is loaded. Each harness defines
** LLVMFuzzerTestOneInput; tools/fuzz/replay.c supplies a main() that feeds
** it the saved inputs under tests/data/fuzz/ (the suite's replay), and
** -fsanitize=fuzzer supplies one that fuzzes (tools/fuzz/run).
*/
#ifndef ADAPT_FUZZ_COMMON_H
#define ADAPT_FUZZ_COMMON_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Writes the input to DIR/input.EXT (DIR made once per process) and returns
** the path; NULL when it cannot (the input is then skipped). */
static inline const char *fuzz_file(const uint8_t *data, size_t size, const char *ext) {
  static char dir[64], path[128];
  if (!dir[0]) {
    snprintf(dir, sizeof dir, "%s/adapt-fuzz-XXXXXX", access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
    if (!mkdtemp(dir)) { dir[0] = '\0'; return NULL; }
  }
  snprintf(path, sizeof path, "%s/input.%s", dir, ext);
  FILE *f = fopen(path, "wb");
  if (!f) return NULL;
  size_t put = fwrite(data, 1, size, f);
  fclose(f);
  return put == size ? path : NULL;
}

#endif
