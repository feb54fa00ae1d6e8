/* The run loop's thread count (api/threads.c): fixed when the user chose it, else measured and chosen as the run
 * goes, so that a run on a busy machine is no slower than on one thread (within a few per cent: the trials'
 * cost and the scatter, bench/speed.sh --busy). Internal to sim/. */
#ifndef COL_THREADS_H
#define COL_THREADS_H
#include <stddef.h>
#include <stdint.h>

/* The counts tried are max, max/2, max/4, ..., 1 (levels 0, 1, ...). Each level keeps the rate (cells of full
 * force evaluations a second of their wall time: col_sim.eval_cells, eval_wall) it ran at over its last COL_THREADS_TAU seconds of running, as two sums that decay with
 * that time constant while it runs, and with it again for the time it did not run, so that a level's rate is
 * what it did recently. The run holds its level for hold seconds (from COL_THREADS_HOLD_FIRST, after a switch COL_THREADS_HOLD_MIN, doubled after every
 * trial that kept the level, to COL_THREADS_HOLD_MAX), then tries a neighbouring level for COL_THREADS_TRIAL of
 * the hold (at least COL_THREADS_WINDOW seconds and COL_THREADS_WINDOW_STEPS steps), and moves to it when its
 * rate is COL_THREADS_MARGIN above the held one's. A trial stops early once it has taken COL_THREADS_ABORT x the
 * time the held level would have (beside a competing process a thread spinning at a barrier can make a step
 * 10x slower and more), and a hold ends early when its rate falls below COL_THREADS_DROP x the rate it was
 * chosen at (a competing process that starts mid-run). Long averages matter: beside a competing process the
 * slow steps come in bursts, and a 30 ms window of two threads can look faster than one thread while the
 * whole run is 1.5x slower (measured). The run starts with the most threads the machine has free cores for
 * (runnable tasks in /proc/loadavg against the online cores), and a trial of more threads waits while the
 * cores are all busy: beside a competing process such a trial costs a stalled step or two (measured up to
 * 0.25 s on a 2 s run) and can only lose. /proc/loadavg counts the machine's tasks: a niced background job
 * counts as busy (the run then stays below the cores though more threads would win), and in a container on a
 * larger host the count can miss a full cgroup (then the trials' measurement decides). */
#define COL_THREADS_TAU 5.0
#define COL_THREADS_MARGIN 0.08
#define COL_THREADS_HOLD_FIRST 0.25
#define COL_THREADS_HOLD_MIN 0.25
#define COL_THREADS_HOLD_MAX 30.0
#define COL_THREADS_TRIAL 0.02
#define COL_THREADS_WINDOW 0.03
#define COL_THREADS_WINDOW_STEPS 2
#define COL_THREADS_ABORT 2.0
#define COL_THREADS_DROP 0.6
#define COL_THREADS_LEVELS 14

typedef struct col_threads {
    int max;              /* the most threads a run may use */
    int adaptive;         /* 0: always max */
    size_t min_cells;     /* below this many cells the loops run serially: nothing to measure or choose */
    int nlevels;          /* levels: count max >> level, the last 1 */
    int cur;              /* the level held */
    int run;              /* the level running now (cur, or the one on trial) */
    int trial;            /* 1 while a trial runs */
    int down;             /* from a middle level the next trial goes down (else up) */
    double hold, until;   /* the hold's length, and when the hold or the trial ends */
    double work_sum[COL_THREADS_LEVELS], wall_sum[COL_THREADS_LEVELS], left[COL_THREADS_LEVELS];
    double chosen_rate;   /* the held level's rate when it was chosen */
    double p_work, p_wall, p_t0; /* the current hold or trial: its work, the work's wall time, its start */
    double d_work, d_wall, d_t0; /* the same over the hold's latest COL_THREADS_HOLD_MIN s, to see its rate drop */
    int64_t p_steps;
    double last;          /* wall time of the previous call */
    int64_t trials, switches, skipped;
    int started_busy;     /* the count the run began with when below max (other tasks held the cores), else 0 */
    double wall_at[2];    /* wall seconds of parallel steps at max threads [1] and at fewer [0] */
    double wall_serial;   /* of steps below min_cells */
    double wall_trials;   /* of steps in trials */
    int (*others)(int ours); /* runnable tasks on the machine besides `ours` of this run, -1 when unknown */
} col_threads;

/* max >= 1; adaptive: choose between 1 and max by measurement; now: the wall clock (s); others: what runs
 * besides us (NULL: /proc/loadavg's runnable tasks; tests give their own). Sets OpenMP's count. */
void col_threads_init(col_threads *c, int max, int adaptive, size_t min_cells, double now, int (*others)(int ours));
/* OpenMP's count set again to the level running (a run advanced in parts gives the caller's back between them). */
void col_threads_resume(const col_threads *c);
/* After a step with n cells, at wall time now, in which `work` (cells evaluated) took `work_wall` seconds: may
 * change OpenMP's count. The rates compared are work / work_wall: the same work whatever the step did else. */
void col_threads_after_step(col_threads *c, double work, double work_wall, size_t n, double now);
/* One line for the run summary: the count used, the share of the run at each, the trials and switches. */
void col_threads_describe(const col_threads *c, char *buf, size_t len);
/* The OpenMP wait policy in effect as the environment sets it, for the summary. */
void col_threads_wait_policy(char *buf, size_t len);

#endif
