/*
** adapt_pool.c -- worker threads waiting on a condition variable for the
** next loop (a generation counter), taking chunks of indices from one atomic
** counter until none are left (so a thread that drew cheap work takes more).
*/
#include "core/adapt_pool.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdlib.h>

struct adapt_pool {
  int threads;
  pthread_t workers[ADAPT_MAX_THREADS];
  pthread_mutex_t lock;
  pthread_cond_t start, done;
  unsigned generation;     /* bumped for every loop */
  int running;             /* workers still in the current loop */
  bool quit;
  /* the current loop */
  int count;
  atomic_int next;         /* the first index not yet taken */
  void (*fn)(void *ud, int index, int thread);
  void *ud;
};

typedef struct worker_arg { adapt_pool *pool; int thread; } worker_arg;

enum { CHUNK = 8 }; /* indices taken at a time: a few characters' work, far more than the atomic costs */

static void run_range(adapt_pool *p, int thread) {
  for (;;) {
    int from = atomic_fetch_add_explicit(&p->next, CHUNK, memory_order_relaxed);
    if (from >= p->count) return;
    int to = from + CHUNK < p->count ? from + CHUNK : p->count;
    for (int i = from; i < to; i++) p->fn(p->ud, i, thread);
  }
}

typedef struct pool_with_args { adapt_pool pool; worker_arg arg[ADAPT_MAX_THREADS]; } pool_with_args;

static void *worker(void *v) {
  worker_arg *a = v;
  adapt_pool *p = a->pool;
  unsigned seen = 0;
  pthread_mutex_lock(&p->lock);
  for (;;) {
    while (!p->quit && p->generation == seen) pthread_cond_wait(&p->start, &p->lock);
    if (p->quit) break;
    seen = p->generation;
    pthread_mutex_unlock(&p->lock);
    run_range(p, a->thread);
    pthread_mutex_lock(&p->lock);
    if (--p->running == 0) pthread_cond_signal(&p->done);
  }
  pthread_mutex_unlock(&p->lock);
  return NULL;
}

adapt_pool *adapt_pool_make(int threads, adapt_error *err) {
  pool_with_args *pa = calloc(1, sizeof *pa);
  if (!pa) { adapt_error_set(err, ADAPT_ERR_NOMEM, "threads: out of memory"); return NULL; }
  adapt_pool *p = &pa->pool;
  p->threads = threads < 1 ? 1 : threads > ADAPT_MAX_THREADS ? ADAPT_MAX_THREADS : threads;
  atomic_init(&p->next, 0);
  pthread_mutex_init(&p->lock, NULL);
  pthread_cond_init(&p->start, NULL);
  pthread_cond_init(&p->done, NULL);
  for (int t = 1; t < p->threads; t++) {
    pa->arg[t] = (worker_arg){p, t};
    if (pthread_create(&p->workers[t], NULL, worker, &pa->arg[t]) != 0) {
      p->threads = t; /* the ones started are stopped by destroy */
      adapt_pool_destroy(p);
      adapt_error_set(err, ADAPT_ERR_INVALID, "threads: cannot start worker thread %d", t);
      return NULL;
    }
  }
  return p;
}

void adapt_pool_destroy(adapt_pool *p) {
  if (!p) return;
  pthread_mutex_lock(&p->lock);
  p->quit = true;
  pthread_cond_broadcast(&p->start);
  pthread_mutex_unlock(&p->lock);
  for (int t = 1; t < p->threads; t++) pthread_join(p->workers[t], NULL);
  pthread_cond_destroy(&p->start);
  pthread_cond_destroy(&p->done);
  pthread_mutex_destroy(&p->lock);
  free((pool_with_args *)p);
}

int adapt_pool_threads(const adapt_pool *p) { return p ? p->threads : 1; }

void adapt_pool_run(adapt_pool *p, int count, void (*fn)(void *ud, int index, int thread), void *ud) {
  if (!p || p->threads == 1 || count < 2) {
    for (int i = 0; i < count; i++) fn(ud, i, 0);
    return;
  }
  pthread_mutex_lock(&p->lock);
  p->count = count;
  atomic_store_explicit(&p->next, 0, memory_order_relaxed); /* published by the lock */
  p->fn = fn;
  p->ud = ud;
  p->running = p->threads - 1;
  p->generation++;
  pthread_cond_broadcast(&p->start);
  pthread_mutex_unlock(&p->lock);
  run_range(p, 0);
  pthread_mutex_lock(&p->lock);
  while (p->running > 0) pthread_cond_wait(&p->done, &p->lock);
  pthread_mutex_unlock(&p->lock);
}
