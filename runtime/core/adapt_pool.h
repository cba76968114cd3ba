/*
** adapt_pool.h -- a small fixed pool of worker threads for data-parallel
** loops (POSIX threads).
**
** adapt_pool_run(pool, count, fn, ud) calls fn(ud, index, thread) once for
** every index in [0, count), thread 0 being the caller's own; threads take
** indices in small chunks of consecutive ones until none are left, so which
** thread runs an index varies from run to run: fn's result must not depend
** on `thread` (use it only to pick scratch space the thread owns). It
** returns when all calls have. fn must not touch what another index's call
** writes. A pool of 1 thread runs
** everything on the caller, with no threads made.
*/
#ifndef ADAPT_POOL_H
#define ADAPT_POOL_H

#include "core/adapt_status.h"

#define ADAPT_MAX_THREADS 16

typedef struct adapt_pool adapt_pool;

/* threads: 1..ADAPT_MAX_THREADS (clamped). NULL with err when a thread cannot start. */
adapt_pool *adapt_pool_make(int threads, adapt_error *err);
void adapt_pool_destroy(adapt_pool *pool);
int adapt_pool_threads(const adapt_pool *pool);
void adapt_pool_run(adapt_pool *pool, int count, void (*fn)(void *ud, int index, int thread), void *ud);

#endif
