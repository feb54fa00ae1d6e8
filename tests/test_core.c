/* Unit tests of the model's pieces: pair overlap and force, wall, minimum image, neighbour search against
 * brute force, division, lone-cell growth, reproducibility of the step across thread counts, and the
 * instability rules (rattling and non-finite values stop the run with step, cell and cause). */
#include "check.h"
#include "sim/sim.h"

#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static col_err e;

static void pair_tests(void)
{
    /* two active cells, overlap 0.1 along x */
    col_sim s;
    col_sim_init(&s, 0.01, 1.0, 1.0, COL_GEOM_FREE, 0, 1, &e);
    col_sim_add(&s, 0, 0, 0.8, COL_ACTIVE, -1, &e);
    col_sim_add(&s, 1.5, 0, 0.8, COL_ACTIVE, -1, &e);
    col_forces(&s, &e);
    const double d = 0.8 + 0.8 - 1.5;
    CHECK(fabs(s.d[0] - d) < 1e-15 && fabs(s.d[1] - d) < 1e-15, "pair overlap d_ij = a_i + a_j - r = %.3g (got %.17g)", d, s.d[0]);
    const double v = (1.0 / (0.01 * 0.8)) * d; /* Theta2/(Theta1 a_i) d_ij */
    CHECK(fabs(s.vx[0] + v) < 1e-12 && fabs(s.vx[1] - v) < 1e-12, "overlap pushes apart at Theta2/(Theta1 a) d: %.6g, %.6g (expected -+%.6g)", s.vx[0], s.vx[1], v);
    CHECK(s.vx[0] * 0.8 == -(s.vx[1] * 0.8) && s.vy[0] == 0 && s.vy[1] == 0, "pair force antisymmetric (mu a_i v_i = -mu a_j v_j)");
    CHECK(fabs(s.da[0] - (1 - 1.0 * d)) < 1e-15, "growth slowed by overlap: da/dt = 1 - Theta2 d = %.6g", s.da[0]);
    /* unequal radii, oblique: antisymmetry of the force mu a v */
    s.a[1] = 0.71, s.x[1] = 0.9, s.y[1] = 0.7;
    col_forces(&s, &e);
    CHECK(fabs(0.8 * s.vx[0] + 0.71 * s.vx[1]) < 1e-12 && fabs(0.8 * s.vy[0] + 0.71 * s.vy[1]) < 1e-12,
          "oblique unequal pair: forces equal and opposite");
    /* no contact -> no force, free growth */
    s.x[1] = 3;
    col_forces(&s, &e);
    CHECK(s.d[0] == 0 && s.vx[0] == 0 && s.da[0] == 1, "separated cells do not interact, grow at rate 1");
    /* passive neighbour counts in d_i and moves with beta Theta1 */
    s.x[1] = 1.5, s.y[1] = 0, s.a[1] = 0.8, s.type[1] = COL_PASSIVE;
    s.beta = 0.1;
    col_forces(&s, &e);
    CHECK(fabs(s.da[0] - (1 - d)) < 1e-15 && s.da[1] == 0, "overlap with a passive particle slows growth; passive does not grow");
    CHECK(fabs(s.vx[1] - 10 * v) < 1e-9, "passive particle moves with Theta1 -> beta Theta1 (v = %.6g, expected %.6g)", s.vx[1], 10 * v);
    col_sim_free(&s);

    /* wall at y = 0 in the channel */
    col_sim_init(&s, 0.01, 2.0, 1.0, COL_GEOM_CHANNEL, 20, 1, &e);
    col_sim_add(&s, 5, 0.6, 0.8, COL_ACTIVE, -1, &e);
    col_forces(&s, &e);
    CHECK(s.vy[0] > 0 && fabs(s.vy[0] - 2.0 / (0.01 * 0.8) * 0.2) < 1e-12 && s.vx[0] == 0, "wall pushes in +y at (Theta2/(Theta1 a)) d_iw (%.6g)", s.vy[0]);
    CHECK(fabs(s.d[0] - 0.2) < 1e-15 && fabs(s.da[0] - (1 - 2 * 0.2)) < 1e-15, "wall overlap counts in d_i and slows growth");
    /* minimum image across the seam */
    col_sim_add(&s, 19.7, 0.6 + 1.0, 0.8, COL_ACTIVE, -1, &e); /* dx = 0.3 - ... across x = 0 */
    s.x[0] = 0.2;
    s.y[0] = 1.6;
    s.y[1] = 1.6;
    col_forces(&s, &e);
    const double dm = 1.6 - 0.5; /* separation 0.5 across the seam */
    CHECK(fabs(s.d[0] - dm) < 1e-12 && s.vx[0] > 0 && s.vx[1] < 0, "periodic minimum image across the seam: overlap %.6g, pushes apart through it", s.d[0]);
    col_sim_wrap(&s);
    s.x[1] = 20.0 + 1e-17; /* wraps to [0, w) */
    col_sim_wrap(&s);
    CHECK(s.x[1] >= 0 && s.x[1] < 20, "wrap keeps x in [0, w)");
    col_sim_free(&s);
}

typedef struct {
    size_t n;
    char *seen;
} pairs;

static void mark(size_t i, size_t j, void *c)
{
    pairs *p = c;
    p->seen[i * p->n + j]++;
}

/* Largest difference between each cell's total overlap d_i from col_forces and a brute-force O(N^2) sum. */
static double overlap_error(const col_sim *s)
{
    double worst = 0;
    for (size_t i = 0; i < s->n; i++) {
        double d = 0;
        for (size_t j = 0; j < s->n; j++) {
            if (i == j) continue;
            double dx, dy;
            col_separation(s, i, j, &dx, &dy);
            const double r = sqrt(dx * dx + dy * dy), dij = s->a[i] + s->a[j] - r;
            if (dij > 0) d += dij;
        }
        if (s->geometry == COL_GEOM_CHANNEL && s->y[i] < s->a[i]) d += s->a[i] - s->y[i];
        worst = fmax(worst, fabs(d - s->d[i]));
    }
    return worst;
}

static void neighbour_tests(int geom)
{
    col_sim s;
    const double w = 37.3;
    col_sim_init(&s, 0.01, 1.0, 1.0, geom, w, 5, &e);
    const size_t n = 1500;
    for (size_t k = 0; k < n; k++) {
        /* polydisperse radii 0.3 .. 1.4 (larger than any cell, to test the cell size), dense enough to touch */
        const double a = 0.3 + 1.1 * col_rng_uniform(9, k, 1);
        col_sim_add(&s, w * col_rng_uniform(9, k, 2) - (geom ? 0 : w / 2), 60 * col_rng_uniform(9, k, 3) - 3, a, k % 7 == 0, -1, &e);
    }
    col_forces(&s, &e); /* builds the Verlet list (and sorts the cells into grid order) */
    pairs p = {n, calloc(n * n, 1)};
    col_foreach_contact(&s, mark, &p);
    size_t missing = 0, extra = 0, contacts = 0;
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            if (i == j) continue;
            double dx, dy;
            col_separation(&s, i, j, &dx, &dy);
            const int touch = dx * dx + dy * dy < (s.a[i] + s.a[j]) * (s.a[i] + s.a[j]);
            contacts += touch;
            if (touch && p.seen[i * n + j] != 1) missing++;
            if (!touch && p.seen[i * n + j]) extra++;
        }
    CHECK(missing == 0 && extra == 0 && contacts > 1000, "%s: cell list equals brute force over %zu ordered contacts (missing %zu, extra %zu)",
          geom ? "periodic" : "free", contacts, missing, extra);
    /* forces from the grid equal a brute-force sum */
    col_forces(&s, &e);
    const double worst = overlap_error(&s);
    CHECK(worst < 1e-12, "%s: total overlaps equal brute force (max difference %.3g)", geom ? "periodic" : "free", worst);
    /* The list is kept while every cell moved plus grew by at most skin/2, and still holds every contact;
     * a larger move rebuilds it. Moves of 0.9 skin/2 (random direction) plus growth of 0.05 skin/2. */
    for (int round = 0; round < 2; round++) {
        const int64_t builds = s.nl.builds;
        const double reach = (round == 0 ? 0.45 : 1.2) * s.nl.skin;
        for (size_t i = 0; i < n; i++) {
            const double th = 2 * M_PI * col_rng_uniform(11, i, (uint64_t)round);
            s.x[i] += 0.95 * reach * cos(th), s.y[i] += 0.95 * reach * sin(th);
            s.a[i] += 0.05 * reach;
        }
        col_sim_wrap(&s);
        col_forces(&s, &e);
        const double worst2 = overlap_error(&s);
        CHECK(worst2 < 1e-12 && (s.nl.builds == builds) == (round == 0),
              "%s: after moves of %.2f skin the list was %s and overlaps equal brute force (max difference %.3g)",
              geom ? "periodic" : "free", reach / s.nl.skin, s.nl.builds == builds ? "kept" : "rebuilt", worst2);
    }
    free(p.seen);
    col_sim_free(&s);
}

static void division_tests(void)
{
    col_sim s;
    col_sim_init(&s, 0.01, 1.0, 1.0, COL_GEOM_FREE, 0, 3, &e);
    col_init_single(&s, &e);
    s.dt = 0.001;
    /* lone cell: a(t) = a0 + t exactly until it passes 1 */
    double worst = 0;
    while (s.n == 1) {
        const double expect = COL_A_DAUGHTER + s.t;
        worst = fmax(worst, fabs(s.a[0] - expect));
        if (col_step(&s, &e)) break;
    }
    /* division happens at the first step start with a > 1: t_div in (1 - 1/sqrt2, 1 - 1/sqrt2 + 2 dt] */
    const double tdiv = s.divlog.time[0], t_expect = 1 - COL_A_DAUGHTER;
    CHECK(worst < 1e-12, "lone cell grows as a = a0 + t (max deviation %.3g)", worst);
    CHECK(tdiv > t_expect && tdiv <= t_expect + 2 * s.dt + 1e-12, "lone cell divides once a passes 1: t = %.6f (a0 + t = 1 at %.6f)", tdiv, t_expect);
    col_sim_free(&s);

    /* one division by hand */
    col_sim_init(&s, 0.01, 1.0, 1.0, COL_GEOM_FREE, 0, 3, &e);
    col_sim_add(&s, 1, 2, 1.0 + 1e-3, COL_ACTIVE, 42, &e);
    col_sim_add(&s, 10, 2, 0.9, COL_ACTIVE, 43, &e);
    col_sim_add(&s, 20, 2, 1.0, COL_PASSIVE, -1, &e);
    s.gen[0] = 4;
    const double area_before = M_PI * (1 + 1e-3) * (1 + 1e-3);
    long nd = col_divide(&s, &e);
    CHECK(nd == 1 && s.n == 4, "only the active cell with a > 1 divides (divisions %ld, cells %zu)", nd, s.n);
    const double area_after = M_PI * (s.a[0] * s.a[0] + s.a[3] * s.a[3]);
    CHECK(fabs(area_after - area_before) < 1e-14 && s.a[0] == s.a[3] && fabs(s.a[0] - (1 + 1e-3) * M_SQRT1_2) < 1e-15,
          "daughters preserve the mother's area, overshoot included (%.15g against %.15g): radius a/sqrt2 = %.15g",
          area_after, area_before, s.a[0]);
    double dx, dy;
    col_separation(&s, 0, 3, &dx, &dy);
    CHECK(fabs(hypot(dx, dy) - 2 * s.a[0]) < 1e-14, "daughters touch without overlap (distance %.15g = 2 a/sqrt2)", hypot(dx, dy));
    CHECK(fabs(0.5 * (s.x[0] + s.x[3]) - 1) < 1e-14 && fabs(0.5 * (s.y[0] + s.y[3]) - 2) < 1e-14, "daughters centred on the mother");
    CHECK(s.id[0] == 3 && s.id[3] == 4 && s.next_id == 5 && s.parent[0] == 0 && s.parent[3] == 0, "daughters get new ids (%lld, %lld), parent = mother id",
          (long long)s.id[0], (long long)s.id[3]);
    CHECK(s.clone[0] == 42 && s.clone[3] == 42 && s.gen[0] == 5 && s.gen[3] == 5, "daughters inherit the clone label, generation + 1");
    CHECK(s.divlog.n == 2 && s.divlog.parent[0] == 0 && s.divlog.id[1] == 4, "division log: one row per daughter");
    /* the angle is a function of (seed, mother id) only */
    col_sim s2;
    col_sim_init(&s2, 0.01, 1.0, 1.0, COL_GEOM_FREE, 0, 3, &e);
    col_sim_add(&s2, 1, 2, 1.0 + 1e-3, COL_ACTIVE, 42, &e); /* same mother, no neighbours */
    col_divide(&s2, &e);
    CHECK(s2.x[0] == s.x[0] && s2.y[1] == s.y[3], "division angle keyed by (seed, mother id), not by other cells");
    col_sim_free(&s2);
    col_sim_free(&s);
}

/* col_forces_rows (the kernels on the groups holding idx, from the packed copy where AVX-512) after idx alone
 * moved, as in the multirate relaxation's substeps, against a full evaluation of that state: the same rates to
 * the bit. idx: every fifth cell, ascending; each moved by up to 0.005 a (inside the list's skin: the same
 * list). The state is put back after. */
static void rows_subset(col_sim *s, int geom, const char *kernel)
{
    col_forces(s, &e); /* packs every position (AVX-512) */
    const size_t nb = s->n * sizeof(double);
    double *x0 = malloc(nb), *y0 = malloc(nb), *v = malloc(3 * nb);
    int *idx = malloc(s->n * sizeof *idx);
    memcpy(x0, s->x, nb), memcpy(y0, s->y, nb);
    size_t m = 0;
    for (size_t i = 0; i < s->n; i += 5) idx[m++] = (int)i;
    for (size_t q = 0; q < m; q++)
        s->x[idx[q]] += 0.01 * (col_rng_uniform(17, q, 1) - 0.5), s->y[idx[q]] += 0.01 * (col_rng_uniform(17, q, 2) - 0.5);
    const int rc = col_forces_rows(s, idx, m, &e);
    for (size_t q = 0; q < m; q++) {
        const int i = idx[q];
        v[3 * q] = s->vx[i], v[3 * q + 1] = s->vy[i], v[3 * q + 2] = s->da[i];
    }
    const int64_t builds = s->nl.builds;
    const int rf = col_forces_in_order(s, &e);
    int same = rc == 0 && rf == 0 && s->nl.builds == builds;
    for (size_t q = 0; same && q < m; q++) {
        const int i = idx[q];
        same = v[3 * q] == s->vx[i] && v[3 * q + 1] == s->vy[i] && v[3 * q + 2] == s->da[i];
    }
    CHECK(same, "%s, %s kernel: the rows of %zu of %zu cells moved alone (col_forces_rows) equal a full evaluation's "
          "bit for bit", geom ? "periodic" : "free", kernel, m, s->n);
    memcpy(s->x, x0, nb), memcpy(s->y, y0, nb);
    col_forces(s, &e);
    free(idx), free(v), free(x0), free(y0);
}

/* The force kernels (sim/pair_kernel.c) give the same bits: each lane adds its row in order with the
 * scalar's operations. Every kernel this CPU has against the scalar, on a polydisperse colony whose rows
 * vary in length (free, and periodic with rows across the seam), and its list built under each. */
static void kernel_tests(int geom)
{
    static const char *names[] = {"avx512", "avx2"};
    col_sim s;
    const double w = 41.7;
    col_sim_init(&s, 0.01, 1.0, 1.0, geom, w, 5, &e);
    s.omp_min = 0;
    const size_t n = 2003; /* not a multiple of 8: the vector loops' scalar tails run too */
    for (size_t k = 0; k < n; k++) {
        const double a = 0.5 + 0.6 * col_rng_uniform(13, k, 1);
        col_sim_add(&s, w * col_rng_uniform(13, k, 2) - (geom ? 0 : w / 2), 70 * col_rng_uniform(13, k, 3) - 3, a,
                    k % 5 == 0, -1, &e);
    }
    col_pair_kernel_set("scalar");
    col_forces(&s, &e);
    const size_t nb = s.n * sizeof(double);
    double *vx = malloc(nb), *vy = malloc(nb), *d = malloc(nb);
    memcpy(vx, s.vx, nb), memcpy(vy, s.vy, nb), memcpy(d, s.d, nb);
    const size_t entries = (size_t)s.nl.off[s.n];
    int *list = malloc(entries * sizeof *list);
    memcpy(list, s.nl.list, entries * sizeof *list);
    int tried = 0;
    for (int k = 0; k < 2; k++) {
        if (col_pair_kernel_set(names[k])) continue;
        tried++;
        s.nl.valid = 0; /* the list built under this kernel too (AVX-512 appends with compressed stores) */
        col_forces(&s, &e);
        const int same_list = (size_t)s.nl.off[s.n] == entries && !memcmp(list, s.nl.list, entries * sizeof *list);
        const int same = !memcmp(vx, s.vx, nb) && !memcmp(vy, s.vy, nb) && !memcmp(d, s.d, nb);
        CHECK(same_list && same, "%s: the %s kernel's list (%zu entries) and rates (%zu cells) equal the scalar's bit for bit",
              geom ? "periodic" : "free", names[k], entries, s.n);
        rows_subset(&s, geom, names[k]);
    }
    col_pair_kernel_set("scalar");
    rows_subset(&s, geom, "scalar");
    if (!tried) CHECK(1, "%s: this CPU has no vector kernel: the scalar alone", geom ? "periodic" : "free");
    if (col_pair_kernel_set("avx512") && col_pair_kernel_set("avx2")) col_pair_kernel_set("scalar");
    free(vx), free(vy), free(d), free(list);
    col_sim_free(&s);
}

/* grow a colony a little (free from one cell, or a channel from a row) on this many threads */
static int grow(int threads, int geom, double t_end, col_sim *s)
{
    omp_set_num_threads(threads);
    col_sim_init(s, 0.01, 1.0, 1.0, geom, 30, 11, &e);
    s->omp_min = 0; /* parallel loops even for this small colony */
    if (geom) col_init_row(s, &e);
    else col_init_single(s, &e);
    col_sim_set_dt_auto(s, 0);
    while (s->t < t_end)
        if (col_step(s, &e)) return -1;
    return 0;
}

static void repro_tests(void)
{
    for (int geom = 0; geom < 2; geom++) {
        col_sim a, b;
        int ra = grow(1, geom, 3.0, &a), rb = grow(2, geom, 3.0, &b);
        int same = ra == 0 && rb == 0 && a.n == b.n && a.step == b.step;
        for (size_t i = 0; same && i < a.n; i++)
            same = a.x[i] == b.x[i] && a.y[i] == b.y[i] && a.a[i] == b.a[i] && a.id[i] == b.id[i];
        CHECK(same && a.n > 50, "%s: 1 and 2 threads give bit-identical states (%zu cells, %lld steps)", geom ? "channel" : "free", a.n, (long long)a.step);
        col_sim_free(&a);
        col_sim_free(&b);
    }
    /* and the scalar kernel against the widest this CPU has, over a whole growth with divisions */
    const char *widest = col_pair_kernel();
    for (int geom = 0; geom < 2; geom++) {
        col_sim a, b;
        col_pair_kernel_set("scalar");
        int ra = grow(2, geom, 3.0, &a);
        col_pair_kernel_set(widest);
        int rb = grow(2, geom, 3.0, &b);
        int same = ra == 0 && rb == 0 && a.n == b.n && a.step == b.step;
        for (size_t i = 0; same && i < a.n; i++)
            same = a.x[i] == b.x[i] && a.y[i] == b.y[i] && a.a[i] == b.a[i] && a.id[i] == b.id[i];
        CHECK(same && a.n > 50, "%s: the scalar and %s kernels give bit-identical states (%zu cells, %lld steps)",
              geom ? "channel" : "free", widest, a.n, (long long)a.step);
        col_sim_free(&a);
        col_sim_free(&b);
    }
}

static void stability_tests(void)
{
    /* dt past the Euler bound: the run must stop, naming the step, the cell and the cause */
    col_sim s;
    col_sim_init(&s, 0.01, 1.0, 1.0, COL_GEOM_FREE, 0, 2, &e);
    col_init_single(&s, &e);
    col_sim_set_dt_auto(&s, 0);
    while (s.n < 300) col_step(&s, &e);
    double lam;
    col_stiffness(&s, &lam, &e);
    CHECK(lam * s.theta1 / s.theta2 > 5 && lam * s.theta1 / s.theta2 < 1.2 * COL_LAMBDA_DENSE,
          "stiffest |eigenvalue| of a dense colony %.3f Theta2/Theta1 (documented %.1f)", lam * s.theta1 / s.theta2, COL_LAMBDA_DENSE);
    col_sim_set_dt(&s, 1.3 * 2 / lam); /* 30 % past the bound of this state */
    int rc = 0;
    for (int k = 0; k < 2000 && rc == 0; k++) rc = col_step(&s, &e);
    CHECK(rc != 0 && strstr(e.msg, "rattling") && strstr(e.msg, "step ") && strstr(e.msg, "cell id "), "dt = 1.3 x bound is caught: %s", e.msg);
    int finite = 1;
    for (size_t i = 0; i < s.n; i++) finite &= isfinite(s.x[i]) && isfinite(s.a[i]);
    CHECK(finite, "it is caught as rattling before anything goes non-finite");
    /* a non-finite value is caught with the cell named */
    s.dt = 0.5 * 2 / lam;
    for (size_t i = 0; i < s.n; i++) s.flips[i] = 0, s.pvx[i] = s.pvy[i] = 0;
    s.a[7] = NAN;
    rc = col_step(&s, &e);
    char want[64];
    snprintf(want, sizeof want, "cell id %lld", (long long)s.id[7]);
    CHECK(rc != 0 && strstr(e.msg, "non-finite") && strstr(e.msg, want), "non-finite state stops the step: %s", e.msg);
    col_sim_free(&s);

    /* auto dt stays below the bound and never rattles on a compressed stiff case */
    col_sim_init(&s, 1e-3, 10.0, 1.0, COL_GEOM_FREE, 0, 4, &e);
    col_init_single(&s, &e);
    col_sim_set_dt_auto(&s, 0);
    rc = 0;
    while (rc == 0 && s.n < 400) rc = col_step(&s, &e);
    CHECK(rc == 0 && s.dt <= COL_DT_SAFETY * s.dt_bound * (1 + 1e-12), "dt = auto: %.4g = %.2f of the bound %.4g, run healthy (%s)", s.dt, s.dt / s.dt_bound, s.dt_bound, rc ? e.msg : "ok");
    col_sim_free(&s);
}

static void init_tests(void)
{
    /* the lifted row: no sideways jam, the first division comes after free growth from 1/sqrt2 to 1 */
    col_sim s;
    col_sim_init(&s, 0.01, 1.0, 1.0, COL_GEOM_CHANNEL, 40, 1, &e);
    col_init_row(&s, &e);
    const size_t n0 = s.n;
    int touching_wall = 1;
    for (size_t i = 0; i < s.n; i++) touching_wall &= s.y[i] >= s.a[i] && s.y[i] < s.a[i] + COL_ROW_JITTER;
    CHECK(n0 == 28 && touching_wall, "row: %zu cells across w = 40, lifted by < %.2f a off the wall", n0, COL_ROW_JITTER);
    col_sim_set_dt_auto(&s, 0);
    /* free growth divides at t = 1 - 1/sqrt2 = 0.293; measured first-generation completion: 0.4 with this
     * lift, 0.6 with a lift of 0.05 a, 1.4 for a perfectly flat row (round-off buckling) */
    while (s.t < 0.45) col_step(&s, &e);
    CHECK(s.n >= 2 * n0, "row divides without jamming: %zu cells at t = 0.45 (all %zu mothers divided)", s.n, n0);
    col_sim_free(&s);

    /* a disc of 19 founders: the hexagon of 2 shells (distances 0, 2, 2 sqrt 3, 4 a), ids in that order, each its own
     * clone, radii in [1/sqrt 2, 1), none overlapping; a free colony only */
    col_sim_init(&s, 0.01, 1.0, 1.0, COL_GEOM_FREE, 0, 1, &e);
    int rcd = col_init_disc(&s, 19, &e);
    int ordered = rcd == 0 && s.n == 19, apart = 1;
    double rprev = 0, rmax = 0;
    for (size_t i = 0; ordered && i < s.n; i++) {
        const double r = hypot(s.x[i], s.y[i]);
        ordered &= s.id[i] == (int64_t)i && s.clone[i] == s.id[i] && r >= rprev - 1e-12 && s.a[i] >= COL_A_DAUGHTER && s.a[i] < 1;
        rprev = r, rmax = fmax(rmax, r);
        for (size_t j = 0; j < i; j++) apart &= hypot(s.x[i] - s.x[j], s.y[i] - s.y[j]) > s.a[i] + s.a[j];
    }
    CHECK(ordered && apart && fabs(rmax - 4) < 1e-12, "disc: 19 founders by distance (ids = clones 0..18), outermost at 4 a "
          "(got %.6g), radii in [1/sqrt 2, 1), none overlapping", rmax);
    col_sim_free(&s);
    col_sim_init(&s, 0.01, 1.0, 1.0, COL_GEOM_CHANNEL, 40, 1, &e);
    CHECK(col_init_disc(&s, 3, &e) != 0 && strstr(e.msg, "free geometry"), "disc in a channel refused: %s", e.msg);
    col_sim_free(&s);

    /* medium: reproducible from the seed, dense, relaxed, inside its region */
    col_medium_spec m = {.inner = 3, .outer = 15, .packing = 0.85, .frac_large = 0.5, .relax_tol = 0.02, .relax_force = 1e-4, .relax_max_steps = 20000};
    col_sim a, b;
    int sa = 0, sb = 0;
    double ma = 0, mb = 0;
    col_sim_init(&a, 0.01, 1.0, 0.1, COL_GEOM_CHANNEL, 30, 8, &e);
    col_sim_init(&b, 0.01, 1.0, 0.1, COL_GEOM_CHANNEL, 30, 8, &e);
    int rc = col_medium_build(&a, &m, &sa, &ma, &e) | col_medium_build(&b, &m, &sb, &mb, &e);
    int same = rc == 0 && a.n == b.n;
    for (size_t i = 0; same && i < a.n; i++) same = a.x[i] == b.x[i] && a.y[i] == b.y[i] && a.a[i] == b.a[i];
    CHECK(same && a.n > 100, "medium: same seed, same packing (%zu particles, relaxed in %d steps, largest total overlap %.3f)", a.n, sa, ma);
    double area = 0, ymin = 1e9, ymax = -1e9;
    size_t large = 0;
    for (size_t i = 0; i < a.n; i++) {
        area += M_PI * a.a[i] * a.a[i];
        ymin = fmin(ymin, a.y[i] - a.a[i]), ymax = fmax(ymax, a.y[i] + a.a[i]);
        large += a.a[i] == 1.0;
    }
    const double phi = area / (30 * 12);
    CHECK(fabs(phi - 0.85) < 0.005 && labs(2 * (long)large - (long)a.n) <= 1, "medium: placed area fraction %.3f (target 0.85), equal numbers of radii 1 and 1/sqrt2 (%zu of %zu)", phi, large, a.n);
    CHECK(ma <= m.relax_tol && sa < m.relax_max_steps && ymin > 3 - m.relax_tol,
          "medium: relaxed below the tolerance (%.3f <= %.2f in %d steps), clear of the colony side y = 3 (%.3f)", ma, m.relax_tol, sa, ymin);
    CHECK(ymax < 15 + 3, "medium: spreads at most a few a past its free edge y = 15 (outermost %.2f)", ymax);
    col_sim b2;
    col_sim_init(&b2, 0.01, 1.0, 0.1, COL_GEOM_CHANNEL, 30, 9, &e);
    col_medium_build(&b2, &m, &sb, &mb, &e);
    CHECK(b2.n == a.n && b2.x[0] != a.x[0], "medium: another seed, another packing");
    col_sim_free(&a);
    col_sim_free(&b);
    col_sim_free(&b2);
}

/* col_err_print of a failure that set no message: it says so (a bug report), never "error:  []" */
static void error_tests(void)
{
    char path[] = "/tmp/test_core_err.XXXXXX";
    const int fd = mkstemp(path);
    fflush(stderr);
    const int saved = dup(2);
    if (fd < 0 || saved < 0 || dup2(fd, 2) < 0) {
        CHECK(0, "errors: cannot redirect stderr");
        return;
    }
    col_err e;
    memset(&e, 0, sizeof e);
    col_err_push(&e, "caller", 7);
    col_err_print(&e, "colony");
    COL_FAIL(&e, "a message");
    col_err_print(&e, "colony"); /* for users: the message alone */
    col_err_debug(1);
    COL_FAIL(&e, "a second message");
    col_err_print(&e, "colony"); /* --debug: with the chain */
    col_err_debug(0);
    fflush(stderr);
    dup2(saved, 2);
    close(saved);
    char buf[1024] = "";
    const ssize_t got = pread(fd, buf, sizeof buf - 1, 0);
    buf[got > 0 ? got : 0] = 0;
    close(fd);
    unlink(path);
    CHECK(strstr(buf, "colony: error: failed without saying why") && strstr(buf, "[caller:7"),
          "errors: a failure without a message is reported as colony's bug, with where it was");
    CHECK(strstr(buf, "colony: error: a message\n") != NULL, "errors: a message is printed alone (no call chain without --debug)");
    CHECK(strstr(buf, "colony: error: a second message [error_tests:") != NULL, "errors: with col_err_debug(1) (--debug), its chain too");
    CHECK(!strstr(buf, "error:  ["), "errors: never an empty message");
}

int main(void)
{
    error_tests();
    init_tests();
    pair_tests();
    neighbour_tests(COL_GEOM_FREE);
    neighbour_tests(COL_GEOM_CHANNEL);
    kernel_tests(COL_GEOM_FREE);
    kernel_tests(COL_GEOM_CHANNEL);
    division_tests();
    repro_tests();
    stability_tests();
    return check_done();
}
