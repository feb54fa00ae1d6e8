/* The continuum theory (SPEC section 5): front dynamics, profiles, dispersion relations and growth rates,
 * in units of chi, u0 and t* (u0/chi = 2/t*). Special functions, ODEs and the minimiser come from GSL;
 * its abort-on-error handler is turned off by callers (colony main, tests) and every status is checked. */
#include "sim.h"
#include "colony_theory.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>
#include <stdlib.h>

double col_chi(double theta1) { return 0.5 / sqrt(theta1); } /* chi = a Theta1^(-1/2) / 2 */
double col_u0(double theta1) { return 1.0 / sqrt(theta1); }  /* u0 = nu Theta1^(-1/2) = 2 chi / t* */

/* I1/I0 from the exponentially scaled functions: finite for any R */
double col_th_front_speed(double R) { return gsl_sf_bessel_I1_scaled(R) / gsl_sf_bessel_I0_scaled(R); }

static int front_rhs(double t, const double y[], double f[], void *p)
{
    (void)t, (void)p;
    f[0] = 2 * col_th_front_speed(y[0]); /* dR/dt in chi per t*: u0 I1/I0 with u0 = 2 chi / t* (Eq. (10)) */
    return GSL_SUCCESS;
}

/* y(t[k]) for dy/dt = sys from y(0) = y0, at increasing times t[k] of either sign: forward from 0 over t >= 0, backward
 * from 0 over t < 0 (a second driver, its first step negative), so that a run's curve can be matched at any of its
 * points and drawn over its whole span. */
static int ode_both_ways(gsl_odeiv2_system *sys, double y0, const double *t, size_t n, double *out, const char *what,
                         col_err *e)
{
    for (size_t k = 1; k < n; k++)
        if (!(t[k] >= t[k - 1])) return COL_FAIL(e, "%s: times must increase (t[%zu] = %g after %g)", what, k, t[k], t[k - 1]);
    size_t k0 = 0;
    while (k0 < n && t[k0] < 0) k0++;
    for (int dir = 1; dir >= -1; dir -= 2) {
        if (dir > 0 ? k0 == n : k0 == 0) continue;
        gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(sys, gsl_odeiv2_step_rk8pd, dir * 1e-6, 1e-12, 1e-12);
        if (!d) return COL_FAIL(e, "%s: gsl_odeiv2_driver_alloc failed", what);
        double tt = 0, y[1] = {y0};
        for (size_t q = 0; q < (dir > 0 ? n - k0 : k0); q++) {
            const size_t k = dir > 0 ? k0 + q : k0 - 1 - q;
            const int st = t[k] != tt ? gsl_odeiv2_driver_apply(d, &tt, t[k], y) : GSL_SUCCESS;
            if (st != GSL_SUCCESS) {
                gsl_odeiv2_driver_free(d);
                return COL_FAIL(e, "%s: GSL ODE failed at t = %g: %s", what, tt, gsl_strerror(st));
            }
            out[k] = y[0];
        }
        gsl_odeiv2_driver_free(d);
    }
    return 0;
}

int col_th_front(double R0, const double *t, size_t n, double *R, col_err *e)
{
    COL_TRY(e, col_init(e)); /* GSL reports, not aborts */
    if (!(R0 > 0)) return COL_FAIL(e, "front: R0 must be > 0 (got %g)", R0);
    gsl_odeiv2_system sys = {front_rhs, NULL, 1, NULL};
    return ode_both_ways(&sys, R0, t, n, R, "front", e);
}

/* L(t) = chi asinh(exp(u0 t/chi) sinh(L0/chi)), u0/chi = 2/t*; written with logs to stay finite */
double col_th_channel_L(double L0, double t)
{
    const double z = 2 * t + log(sinh(L0)); /* log of the asinh argument */
    return z > 20 ? z + log(2.0) + log1p(exp(-2 * z) / 4) /* asinh(x) = log(2x) + O(x^-2) */ : asinh(exp(z));
}

double col_th_channel_speed(double L) { return tanh(L); }

void col_th_profile_free(double r, double R, double *p, double *u)
{
    /* ratios of scaled Bessel functions: I(r)/I0(R) = I_scaled(r)/I0_scaled(R) * exp(r - R) */
    const double s = exp(r - R) / gsl_sf_bessel_I0_scaled(R);
    *p = 1 - gsl_sf_bessel_I0_scaled(r) * s;
    *u = gsl_sf_bessel_I1_scaled(r) * s; /* I1 in u = -zeta dp/dr (the Supplement's I0 is a typo) */
}

void col_th_profile_channel(double y, double L, double *p, double *u)
{
    *p = 1 - cosh(y) / cosh(L);
    *u = sinh(y) / cosh(L);
}

/* Main text Eq. (12), sigma in nu/a; lam = lambda / chi */
double col_th_sigma(double lam, double beta, double Lambda)
{
    const double s = sqrt(1 + 4 * M_PI * M_PI / (lam * lam));
    return (1 + (beta - 1) * s) / (2 * M_PI + beta * lam * s * tanh(2 * M_PI * Lambda / lam)) * 4 * M_PI /
           (Lambda * beta + 1);
}

/* Main text Eq. (15): sigma_eta = -zeta (xi^-1 d_y q1 + d_y^2 q0 - (2 pi eta / lambda)(xi^-1 q1 + d_y q0)) at
 * the interface, on the active side, with the Supplement S4.2 fields in units chi = q_c = 1 (zeta q_c / chi^2
 * = u0 / chi = 2 nu/a): q_I = (1 + kappa/Lambda)^-1, A and C from continuity of field and flux. */
double col_th_sigma_eta(double lam, double kappa, double Lambda, int eta)
{
    const double k = 2 * M_PI / lam, kt = sqrt(k * k + 1), D = Lambda;
    const double qI = 1 / (1 + kappa / D);
    /* A sinh(k Delta), with A = (kappa + kt (1 - kappa)) / ((Delta + kappa)(kappa k cosh + kt sinh)), written
     * with tanh so that it stays finite for k Delta >> 1 */
    const double T = tanh(k * D);
    const double Ash = (kappa + kt * (1 - kappa)) * T / ((D + kappa) * (kappa * k + kt * T));
    const double C = Ash + (kappa - 1) / (D + kappa); /* q1 at the interface, per unit xi */
    const double dq0 = qI - 1, d2q0 = qI - 1;                     /* d_y q0 and d_y^2 q0 at y_I- */
    return -2 * (kt * C + d2q0 - eta * k * (C + dq0));
}

void col_th_interface_fields(double y, double yI, double Lambda, double kappa, col_th_fields *f)
{
    /* Supplement S4.2's stationary field, chi = 1, q_c = 1: q = 1 + (q_I - 1) e^(y - y_I) in the colony (y <= y_I,
     * deep: y_I >> chi), q_I (L - y)/Delta in the passive region (Delta = Lambda = L - y_I), and q_I = 1/(1 + kappa /
     * Delta) from continuity of the flux, kappa q'(y_I+) = q'(y_I-) (main text Eq. 13 and its interface condition) */
    const double qI = 1 / (1 + kappa / Lambda), L = yI + Lambda;
    const int inside = y <= yI;
    f->q = inside ? 1 + (qI - 1) * exp(y - yI) : y <= L ? qI * (L - y) / Lambda : 0;
    f->p_mech = f->q;                   /* eta = 0: the pressure is the field, in both regions (main text Eq. 14) */
    f->p_nutrient = inside ? f->q - qI : NAN; /* eta = 1: q - (alpha n0 - phi), phi = alpha n0 - q_I: 0 at y_I; the
                                                * exterior supports no stress */
    f->n = 1 - f->q;                    /* q_1 = alpha (n0 - n), q_c = alpha n0: n/n0 = 1 - q/q_c */
    f->q_interface = qI;
}

typedef struct {
    double beta, Lambda;
} band_par;

static double neg_sigma(double loglam, void *p)
{
    const band_par *b = p;
    return -col_th_sigma(exp(loglam), b->beta, b->Lambda);
}

const char *col_th_regime_name(int r)
{
    return r == COL_TH_STABLE ? "stable" : r == COL_TH_ONE_FINGER ? "one system-size finger" : "fingers at the selected wavelength";
}

int col_th_band_max(double beta, double Lambda, double lam_min, double lam_max, col_th_band *b, col_err *e)
{
    COL_TRY(e, col_init(e)); /* GSL reports, not aborts */
    if (!(lam_min > 0) || !(lam_max > lam_min)) return COL_FAIL(e, "band: need 0 < lambda_min < lambda_max (got %g, %g)", lam_min, lam_max);
    band_par par = {beta, Lambda};
    /* scan on a log grid, then refine an interior maximum with Brent */
    const int n = 4000;
    int best = 0;
    double fbest = INFINITY;
    for (int i = 0; i <= n; i++) {
        const double f = neg_sigma(log(lam_min) + (log(lam_max) - log(lam_min)) * i / n, &par);
        if (f < fbest) fbest = f, best = i;
    }
    double x = log(lam_min) + (log(lam_max) - log(lam_min)) * best / n;
    if (best > 0 && best < n) {
        const double a = log(lam_min) + (log(lam_max) - log(lam_min)) * (best - 1) / n;
        const double c = log(lam_min) + (log(lam_max) - log(lam_min)) * (best + 1) / n;
        gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
        gsl_function F = {neg_sigma, &par};
        if (!m) return COL_FAIL(e, "band: gsl_min_fminimizer_alloc failed");
        int s = gsl_min_fminimizer_set(m, &F, x, a, c);
        for (int it = 0; s == GSL_SUCCESS && it < 100; it++) {
            s = gsl_min_fminimizer_iterate(m);
            if (s != GSL_SUCCESS) break;
            x = gsl_min_fminimizer_x_minimum(m);
            if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(m), gsl_min_fminimizer_x_upper(m), 1e-12, 0) == GSL_SUCCESS) break;
        }
        gsl_min_fminimizer_free(m);
        if (s != GSL_SUCCESS && s != GSL_CONTINUE) return COL_FAIL(e, "band: GSL minimiser failed: %s", gsl_strerror(s));
    }
    b->lam_min = lam_min, b->lam_max = lam_max;
    b->lam_star = exp(x);
    b->sigma_max = -neg_sigma(x, &par);
    b->regime = b->sigma_max <= 0 ? COL_TH_STABLE : best == n ? COL_TH_ONE_FINGER : COL_TH_FINGERS;
    return 0;
}

/* interface pressure with the wall: active side p = 1 + C cosh(y) (dp/dy = 0 at the wall), passive side
 * linear to 0 over Lambda; continuity of p and of kappa dp/dy give q_I = tanh L / (tanh L + kappa/Lambda) */
static double q_interface(double L, double beta, double Lambda)
{
    const double T = tanh(L);
    return T / (T + 1 / (beta * Lambda));
}

double col_th_channel_speed_medium(double L, double beta, double Lambda)
{
    return (1 - q_interface(L, beta, Lambda)) * tanh(L);
}

typedef struct {
    double beta, Lambda;
} med_par;

static int medium_rhs(double t, const double y[], double f[], void *p)
{
    (void)t;
    const med_par *m = p;
    f[0] = 2 * col_th_channel_speed_medium(y[0], m->beta, m->Lambda); /* u0 = 2 chi / t* */
    return GSL_SUCCESS;
}

int col_th_channel_medium(double L0, double beta, double Lambda, const double *t, size_t n, double *L, col_err *e)
{
    COL_TRY(e, col_init(e)); /* GSL reports, not aborts */
    if (!(L0 > 0) || !(beta > 0) || !(Lambda > 0)) return COL_FAIL(e, "channel with medium: need L0, beta, Lambda > 0");
    med_par par = {beta, Lambda};
    gsl_odeiv2_system sys = {medium_rhs, NULL, 1, &par};
    return ode_both_ways(&sys, L0, t, n, L, "channel with medium", e);
}

double col_th_g_flat(double L, double beta, double Lambda, int medium)
{
    /* g = (2/chi) int_0^L (1 - p/p_c) dy = 2 (1 - q_I) tanh(L) for p = 1 + (q_I - 1) cosh(y)/cosh(L) */
    return 2 * (1 - (medium ? q_interface(L, beta, Lambda) : 0)) * tanh(L);
}
