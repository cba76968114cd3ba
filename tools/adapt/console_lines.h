/*
** console_lines.h -- the console's line reader: bytes as they arrive (any
** split), complete lines out. Pure (no I/O, no Lua), so the fuzz harness
** drives exactly what the console runs. Private to tools/adapt.
**
** Contract: a line is the bytes before a '\n', without a '\r' just before
** it, NUL-terminated for the caller (a NUL inside is kept and counted in
** len, for the caller to refuse). A line of CONSOLE_LINE_MAX - 1 bytes or
** more is never passed on, not even in part: too_long is called once for it
** and everything up to its '\n' is dropped.
*/
#ifndef ADAPT_CONSOLE_LINES_H
#define ADAPT_CONSOLE_LINES_H

#include <stdbool.h>
#include <stddef.h>

#define CONSOLE_LINE_MAX 8192

typedef struct console_lines {
  char buf[CONSOLE_LINE_MAX];
  size_t len;
  bool skipping; /* inside an over-long line, up to its newline */
} console_lines;

/* Return false to stop reading (the rest of the bytes are not looked at). */
typedef bool (*console_line_fn)(void *ud, const char *line, size_t len);
typedef void (*console_too_long_fn)(void *ud);

/* Feeds n bytes; false when a callback stopped it. */
bool console_lines_feed(console_lines *r, const char *data, size_t n, console_line_fn line, console_too_long_fn too_long, void *ud);
/* End of input: a last line without its '\n' is passed on (unless it was
** too long); the reader is empty after. */
void console_lines_finish(console_lines *r, console_line_fn line, void *ud);

#endif
