/* Initial conditions of SPEC section 3: a single cell (free) or a row on the wall (channel); and a block with
 * a seeded sinusoidal front (channel), for measuring the dispersion relation. */
#include "colony.h"

#include "geometry.h"

#include <math.h>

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

void col_separation(const col_sim *s, size_t i, size_t j, double *dx, double *dy) { col_sep(s, i, j, dx, dy); }
