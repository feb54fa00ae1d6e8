/* Division, step (i) of the Methods, at the start of every step: each active cell with a_i > 1 is
 * replaced by two daughters that preserve its area, of radius a_i/sqrt(2) (1/sqrt 2 for a mother at the
 * threshold a = 1), centred at r_i +/- (a_i/sqrt 2) e with e at an angle uniform in [0, 2 pi): they touch
 * without overlapping. A mother found at a step start has overshot the threshold by up to dt da/dt;
 * daughters pinned at 1/sqrt 2 would delete that area, pi dt per division on average (mean overshoot
 * dt/2 at da/dt = 1) against the pi/2 a cell grows per cycle: a proliferation deficit of about 2 dt per cell cycle (0.4 % at dt = 2e-3, measured as a lagging front in
 * colony bench accuracy) that no integrator could remove. Preserving the area, as the paper's Methods and
 * Supplement state, leaves only the division time late by < dt. The angle is a counter-based draw keyed
 * by (seed, mother id), so it does not depend on thread count or on the order of other divisions. */
#include "sim.h"

#include <math.h>
#include <stdlib.h>

void col_divlog_clear(col_sim *s) { s->divlog.n = 0; }

static int divlog_push(col_sim *s, size_t i, col_err *e)
{
    if (s->divlog.n == s->divlog.cap) {
        size_t c = s->divlog.cap ? 2 * s->divlog.cap : 256;
#define COL_EACH(f)                                                                                \
    {                                                                                              \
        void *p = realloc(s->divlog.f, c * sizeof *s->divlog.f);                                   \
        if (!p) return COL_FAIL(e, "out of memory for the division log");                          \
        s->divlog.f = p;                                                                           \
    }
        COL_EACH(time)
        COL_EACH_LOGGED /* the logged per-cell fields (sim/fields.h) */
#undef COL_EACH
        s->divlog.cap = c;
    }
    const size_t k = s->divlog.n++;
    s->divlog.time[k] = s->t;
#define COL_EACH(f) s->divlog.f[k] = s->f[i];
    COL_EACH_LOGGED
#undef COL_EACH
    return 0;
}

long col_divide(col_sim *s, col_err *e)
{
    const size_t n0 = s->n;
    long count = 0;
    /* while cells sleep only the live cells can have grown (sim/neighbors.c): those past a = 1, in index
     * order as the full loop takes them (the daughters' ids follow that order) */
    size_t nlive = 0, ndue = 0;
    const int *live = col_sleep_live(s, &nlive);
    int *due = NULL;
    if (live) {
        for (size_t q = 0; q < nlive; q++) ndue += s->type[live[q]] == COL_ACTIVE && s->a[live[q]] > 1.0;
        if (ndue && !(due = malloc(ndue * sizeof *due))) live = NULL; /* no memory: the full loop */
        else {
            size_t m = 0;
            for (size_t q = 0; q < nlive; q++)
                if (s->type[live[q]] == COL_ACTIVE && s->a[live[q]] > 1.0) due[m++] = live[q];
            for (size_t q = 1; q < m; q++) { /* a few cells: insertion */
                const int v = due[q];
                size_t p = q;
                while (p > 0 && due[p - 1] > v) due[p] = due[p - 1], p--;
                due[p] = v;
            }
        }
    }
    const size_t steps = live ? ndue : n0;
    for (size_t q = 0; q < steps; q++) {
        const size_t i = live ? (size_t)due[q] : q;
        if (s->type[i] != COL_ACTIVE || !(s->a[i] > 1.0)) continue;
        const double th = 2 * M_PI * col_rng_uniform(s->seed, (uint64_t)s->id[i], 1);
        const double ad = s->a[i] * M_SQRT1_2; /* = COL_A_DAUGHTER for a mother at a = 1 */
        const double ex = ad * cos(th), ey = ad * sin(th);
        const double x = s->x[i], y = s->y[i];
        const int64_t mother = s->id[i], clone = s->clone[i];
        const int32_t gen = s->gen[i] + 1;
        long j = col_sim_add(s, x - ex, y - ey, ad, COL_ACTIVE, clone, e);
        if (j < 0) {
            free(due);
            return col_err_push(e, __func__, __LINE__);
        }
        /* the first daughter takes the mother's slot: a new cell like the second (every field of
         * COL_CELL_FIELDS as col_sim_add made it: the list's init column, birth now), with the other centre
         * and the first fresh id */
#define COL_EACH(f) s->f[i] = s->f[j];
        COL_EACH_MEMBER
#undef COL_EACH
        s->x[i] = x + ex;
        s->y[i] = y + ey;
        s->id[j] = s->next_id++;
        for (size_t k = 0; k < 2; k++) {
            const size_t c = k ? (size_t)j : i;
            s->parent[c] = mother;
            s->gen[c] = gen;
            if (divlog_push(s, c, e)) {
                free(due);
                return col_err_push(e, __func__, __LINE__);
            }
        }
        const int moved[2] = {(int)i, (int)j};
        col_sim_wrap_some(s, moved, 2); /* the only cells that moved */
        count++;
    }
    free(due);
    if (count) {
        s->rates_valid = 0;
        s->nl.valid = 0;
    }
    return count;
}
