/* A view of cells shared by a live simulation and a stored frame, and the measures every caller needs from
 * both: the Methods' colony size and the centroid of the active cells. */
#include "analysis.h"

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <math.h>

col_cells col_cells_of_sim(const col_sim *s)
{
    const int rates = s->rates_valid;
    return (col_cells){
        .n = s->n, .stride = 1, .x = s->x, .y = s->y, .radius = s->a, .type = s->type,
        .vx = rates ? s->vx : NULL, .vy = rates ? s->vy : NULL, .overlap = rates ? s->d : NULL,
        .generation = s->gen, .id = s->id, .clone = s->clone, .t = s->t,
        .theta1 = s->theta1, .theta2 = s->theta2, .width = s->width, .beta = s->beta,
        .channel = s->geometry == COL_GEOM_CHANNEL,
    };
}

col_cells col_cells_of_frame(const col_frame *fr)
{
    return (col_cells){
        .n = fr->n, .stride = 2, .x = fr->position, .y = fr->position ? fr->position + 1 : NULL, .radius = fr->radius,
        .type = fr->type, .vx = fr->velocity, .vy = fr->velocity ? fr->velocity + 1 : NULL,
        .overlap = fr->overlap, .generation = fr->generation, .id = fr->id, .clone = fr->clone, .t = fr->t,
        .theta1 = fr->theta1, .theta2 = fr->theta2, .width = fr->width, .beta = fr->beta, .channel = fr->channel,
    };
}

double col_cells_R(const col_cells *c)
{
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (size_t i = 0; i < c->n; i++) {
        if (c->type[i] != COL_ACTIVE) continue;
        const double x = c->x[i * c->stride], y = c->y[i * c->stride];
        x0 = fmin(x0, x), x1 = fmax(x1, x), y0 = fmin(y0, y), y1 = fmax(y1, y);
    }
    if (x1 < x0) return 0;
    /* Methods: R = (1/2) (max(a, |x_i - x_j|) + max(a, |y_i - y_j|)) / 2 over all pairs */
    return 0.5 * (fmax(1.0, x1 - x0) + fmax(1.0, y1 - y0)) / 2;
}

double col_cells_L(const col_cells *c)
{
    double L = 1.0; /* Methods: L = max(y_i, a) */
    for (size_t i = 0; i < c->n; i++)
        if (c->type[i] == COL_ACTIVE && c->y[i * c->stride] > L) L = c->y[i * c->stride];
    return L;
}

double col_cells_size(const col_cells *c) { return c->channel ? col_cells_L(c) : col_cells_R(c); }

size_t col_cells_centroid(const col_cells *c, double *cx, double *cy)
{
    double sx = 0, sy = 0;
    size_t na = 0;
    for (size_t i = 0; i < c->n; i++)
        if (c->type[i] == COL_ACTIVE) sx += c->x[i * c->stride], sy += c->y[i * c->stride], na++;
    if (na) sx /= na, sy /= na;
    *cx = sx, *cy = sy;
    return na;
}

#define OFF1(m, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) [COL_CF_##m] = offsetof(col_frame, ds),
#define OFF2(m, m2, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) [COL_CF_##m] = offsetof(col_frame, ds),
const size_t col_frame_offset[COL_NCELLFIELDS] = {COL_CELL_FIELDS(OFF1, OFF2)};
#undef OFF1
#undef OFF2

void col_frame_free(col_frame *fr)
{
    for (int f = 0; f < COL_NCELLFIELDS; f++) free(col_frame_field(fr, f));
    free(fr->scene);
    memset(fr, 0, sizeof *fr);
}
