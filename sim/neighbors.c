/* Cell-list neighbour search, O(N) per build. The grid side is at least the largest diameter present,
 * so every overlapping pair lies in the same or an adjacent grid cell, whatever the radii. Particles are
 * counting-sorted by cell (stable, so a fixed order within a cell), and their coordinates gathered into
 * contiguous arrays in that order for the force loops. */
#include "colony.h"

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
    double cs = 2 * amax;
    if (!(cs > 0)) cs = 1;
    g->periodic_x = s->geometry == COL_GEOM_CHANNEL;
    g->width = s->width;
    for (;;) {
        g->cs = cs;
        g->y0 = ymin;
        g->ny = (int)((ymax - ymin) / cs) + 1;
        if (g->periodic_x) {
            g->x0 = 0;
            g->nx = (int)(s->width / cs);
            if (g->nx < 1) g->nx = 1;
            g->csx = s->width / g->nx;
        } else {
            g->x0 = xmin;
            g->nx = (int)((xmax - xmin) / cs) + 1;
            g->csx = cs;
        }
        /* A sparse spread (a few far-flung cells) must not cost more than O(N) memory: coarser cells
         * keep the search correct, only less selective. */
        if ((double)g->nx * g->ny <= 4.0 * n + 64) break;
        cs *= 1.5;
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

void col_grid_foreach_contact(const col_grid *g, const col_sim *s, void (*f)(size_t, size_t, void *), void *ctx)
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
                            double dx = g->xs[l] - g->xs[k], dy = g->ys[l] - g->ys[k];
                            if (g->periodic_x) {
                                if (dx > hw) dx -= w;
                                else if (dx < -hw) dx += w;
                            }
                            const double sr = g->as[k] + g->as[l];
                            if (dx * dx + dy * dy < sr * sr) f((size_t)g->order[k], (size_t)g->order[l], ctx);
                        }
                    }
                }
            }
        }
    (void)s;
}

/* Permute every per-cell array into the grid's order, so that neighbours are neighbours in memory and
 * each thread's cells (a contiguous block of grid cells) are a contiguous block of the arrays: without it,
 * threads write rates to interleaved cache lines and the force loop does not scale (measured 1.38x on 2
 * cores). The order is a function of the state, so runs stay reproducible. */
int col_sim_sort(col_sim *s, col_err *e)
{
    col_grid *g = &s->grid;
    const size_t n = s->n;
    if (!s->grid_valid) return COL_FAIL(e, "sorting needs a current grid");
    unsigned char *tmp = malloc((n ? n : 1) * sizeof(double));
    if (!tmp) return COL_FAIL(e, "out of memory sorting %zu cells", n);
#define PERMUTE(f)                                                                                 \
    {                                                                                              \
        __typeof__(s->f[0]) *t = (void *)tmp;                                                      \
        for (size_t k = 0; k < n; k++) t[k] = s->f[g->order[k]];                                   \
        memcpy(s->f, t, n * sizeof *t);                                                            \
    }
    PERMUTE(x) PERMUTE(y) PERMUTE(a) PERMUTE(type) PERMUTE(id) PERMUTE(clone) PERMUTE(parent)
    PERMUTE(gen) PERMUTE(birth) PERMUTE(vx) PERMUTE(vy) PERMUTE(da) PERMUTE(d) PERMUTE(pvx) PERMUTE(pvy)
    PERMUTE(flips)
#undef PERMUTE
    free(tmp);
    const int ncell = g->nx * g->ny;
    for (int c = 0; c < ncell; c++)
        for (int k = g->start[c]; k < g->start[c + 1]; k++) g->order[k] = k, g->cell[k] = c;
    return 0;
}
