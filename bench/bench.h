/* Benchmarks reachable as `colony bench NAME` (part of the application: colony_ names, app/app.h's parser). */
#ifndef COLONY_BENCH_H
#define COLONY_BENCH_H
#include "../app/app.h"
/* colony bench throughput [--cells N]... [--steps S] [--threads T] */
int colony_bench_throughput(int argc, char **argv);
/* colony bench accuracy [--case stiff|mild|both] [--seeds N] ... */
int colony_bench_accuracy(int argc, char **argv);
/* colony bench render [--discs N]... [--size WxH] [--reps R] */
int colony_bench_render(int argc, char **argv);
#endif
