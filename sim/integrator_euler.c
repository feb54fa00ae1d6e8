/* Explicit Euler, the paper's reference integrator (Methods step (v)): r += dt dr/dt, a += dt da/dt.
 * Rates are current on entry (col_step computed them). */
#include "colony.h"

#include <math.h>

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

/* Past its stability bound explicit Euler does not blow up: the stiffest mode saturates into a period-2
 * rattle. Nothing to adapt: dt is too large for this state. */
static int euler_on_rattle(col_sim *s, long i, col_err *e)
{
    return col_rattle_fail(s, i, e, "dt = %.4g exceeds the explicit Euler stability bound of this state (about %.4g)",
                           s->dt, s->dt_bound);
}

/* One force evaluation per step, at the step dt = auto takes (or the scene's, if it is stable), each from the
 * grid: a large colony divides at every step. */
static double euler_cost(const col_cost_query *q)
{
    const double bound = col_dt_bound_dense(q->theta1, q->theta2, q->beta_min);
    if (q->dt > 0) return q->dt <= bound ? COL_GRID_EVAL_COST / q->dt : INFINITY;
    return COL_GRID_EVAL_COST / col_dt_explicit_auto(bound, COL_DT_SAFETY);
}

/* health_keep 0.25: a saturated rattle (a stable mode of explicit Euler decays by |1 + z| < 1 and does not
 * reverse at all unless z < -1). */
const col_integrator col_integrator_euler = {
    .name = "euler",
    .step = euler_step,
    .on_rattle = euler_on_rattle,
    .cost = euler_cost,
    .grid_when_dividing = 1,
    .needs_lambda = 0,
    .stiffness_refresh = COL_DT_REFRESH,
    .health_keep = COL_EULER_HEALTH_KEEP,
    .skin = COL_SKIN,
    .dt_auto = 0,
};
