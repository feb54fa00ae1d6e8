/* Initial conditions of SPEC section 3: a single cell (free) or a row on the wall (channel). */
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

void col_separation(const col_sim *s, size_t i, size_t j, double *dx, double *dy) { col_sep(s, i, j, dx, dy); }
