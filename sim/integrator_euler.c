/* Explicit Euler, the paper's reference integrator (Methods step (v)): r += dt dr/dt, a += dt da/dt.
 * Rates are current on entry (col_step computed them). */
#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void col_euler_advance(col_sim *s, double dt)
{
    const size_t n = s->n;
    double *restrict x = s->x, *restrict y = s->y, *restrict a = s->a;
    const double *restrict vx = s->vx, *restrict vy = s->vy, *restrict da = s->da;
    size_t m = 0;
    const int *live = col_sleep_live(s, &m);
    if (live) { /* only the cells that can be awake (sim/neighbors.c, "resting cells") */
        const long nm = (long)m;
        const uint8_t *restrict calm = s->calm;
#pragma omp parallel for schedule(static) if (m > s->omp_min)
        for (long q = 0; q < nm; q++) {
            const int i = live[q];
            if (calm[i] < COL_ASLEEP) x[i] += dt * vx[i], y[i] += dt * vy[i], a[i] += dt * da[i];
        }
        return;
    }
    if (s->sleep_mode) { /* asleep cells (rates 0) are not read: most of a jammed colony's bytes (sim/sleep.c) */
        const uint8_t *restrict calm = s->calm;
#pragma omp parallel for schedule(static) if (s->n > s->omp_min)
        for (size_t i = 0; i < n; i++)
            if (calm[i] < COL_ASLEEP) x[i] += dt * vx[i], y[i] += dt * vy[i], a[i] += dt * da[i];
        return;
    }
#pragma omp parallel for schedule(static) if (s->n > s->omp_min)
    for (size_t i = 0; i < n; i++) x[i] += dt * vx[i], y[i] += dt * vy[i], a[i] += dt * da[i];
}

static int euler_step(col_sim *s, col_err *e)
{
    (void)e;
    col_euler_advance(s, s->dt);
    size_t m = 0;
    const int *live = col_sleep_live(s, &m);
    if (live) col_sim_wrap_some(s, live, m); /* asleep cells did not move */
    else col_sim_wrap(s);
    s->rates_valid = 0;
    return 0;
}

/* Past its stability bound explicit Euler does not blow up: the stiffest mode saturates into a period-2
 * rattle. With dt = auto the bound moved between estimates (every COL_DT_REFRESH steps or when N doubles):
 * a colony that compresses stiffens, its cells shrink and gain contacts (measured: Fig. 2 at Theta2 = 0.1,
 * chi = 10 a, beta = 2: |lambda_max| = 520 at t = 3.7 against the dense rule's 292, 12-13 contacts per cell,
 * radii 0.72 a). Estimate this state now and take safety x its bound, if that is a real cut; else, and with
 * a fixed dt, dt is too large for this state or the rattle is not a missed stiffness: stop. */
static int euler_on_rattle(col_sim *s, long i, col_err *e)
{
    double lam;
    COL_TRY(e, col_stiffness(s, &lam, e));
    const double bound = col_dt_bound(s, lam);
    if (s->dtctl.automatic) {
        const double dt = col_dt_explicit_auto(bound, s->dtctl.safety);
        if (dt < COL_EULER_CUT * s->dt) {
            s->dtctl.lambda = lam;
            s->dtctl.last_step = s->step;
            s->dtctl.last_n = s->n;
            s->dtctl.cuts++;
            s->dt_bound = bound;
            s->dt = dt;
            memset(s->flips, 0, s->n * sizeof *s->flips);
            return 0;
        }
        return col_rattle_fail(s, i, e,
                               "dt = auto = %.4g is already %.2f of this state's explicit Euler bound %.4g "
                               "(|lambda_max| = %.4g, estimated now): not a stiffness the estimate missed",
                               s->dt, s->dt / bound, bound, lam);
    }
    return col_rattle_fail(s, i, e,
                           "dt = %.4g against this state's explicit Euler stability bound %.4g (|lambda_max| = "
                           "%.4g, estimated now; the run started with %.4g): use dt = auto, or a smaller dt",
                           s->dt, bound, lam, s->dt_bound);
}

static void euler_summary(const col_sim *s, int64_t steps, char *buf, size_t size)
{
    (void)steps;
    if (s->dtctl.cuts) snprintf(buf, size, "; dt = auto cut on rattling %lld time%s, to %.4g", (long long)s->dtctl.cuts, s->dtctl.cuts == 1 ? "" : "s", s->dt);
    else if (size) buf[0] = 0;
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
    .summary = euler_summary,
    .cost = euler_cost,
    .grid_when_dividing = 1,
    .needs_lambda = 0,
    .stiffness_refresh = COL_DT_REFRESH,
    .health_keep = COL_EULER_HEALTH_KEEP,
    .skin = COL_SKIN,
    .dt_auto = 0,
};
