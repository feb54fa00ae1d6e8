/* Passive medium (SPEC section 3): a disordered, dense, relaxed packing of non-growing particles of radii
 * 1 and 1/sqrt(2), filling an annulus (free) or a slab (channel). Random placement from GSL's MT19937
 * seeded by the scene seed, then overdamped relaxation (dr/dt = F/a, unit stiffness) between soft walls
 * at the region's edges until the largest total overlap is below the tolerance, or, for a packing
 * above jamming whose overlaps cannot vanish, until every particle is in force balance. The walls exist only
 * during preparation: in the run the outer edge is free. */
#include "sim.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>

#define COL_RELAX_DT 0.1 /* stability bound of the relaxation: 2/|lambda| with |lambda| ~ 7.3/0.707 ~ 10, i.e. ~0.19 */

static void wall(double gap, double nx, double ny, double *vx, double *vy, double a, double *dsum)
{
    /* gap < 0: penetration of the wall by |gap|; push along the inward normal (nx, ny) */
    if (gap < 0) {
        *vx += -gap * nx / a;
        *vy += -gap * ny / a;
        *dsum += -gap;
    }
}

/* channel: how far the slab's edges are moved up at x (a modulated slab over a seeded front) */
static double edge_shift(const col_medium_spec *m, double width, double x)
{
    return m->amplitude != 0 ? m->amplitude * cos(2 * M_PI * (double)m->mode * x / width) : 0;
}

int col_medium_build(col_sim *s, const col_medium_spec *m, int *steps_out, double *max_overlap_out, col_err *e)
{
    if (!(m->outer > m->inner) || !(m->inner >= 0))
        return COL_FAIL(e, "medium region is empty (inner %g, outer %g)", m->inner, m->outer);
    const int channel = s->geometry == COL_GEOM_CHANNEL;
    const double area = channel ? s->width * (m->outer - m->inner)
                                : M_PI * (m->outer * m->outer - m->inner * m->inner);
    const double mean_area = M_PI * (m->frac_large * 1.0 + (1 - m->frac_large) * 0.5);
    const long np = lround(m->packing * area / mean_area);
    const long nlarge = lround(m->frac_large * (double)np);

    col_sim tmp;
    COL_TRY(e, col_sim_init(&tmp, 1.0, 1.0, 1.0, s->geometry, s->width, s->seed, e));
    gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
    if (!r) {
        col_sim_free(&tmp);
        return COL_FAIL(e, "gsl_rng_alloc failed");
    }
    gsl_rng_set(r, (unsigned long)(s->seed * 2654435761u + 12345u));
    int rc = col_sim_reserve(&tmp, (size_t)np, e);
    for (long k = 0; k < np && rc == 0; k++) {
        const double a = k < nlarge ? 1.0 : COL_A_DAUGHTER;
        double x, y;
        if (channel) {
            x = gsl_rng_uniform(r) * s->width;
            y = m->inner + gsl_rng_uniform(r) * (m->outer - m->inner) + edge_shift(m, s->width, x);
        } else {
            const double rr = sqrt(m->inner * m->inner + gsl_rng_uniform(r) * (m->outer * m->outer - m->inner * m->inner));
            const double th = 2 * M_PI * gsl_rng_uniform(r);
            x = rr * cos(th), y = rr * sin(th);
        }
        if (col_sim_add(&tmp, x, y, a, COL_PASSIVE, -1, e) < 0) rc = -1;
    }
    gsl_rng_free(r);
    int step = 0;
    double maxd = 0, maxf = 0;
    while (rc == 0) {
        if (col_forces(&tmp, e)) {
            rc = -1;
            break;
        }
        maxd = 0, maxf = 0;
        for (size_t i = 0; i < tmp.n; i++) {
            const double a = tmp.a[i];
            double vx = tmp.vx[i], vy = tmp.vy[i], dsum = tmp.d[i];
            if (channel) {
                /* a modulated edge pushes along +y, not its normal: the slope 2 pi mode amplitude / width is small */
                wall(tmp.y[i] - a - m->inner - edge_shift(m, s->width, tmp.x[i]), 0, 1, &vx, &vy, a, &dsum);
                /* the outer edge stays free, as in the run: no spring-back at t = 0 */
            } else {
                const double rr = hypot(tmp.x[i], tmp.y[i]);
                const double nx = rr > 0 ? tmp.x[i] / rr : 1, ny = rr > 0 ? tmp.y[i] / rr : 0;
                wall(rr - a - m->inner, nx, ny, &vx, &vy, a, &dsum);
                /* outer edge free */
            }
            tmp.vx[i] = vx, tmp.vy[i] = vy;
            if (dsum > maxd) maxd = dsum;
            const double f = a * hypot(vx, vy); /* unbalanced force: v = F / a */
            if (f > maxf) maxf = f;
        }
        if (maxd < m->relax_tol || maxf < m->relax_force || step >= m->relax_max_steps) break;
        if (step % 200 == 0) {
            if (m->interrupt && *m->interrupt) {
                rc = COL_FAIL(e, "interrupted while relaxing the passive medium (step %d of at most %d)", step, m->relax_max_steps);
                break;
            }
            col_report_progress(m->report, &(col_progress){.task = "medium", .particles = tmp.n, .step = step,
                                                           .overlap = maxd, .target = m->relax_tol});
        }
        for (size_t i = 0; i < tmp.n; i++) {
            tmp.x[i] += COL_RELAX_DT * tmp.vx[i];
            tmp.y[i] += COL_RELAX_DT * tmp.vy[i];
        }
        col_sim_wrap(&tmp);
        step++;
    }
    col_report_progress(m->report, &(col_progress){.task = "medium", .final = 1, .particles = tmp.n, .step = step,
                                                   .overlap = maxd, .target = m->relax_tol});
    for (size_t i = 0; i < tmp.n && rc == 0; i++) {
        long j = col_sim_add(s, tmp.x[i], tmp.y[i], tmp.a[i], COL_PASSIVE, -1, e);
        if (j < 0) rc = -1;
        else s->clone[j] = -1; /* passive particles belong to no lineage */
    }
    col_sim_free(&tmp);
    if (rc) return col_err_push(e, __func__, __LINE__);
    *steps_out = step;
    *max_overlap_out = maxd;
    return 0;
}
