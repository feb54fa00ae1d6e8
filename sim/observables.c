/* Measured quantities of SPEC section 4 (the Methods from "Colony size" on). Computed only when asked. */
#include "analysis.h"

#include "geometry.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

size_t col_count_active(const col_sim *s)
{
    size_t k = 0;
    for (size_t i = 0; i < s->n; i++) k += s->type[i] == COL_ACTIVE;
    return k;
}

double col_radius_R(const col_sim *s)
{
    const col_cells c = col_cells_of_sim(s);
    return col_cells_R(&c);
}

double col_length_L(const col_sim *s)
{
    const col_cells c = col_cells_of_sim(s);
    return col_cells_L(&c);
}

double col_area(const col_sim *s)
{
    double A = 0;
    for (size_t i = 0; i < s->n; i++)
        if (s->type[i] == COL_ACTIVE) A += M_PI * s->a[i] * s->a[i];
    return A;
}

double col_profile_default_width(const col_sim *s) { return s->theta1 < 1e-2 ? 5.0 : 1.0; }

double **col_profile_field(col_profile *p, int f)
{
    switch (f) {
#define CASE(m, ...)                                                                               \
    case COL_PF_##m: return &p->m;
        COL_PROFILE_FIELDS(CASE)
#undef CASE
    default: return NULL;
    }
}

void col_profile_free(col_profile *p)
{
    for (int f = 0; f < COL_NPROFILEFIELDS; f++) free(*col_profile_field(p, f)), *col_profile_field(p, f) = NULL;
    p->nbins = p->cap = 0;
}

typedef struct {
    const col_sim *s;
    col_profile *p;
    const int *bin;
} virial_ctx;

/* sigma^{ab} = -(K / (2 A_bin)) sum_{i in bin} sum_j (a_i + a_j - d_ij) d_ij rhat^a rhat^b, i.e. the
 * pair's r_ij (x) f_ij shared half-half between i and j (Supplement S2.3). */
static void virial_pair(size_t i, size_t j, void *vc)
{
    virial_ctx *c = vc;
    const int b = c->bin[i];
    if (b < 0) return;
    double dx, dy;
    col_sep(c->s, i, j, &dx, &dy);
    const double r = sqrt(dx * dx + dy * dy);
    if (!(r > 0)) return;
    const double dij = c->s->a[i] + c->s->a[j] - r;
    const double nx = dx / r, ny = dy / r, w = r * dij; /* (a_i + a_j - d_ij) = r */
    c->p->sxx[b] += w * nx * nx;
    c->p->sxy[b] += w * nx * ny;
    c->p->syy[b] += w * ny * ny;
}

int col_profile_compute(const col_sim *s, double width, col_profile *p, col_err *e)
{
    if (!(width > 0)) return COL_FAIL(e, "profile bin width must be > 0 (got %g)", width);
    if (!s->rates_valid) return COL_FAIL(e, "profiles need current rates: call col_forces first");
    const int channel = s->geometry == COL_GEOM_CHANNEL;
    double cx = 0, cy = 0;
    const col_cells cells = col_cells_of_sim(s);
    const size_t na = col_cells_centroid(&cells, &cx, &cy); /* annuli about the active centroid */
    if (channel) cx = cy = 0;                                 /* slabs in y */
    p->cx = cx, p->cy = cy, p->width = width;
    int *bin = malloc((s->n ? s->n : 1) * sizeof *bin);
    if (!bin) return COL_FAIL(e, "out of memory for profile bins");
    double rmax = 0;
    for (size_t i = 0; i < s->n; i++) {
        if (s->type[i] != COL_ACTIVE) continue;
        const double r = channel ? s->y[i] : hypot(s->x[i] - cx, s->y[i] - cy);
        if (r > rmax) rmax = r;
    }
    if (!(rmax / width < COL_PROFILE_MAX_BINS)) { /* also a NaN position */
        free(bin);
        return COL_FAIL(e, "profiles: bins of %g a over a colony %g a deep would be %.3g bins, more than %g: give a wider "
                           "[output] profile_width", width, rmax, rmax / width, (double)COL_PROFILE_MAX_BINS);
    }
    for (size_t i = 0; i < s->n; i++) {
        const double r = channel ? s->y[i] : hypot(s->x[i] - cx, s->y[i] - cy);
        bin[i] = s->type[i] != COL_ACTIVE ? -1 : r < 0 ? 0 : (int)(r / width);
    }
    const size_t nb = na ? (size_t)(rmax / width) + 1 : 0;
    if (nb > p->cap) {
        for (int f = 0; f < COL_NPROFILEFIELDS; f++) {
            double **m = col_profile_field(p, f), *q = realloc(*m, nb * sizeof *q);
            if (!q) {
                free(bin);
                return COL_FAIL(e, "out of memory for %zu profile bins", nb);
            }
            *m = q;
        }
        p->cap = nb;
    }
    p->nbins = nb;
    for (size_t b = 0; b < nb; b++) {
        p->lo[b] = b * width, p->hi[b] = (b + 1) * width;
        p->count[b] = p->overlap[b] = p->velocity[b] = p->sxx[b] = p->sxy[b] = p->syy[b] = p->radius[b] = 0;
    }
    for (size_t i = 0; i < s->n; i++) {
        const int b = bin[i];
        if (b < 0) continue;
        double vr = s->vy[i];
        if (!channel) {
            const double dx = s->x[i] - cx, dy = s->y[i] - cy, r = hypot(dx, dy);
            vr = r > 0 ? (s->vx[i] * dx + s->vy[i] * dy) / r : 0;
        }
        p->count[b] += 1;
        p->overlap[b] += s->d[i];
        p->velocity[b] += vr;
        p->radius[b] += s->a[i];
        if (channel && s->y[i] < s->a[i]) { /* wall contact: the cell's half of the pair virial */
            const double dw = s->a[i] - s->y[i];
            p->syy[b] += s->y[i] * dw;
        }
    }
    virial_ctx vc = {s, p, bin};
    col_foreach_contact(s, virial_pair, &vc);
    for (size_t b = 0; b < nb; b++) {
        const double abin = channel ? s->width * width : M_PI * (p->hi[b] * p->hi[b] - p->lo[b] * p->lo[b]);
        const double c = p->count[b];
        if (c > 0) p->overlap[b] /= c, p->velocity[b] /= c, p->radius[b] /= c;
        p->sxx[b] *= -1 / (2 * abin);
        p->sxy[b] *= -1 / (2 * abin);
        p->syy[b] *= -1 / (2 * abin);
        p->pressure[b] = -(p->sxx[b] + p->syy[b]) / 2;
    }
    free(bin);
    return 0;
}
