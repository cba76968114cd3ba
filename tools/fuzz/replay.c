/*
** replay.c -- main() for a harness outside libFuzzer: feeds it every file
** under the folders (or the files) given, in name order, and says how many.
** The suite runs this on tests/data/fuzz/<harness>/ in the normal and the
** sanitizer builds, so every input saved there (seeds, and the crashes fuzzing
** found) is checked on every run.
*/
#include <dirent.h>
#include <sys/stat.h>

#include "fuzz_common.h"

static int replay_file(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) { fprintf(stderr, "replay: cannot open %s\n", path); return -1; }
  size_t cap = 1 << 16, n = 0;
  uint8_t *buf = malloc(cap);
  size_t got;
  while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
    n += got;
    if (n == cap) { uint8_t *nb = realloc(buf, cap * 2); if (!nb) { free(buf); buf = NULL; break; } buf = nb; cap *= 2; }
  }
  fclose(f);
  if (!buf) { fprintf(stderr, "replay: out of memory for %s\n", path); return -1; }
  LLVMFuzzerTestOneInput(buf, n);
  free(buf);
  return 1;
}

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

int main(int argc, char **argv) {
  int total = 0;
  for (int i = 1; i < argc; i++) {
    struct stat st;
    if (stat(argv[i], &st) != 0) { fprintf(stderr, "replay: %s does not exist\n", argv[i]); return 1; }
    if (!S_ISDIR(st.st_mode)) { if (replay_file(argv[i]) < 0) return 1; total++; continue; }
    DIR *d = opendir(argv[i]);
    if (!d) { fprintf(stderr, "replay: cannot read %s\n", argv[i]); return 1; }
    char *names[4096];
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) && n < 4096)
      if (e->d_name[0] != '.') names[n++] = strdup(e->d_name);
    closedir(d);
    qsort(names, (size_t)n, sizeof names[0], by_name);
    for (int k = 0; k < n; k++) {
      char path[4096];
      snprintf(path, sizeof path, "%s/%s", argv[i], names[k]);
      if (replay_file(path) < 0) return 1;
      free(names[k]);
      total++;
    }
  }
  if (total == 0) { fprintf(stderr, "replay: no inputs\n"); return 1; }
  printf("replay: %d inputs, none crashed\n", total);
  return 0;
}
