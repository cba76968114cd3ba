/*
** adapt_checked.h -- size arithmetic that says when it overflows. The one
** helper every loader uses for count x stride and offset + size before it
** allocates or reads: a file's numbers are never trusted to fit.
**
** Each returns 1 and stores the result, or returns 0 (and stores nothing)
** when the exact result does not fit in a size_t.
*/
#ifndef ADAPT_CHECKED_H
#define ADAPT_CHECKED_H

#include <stddef.h>

static inline int adapt_size_mul(size_t a, size_t b, size_t *out) {
  size_t r;
  if (__builtin_mul_overflow(a, b, &r)) return 0;
  *out = r;
  return 1;
}

static inline int adapt_size_add(size_t a, size_t b, size_t *out) {
  size_t r;
  if (__builtin_add_overflow(a, b, &r)) return 0;
  *out = r;
  return 1;
}

/* a * b + c, checked as a whole. */
static inline int adapt_size_mul_add(size_t a, size_t b, size_t c, size_t *out) {
  size_t m;
  return adapt_size_mul(a, b, &m) && adapt_size_add(m, c, out);
}

#endif
