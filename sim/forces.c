/* Overlaps, velocities and growth rates: the hot loop of every step. No I/O here.
 *
 * Main text Eqs. (1)-(2), scaled as in Supplement Eqs. (S7)-(S8) (SPEC section 2):
 *   dr_i/dt = -(Theta2 / (Theta1_i a_i)) sum_j d_ij H(d_ij) rhat_ij  + (Theta2 / (Theta1_i a_i)) d_iw yhat
 *   da_i/dt = 1 - Theta2 d_i,   d_i = sum_j d_ij H(d_ij) + d_iw        (active cells only)
 * with d_ij = a_i + a_j - |r_j - r_i| and d_iw = a_i - y_i (channel wall at y = 0) when positive.
 * (The Methods section's min(0, ...) form has sign slips; overlap pushes apart and slows growth.)
 *
 * Each cell gathers over its Verlet-list row (the grid's fixed order) and writes only its own rates, so the
 * OpenMP loop is race-free and bit-identical for any thread count (no Newton's-third-law scatter). */
#include "sim.h"

#include "geometry.h"
#include "health.h"

#include <math.h>
#include <omp.h>
#include <stdlib.h>

/* What both kernels do with a cell's sums: mobility, wall push, growth rate, and the step's health test. */
typedef struct {
    double th1, th1p, th2, vfloor, keep;
    int periodic, fixed_a, check;
    col_health_arrays ha;
} rates_ctx;

static rates_ctx rates_ctx_of(col_sim *s)
{
    return (rates_ctx){s->theta1, s->beta * s->theta1, s->theta2, col_health_vfloor(s), col_health_keep(s),
                       s->geometry == COL_GEOM_CHANNEL, s->mechanics_only, s->health_pending, col_health_of(s)};
}

/* Returns 1 if the health test ran and failed for cell i. */
static inline int cell_rates(col_sim *s, const rates_ctx *c, long i, double fx, double fy, double dsum)
{
    const double yk = s->y[i], ak = s->a[i];
    const int passive = s->type[i] == COL_PASSIVE;
    const double mob = c->th2 / ((passive ? c->th1p : c->th1) * ak);
    const double vx = -mob * fx;
    double vy = -mob * fy;
    if (c->periodic && yk < ak) { /* channel wall: overlap pushes in +y and counts in d_i */
        const double dw = ak - yk;
        dsum += dw;
        vy += mob * dw;
    }
    s->vx[i] = vx;
    s->vy[i] = vy;
    s->d[i] = dsum;
    s->da[i] = passive || c->fixed_a ? 0.0 : 1.0 - c->th2 * dsum;
    return c->check && col_health_cell(c->ha, i, ak, vx, vy, dsum, c->vfloor, c->keep);
}

/* The candidates of grid cell (cx, cy) in row ny: cells cx-1 .. cx+1 of a row are consecutive in the
 * sorted order, so they form one range, or two where a periodic row wraps. Returns the range count. */
static int row_ranges(const col_grid *g, int cx, int ny, int lo[2], int hi[2])
{
    const int base = ny * g->nx;
    if (!g->periodic_x) {
        const int c0 = cx > 0 ? cx - 1 : 0, c1 = cx + 1 < g->nx ? cx + 1 : g->nx - 1;
        lo[0] = g->start[base + c0], hi[0] = g->start[base + c1 + 1];
        return 1;
    }
    if (g->nx <= 3) { /* every column of the row is a neighbour column, each once */
        lo[0] = g->start[base], hi[0] = g->start[base + g->nx];
        return 1;
    }
    if (cx == 0) {
        lo[0] = g->start[base + g->nx - 1], hi[0] = g->start[base + g->nx];
        lo[1] = g->start[base], hi[1] = g->start[base + 2];
        return 2;
    }
    if (cx == g->nx - 1) {
        lo[0] = g->start[base + cx - 1], hi[0] = g->start[base + g->nx];
        lo[1] = g->start[base], hi[1] = g->start[base + 1];
        return 2;
    }
    lo[0] = g->start[base + cx - 1], hi[0] = g->start[base + cx + 2];
    return 1;
}

/* Rates straight from a fresh grid (col_grid_prepare), without storing a list: cheaper than a list that
 * would be rebuilt at the next step anyway (Euler on a colony that divides at every step). */
static void forces_grid(col_sim *s)
{
    const col_grid *g = &s->grid;
    const int periodic = g->periodic_x;
    const double w = periodic ? g->width : 0, hw = 0.5 * w;
    const double *xs = g->xs, *ys = g->ys, *as = g->as;
    const int ncell = g->nx * g->ny;
    const int check = s->health_pending;
    const rates_ctx rc = rates_ctx_of(s);
    long bad = (long)s->n;
    const int sleep = s->sleep_mode != 0; /* asleep cells not due (sim/sleep.c): no sum of their own */

#pragma omp parallel for schedule(static) reduction(min : bad) if (s->n > s->omp_min)
    for (int c = 0; c < ncell; c++) {
        const int cx = c % g->nx, cy = c / g->nx;
        int lo[6], hi[6], nr = 0;
        for (int ny = cy - 1; ny <= cy + 1; ny++)
            if (ny >= 0 && ny < g->ny) nr += row_ranges(g, cx, ny, lo + nr, hi + nr);
        for (int k = g->start[c]; k < g->start[c + 1]; k++) {
            if (sleep && col_sleep_frozen(s, (size_t)g->order[k])) {
                const int i = g->order[k];
                s->vx[i] = s->vy[i] = s->da[i] = 0;
                continue;
            }
            const double xk = xs[k], yk = ys[k], ak = as[k];
            double fx = 0, fy = 0, dsum = 0;
            /* the same ranges with the cell itself cut out of the one that holds it */
            int lk[7], hk[7], nk = 0;
            for (int q = 0; q < nr; q++) {
                if (k >= lo[q] && k < hi[q]) {
                    lk[nk] = lo[q], hk[nk++] = k;
                    lk[nk] = k + 1, hk[nk++] = hi[q];
                } else {
                    lk[nk] = lo[q], hk[nk++] = hi[q];
                }
            }
            for (int q = 0; q < nk; q++) {
                /* branch-free: non-contacts contribute exact zeros */
                for (int l = lk[q]; l < hk[q]; l++)
                    col_pair_add(xs[l] - xk, ys[l] - yk, ak + as[l], periodic, w, hw, &fx, &fy, &dsum);
            }
            const int i = g->order[k];
            if (cell_rates(s, &rc, i, fx, fy, dsum)) bad = i < bad ? i : bad;
        }
    }
    if (check) s->health_bad = bad, s->health_ready = 1;
}

/* The list path: the pair sums from the kernel (sim/pair_kernel.c), then the per-cell tail (mobility,
 * wall, health) over the same cells. */
static int forces_list(col_sim *s, col_err *e)
{
    const long n = (long)s->n;
    const int check = s->health_pending;
    const rates_ctx rc = rates_ctx_of(s);
    long bad = n;
    const int sleep = s->sleep_mode != 0; /* asleep cells' rows are empty (sim/sleep.c) */
    double *dsum = s->d;
    if (sleep) { /* the sums elsewhere: an asleep cell keeps its overlap d_i (frames, profiles), not its row's 0 */
        if (s->sleep_d_cap < s->n) {
            double *b = realloc(s->sleep_d, s->cap * sizeof *b);
            if (!b) return COL_FAIL(e, "out of memory for the overlaps of %zu cells", s->n);
            s->sleep_d = b, s->sleep_d_cap = s->cap;
        }
        dsum = s->sleep_d;
    }
    COL_TRY(e, col_pair_sums(s, s->vx, s->vy, dsum, e));
    size_t nlive = 0;
    const int *live = col_sleep_live(s, &nlive); /* the others are frozen: empty rows, their sums 0 */
    const long m = live ? (long)nlive : n;
#pragma omp parallel for schedule(static) reduction(min : bad) if ((size_t)m > s->omp_min)
    for (long q = 0; q < m; q++) {
        const long i = live ? live[q] : q;
        if (sleep && col_sleep_frozen(s, (size_t)i)) {
            s->vx[i] = s->vy[i] = s->da[i] = 0;
            continue;
        }
        if (cell_rates(s, &rc, i, s->vx[i], s->vy[i], dsum[i])) bad = i < bad ? i : bad;
    }
    if (check) s->health_bad = bad, s->health_ready = 1;
    return 0;
}

int col_forces_rows(col_sim *s, const int *idx, size_t m, col_err *e)
{
    if (!(s->nl.valid && s->nl.n == s->n))
        return COL_FAIL(e, "step %lld: the rows of %zu cells need a neighbour list of the current %zu cells",
                        (long long)s->step, m, s->n);
    if (s->rows_cap < s->n) {
        const size_t c = s->n + s->n / 4 + 16;
        double *b = realloc(s->rows_sum, 3 * c * sizeof *b);
        if (b) s->rows_sum = b;
        int *g = b ? realloc(s->rows_groups, c * sizeof *g) : NULL;
        if (g) s->rows_groups = g;
        if (!b || !g) return COL_FAIL(e, "out of memory for the pair sums of %zu cells", s->n);
        s->rows_cap = c;
    }
    double *fx = s->rows_sum, *fy = fx + s->rows_cap, *ds = fy + s->rows_cap;
    col_pair_sums_subset(s, idx, m, s->rows_groups, fx, fy, ds);
    rates_ctx rc = rates_ctx_of(s);
    rc.check = 0;
    const long nm = (long)m;
    s->force_evals++;
#pragma omp parallel for schedule(static) if (m > s->omp_min)
    for (long q = 0; q < nm; q++) {
        const int i = idx[q];
        if (col_sleep_frozen(s, (size_t)i)) {
            s->vx[i] = s->vy[i] = s->da[i] = 0;
            continue;
        }
        (void)cell_rates(s, &rc, i, fx[i], fy[i], ds[i]);
    }
    return 0;
}

/* While cells sleep and a list would be rebuilt at every step anyway (a dividing colony under a method that
 * evaluates once a step): the live cells' rates straight from the resting cells' grids, each row's
 * candidates in index order (the list path's order), no list packed. Returns 1 if a row did not fit (the
 * caller takes the list path). */
static int forces_split(col_sim *s, int allow_sort, col_err *e)
{
    COL_TRY(e, col_split_prepare(s, allow_sort, e));
    if (s->touch_cap < s->n || !s->touch) {
        const size_t c = s->n + s->n / 4 + 16;
        uint8_t *t = realloc(s->touch, c);
        if (!t) return COL_FAIL(e, "out of memory for the contact flags of %zu cells", s->n);
        s->touch = t, s->touch_cap = c;
    }
    size_t m = 0;
    const int *live = col_sleep_live(s, &m);
    if (!live) return 1;
    const int periodic = s->geometry == COL_GEOM_CHANNEL;
    const double w = periodic ? s->width : 0, hw = 0.5 * w;
    const double *xs = s->x, *ys = s->y, *as = s->a;
    const uint8_t *calm = s->calm;
    const int check = s->health_pending;
    const rates_ctx rc = rates_ctx_of(s);
    long bad = (long)s->n;
    int over = 0;
    const long nm = (long)m;
#pragma omp parallel for schedule(static) reduction(min : bad) reduction(| : over) if (m > s->omp_min / COL_OMP_ROWS_DIV)
    for (long q = 0; q < nm; q++) {
        const int i = live[q];
        if (col_sleep_frozen(s, (size_t)i)) continue; /* its rates are 0 already (sim/sleep.c) */
        int row[COL_SPLIT_ROW + 1]; /* and the build's spare slot */
        const int len = col_split_candidates(s, (size_t)i, row, COL_SPLIT_ROW);
        if (len > COL_SPLIT_ROW) {
            over = 1;
            continue;
        }
        const double xk = xs[i], yk = ys[i], ak = as[i];
        double fx = 0, fy = 0, dsum = 0;
        int touch = 0;
        for (int p = 0; p < len; p++) {
            const int j = row[p];
            const double dx = xs[j] - xk, dy = ys[j] - yk, sr = ak + as[j];
            col_pair_add(dx, dy, sr, periodic, w, hw, &fx, &fy, &dsum);
            if (calm[j] >= COL_SLEEP_CALM - 1) { /* asleep, or falling asleep at this step's update */
                const double ex = periodic ? col_min_image(dx, w, hw) : dx;
                touch |= ex * ex + dy * dy < sr * sr;
            }
        }
        s->touch[i] = (uint8_t)touch;
        if (cell_rates(s, &rc, i, fx, fy, dsum)) bad = i < bad ? i : bad;
    }
    if (over) return 1;
    if (check) s->health_bad = bad, s->health_ready = 1;
    s->rates_valid = 1, s->rates_from_grid = 2;
    return 0;
}

static int forces_timed(col_sim *s, int allow_sort, col_err *e)
{
    /* the direct path whenever the list would be rebuilt (any path gives the same sums: sorted rows) */
    if (s->sleep_tol > 0 && s->grid_when_dividing && s->sleep_mode == 1 && !(s->nl.valid && s->nl.n == s->n)) {
        const int rc = forces_split(s, allow_sort, e);
        if (rc <= 0) return rc; /* else a row too long for the direct path: the list's */
    }
    /* while cells may sleep, always the list: its build then costs what the awake cells cost (neighbors.c) */
    if (!(s->sleep_tol > 0) && s->grid_when_dividing && s->nl.streak >= 2) {
        COL_TRY(e, col_grid_prepare(s, allow_sort, e));
        s->rates_valid = 1, s->rates_from_grid = 1;
        forces_grid(s);
        return 0;
    }
    s->rates_from_grid = 0;
    if (col_nlist_update(s, allow_sort, e) < 0) return col_err_push(e, __func__, __LINE__);
    COL_TRY(e, forces_list(s, e));
    s->rates_valid = 1;
    return 0;
}

static int forces(col_sim *s, int allow_sort, col_err *e)
{
    s->force_evals++;
    const double t0 = omp_get_wtime();
    const int rc = forces_timed(s, allow_sort, e);
    s->eval_wall += omp_get_wtime() - t0, s->eval_cells += (double)s->n;
    return rc;
}

int col_forces(col_sim *s, col_err *e) { return forces(s, 1, e); }

int col_forces_quiet(col_sim *s, col_err *e)
{
    COL_TRY(e, col_grid_build(&s->grid, s, e)); /* the grid is rebuilt before every use: nothing relies on it */
    s->force_evals++;
    forces_grid(s);
    s->rates_valid = 1;
    return 0;
}
int col_forces_in_order(col_sim *s, col_err *e) { return forces(s, 0, e); }

/* The Jacobian is built once per state and applied many times (the power iteration's 60 products): the
 * contacts' geometry (n_ij, d_ij / r_ij) and each row's force sums are computed here, so that a product is a
 * pass over the contacts alone, not the Verlet list with a square root per entry (each product cost ~9 force
 * evaluations that way, 13 % of Fig. 4b's step: perf, 2026-12-25). The products' operations and their order
 * are those of the direct loop, so the estimate is the same to the bit. */
/* Neighbour j of a cell at (xk, yk) of radius ak: its separation (minimum image), r^2 and a_k + a_j, and
 * whether the two touch (both of col_jacobian_init's passes ask it, in the list's order) */
static inline int jac_contact(const col_sim *s, int j, double xk, double yk, double ak, int periodic, double w,
                              double hw, double *dx, double *dy, double *r2, double *sr)
{
    *dx = s->x[j] - xk, *dy = s->y[j] - yk;
    if (periodic) *dx = col_min_image(*dx, w, hw);
    *sr = ak + s->a[j], *r2 = *dx * *dx + *dy * *dy;
    return *r2 < *sr * *sr && *r2 > 0;
}

int col_jacobian_init(col_jacobian *J, const col_sim *s, int tangential, col_err *e)
{
    *J = (col_jacobian){0};
    const col_nlist *l = &s->nl;
    const int periodic = s->geometry == COL_GEOM_CHANNEL;
    const double w = s->width, hw = 0.5 * w;
    const double *xs = s->x, *ys = s->y, *as = s->a;
    const long n = (long)s->n;
    J->n = s->n;
    J->off = malloc((s->n + 1) * sizeof *J->off);
    J->row = malloc((s->n ? s->n : 1) * sizeof *J->row);
    if (!J->off || !J->row) goto oom;
    J->off[0] = 0;
    /* pass 1: each row's contact count (a frozen cell has no row: it has no mode of its own) */
#pragma omp parallel for schedule(static) if (s->n > s->omp_min)
    for (long i = 0; i < n; i++) {
        int c = 0;
        if (!(s->sleep_tol > 0 && s->calm[i] >= COL_ASLEEP)) {
            const double xk = xs[i], yk = ys[i], ak = as[i];
            for (int m = l->off[i]; m < l->off[i + 1]; m++) {
                double dx, dy, r2, sr;
                c += jac_contact(s, l->list[m], xk, yk, ak, periodic, w, hw, &dx, &dy, &r2, &sr);
            }
        }
        J->off[i + 1] = c;
    }
    for (long i = 0; i < n; i++) J->off[i + 1] += J->off[i];
    const size_t nc = (size_t)J->off[n];
    J->c = malloc((nc ? nc : 1) * sizeof *J->c);
    if (!J->c) goto oom;
    /* pass 2: the contacts, in the list's order, and the rows' sums */
#pragma omp parallel for schedule(static) if (s->n > s->omp_min)
    for (long i = 0; i < n; i++) {
        col_jacobian_row *rw = &J->row[i];
        const int pi = s->type[i] == COL_PASSIVE || s->mechanics_only;
        const double xk = xs[i], yk = ys[i], ak = as[i];
        double fx = 0, fy = 0;
        int c = J->off[i];
        if (c < J->off[i + 1])
            for (int m = l->off[i]; m < l->off[i + 1]; m++) {
                const int j = l->list[m];
                double dx, dy, r2, sr;
                if (jac_contact(s, j, xk, yk, ak, periodic, w, hw, &dx, &dy, &r2, &sr)) {
                    const double r = sqrt(r2), dij = sr - r;
                    const double nx = dx / r, ny = dy / r;
                    J->c[c++] = (col_jacobian_contact){nx, ny, tangential ? dij / r : 0, j,
                                                       s->type[j] == COL_PASSIVE || s->mechanics_only};
                    fx += dij * nx;
                    fy += dij * ny;
                }
            }
        rw->fx = fx, rw->fy = fy;
        rw->mob = s->theta2 / ((s->type[i] == COL_PASSIVE ? s->beta * s->theta1 : s->theta1) * ak);
        rw->fixed_a = pi;
        rw->frozen = s->sleep_tol > 0 && s->calm[i] >= COL_ASLEEP;
        rw->wall = periodic && yk < ak;
    }
    return 0;
oom:
    col_jacobian_free(J);
    return COL_FAIL(e, "out of memory for the Jacobian of %zu cells", s->n);
}

void col_jacobian_free(col_jacobian *J)
{
    free(J->off), free(J->row), free(J->c);
    *J = (col_jacobian){0};
}

void col_jacobian_mul(const col_jacobian *J, const col_sim *s, const double *v, double *out)
{
    const double th2 = s->theta2, *as = s->a, *ys = s->y;
    const long n = (long)J->n;
#pragma omp parallel for schedule(static) if (J->n > s->omp_min)
    for (long i = 0; i < n; i++) {
        const col_jacobian_row *rw = &J->row[i];
        if (rw->frozen) {
            out[3 * i] = out[3 * i + 1] = out[3 * i + 2] = 0;
            continue;
        }
        const int pi = rw->fixed_a;
        const double ak = as[i];
        const double dxi = v[3 * i], dyi = v[3 * i + 1], dai = pi ? 0 : v[3 * i + 2];
        double gx = 0, gy = 0, gd = 0;
        for (int m = J->off[i]; m < J->off[i + 1]; m++) {
            const col_jacobian_contact *c = &J->c[m];
            const int j = c->j;
            const double nx = c->nx, ny = c->ny;
            const double ex = v[3 * j] - dxi, ey = v[3 * j + 1] - dyi;
            const double daj = c->fixed_a ? 0 : v[3 * j + 2];
            const double en = nx * ex + ny * ey;
            const double dd = dai + daj - en; /* delta d_ij */
            const double q = c->q;            /* d delta rhat = (d/r)(e - n (n.e)) */
            gx += dd * nx + q * (ex - nx * en);
            gy += dd * ny + q * (ey - ny * en);
            gd += dd;
        }
        const double mob = rw->mob;
        const double dmob = -mob * dai / ak; /* delta of Theta2/(Theta1_i a_i) */
        double oy = -mob * gy - dmob * rw->fy;
        if (rw->wall) {
            const double dw = ak - ys[i];
            const double ddw = dai - dyi;
            gd += ddw;
            oy += mob * ddw + dmob * dw;
        }
        out[3 * i] = -mob * gx - dmob * rw->fx;
        out[3 * i + 1] = oy;
        out[3 * i + 2] = pi ? 0 : -th2 * gd;
    }
}

int col_jacobian_apply(const col_sim *s, const double *v, double *out, int tangential, col_err *e)
{
    col_jacobian J;
    COL_TRY(e, col_jacobian_init(&J, s, tangential, e));
    col_jacobian_mul(&J, s, v, out);
    col_jacobian_free(&J);
    return 0;
}
