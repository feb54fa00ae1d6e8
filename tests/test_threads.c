/* The run loop's thread choice (api/threads.c) on a simulated clock, and the thread count changed between steps
 * of a real growth without changing a bit of it. Timings are not tested here (bench/speed.sh --busy measures
 * them): each simulated machine below gives every step a wall time from a model of the threads' speed, so the
 * controller's decisions are deterministic and the bounds follow from its constants (api/threads.h). */
#include "check.h"
#include "sim/sim.h"
#include "api/threads.h"

#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <unistd.h>

static col_err e;

static int no_others(int ours) { return (void)ours, 0; }
static int all_busy(int ours) { return (void)ours, (int)sysconf(_SC_NPROCESSORS_ONLN); }

/* A machine: seconds for `work` at k threads at simulated time t, step number `step`. */
typedef double (*machine_fn)(double work, int k, double t, long step);

/* idle: two threads 1.6x one thread's rate (the default scene measured 1.45x) */
static double idle(double work, int k, double t, long step)
{
    (void)t, (void)step;
    return work / (k > 1 ? 1.6e7 : 1e7);
}
/* beside a competing process: two threads mostly fast, but every 20th step stalls 60 ms (measured: a 30 ms
 * window of two threads looked faster than one thread while the whole run was 1.5x slower) */
static double bursty(double work, int k, double t, long step)
{
    (void)t;
    if (k == 1) return work / 1e7;
    return work / 1.4e7 + (step % 20 == 0 ? 0.06 : 0);
}
/* a competitor that starts at t = 30 s: two threads 1.6x before, 0.5x after */
static double load_at_30(double work, int k, double t, long step)
{
    (void)step;
    if (k == 1) return work / 1e7;
    return work / (t < 30 ? 1.6e7 : 0.5e7);
}

typedef struct outcome {
    double wall, best;   /* the run's wall time, and the fastest level's at every step */
    double one;          /* the wall time on one thread */
    double at_max;       /* share of the parallel wall at 2 threads */
    col_threads c;
} outcome;

/* 12,000 steps of 5e4 particle force evaluations (1e4 cells, 5 evaluations a step): 60 s on one thread. */
static outcome simulate(machine_fn m, int (*others)(int))
{
    outcome o = {0};
    col_threads *c = &o.c;
    col_threads_init(c, 2, 1, 2000, 0.0, others);
    double t = 0;
    for (long step = 0; step < 12000; step++) {
        const double work = 5e4;
        const double dt = m(work, omp_get_max_threads(), t, step);
        const double d1 = m(work, 1, t, step), d2 = m(work, 2, t, step);
        o.best += d1 < d2 ? d1 : d2;
        o.one += d1;
        t += dt;
        col_threads_after_step(c, work, dt, 10000, t);
    }
    o.wall = t;
    const double par = c->wall_at[0] + c->wall_at[1];
    o.at_max = par > 0 ? c->wall_at[1] / par : 0;
    return o;
}

static void controller_tests(void)
{
    /* idle: two threads nearly all the time; what trials at one thread cost is their share (<= COL_THREADS_TRIAL
     * of each hold, at least a window) x the one thread's slowdown: below 3 % here */
    outcome a = simulate(idle, no_others);
    CHECK(a.at_max > 0.95 && a.wall < 1.03 * a.best,
          "idle, two threads 1.6x: at 2 threads %.1f %% of the time (> 95 %%), wall %.2f s against %.2f s at the best "
          "count throughout (< 3 %% over); %lld trials, %lld switches",
          100 * a.at_max, a.wall, a.best, (long long)a.c.trials, (long long)a.c.switches);
    /* bursty: two threads lose on average though most of their steps are faster; the target of the busy-machine
     * issue, all cores <= 1.05x one thread's time, is the bound */
    outcome b = simulate(bursty, no_others);
    CHECK(b.wall <= 1.05 * b.one && b.at_max < 0.1,
          "bursty two threads (every 20th step stalls 60 ms): wall %.2f s against %.2f s on one thread (<= 1.05x), at 2 "
          "threads %.1f %% of the time (< 10 %%); %lld trials, %lld switches",
          b.wall, b.one, 100 * b.at_max, (long long)b.c.trials, (long long)b.c.switches);
    /* a competitor from t = 30 s: the hold's drop (< COL_THREADS_DROP of its chosen rate) starts a trial within
     * COL_THREADS_HOLD_MIN; the loss is then that and the trials' few per cent */
    outcome d = simulate(load_at_30, no_others);
    CHECK(d.wall <= 1.05 * d.best && d.c.switches >= 1,
          "a competitor from t = 30 s: wall %.2f s against %.2f s at the best count throughout (<= 1.05x), %lld switches",
          d.wall, d.best, (long long)d.c.switches);
    /* a machine whose cores are all taken: one thread from the start, and no trial of two */
    outcome f = simulate(bursty, all_busy);
    CHECK(f.c.started_busy == 1 && f.c.trials == 0 && f.c.skipped > 0 && f.at_max == 0,
          "cores all busy (/proc/loadavg): started with %d thread, %lld trials, %lld skipped, at 2 threads %.1f %%",
          f.c.started_busy, (long long)f.c.trials, (long long)f.c.skipped, 100 * f.at_max);
    /* fixed: never changes the count */
    col_threads g;
    col_threads_init(&g, 2, 0, 2000, 0, no_others);
    for (int k = 0; k < 1000; k++) col_threads_after_step(&g, 5e4, 0.01, 10000, 0.01 * (k + 1));
    CHECK(omp_get_max_threads() == 2 && g.trials == 0, "a fixed count (--threads 2) stays 2 over 1000 steps");
}

/* A growth whose thread count changes every step (1, 2, 1, ...) against one on one thread: the controller may
 * change the count between any two steps, so this is the reproducibility it needs. */
static void switching_tests(void)
{
    for (int geom = 0; geom < 2; geom++) {
        col_sim s[2];
        int rc = 0;
        for (int v = 0; v < 2; v++) {
            omp_set_num_threads(1);
            col_sim_init(&s[v], 0.01, 1.0, 1.0, geom, 30, 11, &e);
            s[v].omp_min = 0; /* parallel loops even for this small colony */
            rc |= geom ? col_init_row(&s[v], &e) : col_init_single(&s[v], &e);
            col_sim_set_dt_auto(&s[v], 0);
            for (long k = 0; s[v].t < 3.0 && !rc; k++) {
                omp_set_num_threads(v ? 1 + (int)(k % 2) : 1);
                rc |= col_step(&s[v], &e);
            }
        }
        int same = !rc && s[0].n == s[1].n && s[0].step == s[1].step;
        for (size_t i = 0; same && i < s[0].n; i++)
            same = s[0].x[i] == s[1].x[i] && s[0].y[i] == s[1].y[i] && s[0].a[i] == s[1].a[i] && s[0].id[i] == s[1].id[i];
        CHECK(same && s[0].n > 50, "%s: threads switched 1, 2, 1, ... every step give the one thread's state bit for bit (%zu cells, %lld steps)",
              geom ? "channel" : "free", s[0].n, (long long)s[0].step);
        col_sim_free(&s[0]);
        col_sim_free(&s[1]);
    }
}

int main(void)
{
    controller_tests();
    switching_tests();
    return check_done();
}
