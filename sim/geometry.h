/* Distances in the run's geometry: the one minimum-image rule every loop of sim/ uses. Internal to sim/. */
#ifndef COL_GEOMETRY_H
#define COL_GEOMETRY_H

#include "sim.h"

#include <math.h>

/* Minimum image of an x separation across a periodic width w (hw = w / 2): one wrap, exact for |dx| < 1.5 w,
 * which holds for every pair (positions are wrapped into [0, w) after each step and move far less than w/2
 * within one). Branch-free in the compiled loops. */
static inline double col_min_image(double dx, double w, double hw)
{
    return dx > hw ? dx - w : (dx < -hw ? dx + w : dx);
}

/* Separation vector from cell i to cell j (minimum image in the channel). */
static inline void col_sep(const col_sim *s, size_t i, size_t j, double *dx, double *dy)
{
    double x = s->x[j] - s->x[i];
    if (s->geometry == COL_GEOM_CHANNEL) x = col_min_image(x, s->width, 0.5 * s->width);
    *dx = x;
    *dy = s->y[j] - s->y[i];
}

/* One list or grid entry's share of a cell's sums (Eqs. 1-2), the formula of every force loop (sim/forces.c, and
 * the scalar kernel the vector lanes of sim/pair_kernel.c reproduce): branch-free, so entries out of contact
 * contribute exact zeros; coincident centres (r = 0) have dx = dy = 0: no direction, no push. */
static inline void col_pair_add(double dx, double dy, double sr, int periodic, double w, double hw, double *fx,
                                double *fy, double *dsum)
{
    if (periodic) dx = col_min_image(dx, w, hw);
    const double r = sqrt(dx * dx + dy * dy);
    double dij = sr - r;
    dij = dij > 0 ? dij : 0.0;
    const double qr = dij / (r > 0 ? r : 1.0);
    *dsum += dij;
    *fx += qr * dx;
    *fy += qr * dy;
}

#endif
