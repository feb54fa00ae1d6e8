/* Cell-list neighbour search, O(N) per build. The grid side is at least the largest diameter present,
 * so every overlapping pair lies in the same or an adjacent grid cell, whatever the radii. Particles are
 * counting-sorted by cell (stable, so a fixed order within a cell), and their coordinates gathered into
 * contiguous arrays in that order for the force loops. */
#include "colony.h"

#include "geometry.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void col_grid_free(col_grid *g)
{
    free(g->start);
    free(g->order);
    free(g->cell);
    free(g->xs);
    free(g->ys);
    free(g->as);
    memset(g, 0, sizeof *g);
}

static int grow(void **p, size_t count, size_t size, col_err *e)
{
    void *q = realloc(*p, count * size);
    if (!q) return COL_FAIL(e, "out of memory (%zu x %zu bytes) in the neighbour grid", count, size);
    *p = q;
    return 0;
}

int col_grid_build(col_grid *g, const col_sim *s, col_err *e)
{
    const size_t n = s->n;
    double amax = 0, xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        const double x = s->x[i], y = s->y[i], a = s->a[i];
        if (!isfinite(x) || !isfinite(y) || !isfinite(a))
            return COL_FAIL(e, "step %lld: cell id %lld has a non-finite position or radius (%g, %g, %g)",
                            (long long)s->step, (long long)s->id[i], x, y, a);
        if (a > amax) amax = a;
        if (x < xmin) xmin = x;
        if (x > xmax) xmax = x;
        if (y < ymin) ymin = y;
        if (y > ymax) ymax = y;
    }
    if (n == 0) xmin = xmax = ymin = ymax = 0;
    double cs = 2 * amax + s->nl.skin; /* list pairs reach a_i + a_j + skin */
    if (!(cs > 0)) cs = 1;
    g->periodic_x = s->geometry == COL_GEOM_CHANNEL;
    g->width = s->width;
    if (!isfinite(xmax - xmin) || !isfinite(ymax - ymin))
        return COL_FAIL(e, "step %lld: the cells spread over x %g .. %g, y %g .. %g: beyond what a grid can span",
                        (long long)s->step, xmin, xmax, ymin, ymax);
    for (;;) {
        /* the counts as doubles first: a sparse spread (a few far-flung cells, or a restored state's huge
         * positions) must neither cost more than O(N) memory nor overflow an int; coarser cells keep the
         * search correct, only less selective */
        const double fy = floor((ymax - ymin) / cs) + 1,
                     fx = g->periodic_x ? fmax(1, floor(s->width / cs)) : floor((xmax - xmin) / cs) + 1;
        if (fx * fy > 4.0 * n + 64) {
            cs *= 1.5;
            continue;
        }
        g->cs = cs;
        g->y0 = ymin;
        g->ny = (int)fy;
        g->nx = (int)fx;
        g->x0 = g->periodic_x ? 0 : xmin;
        g->csx = g->periodic_x ? s->width / g->nx : cs;
        break;
    }
    if (g->periodic_x && g->nx >= 3) {
        g->ncols = 3, g->cols[0] = -1, g->cols[1] = 0, g->cols[2] = 1;
    } else if (g->periodic_x && g->nx == 2) {
        g->ncols = 2, g->cols[0] = 0, g->cols[1] = 1; /* -1 and +1 are the same column */
    } else if (g->periodic_x) {
        g->ncols = 1, g->cols[0] = 0;
    } else {
        g->ncols = 3, g->cols[0] = -1, g->cols[1] = 0, g->cols[2] = 1;
    }
    const size_t ncell = (size_t)g->nx * g->ny;
    if (ncell + 1 > g->ncell_cap) {
        COL_TRY(e, grow((void **)&g->start, ncell + 1, sizeof *g->start, e));
        g->ncell_cap = ncell + 1;
    }
    if (n > g->n_cap || !g->order) {
        size_t c = n > 16 ? n + n / 4 : 16;
        COL_TRY(e, grow((void **)&g->order, c, sizeof *g->order, e));
        COL_TRY(e, grow((void **)&g->cell, c, sizeof *g->cell, e));
        COL_TRY(e, grow((void **)&g->xs, c, sizeof *g->xs, e));
        COL_TRY(e, grow((void **)&g->ys, c, sizeof *g->ys, e));
        COL_TRY(e, grow((void **)&g->as, c, sizeof *g->as, e));
        g->n_cap = c;
    }
    memset(g->start, 0, (ncell + 1) * sizeof *g->start);
    const double icx = 1 / g->csx, icy = 1 / g->cs;
    for (size_t i = 0; i < n; i++) {
        int cx = (int)((s->x[i] - g->x0) * icx);
        int cy = (int)((s->y[i] - g->y0) * icy);
        if (cx < 0) cx = 0;
        if (cx >= g->nx) cx = g->nx - 1;
        if (cy < 0) cy = 0;
        if (cy >= g->ny) cy = g->ny - 1;
        const int c = cy * g->nx + cx;
        g->cell[i] = c;
        g->start[c + 1]++;
    }
    for (size_t c = 0; c < ncell; c++) g->start[c + 1] += g->start[c];
    /* stable scatter: fill positions from a running cursor per cell (reuse start shifted by one) */
    for (size_t i = 0; i < n; i++) {
        const int k = g->start[g->cell[i]]++;
        g->order[k] = (int)i;
    }
    for (size_t c = ncell; c > 0; c--) g->start[c] = g->start[c - 1];
    g->start[0] = 0;
#pragma omp parallel for schedule(static) if (n > s->omp_min)
    for (size_t k = 0; k < n; k++) {
        const int i = g->order[k];
        g->xs[k] = s->x[i];
        g->ys[k] = s->y[i];
        g->as[k] = s->a[i];
    }
    return 0;
}

/* Permute every per-cell array into the grid's order, so that neighbours are neighbours in memory and
 * each thread's cells (a contiguous block of grid cells) are a contiguous block of the arrays: without it,
 * threads write rates to interleaved cache lines and the force loop does not scale (measured 1.38x on 2
 * cores). The order is a function of the state, so runs stay reproducible. */
int col_sim_sort(col_sim *s, col_err *e)
{
    col_grid *g = &s->grid;
    const size_t n = s->n;
    unsigned char *tmp = malloc((n ? n : 1) * sizeof(double));
    if (!tmp) return COL_FAIL(e, "out of memory sorting %zu cells", n);
#define PERMUTE(f)                                                                                 \
    {                                                                                              \
        __typeof__(s->f[0]) *t = (void *)tmp;                                                      \
        for (size_t k = 0; k < n; k++) t[k] = s->f[g->order[k]];                                   \
        memcpy(s->f, t, n * sizeof *t);                                                            \
    }
#define COL_EACH PERMUTE
    COL_EACH_SORTED /* the per-cell fields (include/colony_fields.h) */
#undef COL_EACH
#undef PERMUTE
    free(tmp);
    const int ncell = g->nx * g->ny;
    for (int c = 0; c < ncell; c++)
        for (int k = g->start[c]; k < g->start[c + 1]; k++) g->order[k] = k, g->cell[k] = c;
    return 0;
}

void col_nlist_free(col_nlist *l)
{
    free(l->cnt);
    free(l->nbr);
    free(l->off);
    free(l->list);
    free(l->x0);
    free(l->y0);
    free(l->a0);
    const double skin = l->skin;
    memset(l, 0, sizeof *l);
    l->skin = skin;
}

/* Largest displacement plus growth of any cell since the build (minimum image across a periodic seam).
 * A max is exact in any order, so the rebuild decision does not depend on the thread count. */
static double max_drift(const col_sim *s)
{
    const col_nlist *l = &s->nl;
    const long n = (long)s->n;
    const int periodic = s->geometry == COL_GEOM_CHANNEL;
    const double w = s->width, hw = 0.5 * w;
    double m = 0;
#pragma omp parallel for schedule(static) reduction(max : m) if (s->n > s->omp_min)
    for (long i = 0; i < n; i++) {
        double dx = s->x[i] - l->x0[i];
        const double dy = s->y[i] - l->y0[i], da = s->a[i] - l->a0[i];
        if (periodic) dx = col_min_image(dx, w, hw);
        const double v = sqrt(dx * dx + dy * dy) + (da > 0 ? da : 0);
        m = v > m ? v : m;
    }
    return m;
}

/* Fill the rows from the grid; returns the longest row (rows longer than the stride are cut: caller retries). */
static int fill_rows(col_sim *s)
{
    const col_grid *g = &s->grid;
    col_nlist *l = &s->nl;
    const int periodic = g->periodic_x, stride = l->stride;
    const double w = g->width, hw = 0.5 * w, skin = l->skin;
    const int ncell = g->nx * g->ny;
    int longest = 0;
#pragma omp parallel for schedule(static) reduction(max : longest) if (s->n > s->omp_min)
    for (int c = 0; c < ncell; c++) {
        const int cx = c % g->nx, cy = c / g->nx;
        for (int k = g->start[c]; k < g->start[c + 1]; k++) {
            const int i = g->order[k];
            const double xk = g->xs[k], yk = g->ys[k], reach = g->as[k] + skin;
            int *row = l->nbr + (size_t)i * (stride + 1), m = 0; /* stride slots and a spare */
            for (int ny = cy - 1; ny <= cy + 1; ny++) {
                if (ny < 0 || ny >= g->ny) continue;
                for (int q = 0; q < g->ncols; q++) {
                    int nx = cx + g->cols[q];
                    if (periodic) nx = nx < 0 ? nx + g->nx : (nx >= g->nx ? nx - g->nx : nx);
                    else if (nx < 0 || nx >= g->nx) continue;
                    const int cn = ny * g->nx + nx;
                    /* branch-free append: about half the candidates are taken, so a branch mispredicts often
                     * (measured: the build was ~7 force evaluations on Fig. 4b, 31 % of a late step) */
                    for (int q2 = g->start[cn]; q2 < g->start[cn + 1]; q2++) {
                        double dx = g->xs[q2] - xk;
                        const double dy = g->ys[q2] - yk, sr = reach + g->as[q2];
                        if (periodic) dx = col_min_image(dx, w, hw);
                        const int take = (q2 != k) & (dx * dx + dy * dy < sr * sr);
                        row[m < stride ? m : stride] = g->order[q2]; /* slot stride: the row's spare */
                        m += take;
                    }
                }
            }
            l->cnt[i] = m < stride ? m : stride;
            longest = m > longest ? m : longest;
        }
    }
    return longest;
}

static int reserve_list(col_nlist *l, size_t n, col_err *e)
{
    if (!l->stride) l->stride = 16;
    if (n <= l->cap) return 0;
    const size_t c = n + n / 4 + 16;
    int *cnt = realloc(l->cnt, c * sizeof *cnt);
    if (cnt) l->cnt = cnt;
    int *off = realloc(l->off, (c + 1) * sizeof *off);
    if (off) l->off = off;
    double *x0 = realloc(l->x0, c * sizeof *x0);
    if (x0) l->x0 = x0;
    double *y0 = realloc(l->y0, c * sizeof *y0);
    if (y0) l->y0 = y0;
    double *a0 = realloc(l->a0, c * sizeof *a0);
    if (a0) l->a0 = a0;
    int *nbr = realloc(l->nbr, c * (size_t)(l->stride + 1) * sizeof *nbr);
    if (nbr) l->nbr = nbr;
    if (!cnt || !off || !x0 || !y0 || !a0 || !nbr) return COL_FAIL(e, "out of memory for the neighbour list of %zu cells", n);
    l->cap = c;
    return 0;
}

/* Grid of the current positions, with the cells sorted into grid order when the schedule says so: every
 * COL_SORT_EVERY builds (list or grid path alike) and at the first. */
static int grid_sorted(col_sim *s, int allow_sort, col_err *e)
{
    col_nlist *l = &s->nl;
    COL_TRY(e, col_grid_build(&s->grid, s, e));
    if (allow_sort && (l->since_sort >= COL_SORT_EVERY || l->builds == 0)) {
        COL_TRY(e, col_sim_sort(s, e));
        l->since_sort = 0;
    }
    return 0;
}

int col_grid_prepare(col_sim *s, int allow_sort, col_err *e)
{
    col_nlist *l = &s->nl;
    if (!(l->skin > 0)) l->skin = COL_SKIN;
    COL_TRY(e, grid_sorted(s, allow_sort, e));
    l->valid = 0;
    l->since_sort++;
    l->builds++;
    return 0;
}

/* Grid of the current positions, then the rows (widening them until the longest fits). */
static int build_rows(col_sim *s, int allow_sort, col_err *e)
{
    col_nlist *l = &s->nl;
    COL_TRY(e, grid_sorted(s, allow_sort, e));
    COL_TRY(e, reserve_list(l, s->n, e));
    for (;;) {
        const int longest = fill_rows(s);
        if (longest <= l->stride) break;
        const int stride = longest + longest / 2;
        int *nbr = realloc(l->nbr, l->cap * (size_t)(stride + 1) * sizeof *nbr);
        if (!nbr) return COL_FAIL(e, "out of memory for a neighbour list of %d per cell", stride);
        l->nbr = nbr, l->stride = stride;
    }
    /* pack the rows: the force loops then stream one short array instead of mostly empty slots */
    const size_t n = s->n;
    l->off[0] = 0;
    for (size_t i = 0; i < n; i++) l->off[i + 1] = l->off[i] + l->cnt[i];
    const size_t total = (size_t)l->off[n];
    if (total > l->list_cap || !l->list) {
        const size_t c = total + total / 4 + 16;
        int *list = realloc(l->list, c * sizeof *list);
        if (!list) return COL_FAIL(e, "out of memory for a neighbour list of %zu entries", total);
        l->list = list, l->list_cap = c;
    }
    const long nl = (long)n;
#pragma omp parallel for schedule(static) if (s->n > s->omp_min)
    for (long i = 0; i < nl; i++)
        memcpy(l->list + l->off[i], l->nbr + (size_t)i * (l->stride + 1), (size_t)l->cnt[i] * sizeof *l->list);
    l->n = s->n;
    l->valid = 1;
    l->since_sort++;
    l->builds++;
    return 0;
}

int col_nlist_update(col_sim *s, int allow_sort, col_err *e)
{
    col_nlist *l = &s->nl;
    if (l->valid && l->n == s->n && max_drift(s) <= 0.5 * l->skin) return 0;
    if (!(l->skin > 0)) l->skin = COL_SKIN;
    COL_TRY(e, build_rows(s, allow_sort, e));
    const size_t n = s->n;
    memcpy(l->x0, s->x, n * sizeof *s->x);
    memcpy(l->y0, s->y, n * sizeof *s->y);
    memcpy(l->a0, s->a, n * sizeof *s->a);
    return 1;
}

int col_nlist_restore(col_sim *s, const double *xy0, const double *a0, int since_sort, int64_t builds, col_err *e)
{
    col_nlist *l = &s->nl;
    const size_t n = s->n;
    if (!(l->skin > 0)) l->skin = COL_SKIN;
    COL_TRY(e, reserve_list(l, n, e));
    for (size_t i = 0; i < n; i++) l->x0[i] = xy0[2 * i], l->y0[i] = xy0[2 * i + 1], l->a0[i] = a0[i];
    /* build from the reference state: swap it in as the positions, without sorting (the order is the
     * checkpoint's), then swap back */
    double *x = s->x, *y = s->y, *a = s->a;
    s->x = l->x0, s->y = l->y0, s->a = l->a0;
    const int rc = build_rows(s, 0, e);
    s->x = x, s->y = y, s->a = a;
    if (rc) return col_err_push(e, __func__, __LINE__);
    l->since_sort = since_sort;
    l->builds = builds;
    return 0;
}

static void grid_foreach_contact(const col_grid *g, const col_sim *s, void (*f)(size_t, size_t, void *), void *ctx)
{
    const double w = g->width, hw = 0.5 * g->width;
    for (int cy = 0; cy < g->ny; cy++)
        for (int cx = 0; cx < g->nx; cx++) {
            const int c = cy * g->nx + cx;
            for (int k = g->start[c]; k < g->start[c + 1]; k++) {
                for (int ny = cy - 1; ny <= cy + 1; ny++) {
                    if (ny < 0 || ny >= g->ny) continue;
                    for (int q = 0; q < g->ncols; q++) {
                        int nx = cx + g->cols[q];
                        if (g->periodic_x) nx = (nx + g->nx) % g->nx;
                        else if (nx < 0 || nx >= g->nx) continue;
                        const int cn = ny * g->nx + nx;
                        for (int l = g->start[cn]; l < g->start[cn + 1]; l++) {
                            if (l == k) continue;
                            double dx = g->xs[l] - g->xs[k];
                            const double dy = g->ys[l] - g->ys[k];
                            if (g->periodic_x) dx = col_min_image(dx, w, hw);
                            const double sr = g->as[k] + g->as[l];
                            if (dx * dx + dy * dy < sr * sr) f((size_t)g->order[k], (size_t)g->order[l], ctx);
                        }
                    }
                }
            }
        }
    (void)s;
}

void col_foreach_contact(const col_sim *s, void (*f)(size_t, size_t, void *), void *ctx)
{
    const col_nlist *l = &s->nl;
    if (!(l->valid && l->n == s->n)) { /* rates came straight from the grid (see forces.c) */
        grid_foreach_contact(&s->grid, s, f, ctx);
        return;
    }
    for (size_t i = 0; i < s->n; i++)
        for (int m = l->off[i]; m < l->off[i + 1]; m++) {
            const size_t j = (size_t)l->list[m];
            double dx, dy;
            col_sep(s, i, j, &dx, &dy);
            const double sr = s->a[i] + s->a[j];
            if (dx * dx + dy * dy < sr * sr) f(i, j, ctx);
        }
}
