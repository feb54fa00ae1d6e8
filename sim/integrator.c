/* The step driver shared by all integrators: divisions first (Methods step (i)), then rates, health,
 * the automatic time step, and the integrator's own update. */
#include "colony.h"

#include <math.h>
#include <string.h>

static const col_integrator *const integrators[] = {&col_integrator_euler, &col_integrator_rkc,
                                                         &col_integrator_rkc1};

const col_integrator *col_integrator_find(const char *name)
{
    for (size_t k = 0; k < sizeof integrators / sizeof *integrators; k++)
        if (strcmp(integrators[k]->name, name) == 0) return integrators[k];
    return NULL;
}

void col_integrator_prepare(col_sim *s, const col_integrator *in)
{
    s->nl.skin = in->skin;
    s->nl.valid = 0;
}

/* Re-estimate the stiffest mode this often (steps), when the cell count doubled, or at every change of a
 * small colony (< 64 cells, where one division changes the contact network). A power iteration costs
 * COL_POWER_ITERS force evaluations: about 4 % of the steps between refreshes. */
#define COL_DT_REFRESH 1500
/* dt never exceeds this (t*): radii grow at rate <= 1, so a division threshold is overshot by <= dt. */
#define COL_DT_CAP 0.01

static int update_dt(col_sim *s, const col_integrator *in, col_err *e)
{
    col_dtctl *c = &s->dtctl;
    const int64_t every = in->needs_lambda ? COL_RKC_REFRESH : COL_DT_REFRESH;
    const int due = c->last_step < 0 || s->step - c->last_step >= every || s->n >= 2 * c->last_n ||
                    2 * s->n <= c->last_n || (s->n < 64 && s->n != c->last_n);
    /* a fixed dt needs no refresh: the run checked it against the bound at its start */
    if (!due || !(c->automatic || in->needs_lambda)) return 0;
    double lam;
    COL_TRY(e, col_stiffness(s, &lam, e));
    c->lambda = lam;
    c->last_step = s->step;
    c->last_n = s->n;
    const double nominal = col_dt_bound_nominal(s);
    const double state = lam > 0 ? 2.0 / lam : INFINITY;
    s->dt_bound = nominal < state ? nominal : state;
    if (c->automatic && in->needs_lambda) {
        s->dt = in->dt_auto; /* dt by accuracy; the stages follow lambda */
    } else if (c->automatic) {
        s->dt = c->safety * s->dt_bound;
        if (s->dt > COL_DT_CAP) s->dt = COL_DT_CAP;
    }
    return 0;
}

int col_step(col_sim *s, const col_integrator *in, col_err *e)
{
    const long divided = s->mechanics_only ? 0 : col_divide(s, e);
    if (divided < 0) return col_err_push(e, __func__, __LINE__);
    s->nl.streak = divided ? s->nl.streak + 1 : 0;
    s->nl.grid_when_dividing = in->evals_per_step == 1;
    s->integrator_needs_lambda = in->needs_lambda;
    s->health_pending = 1; /* the force kernel tests the step's first rates on the fly */
    COL_TRY(e, col_forces(s, e));
    s->health_pending = 0;
    COL_TRY(e, col_check_health(s, e));
    COL_TRY(e, update_dt(s, in, e));
    COL_TRY(e, in->step(s, e));
    s->t += s->dt;
    s->step++;
    return 0;
}
