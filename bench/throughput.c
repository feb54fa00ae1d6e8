/* colony bench throughput: particle-steps per second of the core step (divisions, neighbours, forces,
 * Euler) on grown colonies, at 1 and 2 threads side by side. A colony is grown once to each size (free,
 * Theta1 = 1e-2, Theta2 = 1, dt = auto) and then timed over a fixed number of steps from that same state
 * for each thread count, so the cases differ only in the threads. */
#include "bench.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int copy_sim(col_sim *dst, const col_sim *src, col_err *e)
{
    COL_TRY(e, col_sim_init(dst, src->theta1, src->theta2, src->beta, src->geometry, src->width, src->seed, e));
    COL_TRY(e, col_sim_reserve(dst, src->n, e));
    dst->n = src->n;
#define CP(f) memcpy(dst->f, src->f, src->n * sizeof *src->f);
    CP(x) CP(y) CP(a) CP(type) CP(id) CP(clone) CP(parent) CP(gen) CP(birth) CP(pvx) CP(pvy) CP(flips)
#undef CP
    dst->t = src->t, dst->step = src->step, dst->next_id = src->next_id, dst->dt = src->dt;
    dst->dtctl = src->dtctl;
    dst->dt_bound = src->dt_bound;
    return 0;
}

/* a positive integer up to max (1e6 style accepted), or -1 */
static long positive(const char *s, long max)
{
    char *end;
    const double v = strtod(s, &end);
    if (end == s || *end || !(v >= 1) || v > max || v != floor(v)) return -1;
    return (long)v;
}

int col_bench_throughput(int argc, char **argv)
{
    long sizes[8] = {10000, 100000};
    int nsizes = 2, steps = 200, maxthreads = 2, given_cells = 0;
    for (int k = 0; k < argc; k++) {
        if (!strcmp(argv[k], "--help") || !strcmp(argv[k], "-h")) {
            printf("usage: colony bench throughput [--cells N]... [--steps S] [--threads T]\n\n"
                   "Grow a free colony (Theta1 = 1e-2, Theta2 = 1, dt = auto) to each N (default 1e4 and 1e5),\n"
                   "then time S whole steps (default 200) from that state with 1..T threads (default 2).\n"
                   "One line per case, ending in particle_steps_per_s=VALUE.\n");
            return 0;
        } else if (!strcmp(argv[k], "--cells") && k + 1 < argc) {
            if (!given_cells) nsizes = 0;
            given_cells = 1;
            const long v = positive(argv[++k], 100000000);
            if (v < 2 || nsizes >= 8) {
                fprintf(stderr, "colony bench throughput: --cells: expected 2..1e8 (at most 8 sizes), got '%s'\n", argv[k]);
                return 2;
            }
            sizes[nsizes++] = v;
        } else if (!strcmp(argv[k], "--steps") && k + 1 < argc) {
            if ((steps = (int)positive(argv[++k], 1000000)) < 1) {
                fprintf(stderr, "colony bench throughput: --steps: expected a positive integer, got '%s'\n", argv[k]);
                return 2;
            }
        } else if (!strcmp(argv[k], "--threads") && k + 1 < argc) {
            if ((maxthreads = (int)positive(argv[++k], 1024)) < 1) {
                fprintf(stderr, "colony bench throughput: --threads: expected a positive integer, got '%s'\n", argv[k]);
                return 2;
            }
        } else {
            fprintf(stderr, "colony bench throughput: unknown option '%s'\n", argv[k]);
            return 2;
        }
    }
    col_err e;
    for (int q = 0; q < nsizes; q++) {
        col_sim g;
        if (col_sim_init(&g, 1e-2, 1.0, 1.0, COL_GEOM_FREE, 0, 1, &e) || col_init_single(&g, &e)) goto fail;
        g.dtctl.automatic = 1;
        omp_set_num_threads(maxthreads);
        const double tg = omp_get_wtime();
        while ((long)g.n < sizes[q])
            if (col_step(&g, &col_integrator_euler, &e)) goto fail;
        fprintf(stderr, "grew %zu cells in %.1f s\n", g.n, omp_get_wtime() - tg);
        double base = 0;
        for (int th = 1; th <= maxthreads; th++) {
            col_sim s;
            if (copy_sim(&s, &g, &e)) goto fail;
            omp_set_num_threads(th);
            double ps = 0;
            const double t0 = omp_get_wtime();
            for (int k = 0; k < steps; k++) {
                if (col_step(&s, &col_integrator_euler, &e)) goto fail;
                ps += (double)s.n;
            }
            const double wall = omp_get_wtime() - t0, rate = ps / wall;
            if (th == 1) base = rate;
            printf("case=growth_step cells=%zu threads=%d steps=%d ns_per_particle_step=%.2f speedup=%.2f particle_steps_per_s=%.4g\n",
                   s.n, th, steps, 1e9 / rate, rate / base, rate);
            fflush(stdout);
            col_sim_free(&s);
        }
        col_sim_free(&g);
    }
    return 0;
fail:
    col_err_print(&e, "colony bench");
    return 1;
}
