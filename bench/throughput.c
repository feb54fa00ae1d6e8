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

int col_bench_throughput(int argc, char **argv)
{
    long sizes[8] = {10000, 100000};
    int nsizes = 2, steps = 200, maxthreads = 2;
    for (int k = 0; k < argc; k++) {
        if (!strcmp(argv[k], "--help") || !strcmp(argv[k], "-h")) {
            printf("usage: colony bench throughput [--cells N]... [--steps S] [--threads T]\n\n"
                   "Grow a free colony (Theta1 = 1e-2, Theta2 = 1, dt = auto) to each N (default 1e4 and 1e5),\n"
                   "then time S whole steps (default 200) from that state with 1..T threads (default 2).\n"
                   "One line per case, ending in particle_steps_per_s=VALUE.\n");
            return 0;
        } else if (!strcmp(argv[k], "--cells") && k + 1 < argc) {
            if (nsizes == 2 && sizes[0] == 10000 && sizes[1] == 100000 && argv[k][0]) nsizes = 0;
            if (nsizes < 8) sizes[nsizes++] = atol(argv[++k]);
        } else if (!strcmp(argv[k], "--steps") && k + 1 < argc) {
            steps = atoi(argv[++k]);
        } else if (!strcmp(argv[k], "--threads") && k + 1 < argc) {
            maxthreads = atoi(argv[++k]);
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
    fprintf(stderr, "colony bench: error: %s\n", e.msg);
    return 1;
}
