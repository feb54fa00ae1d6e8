/* colony bench throughput: particle-steps per second of the mechanics alone and of whole growth steps
 * (divisions, neighbours, forces, Euler), at 1 and 2 threads side by side. Each size starts from the dense
 * packing of ../shared/bench/lammps/in.disks and every case is timed over a fixed number of steps from that
 * same state, so the cases differ only in what they time and the threads. */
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
#define COL_EACH(f) memcpy(dst->f, src->f, src->n * sizeof *src->f);
    COL_EACH_MEMBER /* every per-cell array (the rates too: the first step recomputes them) */
#undef COL_EACH
    dst->t = src->t, dst->step = src->step, dst->next_id = src->next_id, dst->dt = src->dt;
    dst->dtctl = src->dtctl;
    dst->dt_bound = src->dt_bound;
    dst->mechanics_only = src->mechanics_only;
    return 0;
}

static void count_contact(size_t i, size_t j, void *z)
{
    (void)i, (void)j;
    *(double *)z += 1;
}

int colony_bench_throughput(int argc, char **argv)
{
    static const char *const case_names[] = {"mechanics", "growth_step", NULL};
    long sizes[8] = {10000, 100000, 1000000};
    double skin = COL_SKIN;
    int cases = 3, nsizes = 3, steps = 200, maxthreads = 2, given_cells = 0;
    colony_opts o;
    colony_opts_init(&o, "colony bench throughput", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            printf("usage: colony bench throughput [--cells N]... [--steps S] [--threads T] [--case mechanics|growth_step] [--skin S]\n\n"
                   "Pack N disks as ../shared/bench/lammps/in.disks does (radii uniform in [0.7, 1], packing fraction\n"
                   "0.95, K = mu = 1, 100 untimed Euler steps of dt = 0.02; default N = 1e4, 1e5, 1e6), then time\n"
                   "S steps (default 200) from that same state with 1..T threads (default 2), two cases:\n"
                   "  mechanics    the mechanics alone, as in.disks: Euler at dt = 0.02, radii fixed, no divisions,\n"
                   "               Verlet skin 0.3 checked every step (the LAMMPS comparison: bench/lammps.sh)\n"
                   "  growth_step  whole steps of a run: the disks grow (Theta1 = 1e-2, Theta2 = 1) and divide;\n"
                   "               divisions, rates, health check, dt = auto, Euler\n"
                   "One line per case, ending in particle_steps_per_s=VALUE; ns_vs_first_size is the time per\n"
                   "particle-step relative to the first size (flat: the cost grows as O(N)).\n");
            return 0;
        } else if (colony_opt(&o, "--cells", NULL)) {
            if (!given_cells) nsizes = 0;
            given_cells = 1;
            if (nsizes == 8) colony_opts_fail(&o, "--cells: at most 8 sizes");
            else if (colony_opt_long(&o, &sizes[nsizes], 2, 100000000) == 0) nsizes++;
        } else if (colony_opt(&o, "--skin", NULL)) {
            colony_opt_num(&o, &skin, (col_range){0, 2, 0, 1});
        } else if (colony_opt(&o, "--case", NULL)) {
            const int c = colony_opt_choice(&o, case_names);
            if (c >= 0) cases = c == 0 ? 2 : 1; /* bit 2: mechanics, bit 1: growth_step */
        } else if (colony_opt(&o, "--steps", NULL)) {
            colony_opt_int(&o, &steps, 1, 1000000);
        } else if (colony_opt(&o, "--threads", NULL)) {
            colony_opt_int(&o, &maxthreads, 1, 1024);
        } else {
            colony_opt_unknown(&o);
        }
    }
    if (o.err) return 2;
    col_err e;
    printf("# colony %s, %d steps a case; cells counted at the start of each case\n", COL_VERSION, steps);
    double first_ns[2][3] = {{0}}; /* [mechanics][threads] at the first size */
    for (int q = 0; q < nsizes; q++) {
        col_sim g;
        omp_set_num_threads(maxthreads);
        const double tg = omp_get_wtime();
        if (col_sim_pack_disks(&g, sizes[q], &e)) goto fail;
        fprintf(stderr, "packed and relaxed %zu disks in %.1f s\n", g.n, omp_get_wtime() - tg);
        for (int mech = 1; mech >= 0; mech--) {
            if (!(cases & (mech ? 2 : 1))) continue;
            double base = 0;
            for (int th = 1; th <= maxthreads; th++) {
                col_sim s;
                if (copy_sim(&s, &g, &e)) goto fail;
                if (mech) {
                    s.mechanics_only = 1;
                    col_sim_set_dt(&s, 0.02);
                } else { /* cells that grow (Theta1 = 1e-2, Theta2 = 1) and divide, dt = auto */
                    s.theta1 = 1e-2;
                    col_sim_set_dt_auto(&s, 0);
                }
                s.nl.skin = skin;
                omp_set_num_threads(th);
                if (col_step(&s, &e)) goto fail; /* first list build, untimed */
                const int64_t b0 = s.nl.builds;
                double ps = 0;
                const double t0 = omp_get_wtime();
                for (int k = 0; k < steps; k++) {
                    ps += (double)s.n;
                    if (col_step(&s, &e)) goto fail;
                }
                const double wall = omp_get_wtime() - t0, rate = ps / wall;
                if (th == 1) base = rate;
                /* mean contacts per cell, for comparison with LAMMPS' contact/atom */
                double z = 0;
                if (col_forces(&s, &e)) goto fail;
                col_foreach_contact(&s, count_contact, &z);
                if (q == 0 && th <= 2) first_ns[mech][th] = 1e9 / rate;
                double rows = 0;
                for (size_t i = 0; s.nl.valid && i < s.n; i++) rows += s.nl.off[i + 1] - s.nl.off[i];
                printf("case=%s cells=%zu threads=%d steps=%d skin=%g contacts_per_cell=%.2f list_per_cell=%.2f list_builds=%lld "
                       "ns_per_particle_step=%.2f ns_vs_first_size=%.2f speedup=%.2f particle_steps_per_s=%.4g\n",
                       mech ? "mechanics" : "growth_step", s.n, th, steps, skin, s.n ? z / (double)s.n : 0,
                       s.n ? rows / (double)s.n : 0,
                       (long long)(s.nl.builds - b0), 1e9 / rate,
                       th > 2 || !(first_ns[mech][th] > 0) ? 1.0 : 1e9 / rate / first_ns[mech][th], rate / base, rate);
                fflush(stdout);
                col_sim_free(&s);
            }
        }
        col_sim_free(&g);
    }
    return 0;
fail:
    col_err_print(&e, "colony bench");
    return 1;
}
