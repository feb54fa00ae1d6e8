/* The simulation state: allocation, growth of the arrays, adding cells. */
#include "sim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int col_sim_init(col_sim *s, double theta1, double theta2, double beta, col_geometry geom, double width,
                 uint64_t seed, col_err *e)
{
    memset(s, 0, sizeof *s);
    COL_TRY(e, col_init(e));
    if (!(theta1 > 0) || !(theta2 > 0) || !(beta > 0))
        return COL_FAIL(e, "theta1, theta2 and beta must be > 0 (got %g, %g, %g)", theta1, theta2, beta);
    if (geom == COL_GEOM_CHANNEL && !(width >= 5))
        return COL_FAIL(e, "channel width must be >= 5 a (got %g)", width);
    s->theta1 = theta1;
    s->theta2 = theta2;
    s->beta = beta;
    s->geometry = geom;
    s->width = geom == COL_GEOM_CHANNEL ? width : 0;
    s->seed = seed;
    s->dtctl.safety = COL_DT_SAFETY;
    s->omp_min = COL_OMP_MIN;
    s->nl.skin = COL_SKIN;
    s->dtctl.last_step = -1;
    COL_TRY(e, col_sim_reserve(s, 64, e));
    return 0;
}

void col_sim_free(col_sim *s)
{
#define COL_EACH(m) free(s->m);
    COL_EACH_MEMBER
#undef COL_EACH
    free(s->divlog.time);
#define COL_EACH(m) free(s->divlog.m);
    COL_EACH_LOGGED
#undef COL_EACH
    col_grid_free(&s->grid);
    col_grid_free(&s->rest);
    free(s->rest_in);
    free(s->dyn);
    free(s->touch);
    col_nlist_free(&s->nl);
    free(s->sleep_d);
    free(s->rows_sum), free(s->rows_groups);
    if (s->integrator && s->integrator->free) s->integrator->free(s->integrator_state);
    memset(s, 0, sizeof *s);
}

int col_sim_reserve(col_sim *s, size_t cap, col_err *e)
{
    if (cap <= s->cap) return 0;
    if (cap > COL_MAX_PARTICLES)
        return COL_FAIL(e, "%zu cells: more than colony holds (%.3g; their arrays alone would take %.3g bytes)", cap,
                        (double)COL_MAX_PARTICLES, (double)cap * COL_BYTES_PER_PARTICLE);
    size_t nc = s->cap ? s->cap : 64;
    while (nc < cap) nc *= 2;
#define COL_EACH(m)                                                                                   \
    {                                                                                              \
        void *p = realloc(s->m, nc * sizeof *s->m);                                                \
        if (!p) return COL_FAIL(e, "out of memory growing cell arrays to %zu", nc);                \
        s->m = p;                                                                                  \
    }
    COL_EACH_MEMBER
#undef COL_EACH
    s->cap = nc;
    return 0;
}

void col_sim_init_cells(col_sim *s, int f, size_t i0, size_t i1)
{
#define INIT1(m, ctype, kind, units, comment, flags, divlog, frames, init, ...)                   \
    if (f < 0 || f == COL_CF_##m)                                                                  \
        for (size_t i = i0; i < i1; i++) s->m[i] = (ctype)(init);
#define INIT2(m, m2, ctype, kind, units, comment, flags, divlog, frames, init, ...)               \
    if (f < 0 || f == COL_CF_##m)                                                                  \
        for (size_t i = i0; i < i1; i++) s->m[i] = s->m2[i] = (init);
    COL_CELL_FIELDS(INIT1, INIT2)
#undef INIT1
#undef INIT2
}

long col_sim_add(col_sim *s, double x, double y, double a, int type, int64_t clone, col_err *e)
{
    if (col_sim_reserve(s, s->n + 1, e)) return col_err_push(e, __func__, __LINE__);
    size_t i = s->n++;
    col_sim_init_cells(s, -1, i, i + 1);
    s->x[i] = x;
    s->y[i] = y;
    s->a[i] = a;
    s->type[i] = (uint8_t)type;
    s->id[i] = s->next_id++;
    s->clone[i] = clone < 0 ? s->id[i] : clone;
    s->rates_valid = 0;
    return (long)i;
}

/* x brought into [0, w) (channel). */
static inline double wrapped(double x, double w)
{
    if (x < 0 || x >= w) {
        x -= w * floor(x / w);
        if (x >= w) x -= w; /* floor round-off for x just below 0 */
    }
    return x;
}

void col_sim_wrap(col_sim *s)
{
    if (s->geometry != COL_GEOM_CHANNEL) return;
    for (size_t i = 0; i < s->n; i++) s->x[i] = wrapped(s->x[i], s->width);
}

void col_sim_wrap_some(col_sim *s, const int *idx, size_t m)
{
    if (s->geometry != COL_GEOM_CHANNEL) return;
    for (size_t q = 0; q < m; q++) s->x[idx[q]] = wrapped(s->x[idx[q]], s->width);
}

double col_dt_bound_nominal(const col_sim *s)
{
    int has_passive = 0;
    for (size_t i = 0; i < s->n && !has_passive; i++) has_passive = s->type[i] == COL_PASSIVE;
    return col_dt_bound_dense(s->theta1, s->theta2, has_passive && s->beta < 1 ? s->beta : 1.0);
}

double col_dt_bound(const col_sim *s, double lambda)
{
    const double nominal = col_dt_bound_nominal(s);
    return lambda > 0 && 2 / lambda < nominal ? 2 / lambda : nominal;
}

double col_dt_explicit_auto(double bound, double safety)
{
    const double dt = safety * bound;
    return dt > COL_DT_CAP ? COL_DT_CAP : dt;
}

double col_dt_bound_dense(double theta1, double theta2, double beta_min)
{
    return 2.0 / (COL_LAMBDA_DENSE * theta2 / (theta1 * beta_min));
}
