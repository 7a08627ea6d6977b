/* STREAM-style triad a[i] = b[i] + s * c[i] for the memory-bandwidth ceiling of a node.
 *
 *   cc -O3 -march=native -o stream_triad stream_triad.c
 *   ./stream_triad [N_DOUBLES] [SECONDS]
 *
 * Repeats the triad for SECONDS (default 2) on three arrays of N doubles (default 2^24: 384 MiB
 * in all, far beyond the caches) and prints one line: "triad_GBps MEDIAN BEST reps R", counting
 * 24 bytes per element (read b, read c, write a; no write-allocate traffic counted, as STREAM).
 * Run several copies at once to measure what concurrent processes share (jobs/scaling/stream.py).
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp(const void *x, const void *y) {
  double a = *(const double *)x, b = *(const double *)y;
  return (a > b) - (a < b);
}

int main(int argc, char **argv) {
  size_t n = argc > 1 ? strtoull(argv[1], NULL, 10) : ((size_t)1 << 24);
  double seconds = argc > 2 ? atof(argv[2]) : 2.0;
  double *a = malloc(n * sizeof(double)), *b = malloc(n * sizeof(double)), *c = malloc(n * sizeof(double));
  if (!a || !b || !c) { fprintf(stderr, "stream_triad: cannot allocate 3 x %zu doubles\n", n); return 1; }
  for (size_t i = 0; i < n; ++i) { a[i] = 0.0; b[i] = 1.0; c[i] = 2.0; }
  const double s = 3.0;
  double rates[100000];
  int reps = 0;
  const double t_end = now() + seconds;
  while ((now() < t_end || reps < 3) && reps < 100000) {
    double t0 = now();
    for (size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    double t1 = now();
    rates[reps++] = 24.0 * (double)n / (t1 - t0) / 1e9;
    b[reps % n] = a[(reps * 7) % n];  /* keep the compiler from dropping repeats */
  }
  double check = 0.0;
  for (size_t i = 0; i < n; i += n / 16 + 1) check += a[i];
  qsort(rates, reps, sizeof(double), cmp);
  printf("triad_GBps %.3f %.3f reps %d check %g\n", rates[reps / 2], rates[reps - 1], reps, check);
  free(a); free(b); free(c);
  return 0;
}
