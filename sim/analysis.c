/* The measurements of `colony analyze` (SPEC sections 4-5): the front and its speed, growth, profiles against
 * the continuum solution, rings, fingers, clones. Everything in the theory's units (chi, u0, d_c, p_c) where the
 * theory has one; no printing, no files. */
#include "analysis.h"
#include "colony_theory.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Point every *p[k] (a NULL-terminated list) at its own n doubles of one malloc'ed block, which *p[0] owns. */
static int alloc_columns(size_t n, double **p[], col_err *e)
{
    size_t k = 0;
    while (p[k]) k++;
    double *q = malloc((k * n + 1) * sizeof *q);
    if (!q) return COL_FAIL(e, "out of memory for %zu x %zu values", k, n);
    for (size_t j = 0; j < k; j++) *p[j] = q + j * n;
    return 0;
}

double col_local_slope(const double *t, const double *y, size_t n, size_t k, double w)
{
    double s0 = 0, st = 0, sy = 0, stt = 0, sty = 0;
    for (size_t j = 0; j < n; j++) {
        if (fabs(t[j] - t[k]) > w) continue;
        s0++, st += t[j], sy += y[j], stt += t[j] * t[j], sty += t[j] * y[j];
    }
    const double den = s0 * stt - st * st;
    return s0 >= 3 && den > 0 ? (s0 * sty - st * sy) / den : NAN;
}

double col_spectral_peak(const double *y, size_t n, double h, double lmin, double lmax)
{
    double mean = 0;
    for (size_t i = 0; i < n; i++) mean += y[i];
    mean /= n;
    double best = -1, lbest = NAN;
    const int nf = 4000;
    for (int q = 0; q <= nf; q++) {
        const double lam = lmin * pow(lmax / lmin, (double)q / nf), k = 2 * M_PI / lam;
        double re = 0, im = 0;
        for (size_t i = 0; i < n; i++) {
            const double w = 0.5 - 0.5 * cos(2 * M_PI * (i + 0.5) / n), v = (y[i] - mean) * w;
            re += v * cos(k * h * i), im += v * sin(k * h * i);
        }
        if (re * re + im * im > best) best = re * re + im * im, lbest = lam;
    }
    return lbest;
}

/* ---------- front and growth ---------- */

int col_front_analyze(const double *t, const double *size, size_t n, double window, const col_run_model *m,
                      col_front *f, col_err *e)
{
    memset(f, 0, sizeof *f);
    double **cols[] = {&f->size, &f->speed, &f->speed_theory, NULL};
    COL_TRY(e, alloc_columns(n, cols, e));
    f->n = n;
    const double chi = col_chi(m->theta1), u0 = col_u0(m->theta1);
    double smax = 0;
    for (size_t k = 0; k < n; k++) smax = fmax(smax, size[k] / chi);
    f->late_from_size = 2 * smax / 3;
    /* late speed: one fit over the last third of the size range, theory averaged over the same samples */
    double s0 = 0, st = 0, sy = 0, stt = 0, sty = 0, th = 0;
    for (size_t k = 0; k < n; k++) {
        const double s = size[k] / chi, v = col_local_slope(t, size, n, k, window) / u0;
        const double vt = m->medium ? (m->channel ? col_th_channel_speed_medium(s, m->beta, m->Lambda) : NAN)
                          : m->channel ? col_th_channel_speed(s) : col_th_front_speed(s);
        f->size[k] = s, f->speed[k] = v, f->speed_theory[k] = vt;
        if (s >= 2 * smax / 3) s0++, st += t[k], sy += size[k], stt += t[k] * t[k], sty += t[k] * size[k], th += vt;
    }
    f->late_speed = s0 >= 3 ? (s0 * sty - st * sy) / (s0 * stt - st * st) / u0 : NAN;
    f->late_speed_theory = s0 ? th / s0 : NAN;
    return 0;
}

void col_front_free(col_front *f) { free(f->size), memset(f, 0, sizeof *f); }

int col_growth_analyze(const double *t, const double *area, const double *size, size_t n, double window,
                       const col_run_model *m, col_growth *g, col_err *e)
{
    memset(g, 0, sizeof *g);
    double **cols[] = {&g->dAdt, &g->g, &g->g_theory, NULL};
    COL_TRY(e, alloc_columns(n, cols, e));
    g->n = n;
    const double chi = col_chi(m->theta1);
    double gsum = 0, gth = 0;
    size_t gn = 0;
    for (size_t k = 0; k < n; k++) {
        const double dA = col_local_slope(t, area, n, k, window);
        const double gk = m->channel ? dA / (m->width * chi) : NAN;
        const double gt = m->channel ? col_th_g_flat(size[k] / chi, m->beta, m->Lambda, m->medium) : NAN;
        g->dAdt[k] = dA, g->g[k] = gk, g->g_theory[k] = gt;
        if (m->channel && isfinite(gk) && k >= 2 * n / 3) gsum += gk, gth += gt, gn++;
    }
    g->g_late = gn ? gsum / gn : NAN;
    g->g_late_theory = gn ? gth / gn : NAN;
    return 0;
}

void col_growth_free(col_growth *g) { free(g->dAdt), memset(g, 0, sizeof *g); }

/* ---------- profiles ---------- */

int col_profiles_analyze(const col_cells *c, const col_profile_bins *b, col_profiles *p, col_err *e)
{
    memset(p, 0, sizeof *p);
    double **cols[] = {&p->r, &p->d, &p->u, &p->p, &p->sxx, &p->sxy, &p->syy, &p->d_theory, &p->u_theory, NULL};
    COL_TRY(e, alloc_columns(b->n, cols, e));
    p->n = b->n;
    const double chi = col_chi(c->theta1), u0 = col_u0(c->theta1);
    const double size = p->size = col_cells_size(c) / chi;
    const double pc = 1 / (2 * M_PI * c->theta2); /* p_c = K rho d_c / (2 pi a rho0), Eq. (7), K = a = 1 */
    double ed = 0, eu = 0;
    int ne = 0;
    for (size_t k = 0; k < b->n; k++) {
        const double r = 0.5 * (b->lo[k] + b->hi[k]) / chi;
        double pt, ut;
        if (c->channel) col_th_profile_channel(r, size, &pt, &ut);
        else col_th_profile_free(r, size, &pt, &ut);
        const double d = b->overlap ? b->overlap[k] * c->theta2 : NAN, u = b->velocity ? b->velocity[k] / u0 : NAN;
        p->r[k] = r, p->d[k] = d, p->u[k] = u, p->d_theory[k] = pt, p->u_theory[k] = ut;
        p->p[k] = b->pressure ? b->pressure[k] / pc : NAN;
        p->sxx[k] = b->sxx ? b->sxx[k] / pc : NAN;
        p->sxy[k] = b->sxy ? b->sxy[k] / pc : NAN;
        p->syy[k] = b->syy ? b->syy[k] / pc : NAN;
        if (b->count[k] >= 5 && r <= size) ed += (d - pt) * (d - pt), eu += (u - ut) * (u - ut), ne++;
    }
    p->bins = ne;
    p->rms_d = ne ? sqrt(ed / ne) : NAN;
    p->rms_u = ne ? sqrt(eu / ne) : NAN;
    return 0;
}

void col_profiles_free(col_profiles *p) { free(p->r), memset(p, 0, sizeof *p); }

/* ---------- rings ---------- */

/* largest distance of an active centre from (cx, cy) */
static double active_extent(const col_cells *c, double cx, double cy)
{
    double R = 0;
    for (size_t i = 0; i < c->n; i++)
        if (c->type[i] == COL_ACTIVE) R = fmax(R, hypot(c->x[i * c->stride] - cx, c->y[i * c->stride] - cy));
    return R;
}

/* Can n cells fill `count` bins of about a cell's size? A colony's front columns and annuli are fewer than its
 * cells (a channel's row alone holds width cells); a stored frame that says otherwise (a hostile width, or
 * far-flung positions) would ask for memory out of proportion to what it holds. NaN does not fit. */
static int bins_fit(double count, size_t n)
{
    return count <= 4.0 * (double)n + 64;
}

/* sum and cnt[b] (nb annuli of width h from r0): the active cells' radii and their number, by centre distance */
static void annulus_sums(const col_cells *c, double cx, double cy, double r0, double h, size_t nb, double *sum,
                         double *cnt)
{
    for (size_t i = 0; i < c->n; i++) {
        if (c->type[i] != COL_ACTIVE) continue;
        const double ri = hypot(c->x[i * c->stride] - cx, c->y[i * c->stride] - cy);
        if (ri < r0 || ri >= r0 + nb * h) continue;
        const size_t b = (size_t)((ri - r0) / h);
        sum[b] += c->radius[i], cnt[b]++;
    }
}

int col_size_profile_analyze(const col_cells *c, double h, col_size_profile *p, col_err *e)
{
    *p = (col_size_profile){.h = h};
    if (!(h > 0)) return COL_FAIL(e, "size profile: annulus width %g: expected > 0", h);
    col_cells_centroid(c, &p->cx, &p->cy);
    p->R = active_extent(c, p->cx, p->cy);
    const double nbf = ceil((p->R + 1e-9) / h);
    if (!bins_fit(nbf, c->n))
        return COL_FAIL(e, "size profile: %.3g annuli for %zu cells (R = %g a): the frame's positions are not a colony's",
                        nbf, c->n, p->R);
    const size_t nb = (size_t)nbf > 0 ? (size_t)nbf : 1;
    p->r = calloc(nb, sizeof *p->r), p->mean = calloc(nb, sizeof *p->mean), p->count = calloc(nb, sizeof *p->count);
    if (!p->r || !p->mean || !p->count) {
        col_size_profile_free(p);
        return COL_FAIL(e, "out of memory for %zu annuli", nb);
    }
    p->n = nb;
    annulus_sums(c, p->cx, p->cy, 0, h, nb, p->mean, p->count);
    for (size_t b = 0; b < nb; b++) {
        p->r[b] = (b + 0.5) * h;
        p->mean[b] = p->count[b] > 0 ? p->mean[b] / p->count[b] : NAN;
    }
    return 0;
}

void col_size_profile_free(col_size_profile *p)
{
    free(p->r), free(p->mean), free(p->count);
    p->r = p->mean = p->count = NULL, p->n = 0;
}

int col_rings_spacing(const col_cells *c, col_rings *r, col_err *e)
{
    *r = (col_rings){.spacing = NAN, .t_c = NAN};
    col_cells_centroid(c, &r->cx, &r->cy);
    const double cx = r->cx, cy = r->cy, R = r->R = active_extent(c, cx, cy);
    const double h = 0.5, r0 = 0.3 * R, r1 = R - 1;
    if (!bins_fit((r1 - r0) / h, c->n))
        return COL_FAIL(e, "rings: %.3g annuli for %zu cells (R = %g a): the frame's positions are not a colony's",
                        (r1 - r0) / h, c->n, R);
    const size_t nb = r1 > r0 + 8 * h ? (size_t)((r1 - r0) / h) : 0;
    if (nb == 0) return COL_FAIL_INPUT(e, "colony too small (R = %.3g a)", R);
    double *sum = calloc(nb + 1, sizeof *sum), *cnt = calloc(nb + 1, sizeof *cnt);
    if (!sum || !cnt) {
        free(sum), free(cnt);
        return COL_FAIL(e, "out of memory for %zu annuli", nb);
    }
    annulus_sums(c, cx, cy, r0, h, nb, sum, cnt);
    size_t m = 0;
    for (size_t b = 0; b < nb; b++)
        if (cnt[b] > 0) sum[m++] = sum[b] / cnt[b]; /* empty annuli are rare and only near r0 of tiny colonies */
    r->spacing = col_spectral_peak(sum, m, h, 2.0, 0.5 * (r1 - r0));
    free(sum), free(cnt);
    return 0;
}

typedef struct id_row {
    double id;
    size_t row;
} id_row;

static int cmp_id_row(const void *a, const void *b)
{
    const id_row *x = a, *y = b;
    return x->id != y->id ? (x->id > y->id) - (x->id < y->id) : (x->row > y->row) - (x->row < y->row);
}

/* The last birth row of the daughter with this id, or -1 (ix sorted by id, then row). */
static long birth_row(const id_row *ix, size_t n, double id)
{
    size_t lo = 0, hi = n; /* the first entry past id */
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (ix[mid].id <= id) lo = mid + 1;
        else hi = mid;
    }
    return lo > 0 && ix[lo - 1].id == id ? (long)ix[lo - 1].row : -1;
}

int col_rings_cycle_time(const col_division_log *d, const double *series_t, const double *series_R, size_t ns,
                         double chi, col_rings *r, col_err *e)
{
    if (ns == 0) return COL_FAIL(e, "rings: the run has no time series (/series) to place the front");
    /* the birth rows sorted by id (a stored file's ids need not be dense, nor sane) */
    id_row *ix = malloc((d->n ? d->n : 1) * sizeof *ix);
    if (!ix) return COL_FAIL(e, "out of memory for %zu division rows", d->n);
    for (size_t k = 0; k < d->n; k++) {
        if (!(d->id[k] >= 0 && d->id[k] == floor(d->id[k]) && d->id[k] < 9.007199254740992e15)) {
            free(ix);
            return COL_FAIL(e, "rings: /divisions/id[%zu] = %g: expected an integer id >= 0", k, d->id[k]);
        }
        ix[k] = (id_row){d->id[k], k};
    }
    qsort(ix, d->n, sizeof *ix, cmp_id_row);
    double tsum = 0;
    size_t tn = 0, j = 0;
    for (size_t k = 0; k < d->n; k += 2) { /* two rows per division: the first daughter's */
        const long br = birth_row(ix, d->n, d->parent[k]);
        if (br < 0) continue;
        const size_t b = (size_t)br; /* the mother's own birth row */
        const double tb = d->time[b], rb = hypot(d->pos[2 * b] - r->cx, d->pos[2 * b + 1] - r->cy);
        while (j + 1 < ns && series_t[j + 1] <= tb) j++;
        if (rb >= series_R[j] - 1 && series_R[j] > 2 * chi) tsum += d->time[k] - tb, tn++; /* front cells, once R > 2 chi */
    }
    free(ix);
    r->t_c = tn ? tsum / tn : NAN;
    r->cycles = tn;
    return 0;
}

/* ---------- fingers ---------- */

void col_fingers_free(col_fingers *f)
{
    free(f->height), free(f->wavelength); /* wavelength's block holds amplitude and phase */
    memset(f, 0, sizeof *f);
}

/* the modes of f->height (ncols, span set) */
static int front_modes(col_fingers *f, col_err *e)
{
    const size_t nb = f->ncols;
    double *h = f->height, mean = 0;
    for (size_t b = 0; b < nb; b++) mean += h[b];
    mean /= nb;
    double rough = 0;
    for (size_t b = 0; b < nb; b++) rough += (h[b] - mean) * (h[b] - mean);
    f->mean = mean, f->roughness = sqrt(rough / nb);
    /* Fourier modes of the periodic front; a finger pattern is a mode with a wavelength of at least 4 a
     * (shorter ones are the cells themselves) standing clear of the rest: above 3 times the median
     * amplitude (for white noise the largest of N modes exceeds the median by about sqrt(ln N / ln 2),
     * 2.4 for N = 100; 3 leaves a margin). Otherwise the front has no selected mode: fingers = 0. */
    const size_t nm = f->nmodes = nb / 2;
    double *sorted, **cols[] = {&f->wavelength, &f->amplitude, &f->phase, &sorted, NULL}; /* sorted: scratch in the same block */
    COL_TRY(e, alloc_columns(nm + 1, cols, e));
    for (size_t m = 1; m <= nm; m++) {
        double re = 0, im = 0;
        for (size_t b = 0; b < nb; b++) re += (h[b] - mean) * cos(2 * M_PI * m * b / nb), im += (h[b] - mean) * sin(2 * M_PI * m * b / nb);
        f->amplitude[m - 1] = sorted[m - 1] = 2 * hypot(re, im) / nb;
        /* sums over the columns' left edges b: at their centres b + 1/2 the phase is pi m / nb later */
        f->phase[m - 1] = remainder(atan2(im, re) + M_PI * (double)m / (double)nb, 2 * M_PI);
        f->wavelength[m - 1] = f->span / m;
    }
    for (size_t i = 1; i < nm; i++) /* insertion sort: nm is small */
        for (size_t j = i; j > 0 && sorted[j - 1] > sorted[j]; j--) {
            const double tmpv = sorted[j];
            sorted[j] = sorted[j - 1], sorted[j - 1] = tmpv;
        }
    f->median = nm ? sorted[nm / 2] : 0;
    int best = 0;
    double abest = 0;
    for (size_t m = 1; m <= nm; m++)
        if (f->span / m >= 4 && f->amplitude[m - 1] > abest) abest = f->amplitude[m - 1], best = (int)m;
    if (!(abest > 3 * f->median)) best = 0;
    f->mode = best;
    f->mode_wavelength = best ? f->span / best : NAN;
    f->mode_amplitude = best ? abest : NAN;
    return 0;
}

int col_fingers_modes(const double *height, size_t ncols, double span, col_fingers *f, col_err *e)
{
    memset(f, 0, sizeof *f);
    if (ncols == 0) return COL_FAIL(e, "a front needs at least one column");
    f->span = span, f->ncols = ncols;
    if (!(f->height = malloc(ncols * sizeof *f->height))) return COL_FAIL(e, "out of memory for %zu front columns", ncols);
    memcpy(f->height, height, ncols * sizeof *f->height);
    if (front_modes(f, e)) {
        col_fingers_free(f);
        return col_err_push(e, __func__, __LINE__);
    }
    return 0;
}

/* The front column (channel: of x; free: of the angle about (cx, cy)) of particle i among nb, and its height
 * there (y, or the distance from (cx, cy)) into *v. */
static size_t front_column(const col_cells *c, size_t i, double cx, double cy, size_t nb, double *v)
{
    const double x = c->x[i * c->stride], y = c->y[i * c->stride];
    double u;
    if (c->channel) u = x / c->width, *v = y;
    else u = (atan2(y - cy, x - cx) + M_PI) / (2 * M_PI), *v = hypot(x - cx, y - cy);
    if (!(u > 0)) return 0; /* also a NaN: the cast below would be undefined */
    const size_t b = (size_t)(u * nb);
    return b >= nb ? nb - 1 : b;
}

/* The front's length (channel: its width; free: the circumference at the active extent R) and its columns of about
 * 1 a (at least 8), or -1 with e when that many columns cannot be a colony's (a hostile width or positions) */
static int front_span(const col_cells *c, double R, const char *what, double *span, size_t *ncols, col_err *e)
{
    *span = c->channel ? c->width : 2 * M_PI * R;
    if ((c->channel && !(*span > 0)) || !bins_fit(*span, c->n))
        return COL_FAIL(e, "%s: a front %g a long would take %.3g columns for %zu cells: the frame's width or "
                           "positions are not a colony's", what, *span, *span, c->n);
    *ncols = *span >= 8 ? (size_t)*span : 8;
    return 0;
}

int col_fingers_analyze(const col_cells *c, col_fingers *f, col_err *e)
{
    memset(f, 0, sizeof *f);
    double cx, cy;
    if (col_cells_centroid(c, &cx, &cy) == 0) return COL_FAIL(e, "no active cells: no front");
    const double R = active_extent(c, cx, cy);
    /* the front: per column (channel) or arc (free) of about 1 a, the outermost active centre */
    COL_TRY(e, front_span(c, R, "fingers", &f->span, &f->ncols, e));
    const size_t nb = f->ncols;
    double *h = f->height = malloc(nb * sizeof *h);
    if (!h) return COL_FAIL(e, "out of memory for %zu front columns", nb);
    for (size_t b = 0; b < nb; b++) h[b] = NAN;
    for (size_t i = 0; i < c->n; i++) {
        if (c->type[i] != COL_ACTIVE) continue;
        double v;
        const size_t b = front_column(c, i, cx, cy, nb, &v);
        if (!(h[b] >= v)) h[b] = v;
    }
    /* empty columns (narrow gaps between fingers) take the lowest height seen: they are troughs */
    double hmin = INFINITY;
    for (size_t b = 0; b < nb; b++)
        if (!isnan(h[b])) hmin = fmin(hmin, h[b]);
    for (size_t b = 0; b < nb; b++) h[b] = isnan(h[b]) ? hmin : h[b];
    for (size_t i = 0; i < c->n; i++) {
        if (c->type[i] != COL_PASSIVE) continue;
        double v;
        const size_t b = front_column(c, i, cx, cy, nb, &v);
        f->passive++;
        if (v < h[b] - 1) f->infiltrated++;
    }
    if (front_modes(f, e)) {
        col_fingers_free(f);
        return col_err_push(e, __func__, __LINE__);
    }
    return 0;
}

/* ---------- clones (lineages at the front) ---------- */

void col_clones_free(col_clones *k)
{
    free(k->boundary);
    memset(k, 0, sizeof *k);
}

static int cmp_i64(const void *pa, const void *pb)
{
    const int64_t a = *(const int64_t *)pa, b = *(const int64_t *)pb;
    return (a > b) - (a < b);
}

/* distinct values of v[0..n) (sorted in place) */
static size_t distinct_i64(int64_t *v, size_t n)
{
    qsort(v, n, sizeof *v, cmp_i64);
    size_t d = 0;
    for (size_t i = 0; i < n; i++) d += i == 0 || v[i] != v[i - 1];
    return d;
}

int col_clones_analyze(const col_cells *c, col_clones *k, col_err *e)
{
    memset(k, 0, sizeof *k);
    if (!c->clone) return COL_FAIL(e, "clones: the frame has no clone labels");
    double cx, cy;
    const size_t na = col_cells_centroid(c, &cx, &cy);
    if (na == 0) return COL_FAIL(e, "no active cells: no front");
    /* the front as in col_fingers_analyze: per column (channel) or arc (free) of about 1 a, the outermost active
     * cell; here its clone */
    const double R = active_extent(c, cx, cy);
    COL_TRY(e, front_span(c, R, "clones", &k->span, &k->ncols, e));
    const double span = k->span;
    const size_t nb = k->ncols;
    double *h = malloc(nb * sizeof *h);
    int64_t *lab = malloc((nb + na) * sizeof *lab), *all = lab + nb;
    if (!h || !lab) {
        free(h), free(lab);
        return COL_FAIL(e, "out of memory for %zu front columns and %zu cells", nb, na);
    }
    for (size_t b = 0; b < nb; b++) h[b] = NAN;
    size_t m = 0;
    for (size_t i = 0; i < c->n; i++) {
        if (c->type[i] != COL_ACTIVE) continue;
        double v;
        const size_t b = front_column(c, i, cx, cy, nb, &v);
        if (!(h[b] >= v)) h[b] = v, lab[b] = c->clone[i];
        all[m++] = c->clone[i];
    }
    k->clones = distinct_i64(all, m);
    /* the labels of the occupied columns in order around the front (periodic); a boundary between two
     * neighbours of different clones, placed at the middle of the gap between their columns */
    size_t nf = 0;
    for (size_t b = 0; b < nb; b++)
        if (!isnan(h[b])) h[nf] = (double)b, lab[nf++] = lab[b]; /* h now holds the occupied columns' indices */
    k->front_columns = nf;
    double *pos = malloc((nf + 1) * sizeof *pos);
    if (!pos) {
        free(h), free(lab);
        return COL_FAIL(e, "out of memory for %zu boundaries", nf);
    }
    size_t nbd = 0;
    for (size_t q = 0; q < nf && nf > 1; q++) {
        const size_t r = (q + 1) % nf;
        if (lab[q] == lab[r]) continue;
        double mid = 0.5 * (h[q] + h[r] + (r == 0 ? (double)nb : 0)) + 0.5; /* column centres are b + 1/2 */
        if (mid >= (double)nb) mid -= (double)nb;
        pos[nbd++] = mid * span / (double)nb;
    }
    k->boundaries = nbd, k->boundary = pos;
    k->sectors = nbd ? nbd : 1;
    memcpy(all, lab, nf * sizeof *lab); /* all[] is free again, and at least nf long: nf <= na */
    k->front_clones = distinct_i64(all, nf);
    free(h), free(lab);
    return 0;
}
