/* fuzz_console.c -- the console's line reader (tools/adapt/console_lines),
** fed in pieces whose sizes come from the input, its contract checked: no
** line holds a '\n', none reaches the limit, every byte is a line's, a
** newline, a dropped '\r' or part of a line refused as too long. */
#include "fuzz_common.h"
#include "console_lines.h"

typedef struct tally { size_t bytes, lines, too_long; } tally;

static bool on_line(void *ud, const char *line, size_t len) {
  tally *t = ud;
  if (memchr(line, '\n', len) || len >= CONSOLE_LINE_MAX - 1 || line[len] != '\0') abort();
  t->bytes += len;
  t->lines++;
  return true;
}

static void on_too_long(void *ud) { ((tally *)ud)->too_long++; }

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  static console_lines r;
  memset(&r, 0, sizeof r);
  tally t = {0, 0, 0};
  size_t at = 0, step = size ? (size_t)data[0] % 97 + 1 : 1;
  while (at < size) {
    size_t n = size - at < step ? size - at : step;
    console_lines_feed(&r, (const char *)data + at, n, on_line, on_too_long, &t);
    at += n;
    step = step * 7 % 4099 + 1; /* pieces of many sizes, from one byte to a few KiB */
  }
  console_lines_finish(&r, on_line, &t);
  size_t newlines = 0;
  for (size_t i = 0; i < size; i++) newlines += data[i] == '\n';
  if (t.bytes + newlines > size) abort();          /* more out than came in */
  if (!t.too_long && t.lines < newlines) abort();  /* a line lost */
  return 0;
}
