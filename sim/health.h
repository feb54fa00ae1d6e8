/* The per-cell health test, shared by the standalone check (stability.c) and the force kernels, which run
 * it on the rates they have just computed (one pass over memory instead of two). Internal to sim/. */
#ifndef COL_HEALTH_H
#define COL_HEALTH_H

#include "sim.h"

#include <math.h>

/* Returns 1 if cell i is unhealthy: a non-finite rate, a radius <= 0, or COL_RATTLE_STEPS consecutive
 * velocity reversals that do not decay (the signature of a saturated unstable mode). Updates the
 * reversal bookkeeping (pvx, pvy, flips). vfloor: speeds below it are round-off, not reversals. */
typedef struct col_health_arrays {
    double *restrict pvx, *restrict pvy;
    uint16_t *restrict flips;
} col_health_arrays;

static inline col_health_arrays col_health_of(col_sim *s)
{
    return (col_health_arrays){s->pvx, s->pvy, s->flips};
}

static inline int col_health_cell(col_health_arrays h, long i, double a, double vx, double vy, double d, double vfloor,
                                  double keep)
{
    if (!isfinite(vx + vy + d) || !(a > 0)) return 1;
    const double px = h.pvx[i], py = h.pvy[i];
    const double v2 = vx * vx + vy * vy, p2 = px * px + py * py, dot = vx * px + vy * py;
    const int flip = v2 > vfloor * vfloor && dot < 0 && dot * dot > 0.25 * v2 * p2 && v2 > keep * p2;
    const uint16_t f = flip ? (uint16_t)(h.flips[i] + 1) : 0;
    h.flips[i] = f;
    h.pvx[i] = vx;
    h.pvy[i] = vy;
    return f >= COL_RATTLE_STEPS;
}

/* A reversal counts when |v|^2 > keep |v_prev|^2: the integrator's health_keep (see integrator_euler.c and
 * integrator_rkc.c for why each value). */
static inline double col_health_keep(const col_sim *s)
{
    return s->integrator ? s->integrator->health_keep : COL_EULER_HEALTH_KEEP; /* none set: col_step's Euler */
}

/* 1e-6 u0: below this a reversal is round-off */
static inline double col_health_vfloor(const col_sim *s)
{
    return 1e-6 / sqrt(s->theta1);
}

#endif
