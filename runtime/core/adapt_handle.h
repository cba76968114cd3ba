/*
** adapt_handle.h -- handles with a generation counter (sokol's habit): an
** index into a pool plus the generation the slot had when the handle was
** made. A slot's generation changes when it is freed, so a handle to a
** removed object is detected instead of silently naming its successor.
** 0 is never a valid handle. Up to 65535 slots per pool.
**
** A slot is used at most 65535 times: once its generation reaches
** ADAPT_HANDLE_LAST_GENERATION it is spent and never reused (wrapping would
** hand out old handles again, so a stale handle would name the newcomer).
** Pools skip spent slots when they look for a free one.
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
#define ADAPT_HANDLE_LAST_GENERATION 0xFFFF

/* Whether a free slot with generation g may be used again. */
static inline int adapt_handle_slot_reusable(uint16_t g) { return g != ADAPT_HANDLE_LAST_GENERATION; }
/* The generation a reusable slot takes when it is (re)used: 1..65535. */
static inline uint16_t adapt_handle_next_generation(uint16_t g) { return (uint16_t)(g + 1); }

#endif
