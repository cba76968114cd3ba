/*
** console_lines.c -- the console's line reader (see console_lines.h).
*/
#include "console_lines.h"

#include <string.h>

bool console_lines_feed(console_lines *r, const char *data, size_t n, console_line_fn line, console_too_long_fn too_long, void *ud) {
  while (n > 0) {
    const char *nl = memchr(data, '\n', n);
    size_t piece = nl ? (size_t)(nl - data) : n;
    if (r->skipping) {
      if (nl) r->skipping = false; /* the end of the line that was too long: dropped */
    } else if (r->len + piece >= sizeof r->buf - 1) {
      too_long(ud);
      r->len = 0;
      r->skipping = !nl;
    } else {
      memcpy(r->buf + r->len, data, piece);
      r->len += piece;
      if (nl) {
        size_t len = r->len;
        if (len > 0 && r->buf[len - 1] == '\r') len--;
        r->buf[len] = '\0';
        r->len = 0;
        if (!line(ud, r->buf, len)) return false;
      }
    }
    if (!nl) break;
    data = nl + 1;
    n -= piece + 1;
  }
  return true;
}

void console_lines_finish(console_lines *r, console_line_fn line, void *ud) {
  if (r->len > 0 && !r->skipping) {
    size_t len = r->len;
    if (r->buf[len - 1] == '\r') len--;
    r->buf[len] = '\0';
    r->len = 0;
    line(ud, r->buf, len);
  }
  r->len = 0;
  r->skipping = false;
}
