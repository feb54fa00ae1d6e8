/* The continuum theory against its limits, closed forms and hand-checked values (SPEC section 5). */
#include "check.h"
#include "sim/sim.h"
#include "colony_theory.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>

static col_err e;

static int tanh_rhs(double t, const double y[], double f[], void *p)
{
    (void)t, (void)p;
    f[0] = 2 * tanh(y[0]); /* dL/dt = u0 tanh(L/chi), u0 = 2 chi / t* */
    return GSL_SUCCESS;
}

int main(void)
{
    if (col_init(&(col_err){0})) return 1;
    /* front, small R: I1/I0(x) = x/2 - x^3/16 + ..., so dR/dt = R/t* (1 - R^2/8 + ...) and R = R0 e^t to a
     * relative R^2/8 */
    const double tt[] = {0, 0.5, 1, 2};
    double R[4];
    int rc = col_th_front(1e-3, tt, 4, R, &e);
    double worst = 0, Rmax = R[3];
    for (int k = 0; k < 4; k++) worst = fmax(worst, fabs(R[k] / (1e-3 * exp(tt[k])) - 1));
    CHECK(rc == 0 && worst < Rmax * Rmax / 8 * 1.01 + 1e-10, "front R << chi: R = R0 e^(t/t*) to %.2g (bound R^2/8 = %.2g)", worst, Rmax * Rmax / 8);
    /* front, large R: u0 (1 - 1/(2R)) <= dR/dt <= u0 (I1/I0 < 1 and > 1 - 1/(2x) - 1/(8x^2) for large x) */
    const double tl[] = {0, 5};
    double RL[2];
    rc = col_th_front(50, tl, 2, RL, &e);
    const double v = (RL[1] - 50) / (2 * 5);
    CHECK(rc == 0 && v < 1 && v > 1 - 1 / (2 * 50.0) - 1 / (8 * 2500.0), "front R >> chi: mean dR/dt = %.6f u0, within [1 - 1/(2R) - 1/(8R^2), 1]", v);
    /* channel closed form against the integrated dL/dt = u0 tanh(L/chi) */
    gsl_odeiv2_system sys = {tanh_rhs, NULL, 1, NULL};
    gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-13, 1e-13);
    double t = 0, y[1] = {0.1};
    worst = 0;
    for (int k = 1; k <= 20; k++) {
        gsl_odeiv2_driver_apply(d, &t, 0.5 * k, y);
        worst = fmax(worst, fabs(y[0] - col_th_channel_L(0.1, t)) / y[0]);
    }
    gsl_odeiv2_driver_free(d);
    CHECK(worst < 1e-10, "channel: closed-form L(t) equals the integrated ODE to %.2g (relative) up to t = 10", worst);
    CHECK(fabs(col_th_channel_L(1, 200) - (400 + log(sinh(1.0)) + log(2.0))) < 1e-9, "channel: L(t) stays finite for u0 t/chi = 400");
    /* profiles: boundary values */
    double p, u;
    col_th_profile_free(8, 8, &p, &u);
    CHECK(fabs(p) < 1e-15 && fabs(u - col_th_front_speed(8)) < 1e-15, "free profile: p(R) = 0 and u(R) = u0 I1/I0(R) = dR/dt (kinematic condition)");
    col_th_profile_free(0, 8, &p, &u);
    CHECK(fabs(p - (1 - 1 / 427.564115721804758)) < 1e-12 && u == 0, "free profile: p(0) = p_c (1 - 1/I0(8)), u(0) = 0");
    col_th_profile_channel(3, 3, &p, &u);
    CHECK(fabs(p) < 1e-15 && fabs(u - tanh(3)) < 1e-15, "channel profile: p(L) = 0, u(L) = u0 tanh(L/chi)");
    /* dispersion, hand-checked: beta = 1, Lambda = 1, lambda' = 2 pi gives s = sqrt 2 and
     * sigma = 1 / (1 + sqrt2 tanh 1) */
    const double hand = 1 / (1 + sqrt(2.0) * tanh(1.0));
    CHECK(fabs(col_th_sigma(2 * M_PI, 1, 1) - hand) < 1e-14, "Eq. (12) at beta = 1, Lambda = 1, lambda' = 2 pi: %.15f = 1/(1 + sqrt2 tanh 1)", col_th_sigma(2 * M_PI, 1, 1));
    /* long-wavelength limit: s -> 1, tanh(2 pi Lambda/lambda') -> 2 pi Lambda/lambda': sigma -> 2 beta / (1 + beta Lambda)^2 */
    const double lim = 2 * 0.3 / ((1 + 0.3 * 4) * (1 + 0.3 * 4));
    CHECK(fabs(col_th_sigma(1e6, 0.3, 4) - lim) < 1e-9, "Eq. (12) long-wavelength limit 2 beta/(1 + beta Lambda)^2 = %.9f (got %.9f)", lim, col_th_sigma(1e6, 0.3, 4));
    int stable = 1;
    for (double b = 0.02; b < 1; b *= 1.5) stable &= col_th_sigma(0.01, b, 5) < 0 && col_th_sigma(0.1, b, 5) < 0;
    CHECK(stable, "Eq. (12): short wavelengths are stable for every beta < 1");
    CHECK(col_th_sigma(0.01, 2, 5) > 0, "Eq. (12): for beta > 1 short wavelengths are unstable (the lambda -> 0 instability of the text)");
    /* Eq. (15) at eta = 0 is Eq. (12), to 1e-10 over a grid of lambda', beta, Lambda */
    worst = 0;
    for (double lam = 0.05; lam < 200; lam *= 1.2)
        for (double b = 0.01; b < 10; b *= 1.6)
            for (double L = 0.25; L < 40; L *= 1.8) {
                const double a = col_th_sigma(lam, b, L), c = col_th_sigma_eta(lam, 1 / b, L, 0);
                worst = fmax(worst, fabs(a - c) / fmax(1, fabs(a)));
            }
    CHECK(worst < 1e-10, "Eq. (15) with eta = 0, kappa = 1/beta equals Eq. (12): max difference %.2g", worst);
    CHECK(col_th_sigma_eta(0.05, 0.5, 5, 1) < 0 && col_th_sigma_eta(0.05, 0.5, 5, 0) > 0,
          "kappa < 1: the nutrient model (eta = 1) keeps short waves stable, the mechanical one does not (Fig. S6)");
    /* the regimes of Fig. 4a: chi = 10 a, w = 250 a (band a/chi .. w/chi = 0.1 .. 25), Lambda = 5 (as in Fig. 4c) */
    const double betas[] = {0.02, 0.1, 0.75};
    const int want[] = {COL_TH_STABLE, COL_TH_ONE_FINGER, COL_TH_FINGERS};
    for (int k = 0; k < 3; k++) {
        col_th_band b;
        rc = col_th_band_max(betas[k], 5, 0.1, 25, &b, &e);
        CHECK(rc == 0 && b.regime == want[k], "Fig. 4a, beta = %.2f: sigma_max = %.4f at lambda' = %.3f: %s", betas[k], b.sigma_max, b.lam_star,
              col_th_regime_name(b.regime));
    }
    CHECK(fabs(col_th_g_flat(30, 0, 0, 0) - 2) < 1e-12, "flat channel without medium: g -> 2 nu/a = u0/chi once L >> chi");
    return check_done();
}
