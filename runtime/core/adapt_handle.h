/*
** adapt_handle.h -- handles with a generation counter (sokol's habit): an
** index into a pool plus the generation the slot had when the handle was
** made. A slot's generation changes when it is freed, so a handle to a
** removed object is detected instead of silently naming its successor.
** 0 is never a valid handle. Up to 65535 slots per pool.
*/
#ifndef ADAPT_HANDLE_H
#define ADAPT_HANDLE_H

#include <stdint.h>

typedef uint32_t adapt_handle;

#define ADAPT_HANDLE_INDEX_BITS 16
#define ADAPT_HANDLE_MAX_INDEX ((1 << ADAPT_HANDLE_INDEX_BITS) - 1)

/* index 0..65534, generation 1..65535 (0 is skipped). */
static inline adapt_handle adapt_handle_make(int index, uint16_t generation) {
  return ((uint32_t)generation << ADAPT_HANDLE_INDEX_BITS) | (uint32_t)(index + 1);
}
/* The pool index, -1 for the null handle. */
static inline int adapt_handle_index(adapt_handle h) { return (int)(h & ADAPT_HANDLE_MAX_INDEX) - 1; }
static inline uint16_t adapt_handle_generation(adapt_handle h) { return (uint16_t)(h >> ADAPT_HANDLE_INDEX_BITS); }
/* The generation a slot takes when it is (re)used: never 0. */
static inline uint16_t adapt_handle_next_generation(uint16_t g) {
  uint16_t n = (uint16_t)(g + 1);
  return n ? n : 1;
}

#endif
