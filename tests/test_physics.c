/* Physics first light: the discrete model against the continuum theory (SPEC section 5), no fitted
 * parameters.
 *
 * Tolerances. The continuum theory is the leading order of a coarse-graining in a/chi (Sections III, S2):
 * its corrections are of relative order a/chi, which is 0.2 at Theta1 = 1e-2 (chi = 5 a); the paper's
 * Figs. 1c, 1g and 3c show discrete curves within about that of the theory at this Theta1. So front
 * speeds must match the theory's u0 I1/I0(R/chi) (free) or u0 tanh(L/chi) (channel), averaged over the
 * same samples, within a/chi in units of u0. The bulk overlap obeys the exact per-cell balance
 * da_i/dt = 1 - d_i/d_c, so its plateau sits at d_c less the bulk's residual growth; the theory predicts
 * that residual as I0(r/chi)/I0(R/chi), up to I0(5)/I0(8) = 0.064 at r = R - 3 chi. We require the
 * measured mean of d_i/d_c over r < R - 3 chi to match the theory's mean over the same cells within
 * 0.05: an error as large as the whole predicted variation across the bulk would mean no plateau. The
 * Theta2 = 10 run checks that the plateau is at 1/Theta2 and not at a constant. */
#include "check.h"
#include "sim/sim.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>

static col_err e;

static double bessel_ratio(double x) { return gsl_sf_bessel_I1_scaled(x) / gsl_sf_bessel_I0_scaled(x); }

/* least-squares slope of y(t) */
typedef struct {
    double n, st, sy, stt, sty, theory;
} fit;
static void fit_add(fit *f, double t, double y, double th)
{
    f->n++, f->st += t, f->sy += y, f->stt += t * t, f->sty += t * y, f->theory += th;
}
static double fit_slope(const fit *f) { return (f->n * f->sty - f->st * f->sy) / (f->n * f->stt - f->st * f->st); }

/* Grow a free colony to R_end_chi; check the front speed when Theta2 = 1; return the bulk's mean
 * d_i/d_c and the theory's mean over the same cells (NAN on failure). */
static void free_colony(double theta2, double R_end_chi, double fit_from_chi, uint64_t seed, double *md_out, double *mt_out,
                        int *nb_out)
{
    *md_out = *mt_out = NAN, *nb_out = 0;
    const double th1 = 1e-2, chi = col_chi(th1), u0 = col_u0(th1);
    col_sim s;
    col_sim_init(&s, th1, theta2, 1.0, COL_GEOM_FREE, 0, seed, &e);
    col_init_single(&s, &e);
    col_sim_set_dt_auto(&s, 0);
    fit f = {0};
    int rc = 0;
    for (;;) {
        const double R = col_radius_R(&s);
        if (R >= R_end_chi * chi) break;
        if (R >= fit_from_chi * chi) fit_add(&f, s.t, R, bessel_ratio(R / chi));
        if ((rc = col_step(&s, &e))) break;
    }
    CHECK(rc == 0, "free colony Theta2 = %g grown to R = %g chi (%zu cells, %lld steps) %s", theta2, R_end_chi, s.n, (long long)s.step, rc ? e.msg : "");
    if (rc) return;
    const double v = fit_slope(&f) / u0, th = f.theory / f.n;
    if (theta2 == 1.0)
        CHECK(fabs(v - th) <= 1 / chi, "free front speed dR/dt / u0 = %.4f over R in [%g, %g] chi; theory <I1/I0> = %.4f; |diff| %.4f <= a/chi = %.2f", v,
              fit_from_chi, R_end_chi, th, fabs(v - th), 1 / chi);
    col_forces(&s, &e);
    const double R = col_radius_R(&s), I0R = gsl_sf_bessel_I0(R / chi);
    double cx = 0, cy = 0;
    for (size_t i = 0; i < s.n; i++) cx += s.x[i], cy += s.y[i];
    cx /= s.n, cy /= s.n;
    double md = 0, mt = 0;
    int nb = 0;
    for (size_t i = 0; i < s.n; i++) {
        const double r = hypot(s.x[i] - cx, s.y[i] - cy);
        if (r >= R - 3 * chi) continue;
        md += s.d[i] * theta2;
        mt += 1 - gsl_sf_bessel_I0(r / chi) / I0R;
        nb++;
    }
    *md_out = md / nb, *mt_out = mt / nb, *nb_out = nb;
    col_sim_free(&s);
}

static void channel(void)
{
    const double th1 = 1e-2, chi = col_chi(th1), u0 = col_u0(th1);
    col_sim s;
    col_sim_init(&s, th1, 1.0, 1.0, COL_GEOM_CHANNEL, 40, 1, &e);
    col_init_row(&s, &e);
    col_sim_set_dt_auto(&s, 0);
    fit f = {0};
    int rc = 0;
    for (;;) {
        const double L = col_length_L(&s);
        if (L >= 8 * chi) break;
        if (L >= 5 * chi) fit_add(&f, s.t, L, tanh(L / chi));
        if ((rc = col_step(&s, &e))) break;
    }
    CHECK(rc == 0, "channel w = 40 grown to L = 8 chi (%zu cells) %s", s.n, rc ? e.msg : "");
    if (rc) return;
    const double v = fit_slope(&f) / u0, th = f.theory / f.n;
    CHECK(fabs(v - th) <= 1 / chi, "channel front speed dL/dt / u0 = %.4f over L in [5, 8] chi; theory <tanh> = %.4f; |diff| %.4f <= a/chi = %.2f", v, th, fabs(v - th),
          1 / chi);
    col_sim_free(&s);
}

int main(void)
{
    if (col_init(&(col_err){0})) return 1;
    double md, mt;
    int nb;
    free_colony(1.0, 8, 6, 1, &md, &mt, &nb);
    CHECK(nb > 50 && fabs(md - mt) <= 0.05, "Theta2 = 1: bulk (r < R - 3 chi, %d cells) overlap / d_c = %.4f, theory %.4f, |diff| %.4f <= 0.05",
          nb, md, mt, fabs(md - mt));
    /* Theta2 = 10 leaves ~135 bulk cells at R = 5 chi, and one seed's mean scatters by 0.049 (measured over
     * 48 seeds: mean 0.918 against the theory's 0.942, the a/chi correction): the mean of 24 seeds has a
     * standard error of 0.010, so the 0.05 tolerance is not a coin toss on seeds */
    enum { NSEED = 24 };
    double sm = 0, smm = 0, st = 0;
    int nmin = 1 << 30;
    for (int q = 0; q < NSEED; q++) {
        free_colony(10.0, 5, 100, (uint64_t)(q + 1), &md, &mt, &nb);
        sm += md / NSEED, smm += md * md / NSEED, st += mt / NSEED;
        nmin = nb < nmin ? nb : nmin;
    }
    const double sd = sqrt(fmax(smm - sm * sm, 0) * NSEED / (NSEED - 1));
    CHECK(nmin > 50 && fabs(sm - st) <= 0.05,
          "Theta2 = 10: bulk (r < R - 3 chi, >= %d cells) overlap / d_c = %.4f (mean of %d seeds, sd %.3f), theory %.4f, |diff| %.4f <= 0.05",
          nmin, sm, NSEED, sd, st, fabs(sm - st));
    channel();
    return check_done();
}
