/* Benchmarks reachable as `colony bench NAME`. */
#ifndef COL_BENCH_H
#define COL_BENCH_H
#include "colony.h"
/* colony bench throughput [--cells N]... [--steps S] [--threads T] */
int col_bench_throughput(int argc, char **argv);
/* colony bench accuracy [--case stiff|mild|both] [--seeds N] ... */
int col_bench_accuracy(int argc, char **argv);
/* colony bench render [--discs N]... [--size WxH] [--reps R] */
int col_bench_render(int argc, char **argv);
#endif
