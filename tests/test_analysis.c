/* The analysis library (include/colony_analysis.h) called directly: the cell view of a live simulation and of
 * the same state read back as a frame give the same colony size; fronts, growth, profiles and division logs
 * built from exact numbers give exact results; sinusoidal fronts give their own modes, wavelengths and
 * amplitudes; periodograms find a known wavelength within their resolution.
 * Tolerances: "exact" where every input and intermediate value is a short binary fraction (sums and products
 * then round to themselves); otherwise a first-order round-off bound derived beside each check.
 * Prints one line per check and "N passed, M failed". */
#include "api/run.h"
#include "sim/analysis.h"
#include "colony_theory.h"
#include "check.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define EPS DBL_EPSILON

/* ---------- the view: a col_sim and its stored frames ---------- */

typedef struct {
    size_t n;
    double R[64], L[64], size[64], cx[64], cy[64], R_sim[64], L_sim[64];
} sizes;

/* on_frame: the colony size of the live state, through the view and through col_radius_R / col_length_L */
static int record(const col_sim *s, void *ctx, col_err *e)
{
    (void)e;
    sizes *z = ctx;
    if (z->n >= 64) return 0;
    const col_cells c = col_cells_of_sim(s);
    const size_t k = z->n++;
    z->R[k] = col_cells_R(&c), z->L[k] = col_cells_L(&c), z->size[k] = col_cells_size(&c);
    z->R_sim[k] = col_radius_R(s), z->L_sim[k] = col_length_L(s);
    col_cells_centroid(&c, &z->cx[k], &z->cy[k]);
    return 0;
}

/* the Methods' definitions over all pairs of active cells, written out: R = (1/2)(max(a, max |x_i - x_j|) +
 * max(a, max |y_i - y_j|))/2, L = max(a, max y_i) */
static void methods_size(const col_frame *fr, double *R, double *L)
{
    double dx = 0, dy = 0, ymax = -INFINITY;
    size_t na = 0;
    for (size_t i = 0; i < fr->n; i++) {
        if (fr->type[i] != COL_ACTIVE) continue;
        na++, ymax = fmax(ymax, fr->position[2 * i + 1]);
        for (size_t j = 0; j < fr->n; j++)
            if (fr->type[j] == COL_ACTIVE)
                dx = fmax(dx, fabs(fr->position[2 * i] - fr->position[2 * j])), dy = fmax(dy, fabs(fr->position[2 * i + 1] - fr->position[2 * j + 1]));
    }
    *R = na ? 0.5 * (fmax(1.0, dx) + fmax(1.0, dy)) / 2 : 0;
    *L = fmax(1.0, ymax);
}

static void test_sim_and_frame(const char *name, const char *text, const char *dir)
{
    col_err e = {0};
    col_scene sc;
    if (col_scene_load_text(&sc, name, text, NULL, NULL, 0, &e)) {
        CHECK(0, "%s: scene: %s", name, e.msg);
        return;
    }
    char path[512];
    snprintf(path, sizeof path, "%s/%s.h5", dir, name);
    sizes z = {0};
    col_run_opts o = {.out_path = path, .on_frame = record, .on_frame_ctx = &z}; /* no reporter: silent */
    col_run_result res;
    if (col_run(&sc, &o, &res, &e)) {
        CHECK(0, "%s: run: %s", name, e.msg);
        col_scene_free(&sc);
        return;
    }
    col_scene_free(&sc);
    size_t same = 0, same_methods = 0, same_sim = 0, nfr = 0, passive = 0;
    for (size_t k = 0; k < z.n; k++) {
        col_frame fr;
        if (col_h5_read_frame(path, (long)k, &fr, &e)) break;
        nfr = fr.nframes;
        const col_cells c = col_cells_of_frame(&fr);
        double cx, cy, R, L;
        col_cells_centroid(&c, &cx, &cy);
        methods_size(&fr, &R, &L);
        for (size_t i = 0; i < fr.n; i++) passive += fr.type[i] != COL_ACTIVE;
        /* positions are stored as float64: the frame holds the live state's numbers, so every result is equal */
        same += col_cells_R(&c) == z.R[k] && col_cells_L(&c) == z.L[k] && col_cells_size(&c) == z.size[k] && cx == z.cx[k] &&
                cy == z.cy[k];
        same_methods += R == z.R[k] && L == z.L[k] && z.size[k] == (fr.channel ? L : R);
        same_sim += z.R_sim[k] == z.R[k] && z.L_sim[k] == z.L[k];
        col_frame_free(&fr);
    }
    CHECK(z.n >= 3 && nfr == z.n, "%s: %zu frames written, %zu states seen by on_frame", name, nfr, z.n);
    CHECK(same == z.n, "%s: R, L, size and centroid of the col_sim view == of the frame view, %zu of %zu frames", name, same, z.n);
    CHECK(same_methods == z.n, "%s: view size == the Methods' all-pairs definition over active cells, %zu of %zu frames", name,
          same_methods, z.n);
    CHECK(same_sim == z.n, "%s: col_radius_R and col_length_L == the view's, %zu of %zu frames (%zu passive cell rows seen)", name,
          same_sim, z.n, passive);
    unlink(path);
}

/* ---------- fingers ---------- */

/* First-order bound on the round-off of one mode's amplitude 2 |sum_b (h_b - mean) e^(-i 2 pi m b / nb)| / nb:
 * the phase 2 pi m b / nb (at most 2 pi nm) carries 4 roundings, cos/sin one ulp, the product one: each term is
 * off by |h_b - mean| (8 pi nm + 2) eps; h_b - mean by eps |h_b| plus the mean's summation error nb eps max|h|;
 * a sum of nb terms adds nb eps sum|terms|; re and im combine into at most sqrt 2 times the worst of them. */
static double mode_tol(size_t nb, const double *h)
{
    const size_t nm = nb / 2;
    double dmax = 0, hmax = 0, mean = 0;
    for (size_t b = 0; b < nb; b++) mean += h[b] / nb, hmax = fmax(hmax, fabs(h[b]));
    for (size_t b = 0; b < nb; b++) dmax = fmax(dmax, fabs(h[b] - mean));
    return 2 * sqrt(2.0) * ((8 * M_PI * nm + 2 + nb) * dmax + (nb + 1) * hmax) * EPS;
}

/* The heights themselves: a sum of sinusoids A cos(2 pi m x / nb + phi) of highest mode mmax, each phase with 4
 * roundings (|phase| <= 2 pi mmax + |phi|), cos one ulp, the products and sums one each, is off by at most
 * (8 pi mmax + 4 |phi| + 2) eps sum A + 4 eps max|h|; an amplitude moves by at most twice that. */
static double input_tol(double mmax, double phi, double sumA, double hmax)
{
    return 2 * ((8 * M_PI * mmax + 4 * phi + 2) * sumA + 4 * hmax) * EPS;
}

static void test_fingers_modes(void)
{
    enum { NB = 64 };
    const double span = 64, A1 = 2, A2 = 0.5, A3 = 3;
    double h[NB];
    /* mode 4 (wavelength 16 a) and mode 9 (7.1 a); mode 20 (3.2 a, the largest) is shorter than 4 a: not a finger */
    for (size_t b = 0; b < NB; b++)
        h[b] = 10 + A1 * cos(2 * M_PI * 4 * b / NB + 0.3) + A2 * sin(2 * M_PI * 9 * b / NB) + A3 * cos(2 * M_PI * 20 * b / NB);
    col_fingers f;
    col_err e = {0};
    if (col_fingers_modes(h, NB, span, &f, &e)) {
        CHECK(0, "col_fingers_modes: %s", e.msg);
        return;
    }
    const double tol = mode_tol(NB, h) + input_tol(20, 0.3, A1 + A2 + A3, 10 + A1 + A2 + A3);
    double worst_other = 0;
    for (size_t m = 1; m <= f.nmodes; m++)
        if (m != 4 && m != 9 && m != 20) worst_other = fmax(worst_other, f.amplitude[m - 1]);
    CHECK(f.nmodes == NB / 2 && f.wavelength[3] == 16 && f.wavelength[8] == span / 9 && f.wavelength[19] == 3.2,
          "modes: %zu modes, wavelengths span/m (16, %.6g, %.6g a)", f.nmodes, f.wavelength[8], f.wavelength[19]);
    CHECK(fabs(f.amplitude[3] - A1) <= tol && fabs(f.amplitude[8] - A2) <= tol && fabs(f.amplitude[19] - A3) <= tol,
          "amplitudes of modes 4, 9, 20 = 2, 0.5, 3 within %.2g: off by %.2g, %.2g, %.2g", tol, fabs(f.amplitude[3] - A1),
          fabs(f.amplitude[8] - A2), fabs(f.amplitude[19] - A3));
    CHECK(worst_other <= tol, "every other mode is 0 within %.2g: largest %.2g", tol, worst_other);
    /* phases at the columns' centres x = b + 1/2: A cos(2 pi m b / NB + p) = A cos(2 pi m x / NB - (pi m / NB - p)),
     * sin = cos(. - pi/2). An error delta in re or im turns the phase by at most delta / |c|: tol / A. */
    const double ph4 = -0.3 + M_PI * 4 / NB, ph9 = M_PI / 2 + M_PI * 9 / NB, ph20 = M_PI * 20 / NB;
    CHECK(fabs(f.phase[3] - ph4) <= 2 * tol / A1 && fabs(f.phase[8] - ph9) <= 2 * tol / A2 &&
              fabs(f.phase[19] - ph20) <= 2 * tol / A3,
          "phases of modes 4, 9, 20 = %.6g, %.6g, %.6g: off by %.2g, %.2g, %.2g", ph4, ph9, ph20, fabs(f.phase[3] - ph4),
          fabs(f.phase[8] - ph9), fabs(f.phase[19] - ph20));
    CHECK(fabs(f.mean - 10) <= NB * 20 * EPS, "mean height 10 within nb eps max|h|: off by %.2g", fabs(f.mean - 10));
    const double rough = sqrt((A1 * A1 + A2 * A2 + A3 * A3) / 2);
    CHECK(fabs(f.roughness - rough) <= tol, "roughness sqrt(sum A^2 / 2) = %.10g within %.2g: off by %.2g", rough, tol,
          fabs(f.roughness - rough));
    CHECK(f.mode == 4 && f.mode_wavelength == 16 && f.mode_amplitude == f.amplitude[3],
          "selected mode 4 (largest of wavelength >= 4 a; mode 20 is shorter): got %d, wavelength %g", f.mode, f.mode_wavelength);
    col_fingers_free(&f);
    for (size_t b = 0; b < NB; b++) h[b] = 5; /* flat: h - mean = 0 exactly, every amplitude exactly 0 */
    if (col_fingers_modes(h, NB, span, &f, &e) == 0) {
        CHECK(f.mode == 0 && isnan(f.mode_wavelength) && f.roughness == 0 && f.median == 0,
              "flat front: no selected mode, roughness 0 (mode %d)", f.mode);
        col_fingers_free(&f);
    }
}

/* a channel colony of width 64 a whose top cell in column b (1 a wide) sits at height H(x_b), x_b = b + 1/2, with
 * two cells under each and a passive particle above (ignored): the analysis must find H's sampled modes */
static void test_fingers_cells(void)
{
    enum { NB = 64, PER = 4 };
    double xy[2 * NB * PER], rad[NB * PER], h[NB];
    uint8_t type[NB * PER];
    for (size_t b = 0; b < NB; b++) {
        const double x = b + 0.5;
        h[b] = 12 + 1.5 * cos(2 * M_PI * 8 * x / NB);
        /* the passive particle: above the front, or 1.5 a below it (infiltrated: b = 1 mod 4), or 0.5 a below
         * (at the interface, not infiltrated: b = 3 mod 4) */
        const double yp = b % 4 == 1 ? h[b] - 1.5 : b % 4 == 3 ? h[b] - 0.5 : h[b] + 4;
        const double ys[PER] = {h[b], h[b] - 1, h[b] - 2.5, yp};
        for (size_t q = 0; q < PER; q++) {
            const size_t i = b * PER + q;
            xy[2 * i] = x, xy[2 * i + 1] = ys[q], rad[i] = 0.7, type[i] = q == PER - 1 ? COL_PASSIVE : COL_ACTIVE;
        }
    }
    const col_cells c = {.n = NB * PER, .stride = 2, .x = xy, .y = xy + 1, .radius = rad, .type = type, .theta1 = 0.25,
                         .theta2 = 1, .width = NB, .beta = 0.5, .channel = 1};
    col_fingers f, g;
    col_err e = {0};
    if (col_fingers_analyze(&c, &f, &e) || col_fingers_modes(h, NB, NB, &g, &e)) {
        CHECK(0, "fingers: %s", e.msg);
        return;
    }
    int same = f.ncols == NB && f.span == NB;
    for (size_t b = 0; same && b < NB; b++) same = f.height[b] == h[b];
    CHECK(same, "channel front: %zu columns over %g a, height of column b = the top active centre in it, exactly", f.ncols, f.span);
    const double tol = mode_tol(NB, h) + input_tol(8, M_PI / 8, 1.5, 13.5); /* x_b = b + 1/2: phase pi m / nb */
    CHECK(f.mode == 8 && f.mode_wavelength == 8 && fabs(f.mode_amplitude - 1.5) <= tol && f.mode_amplitude == g.amplitude[7],
          "channel: 8 fingers of wavelength 8 a, amplitude 1.5 within %.2g (got %d, %g, off by %.2g), = the modes of the heights", tol,
          f.mode, f.mode_wavelength, fabs(f.mode_amplitude - 1.5));
    CHECK(f.passive == NB && f.infiltrated == NB / 4, "passive particles %zu (of %d), infiltrated %zu (of %d): more than 1 a below "
          "the front of their column", f.passive, NB, f.infiltrated, NB / 4);
    col_fingers_free(&f), col_fingers_free(&g);

    /* a free colony: one cell per arc at radius r(theta) = 10.2 + 0.1 cos(5 theta), theta at the arc centres; the
     * centroid is 0 in exact arithmetic (no mode 1), R = max r lies in [64, 65) / (2 pi), so 64 arcs */
    double fx[2 * NB], frad[NB], fh[NB];
    uint8_t ftype[NB];
    double rmax = 0;
    for (size_t b = 0; b < NB; b++) {
        const double th = -M_PI + 2 * M_PI * (b + 0.5) / NB, r = 10.2 + 0.1 * cos(5 * th);
        fx[2 * b] = r * cos(th), fx[2 * b + 1] = r * sin(th), frad[b] = 0.7, ftype[b] = COL_ACTIVE, fh[b] = r;
        rmax = fmax(rmax, r);
    }
    const col_cells cf = {.n = NB, .stride = 2, .x = fx, .y = fx + 1, .radius = frad, .type = ftype, .theta1 = 0.25, .theta2 = 1};
    if (col_fingers_analyze(&cf, &f, &e)) {
        CHECK(0, "free fingers: %s", e.msg);
        return;
    }
    /* each distance from the centroid is off by at most: x, y each (2 + nb) eps r (cos/sin, product, the centroid's sum
     * of nb terms), so hypot by 2 (3 + nb) eps r; an amplitude 2 |sum delta e| / nb by at most 2 max|delta| */
    const double tolf = mode_tol(NB, fh) + input_tol(5, M_PI, 0.1, rmax) + 2 * 2 * (3 + NB) * EPS * rmax;
    CHECK(f.ncols == NB && fabs(f.amplitude[4] - 0.1) <= tolf && f.mode == 5,
          "free front: %zu arcs, mode 5 of amplitude 0.1 within %.2g (off by %.2g), selected mode %d", f.ncols, tolf,
          fabs(f.amplitude[4] - 0.1), f.mode);
    col_fingers_free(&f);
}

/* Clones at the front: a channel of 64 columns, 4 sectors of 16 (clones 0..3), an intruder of clone 7 at the top
 * of column 40, columns 20..23 empty, and under every top cell one of clone 99 (not at the front). Boundaries lie
 * midway between occupied neighbour columns' centres b + 1/2, periodic: 16, 32, 40, 41, 48 and 64 = 0, exactly. */
static void test_clones(void)
{
    enum { NB = 64 };
    double xy[4 * NB], rad[2 * NB];
    uint8_t type[2 * NB];
    int64_t clone[2 * NB];
    size_t n = 0;
    for (size_t b = 0; b < NB; b++) {
        if (b >= 20 && b < 24) continue;
        for (int q = 0; q < 2; q++, n++) {
            xy[2 * n] = b + 0.5, xy[2 * n + 1] = q ? 5 : 3, rad[n] = 0.7, type[n] = COL_ACTIVE;
            clone[n] = !q ? 99 : b == 40 ? 7 : (int64_t)(b / 16);
        }
    }
    col_cells c = {.n = n, .stride = 2, .x = xy, .y = xy + 1, .radius = rad, .type = type, .clone = clone, .theta1 = 0.25,
                   .theta2 = 1, .width = NB, .channel = 1};
    col_clones k;
    col_err e = {0};
    if (col_clones_analyze(&c, &k, &e)) {
        CHECK(0, "clones: %s", e.msg);
        return;
    }
    static const double want[] = {16, 32, 40, 41, 48, 0};
    int at = k.boundaries == 6;
    for (size_t q = 0; at && q < 6; q++) at = k.boundary[q] == want[q];
    CHECK(k.ncols == NB && k.front_columns == NB - 4 && k.clones == 6 && k.front_clones == 5 && k.sectors == 6 && at,
          "clones: %zu columns (%zu occupied), 6 clones, 5 at the front, 6 sectors, boundaries at 16, 32, 40, 41, 48, 0 "
          "exactly (got %zu, %zu, %zu)", k.ncols, k.front_columns, k.clones, k.front_clones, k.boundaries);
    col_clones_free(&k);
    for (size_t i = 0; i < n; i++) clone[i] = 3;
    if (col_clones_analyze(&c, &k, &e)) {
        CHECK(0, "clones: %s", e.msg);
        return;
    }
    CHECK(k.clones == 1 && k.front_clones == 1 && k.boundaries == 0 && k.sectors == 1, "one clone: 1 sector, no boundary");
    col_clones_free(&k);
    c.clone = NULL;
    CHECK(col_clones_analyze(&c, &k, &e) != 0 && strstr(e.msg, "no clone labels"), "a frame without clones is refused: %s", e.msg);
}

/* ---------- front, growth, profiles ---------- */

/* Theta1 = 1/4: u0 = 2, chi = 1. t_k = k/64, size 3 + 2 t (a), area 5 + 3 t: every sum in a least-squares slope
 * is a short binary fraction, so each slope is exactly 2 (3), the speed exactly 2/u0 = 1 and g = 3/(w chi) = 3/8. */
static void test_front_growth(void)
{
    enum { N = 64 };
    double t[N], S[N], A[N];
    for (int k = 0; k < N; k++) t[k] = k / 64.0, S[k] = 3 + 2 * t[k], A[k] = 5 + 3 * t[k];
    const col_run_model free_m = {.theta1 = 0.25}, chan = {.theta1 = 0.25, .channel = 1, .width = 8};
    col_front f;
    col_growth g;
    col_err e = {0};
    if (col_front_analyze(t, S, N, 0.25, &free_m, &f, &e) || col_growth_analyze(t, A, S, N, 0.25, &chan, &g, &e)) {
        CHECK(0, "front/growth: %s", e.msg);
        return;
    }
    int exact = 1, theory = 1, gexact = 1;
    for (int k = 0; k < N; k++) {
        exact &= f.size[k] == S[k] && f.speed[k] == 1;
        theory &= f.speed_theory[k] == col_th_front_speed(S[k]);
        gexact &= g.dAdt[k] == 3 && g.g[k] == 0.375 && g.g_theory[k] == col_th_g_flat(S[k], 0, 0, 0);
    }
    CHECK(exact, "front of constant speed 2 a/t* = u0: size/chi = size and speed/u0 = 1 at every sample, exactly");
    CHECK(theory, "free front theory column = u0 I1/I0 at the sample's size");
    CHECK(f.late_from_size == 2 * S[N - 1] / 3 && f.late_speed == 1, "late speed over size >= 2/3 max = 1 exactly (got %.17g)",
          f.late_speed);
    CHECK(gexact && g.g_late == 0.375, "channel growth: dA/dt = 3, g = 3/(w chi) = 0.375 at every sample and late, exactly");
    col_front_free(&f), col_growth_free(&g);
    const col_run_model med = {.theta1 = 0.25, .medium = 1, .beta = 0.5, .Lambda = 2};
    if (col_front_analyze(t, S, N, 0.25, &med, &f, &e) == 0) {
        CHECK(isnan(f.speed_theory[0]) && isnan(f.late_speed_theory), "free colony in a medium: no theory (NaN)");
        col_front_free(&f);
    }
}

/* stored bins equal to the theory's solution at the frame's size give rms errors of exactly 0 */
static void test_profiles(void)
{
    /* four active cells at (+-10, 0), (0, +-10): R = (20 + 20)/4 = 10 a = 10 chi (Theta1 = 1/4) */
    const double xy[10] = {10, 0, -10, 0, 0, 10, 0, -10, 30, 30};
    const double rad[5] = {1, 1, 1, 1, 1};
    const uint8_t type[5] = {0, 0, 0, 0, COL_PASSIVE};
    const col_cells c = {.n = 5, .stride = 2, .x = xy, .y = xy + 1, .radius = rad, .type = type, .theta1 = 0.25, .theta2 = 1};
    enum { NB = 12 };
    double lo[NB], hi[NB], cnt[NB], ov[NB], ve[NB];
    for (int k = 0; k < NB; k++) {
        double p, u;
        col_th_profile_free(k + 0.5, 10, &p, &u);
        lo[k] = k, hi[k] = k + 1, cnt[k] = k == 3 ? 4 : 5, ov[k] = p, ve[k] = 2 * u; /* d_c = 1/Theta2 = 1, u0 = 2 */
    }
    const col_profile_bins b = {.n = NB, .lo = lo, .hi = hi, .count = cnt, .overlap = ov, .velocity = ve};
    col_profiles p;
    col_err e = {0};
    if (col_profiles_analyze(&c, &b, &p, &e)) {
        CHECK(0, "profiles: %s", e.msg);
        return;
    }
    CHECK(p.size == 10 && p.r[0] == 0.5 && p.r[NB - 1] == NB - 0.5, "profiles: size %g chi, bin centres in chi", p.size);
    /* bins with count >= 5 and centre <= R: k = 0..9 but k = 3 */
    CHECK(p.bins == 9 && p.rms_d == 0 && p.rms_u == 0, "bins equal to the Bessel solution: %d bins, rms %g and %g", p.bins, p.rms_d,
          p.rms_u);
    CHECK(isnan(p.p[0]) && isnan(p.sxx[0]), "fields not stored are NaN");
    col_profiles_free(&p);
}

/* ---------- rings ---------- */

static void test_cycle_time(void)
{
    /* cell 0 (initial) divides into 1 (at 9 a) and 2 (at 5 a) at t = 0.5; 1 divides at 0.8125, 2 at 1.25. With R = 10 a
     * and chi = 1 only cell 1 was born at the front (within 1 a of R) once R > 2 chi: t_c = 0.3125 exactly */
    const double time[6] = {0.5, 0.5, 0.8125, 0.8125, 1.25, 1.25}, id[6] = {1, 2, 3, 4, 5, 6}, par[6] = {0, 0, 1, 1, 2, 2};
    const double pos[12] = {9, 0, 5, 0, 9, 1, 9, -1, 5, 1, 5, -1};
    const double st[4] = {0, 0.25, 0.5, 1.0}, sR[4] = {10, 10, 10, 10};
    const col_division_log d = {6, time, id, par, pos};
    col_rings r = {.cx = 0, .cy = 0};
    col_err e = {0};
    col_rings_cycle_time(&d, st, sR, 4, 1.0, &r, &e);
    CHECK(r.cycles == 1 && r.t_c == 0.3125, "front-cell cycle time: 1 cycle of 0.3125 t* (got %zu, %.17g)", r.cycles, r.t_c);
    col_rings_cycle_time(&d, st, sR, 4, 6.0, &r, &e);
    CHECK(r.cycles == 0 && isnan(r.t_c), "no cycle counts while R <= 2 chi");
}

/* A periodogram over a window of length W resolves frequency to 1/W (Rayleigh): the peak wavelength of a pure
 * cosine lies within lam^2 / W of lam, plus one step of the geometric wavelength grid. */
static double peak_tol(double lam, double W, double lmin, double lmax)
{
    return lam * lam / W + lmax * (pow(lmax / lmin, 1.0 / 4000) - 1);
}

static void test_spectral(void)
{
    enum { N = 200 };
    const double h = 0.5, lam = 9.33;
    double y[N];
    for (int i = 0; i < N; i++) y[i] = 1 + 0.1 * cos(2 * M_PI * h * i / lam + 1);
    const double got = col_spectral_peak(y, N, h, 2, 50), tol = peak_tol(lam, N * h, 2, 50);
    CHECK(fabs(got - lam) <= tol, "spectral peak of a cosine of wavelength %g a: %.6g, within %.3g", lam, got, tol);

    /* a free colony of rings r_j = 0.25 + 0.5 j (j < 120) whose cell radius varies as 0.85 + 0.1 cos(2 pi r / lam):
     * each 0.5 a annulus holds one ring, so the mean-radius profile is that cosine sampled every 0.5 a */
    size_t n = 0, cap = 0;
    for (int j = 0; j < 120; j++) cap += 6 + (size_t)(2 * M_PI * (0.25 + 0.5 * j));
    double *xy = malloc(2 * cap * sizeof *xy), *rad = malloc(cap * sizeof *rad);
    uint8_t *type = calloc(cap, 1);
    if (!xy || !rad || !type) return;
    for (int j = 0; j < 120; j++) {
        const double r = 0.25 + 0.5 * j;
        const size_t q = 6 + (size_t)(2 * M_PI * r);
        for (size_t m = 0; m < q; m++) {
            const double th = 2 * M_PI * m / q;
            xy[2 * n] = m ? r * cos(th) : r, xy[2 * n + 1] = m ? r * sin(th) : 0, rad[n++] = 0.85 + 0.1 * cos(2 * M_PI * r / lam);
        }
    }
    const col_cells c = {.n = n, .stride = 2, .x = xy, .y = xy + 1, .radius = rad, .type = type, .theta1 = 1e-3, .theta2 = 1};
    col_rings rg;
    col_err e = {0};
    if (col_rings_spacing(&c, &rg, &e) == 0) {
        /* the window: 0.3 R .. R - 1 */
        /* R: the centroid is 0 in exact arithmetic; its sums of n coordinates (each within 2 eps r) are off by at most
         * (n + 2) eps max r per axis, which moves a distance by sqrt 2 times that, hypot adding an eps */
        const double W = 0.7 * rg.R - 1, tl = peak_tol(lam, W, 2, 0.5 * W), tR = (sqrt(2.0) * (n + 2) + 1) * EPS * 59.75;
        CHECK(fabs(rg.R - 59.75) <= tR && fabs(rg.spacing - lam) <= tl,
              "rings of %zu cells: R = %.12g a (within %.2g of 59.75), spacing %.6g a = %g within %.3g", n, rg.R, tR, rg.spacing,
              lam, tl);
    } else {
        CHECK(0, "rings: %s", e.msg);
    }
    const col_cells small = {.n = 40, .stride = 2, .x = xy, .y = xy + 1, .radius = rad, .type = type, .theta1 = 1e-3, .theta2 = 1};
    CHECK(col_rings_spacing(&small, &rg, &e) != 0 && strstr(e.msg, "too small"), "a tiny colony is refused: %s", e.msg);
    free(xy), free(rad), free(type);
}

int main(void)
{
    char dir[] = "/tmp/test_analysis.XXXXXX";
    if (!mkdtemp(dir)) return 2;
    test_sim_and_frame("free", "[model]\ntheta1 = 1e-2\ntheta2 = 1\n[geometry]\ntype = free\n[run]\nseed = 1\nt_end = 2\n"
                       "[output]\nframe_dt = 0.25\nseries_dt = 0.05\nfields = velocity overlap\nprofiles = none\n", dir);
    test_sim_and_frame("channel_medium", "[model]\ntheta1 = 1e-2\ntheta2 = 1\n[geometry]\ntype = channel\nwidth = 20\n"
                       "[medium]\nbeta = 0.1\nthickness = 2\n[run]\nseed = 1\nt_end = 0.75\n"
                       "[output]\nframe_dt = 0.25\nseries_dt = 0.05\nfields = velocity\nprofiles = none\n", dir);
    rmdir(dir);
    test_fingers_modes();
    test_fingers_cells();
    test_clones();
    test_front_growth();
    test_profiles();
    test_cycle_time();
    test_spectral();
    return check_done();
}
