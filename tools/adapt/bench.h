/*
** bench.h -- `adapt bench NAME`: the home of every benchmark.
**
** Each benchmark prints a readable table and, for every figure, one line
**   bench NAME key=value ...
** that scripts can grep. Times are medians over repeated runs of wall-clock
** time (CLOCK_MONOTONIC); run them on a quiet machine, or compare ratios
** measured in one run.
*/
#ifndef ADAPT_BENCH_H
#define ADAPT_BENCH_H

typedef struct bench_entry {
  const char *name;
  const char *summary;
  int (*run)(int argc, char **argv);
} bench_entry;

int bench_main(int argc, char **argv);

/* Shared helpers for benchmark files. */
double bench_now(void);
double bench_median(double *values, int n); /* sorts values */

#endif
