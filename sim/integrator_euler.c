/* Explicit Euler, the paper's reference integrator (Methods step (v)): r += dt dr/dt, a += dt da/dt.
 * Rates are current on entry (col_step computed them). */
#include "colony.h"

static int euler_step(col_sim *s, col_err *e)
{
    (void)e;
    const double dt = s->dt;
    const size_t n = s->n;
#pragma omp parallel for schedule(static) if (s->n > s->omp_min)
    for (size_t i = 0; i < n; i++) {
        s->x[i] += dt * s->vx[i];
        s->y[i] += dt * s->vy[i];
        s->a[i] += dt * s->da[i];
    }
    col_sim_wrap(s);
    s->rates_valid = 0;
    return 0;
}

const col_integrator col_integrator_euler = {"euler", euler_step, 1, 0, COL_SKIN, 0};
