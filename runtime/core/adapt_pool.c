/*
** adapt_pool.c -- worker threads waiting for the next loop (a generation
** counter), taking chunks of indices from one atomic counter until none are
** left (so a thread that drew cheap work takes more).
**
** Waiting spins first, for up to SPIN_S, and then sleeps on a condition
** variable. A simulation runs its loops a few milliseconds apart; a worker
** that went to sleep in between is slow to wake on a virtual machine (the
** hypervisor must schedule its halted CPU again: measured here, a loop of
** 500 short items took 0.200 ms on two threads sleeping between loops and
** 0.164 ms spinning, 0.302 on one), so it watches for the next loop a while
** before it sleeps. The caller likewise spins while the last
** workers finish. A pool of more threads than the machine has processors
** never spins (a spinning thread would hold a processor another needs).
*/
#include "core/adapt_pool.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#define SPIN_S 0.002 /* seconds a waiting thread spins before it sleeps */

static double seconds_now(void) {
  struct timespec t;
  timespec_get(&t, TIME_UTC);
  return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static inline void relax(void) {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

struct adapt_pool {
  int threads;
  pthread_t workers[ADAPT_MAX_THREADS];
  pthread_mutex_t lock;
  pthread_cond_t start, done;
  atomic_uint generation;  /* bumped for every loop (under the lock) */
  atomic_int running;      /* workers still in the current loop */
  atomic_bool quit;
  double spin;             /* seconds to spin before sleeping: SPIN_S, or 0 */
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

/* Spins until ready(p, arg), for at most p->spin seconds: true if it came. */
static bool spin(adapt_pool *p, bool (*ready)(adapt_pool *p, unsigned arg), unsigned arg) {
  if (p->spin <= 0) return ready(p, arg);
  double until = seconds_now() + p->spin;
  for (int i = 0;; i++) {
    if (ready(p, arg)) return true;
    relax();
    if ((i & 255) == 255 && seconds_now() > until) return false;
  }
}
/* a loop after the one numbered seen has begun (or the pool is closing) */
static bool next_loop(adapt_pool *p, unsigned seen) {
  return atomic_load_explicit(&p->generation, memory_order_acquire) != seen || atomic_load_explicit(&p->quit, memory_order_acquire);
}
/* every worker has finished the current loop */
static bool all_done(adapt_pool *p, unsigned unused) {
  (void)unused;
  return atomic_load_explicit(&p->running, memory_order_acquire) == 0;
}

static void *worker(void *v) {
  worker_arg *a = v;
  adapt_pool *p = a->pool;
  unsigned seen = 0;
  for (;;) {
    if (!spin(p, next_loop, seen)) {
      pthread_mutex_lock(&p->lock);
      while (!atomic_load(&p->quit) && atomic_load(&p->generation) == seen) pthread_cond_wait(&p->start, &p->lock);
      pthread_mutex_unlock(&p->lock);
    }
    if (atomic_load(&p->quit)) break;
    seen = atomic_load_explicit(&p->generation, memory_order_acquire); /* the loop's fields were written before it */
    run_range(p, a->thread);
    if (atomic_fetch_sub_explicit(&p->running, 1, memory_order_acq_rel) == 1) {
      pthread_mutex_lock(&p->lock); /* the last one out wakes a caller that went to sleep */
      pthread_cond_signal(&p->done);
      pthread_mutex_unlock(&p->lock);
    }
  }
  return NULL;
}

adapt_pool *adapt_pool_make(int threads, adapt_error *err) {
  pool_with_args *pa = calloc(1, sizeof *pa);
  if (!pa) { adapt_error_set(err, ADAPT_ERR_NOMEM, "threads: out of memory"); return NULL; }
  adapt_pool *p = &pa->pool;
  p->threads = threads < 1 ? 1 : threads > ADAPT_MAX_THREADS ? ADAPT_MAX_THREADS : threads;
  atomic_init(&p->next, 0);
  atomic_init(&p->generation, 0);
  atomic_init(&p->running, 0);
  atomic_init(&p->quit, false);
  long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  p->spin = cpus > 0 && p->threads <= cpus ? SPIN_S : 0;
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
  atomic_store(&p->quit, true);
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
  atomic_store_explicit(&p->next, 0, memory_order_relaxed);
  p->fn = fn;
  p->ud = ud;
  atomic_store_explicit(&p->running, p->threads - 1, memory_order_relaxed);
  atomic_fetch_add_explicit(&p->generation, 1, memory_order_release); /* publishes the fields above to spinning workers */
  pthread_cond_broadcast(&p->start);
  pthread_mutex_unlock(&p->lock);
  run_range(p, 0);
  if (!spin(p, all_done, 0)) {
    pthread_mutex_lock(&p->lock);
    while (atomic_load(&p->running) > 0) pthread_cond_wait(&p->done, &p->lock);
    pthread_mutex_unlock(&p->lock);
  }
}
