/* Explicit Euler, the paper's reference integrator (Methods step (v)): r += dt dr/dt, a += dt da/dt.
 * Rates are current on entry (col_step computed them). */
#include "colony.h"

void col_euler_advance(col_sim *s, double dt)
{
    const size_t n = s->n;
    double *restrict x = s->x, *restrict y = s->y, *restrict a = s->a;
    const double *restrict vx = s->vx, *restrict vy = s->vy, *restrict da = s->da;
#pragma omp parallel for schedule(static) if (s->n > s->omp_min)
    for (size_t i = 0; i < n; i++) x[i] += dt * vx[i], y[i] += dt * vy[i], a[i] += dt * da[i];
}

static int euler_step(col_sim *s, col_err *e)
{
    (void)e;
    col_euler_advance(s, s->dt);
    col_sim_wrap(s);
    s->rates_valid = 0;
    return 0;
}

const col_integrator col_integrator_euler = {"euler", euler_step, 1, 0, COL_SKIN, 0};
