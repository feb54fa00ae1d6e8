/* Distances in the run's geometry: the one minimum-image rule every loop of sim/ uses. Internal to sim/. */
#ifndef COL_GEOMETRY_H
#define COL_GEOMETRY_H

#include "colony.h"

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

#endif
