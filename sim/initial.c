/* Initial conditions of SPEC section 3: a single cell (free) or a row on the wall (channel); a block with a
 * seeded sinusoidal front (channel), for measuring the dispersion relation; a disc of founders (free), for
 * lineages. (It was geometry.c, a namesake of geometry.h's minimum image, which it only uses.) */
#include "sim.h"

#include "geometry.h"

#include <math.h>
#include <stdlib.h>

int col_init_single(col_sim *s, col_err *e)
{
    if (col_sim_add(s, 0, 0, COL_A_DAUGHTER, COL_ACTIVE, -1, e) < 0) return col_err_push(e, __func__, __LINE__);
    return 0;
}

int col_init_row(col_sim *s, col_err *e)
{
    if (s->geometry != COL_GEOM_CHANNEL) return COL_FAIL(e, "a row of cells needs the channel geometry");
    /* as many touching daughters as fit across the width, spread evenly (gaps < one diameter / n) */
    const int n = (int)floor(s->width / (2 * COL_A_DAUGHTER));
    const double dx = s->width / n;
    for (int k = 0; k < n; k++) {
        /* A perfectly regular row of identical cells jams sideways (growth stops at a ~ 0.96) until
         * round-off buckles it; a small lift drawn from the seed lets it buckle at once. */
        const double lift = COL_ROW_JITTER * col_rng_uniform(s->seed, (uint64_t)k, 2);
        if (col_sim_add(s, (k + 0.5) * dx, COL_A_DAUGHTER + lift, COL_A_DAUGHTER, COL_ACTIVE, -1, e) < 0)
            return col_err_push(e, __func__, __LINE__);
    }
    return 0;
}

int col_init_block(col_sim *s, double depth, double amplitude, long mode, col_err *e)
{
    if (s->geometry != COL_GEOM_CHANNEL) return COL_FAIL(e, "a block of cells needs the channel geometry");
    if (!(depth - fabs(amplitude) >= 1)) return COL_FAIL(e, "block: depth %g a minus |amplitude| %g a leaves no row", depth, amplitude);
    if (mode < 1) return COL_FAIL(e, "block: mode %ld < 1", mode);
    /* nx sites per row at spacing dx >= 2 (periodic in x); rows sqrt(3) apart, odd rows shifted by dx/2: the
     * nearest sites are >= 2 a apart, more than the sum of two radii below 1 */
    const long nx = (long)floor(s->width / 2);
    const double dx = s->width / (double)nx, dy = sqrt(3.0), k = 2 * M_PI * (double)mode / s->width;
    uint64_t key = 0;
    for (long j = 0;; j++) {
        const double y = 1 + j * dy;
        if (y > depth + fabs(amplitude)) break;
        for (long i = 0; i < nx; i++, key++) {
            const double x = (i + 0.5 * (j % 2)) * dx;
            if (y > depth + amplitude * cos(k * x)) continue;
            /* uniform in radius, not in age: simple, and every phase of the cycle is present */
            const double a = COL_A_DAUGHTER + (1 - COL_A_DAUGHTER) * col_rng_uniform(s->seed, key, 3);
            if (col_sim_add(s, x, y, a, COL_ACTIVE, -1, e) < 0) return col_err_push(e, __func__, __LINE__);
        }
    }
    return 0;
}

/* a lattice site, ordered by distance from the origin, then by angle: the order of the founders' ids */
typedef struct site {
    double r2, angle, x, y; /* r2: the squared distance / 4, an exact integer */
} site;

static int site_cmp(const void *pa, const void *pb)
{
    const site *a = pa, *b = pb;
    if (a->r2 != b->r2) return a->r2 < b->r2 ? -1 : 1;
    return (a->angle > b->angle) - (a->angle < b->angle);
}

int col_init_disc(col_sim *s, long founders, col_err *e)
{
    if (s->geometry != COL_GEOM_FREE) return COL_FAIL(e, "a disc of founders needs the free geometry");
    if (founders < 1) return COL_FAIL(e, "disc: %ld founders: at least one is needed", founders);
    /* the triangular lattice of spacing 2 a: sites (2 i + j, sqrt 3 j); a hexagon of 3 k (k + 1) + 1 sites holds
     * every site within sqrt 3 k a, so k from sqrt(founders) holds the founders nearest the origin */
    const long k = (long)ceil(sqrt((double)founders)) + 1, side = 2 * k + 1;
    site *sites = malloc((size_t)(side * side) * sizeof *sites);
    if (!sites) return COL_FAIL(e, "out of memory for %ld lattice sites", side * side);
    size_t n = 0;
    for (long j = -k; j <= k; j++)
        for (long i = -k; i <= k; i++) {
            /* |(x, y)|^2 = 4 (i^2 + i j + j^2): the exact integer orders equal distances by angle, not round-off */
            const double x = 2.0 * (double)i + (double)j, y = sqrt(3.0) * (double)j;
            sites[n++] = (site){(double)(i * i + i * j + j * j), atan2(y, x), x, y};
        }
    qsort(sites, n, sizeof *sites, site_cmp);
    int rc = 0;
    for (long f = 0; f < founders && rc == 0; f++) {
        /* radii uniform in [1/sqrt 2, 1), as in a block: every phase of the cycle, no synchronous burst */
        const double a = COL_A_DAUGHTER + (1 - COL_A_DAUGHTER) * col_rng_uniform(s->seed, (uint64_t)f, 4);
        if (col_sim_add(s, sites[f].x, sites[f].y, a, COL_ACTIVE, -1, e) < 0) rc = col_err_push(e, __func__, __LINE__);
    }
    free(sites);
    return rc;
}

void col_separation(const col_sim *s, size_t i, size_t j, double *dx, double *dy) { col_sep(s, i, j, dx, dy); }
