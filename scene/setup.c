/* A scene's initial state (cells, the passive medium), the integrator its run takes and the estimates of its
 * initial particles, from the loaded col_scene. */
#include "keys.h"
#include "sim/geometry.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int col_scene_setup(const col_scene *sc, col_sim *s, const col_reporter *report, const volatile int *interrupt,
                    col_err *e)
{
    const double beta = sc->has_medium ? sc->beta : 1.0;
    if (col_sim_init(s, sc->theta1, sc->theta2, beta, sc->geometry, sc->width, sc->seed, e) != 0) {
        col_sim_free(s);
        return col_err_push(e, __func__, __LINE__);
    }
    int init = sc->init_cells;
    if (init == COL_INIT_DEFAULT) init = sc->geometry == COL_GEOM_CHANNEL ? COL_INIT_ROW : COL_INIT_SINGLE;
    const double chi = col_chi(sc->theta1);
    const int rc = init == COL_INIT_ROW     ? col_init_row(s, e)
                   : init == COL_INIT_BLOCK ? col_init_block(s, sc->init_depth * chi, sc->init_amplitude, sc->init_mode, e)
                   : init == COL_INIT_DISC  ? col_init_disc(s, sc->init_founders, e)
                                            : col_init_single(s, e);
    if (rc != 0) {
        col_sim_free(s);
        return col_err_push(e, __func__, __LINE__);
    }
    if (!sc->has_medium) return 0;

    /* The medium starts `gap` beyond the outermost point of the initial colony; over a block, `gap` beyond
     * the seeded front h(x) + 1 a (no block cell reaches higher), following it. */
    const int channel = sc->geometry == COL_GEOM_CHANNEL;
    double extent = 0;
    for (size_t i = 0; i < s->n; i++) {
        const double r = channel ? s->y[i] + s->a[i] : hypot(s->x[i], s->y[i]) + s->a[i];
        if (r > extent) extent = r;
    }
    col_medium_spec m = {
        .inner = extent + sc->medium_gap,
        .packing = sc->medium_packing,
        .frac_large = sc->medium_frac_large,
        .relax_tol = 0.02,
        .relax_force = 1e-4,
        .relax_max_steps = 20000,
    };
    if (init == COL_INIT_BLOCK) {
        m.inner = sc->init_depth * chi + 1 + sc->medium_gap;
        m.amplitude = sc->init_amplitude, m.mode = sc->init_mode;
    }
    m.outer = channel ? m.inner + sc->medium_thickness * chi : sc->medium_radius * chi;
    /* the largest particles have diameter 2: a thinner region cannot hold a single one */
    if (!(m.outer > m.inner + 2)) {
        const int k = channel ? K_THICKNESS : K_RADIUS;
        char where[1100];
        col_sk_locate_key(sc, k, where, sizeof where);
        col_sim_free(s);
        if (channel)
            return COL_FAIL(e,
                            "%s: [medium] thickness: the slab would be thinner than one particle: %g chi = %g a "
                            "(chi = %g a) must exceed 2 a",
                            where, sc->medium_thickness, sc->medium_thickness * chi, chi);
        return COL_FAIL(e,
                        "%s: [medium] radius: the annulus would be thinner than one particle: outer radius "
                        "%g chi = %g a (chi = %g a) must exceed inner radius %g a (colony %g a + gap %g a) + 2 a",
                        where, sc->medium_radius, m.outer, chi, m.inner, extent, sc->medium_gap);
    }
    int steps = 0;
    double maxov = 0;
    const size_t n_active = s->n;
    m.report = report;
    m.interrupt = interrupt;
    if (col_medium_build(s, &m, &steps, &maxov, e) != 0) {
        col_sim_free(s);
        return col_err_push(e, __func__, __LINE__);
    }
    col_report(report, COL_LOG_INFO, "medium: %zu passive particles in %s %.4g..%.4g a, relaxed in %d steps, largest overlap %.3g a",
            s->n - n_active, channel ? "y =" : "r =", m.inner, m.outer, steps, maxov);
    return 0;
}

