/* The run loop's thread count, chosen by measurement while the run goes (api/threads.h).
 *
 * Why: OpenMP's threads wait for each other at the end of every parallel loop, about 20 times a step. On an idle
 * machine the second core speeds a run up 1.4-2x; beside one other CPU-bound process, the thread that arrives
 * first waits for one the scheduler has paused, and the run measured 1.5-2x slower than on one thread here
 * (libgomp spinning; up to 24x in other trials), or 1.0-1.2x with OMP_WAIT_POLICY=passive, which in turn costs an
 * idle machine 1.9x on small colonies (a futex wake per loop, ~23 us each: measured on default.ini). No fixed
 * setting is right for both; a measurement is. The count never changes a result: every loop's work is split
 * statically, and no loop sums across threads. */
#include "threads.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* Runnable tasks on the machine besides ours, the least of three looks 0.5 ms apart (a look can catch a
 * passing task, such as the shell that started us), or -1 where /proc/loadavg cannot tell (not Linux). */
static int others_running(int ours)
{
    int least = -1;
    for (int k = 0; k < 3; k++) {
        FILE *f = fopen("/proc/loadavg", "r");
        double l1, l5, l15;
        int r = -1, total;
        if (f) {
            if (fscanf(f, "%lf %lf %lf %d/%d", &l1, &l5, &l15, &r, &total) != 5) r = -1;
            fclose(f);
        }
        if (r < 0) return -1;
        if (least < 0 || r < least) least = r;
        if (k < 2) nanosleep(&(struct timespec){0, 500000}, NULL);
    }
    return least > ours ? least - ours : 0;
}

/* The machine's cores are all taken if `want` threads of ours joined the other runnable tasks. */
static int machine_full(const col_threads *c, int ours, int want)
{
    const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    const int others = c->others(ours);
    return others >= 0 && cpus > 0 && others + want > cpus;
}

static int count_of(const col_threads *c, int level) { return level >= c->nlevels - 1 ? 1 : c->max >> level; }

static double rate_of(const col_threads *c, int level)
{
    return c->wall_sum[level] > 0 ? c->work_sum[level] / c->wall_sum[level] : 0;
}

/* A new hold or trial window from now. */
static void window_start(col_threads *c, double now) { c->p_work = 0, c->p_wall = 0, c->p_steps = 0, c->p_t0 = now; }

/* Start running a level: its old sums decay for the time it did not run. */
static void run_level(col_threads *c, int level, double now)
{
    if (c->left[level] > 0) {
        const double f = exp(-(now - c->left[level]) / COL_THREADS_TAU);
        c->work_sum[level] *= f, c->wall_sum[level] *= f;
    }
    if (level != c->run) c->left[c->run] = now;
    c->run = level;
    window_start(c, now);
    c->d_work = 0, c->d_wall = 0, c->d_t0 = now;
    omp_set_num_threads(count_of(c, level));
}

void col_threads_resume(const col_threads *c)
{
    omp_set_num_threads(count_of(c, c->run));
}

void col_threads_init(col_threads *c, int max, int adaptive, size_t min_cells, double now, int (*others)(int ours))
{
    memset(c, 0, sizeof *c);
    c->max = max > 0 ? max : 1;
    c->adaptive = adaptive && c->max > 1;
    c->min_cells = min_cells;
    c->nlevels = 1;
    while (c->nlevels < COL_THREADS_LEVELS && (c->max >> c->nlevels) >= 1) c->nlevels++; /* max, max/2, ..., 1 */
    c->others = others ? others : others_running;
    c->down = 1;
    c->hold = COL_THREADS_HOLD_FIRST;
    c->until = now + c->hold;
    c->last = now;
    int level = 0; /* the most threads the machine has cores free for */
    while (c->adaptive && level < c->nlevels - 1 && machine_full(c, 1, count_of(c, level))) level++;
    c->cur = level;
    c->started_busy = level > 0 ? count_of(c, level) : 0;
    run_level(c, level, now);
}

static int neighbour(col_threads *c)
{
    if (c->cur == 0) return 1;
    if (c->cur == c->nlevels - 1) return c->cur - 1;
    c->down = !c->down;
    return c->down ? c->cur - 1 : c->cur + 1; /* alternately more and fewer threads */
}

static void hold_level(col_threads *c, int level, double now)
{
    c->trial = 0;
    c->cur = level;
    c->until = now + c->hold;
    c->chosen_rate = rate_of(c, level);
    run_level(c, level, now);
}

void col_threads_after_step(col_threads *c, double work, double work_wall, size_t n, double now)
{
    const double dw = now - c->last;
    c->last = now;
    if (n <= c->min_cells) c->wall_serial += dw;
    else c->wall_at[count_of(c, c->run) == c->max] += dw;
    if (c->trial) c->wall_trials += dw;
    if (!c->adaptive) return;
    if (n <= c->min_cells) { /* serial loops: nothing to measure, and the hold waits */
        if (c->trial) hold_level(c, c->cur, now);
        c->until = now + c->hold;
        window_start(c, now);
        return;
    }
    const double f = exp(-dw / COL_THREADS_TAU);
    c->work_sum[c->run] = f * c->work_sum[c->run] + work;
    c->wall_sum[c->run] = f * c->wall_sum[c->run] + work_wall;
    c->p_work += work, c->p_wall += work_wall, c->p_steps++;
    if (!c->trial) {
        c->d_work += work, c->d_wall += work_wall;
        int drop = 0;
        if (now - c->d_t0 >= COL_THREADS_HOLD_MIN) {
            drop = c->chosen_rate > 0 && c->d_wall > 0 && c->d_work / c->d_wall < COL_THREADS_DROP * c->chosen_rate;
            if (drop) /* the level's past rate is no longer what it does: its latest window is */
                c->work_sum[c->cur] = c->d_work, c->wall_sum[c->cur] = c->d_wall;
            c->d_work = 0, c->d_wall = 0, c->d_t0 = now;
        }
        if (now < c->until && !drop) return;
        if (drop) c->hold = COL_THREADS_HOLD_MIN;
        if (rate_of(c, c->cur) <= 0) { /* nothing measured yet (the hold began below min_cells) */
            c->until = now + c->hold;
            return;
        }
        const int next = neighbour(c);
        if (next < c->cur && machine_full(c, count_of(c, c->cur), count_of(c, next))) {
            /* more threads than free cores: the trial would only measure the scheduler; look again soon */
            c->skipped++;
            c->until = now + 2 * COL_THREADS_HOLD_MIN;
            window_start(c, now);
            return;
        }
        const double len = COL_THREADS_TRIAL * c->hold;
        c->until = now + (len > COL_THREADS_WINDOW ? len : COL_THREADS_WINDOW);
        c->trial = 1;
        run_level(c, next, now);
        return;
    }
    const double held = rate_of(c, c->cur);
    const int slow = c->p_wall > COL_THREADS_ABORT * c->p_work / held;
    if (!slow && (now < c->until || c->p_steps < COL_THREADS_WINDOW_STEPS)) return;
    c->trials++;
    const int tried = c->run;
    if (!slow && rate_of(c, tried) > (1 + COL_THREADS_MARGIN) * held) {
        c->switches++;
        c->hold = COL_THREADS_HOLD_MIN;
        hold_level(c, tried, now);
    } else {
        c->hold = 2 * c->hold < COL_THREADS_HOLD_MAX ? 2 * c->hold : COL_THREADS_HOLD_MAX;
        hold_level(c, c->cur, now);
    }
}

void col_threads_describe(const col_threads *c, char *buf, size_t len)
{
    if (!c->adaptive) {
        snprintf(buf, len, "%d thread%s", c->max, c->max > 1 ? "s" : "");
        return;
    }
    const double par = c->wall_at[0] + c->wall_at[1], all = par + c->wall_serial;
    if (!(par > 0)) {
        snprintf(buf, len, "up to %d, chosen by measured speed: no parallel part (all steps below %zu cells, serial)",
                 c->max, c->min_cells);
        return;
    }
    const double at_max = 100 * c->wall_at[1] / par;
    int k = snprintf(buf, len, "up to %d, chosen by measured speed: %d for %.0f %% of the parallel part, fewer for %.0f %%",
                     c->max, c->max, at_max, 100 - at_max);
    if (k > 0 && (size_t)k < len && c->started_busy)
        k += snprintf(buf + k, len - (size_t)k, " (started with %d: the machine's cores were busy)", c->started_busy);
    if (k > 0 && (size_t)k < len)
        k += snprintf(buf + k, len - (size_t)k, "; %lld trials (%.1f %% of the wall), %lld switches", (long long)c->trials,
                      all > 0 ? 100 * c->wall_trials / all : 0.0, (long long)c->switches);
    if (k > 0 && (size_t)k < len && c->skipped)
        k += snprintf(buf + k, len - (size_t)k, ", %lld trials of more threads skipped while the cores were busy",
                      (long long)c->skipped);
    if (k > 0 && (size_t)k < len && all > 0)
        snprintf(buf + k, len - (size_t)k, "; %.0f %% of the wall below %zu cells, serial", 100 * c->wall_serial / all,
                 c->min_cells);
}

void col_threads_wait_policy(char *buf, size_t len)
{
    const char *policy = getenv("OMP_WAIT_POLICY"), *spin = getenv("GOMP_SPINCOUNT");
    if (policy && spin) snprintf(buf, len, "OMP_WAIT_POLICY=%s, GOMP_SPINCOUNT=%s (the environment's)", policy, spin);
    else if (policy) snprintf(buf, len, "OMP_WAIT_POLICY=%s (the environment's)", policy);
    else if (spin) snprintf(buf, len, "GOMP_SPINCOUNT=%s (the environment's)", spin);
    else snprintf(buf, len, "the OpenMP runtime's default (libgomp: a short spin at each barrier, then sleep)");
}
