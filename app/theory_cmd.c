/* colony theory: the continuum predictions as CSV (header line first), in units of chi, u0 and t*. */
#include "app.h"
#include "colony_theory.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *f)
{
    fprintf(f,
            "usage: colony theory WHAT [--scene FILE] [options]\n"
            "\n"
            "The continuum theory of SPEC section 5 as CSV on stdout (a header line names the columns).\n"
            "Lengths in chi, velocities in u0, times in t*, rates in nu/a (u0/chi = 2/t*).\n"
            "\n"
            "WHAT:\n"
            "  front          R(t) from dR/dt = u0 I1(R/chi)/I0(R/chi) (GSL rk8pd): t, R, dRdt\n"
            "  channel        L(t) = chi asinh(exp(u0 t/chi) sinh(L0/chi)): t, L, dLdt; with --medium, the front\n"
            "                 pushing a passive slab: dL/dt = u0 (1 - q_I) tanh(L/chi), q_I = tanh/(tanh + 1/(beta Lambda))\n"
            "  profiles       p/p_c, u/u0 and d/d_c (= p/p_c) at size --R (free) or --L (--channel): r, p, u, d\n"
            "  dispersion     sigma(lambda') of Eq. (12) over [lambda_min, lambda_max]: lambda, sigma; on stderr,\n"
            "                 sigma_max over the band, its wavelength and the regime (Fig. 4a)\n"
            "  dispersion-eta Eq. (15): lambda, sigma_eta0, sigma_eta1 for --kappa (eta = 0 uses 1/beta)\n"
            "  growth         flat-front g = 2 (1 - q_I) tanh(L/chi) along L(t) and exp(2 sigma_max t) (with --medium):\n"
            "                 t, L, g_flat, enhancement\n"
            "\n"
            "options (defaults from --scene where it has them):\n"
            "  --theta1 X     Theta1 (default 1e-2): sets chi for the defaults given in a\n"
            "  --beta X       viscosity ratio mu_out/mu (default 0.75)\n"
            "  --Lambda X     passive-medium width in chi (default 5)\n"
            "  --kappa X      contrast for eta = 1 (default 1/beta)\n"
            "  --R0 X, --L0 X initial size in chi (default 0.5 a and the row's 1/sqrt2 a, in chi)\n"
            "  --R X, --L X   size for profiles, in chi (default 8)\n"
            "  --channel      profiles in the channel geometry\n"
            "  --medium       channel/growth: with the passive slab (beta, Lambda); a scene with a medium sets it\n"
            "  --t-end X      end time in t* (default 10)\n"
            "  --lambda-min X, --lambda-max X   accessible band in chi (default a/chi and 250 a/chi; the\n"
            "                 scene's width when given)\n"
            "  --points N     output rows (default 200)\n");
}

int colony_cmd_theory(int argc, char **argv)
{
    const char *what = NULL;
    double theta1 = 1e-2, beta = 0.75, Lambda = 5, kappa = NAN, R0 = NAN, L0 = NAN, Rs = 8, t_end = 10;
    double lmin = NAN, lmax = NAN, width = 250;
    int channel = 0, medium = 0, n = 200;
    col_err e = {0};
    colony_opts o;
    colony_opts_init(&o, "colony theory", argc, argv);
    while (colony_opts_next(&o)) {
        /* the numbers: all positive */
        double *dst = colony_opt(&o, "--theta1", NULL) ? &theta1 : colony_opt(&o, "--beta", NULL) ? &beta
                    : colony_opt(&o, "--Lambda", NULL) ? &Lambda : colony_opt(&o, "--kappa", NULL) ? &kappa
                    : colony_opt(&o, "--R0", NULL) ? &R0 : colony_opt(&o, "--L0", NULL) ? &L0
                    : colony_opt(&o, "--R", NULL) || colony_opt(&o, "--L", NULL) ? &Rs
                    : colony_opt(&o, "--t-end", NULL) ? &t_end : colony_opt(&o, "--lambda-min", NULL) ? &lmin
                    : colony_opt(&o, "--lambda-max", NULL) ? &lmax : NULL;
        if (dst) {
            colony_opt_num(&o, dst, COLONY_POSITIVE);
        } else if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "--channel", NULL)) {
            channel = 1;
        } else if (colony_opt(&o, "--medium", NULL)) {
            medium = 1;
        } else if (colony_opt(&o, "--points", NULL)) {
            colony_opt_int(&o, &n, 2, 10000000);
        } else if (colony_opt(&o, "--scene", NULL)) {
            const char *path = colony_opt_str(&o);
            col_scene sc;
            if (!path) break;
            if (col_scene_load(&sc, path, NULL, 0, &e)) {
                col_err_print(&e, "colony");
                return 2;
            }
            theta1 = sc.theta1;
            if (sc.has_medium) medium = 1, beta = sc.beta, Lambda = sc.medium_thickness > 0 ? sc.medium_thickness : Lambda;
            if (sc.geometry == COL_GEOM_CHANNEL) width = sc.width, channel = 1;
            if (sc.t_end > 0) t_end = sc.t_end;
            col_scene_free(&sc);
        } else if (!colony_opt_operand(&o, &what, 1, "WHAT")) {
            colony_opt_unknown(&o);
        }
    }
    if (o.err) return 2;
    if (!what) {
        usage(stderr);
        return 2;
    }
    const double chi = col_chi(theta1);
    if (isnan(R0)) R0 = 0.5 / chi;               /* the single initial cell: R = (1/2)(1 + 1)/2 a (Methods) */
    if (isnan(L0)) L0 = COL_A_DAUGHTER / chi;     /* the initial row's centres */
    if (isnan(lmin)) lmin = 1 / chi;              /* lambda_min ~ a */
    if (isnan(lmax)) lmax = width / chi;          /* lambda_max ~ w */
    if (isnan(kappa)) kappa = 1 / beta;
    /* stdout is pure CSV (header, rows); parameters and summaries go to stderr */
    fprintf(stderr, "# colony theory %s: theta1 = %g (chi = %g a, u0 = %g a/t*), beta = %g, Lambda = %g\n", what, theta1, chi,
            col_u0(theta1), beta, Lambda);
    if (!strcmp(what, "front")) {
        double *t = malloc(n * sizeof *t), *R = malloc(n * sizeof *R);
        if (!t || !R) return 1;
        for (int k = 0; k < n; k++) t[k] = t_end * k / (n - 1);
        if (col_th_front(R0, t, (size_t)n, R, &e)) {
            col_err_print(&e, "colony");
            free(t), free(R);
            return 1;
        }
        printf("t,R,dRdt\n");
        for (int k = 0; k < n; k++) printf("%.10g,%.10g,%.10g\n", t[k], R[k], col_th_front_speed(R[k]));
        free(t), free(R);
    } else if (!strcmp(what, "channel") || !strcmp(what, "growth")) {
        /* L(t): the closed form, or with a passive slab the ODE dL/dt = u0 (1 - q_I) tanh(L/chi) */
        double *t = malloc(n * sizeof *t), *L = malloc(n * sizeof *L);
        if (!t || !L) return 1;
        for (int k = 0; k < n; k++) t[k] = t_end * k / (n - 1), L[k] = col_th_channel_L(L0, t[k]);
        if (medium && col_th_channel_medium(L0, beta, Lambda, t, (size_t)n, L, &e)) {
            col_err_print(&e, "colony");
            free(t), free(L);
            return 1;
        }
        if (!strcmp(what, "channel")) {
            printf("t,L,dLdt\n");
            for (int k = 0; k < n; k++)
                printf("%.10g,%.10g,%.10g\n", t[k], L[k], medium ? col_th_channel_speed_medium(L[k], beta, Lambda) : col_th_channel_speed(L[k]));
        } else {
            col_th_band b = {0};
            if (medium && col_th_band_max(beta, Lambda, lmin, lmax, &b, &e)) {
                col_err_print(&e, "colony");
                free(t), free(L);
                return 1;
            }
            printf("t,L,g_flat,enhancement\n");
            for (int k = 0; k < n; k++)
                printf("%.10g,%.10g,%.10g,%.10g\n", t[k], L[k], col_th_g_flat(L[k], beta, Lambda, medium),
                       medium ? exp(2 * b.sigma_max * t[k]) : 1.0);
            if (medium)
                fprintf(stderr, "# Delta g ~ exp(2 sigma_max t) with 2 sigma_max = %.6g nu/a (%s)\n", 2 * b.sigma_max,
                        col_th_regime_name(b.regime));
            else
                fprintf(stderr, "# no medium: a flat front has no unstable mode (enhancement 1); give --medium or a scene with one\n");
        }
        free(t), free(L);
    } else if (!strcmp(what, "profiles")) {
        printf("r,p,u,d\n");
        for (int k = 0; k < n; k++) {
            const double r = Rs * k / (n - 1);
            double p, u;
            if (channel) col_th_profile_channel(r, Rs, &p, &u);
            else col_th_profile_free(r, Rs, &p, &u);
            printf("%.10g,%.10g,%.10g,%.10g\n", r, p, u, p); /* linear closure: d/d_c = p/p_c (Eq. (7)) */
        }
    } else if (!strcmp(what, "dispersion") || !strcmp(what, "dispersion-eta")) {
        const int eta = !strcmp(what, "dispersion-eta");
        printf(eta ? "lambda,sigma_eta0,sigma_eta1\n" : "lambda,sigma\n");
        for (int k = 0; k < n; k++) {
            const double lam = lmin * pow(lmax / lmin, (double)k / (n - 1));
            if (eta) printf("%.10g,%.10g,%.10g\n", lam, col_th_sigma_eta(lam, 1 / beta, Lambda, 0), col_th_sigma_eta(lam, kappa, Lambda, 1));
            else printf("%.10g,%.10g\n", lam, col_th_sigma(lam, beta, Lambda));
        }
        col_th_band b;
        if (col_th_band_max(beta, Lambda, lmin, lmax, &b, &e)) {
            col_err_print(&e, "colony");
            return 1;
        }
        fprintf(stderr, "# band lambda' in (%g, %g): sigma_max = %.6g nu/a at lambda' = %.6g (lambda = %.4g a): %s\n", b.lam_min,
               b.lam_max, b.sigma_max, b.lam_star, b.lam_star * chi, col_th_regime_name(b.regime));
    } else {
        fprintf(stderr, "colony theory: unknown WHAT '%s' (front, channel, profiles, dispersion, dispersion-eta, growth)\n", what);
        return 2;
    }
    return 0;
}
