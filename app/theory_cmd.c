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
            "usage: colony theory WHAT [--scene FILE | --from RUN.h5] [--json] [options]\n"
            "\n"
            "The continuum theory of SPEC section 5 as CSV on stdout (a header line names the columns, each with its\n"
            "unit in brackets: t[t*], size[chi], speed[u0], sigma[nu/a]; the same names as colony analyze).\n"
            "Lengths in chi, velocities in u0, times in t*, rates in nu/a (u0/chi = 2/t*).\n"
            "\n"
            "WHAT:\n"
            "  front          R(t) from dR/dt = u0 I1(R/chi)/I0(R/chi) (GSL rk8pd): t[t*], size[chi], speed[u0]\n"
            "  channel        L(t) = chi asinh(exp(u0 t/chi) sinh(L0/chi)): t[t*], size[chi], speed[u0]; with --medium,\n"
            "                 the front pushing a passive slab: dL/dt = u0 (1 - q_I) tanh(L/chi),\n"
            "                 q_I = tanh/(tanh + 1/(beta Lambda))\n"
            "  profiles       p/p_c, u/u0 and d/d_c (= p/p_c) at size --R (free) or --L (--channel):\n"
            "                 r[chi], p[p_c], u[u0], d[d_c]\n"
            "  dispersion     sigma(lambda') of Eq. (12) over [lambda_min, lambda_max]: lambda[chi], sigma[nu/a]; on\n"
            "                 stderr, sigma_max over the band, its wavelength and the regime (Fig. 4a)\n"
            "  dispersion-eta Eq. (15): lambda[chi], sigma_eta0[nu/a], sigma_eta1[nu/a] for --kappa (eta = 0 uses 1/beta)\n"
            "  growth         flat-front g = 2 (1 - q_I) tanh(L/chi) along L(t) and exp(2 sigma_max t) (with --medium):\n"
            "                 t[t*], size[chi], g[nu/a], enhancement\n"
            "  fields         Fig. 5 (bottom): the fields across a flat interface at y_I = --yI (default 4 chi) of a deep\n"
            "                 colony with Lambda chi of passive medium (mechanical) or nutrient reservoir (nutrient)\n"
            "                 beyond it, from the Supplement's S4.2 solution of Eq. (13), contrast --kappa (default\n"
            "                 1/beta): y[chi], q[q_c] (both models), p_mech[q_c] (eta = 0: p = q), p_nutrient[q_c]\n"
            "                 (eta = 1, Eq. 14: q - q_I inside, empty outside), n[n0] (= 1 - q/q_c)\n"
            "\n"
            "  --json         the headline numbers as one JSON object (final size and speed, sigma_max and its\n"
            "                 wavelength, ...; a \"units\" member names each one's unit) instead of the CSV\n"
            "  --from RUN.h5  front, channel, growth: the run's Theta1, geometry and medium (from its scene); the theory\n"
            "                 takes the run's size and time at one of its series samples (by default the first at\n"
            "                 1 chi or more, where the continuum applies: below it the colony is a few cells that grow\n"
            "                 freely) and runs from there, backward and forward, over the run's whole span on its\n"
            "                 clock (to --t-end if given): it overlays colony analyze RUN front without a shift.\n"
            "                 A channel whose front has passed its slab is warned about (the slab no longer ahead).\n"
            "                 dispersion: a channel run's Theta1, beta, Lambda and its width as the band's top\n"
            "  --from-size X  with --from: match at the run's first sample of size >= X chi instead\n"
            "  --t0 T         with --from: match at the run's sample nearest time T instead\n"
            "\n"
            "options (defaults from --scene or --from where they have them):\n"
            "  --theta1 X     Theta1 (default 1e-2): sets chi for the defaults given in a\n"
            "  --beta X       viscosity ratio mu_out/mu (default 0.75)     } the passive medium: for dispersion,\n"
            "  --Lambda X     passive-medium width in chi (default 5)      } dispersion-eta, and with --medium (or\n"
            "  --kappa X      contrast (dispersion-eta's eta = 1, fields;  } a scene that has one); refused otherwise\n"
            "                 default 1/beta)\n"
            "  --yI X         fields: the interface's height in chi (default 4)\n"
            "  --R0 X, --L0 X initial size in chi (default 0.5 a and the row's 1/sqrt2 a, in chi)\n"
            "  --R X, --L X   size for profiles, in chi (default 8)\n"
            "  --channel      profiles in the channel geometry\n"
            "  --medium       channel/growth: with the passive slab (beta, Lambda); a scene with a medium sets it\n"
            "  --t-end X      end time in t* (default 10)\n"
            "  --lambda-min X, --lambda-max X   accessible band in chi (default a/chi and 250 a/chi; the\n"
            "                 scene's width when given)\n"
            "  --points N     output rows (default 200)\n");
}

/* The model of a run: Theta1, geometry, width and medium (from its scene), and its size series (chi). */
typedef struct run_model {
    double theta1, width, beta, Lambda;
    int channel, medium;
    double *t, *size; /* the /series samples, size in chi */
    size_t n;
} run_model;

static int read_run_model(const char *run, run_model *m, col_err *e)
{
    memset(m, 0, sizeof *m);
    col_frame fr;
    COL_TRY(e, col_h5_read_frame(run, 0, &fr, e));
    m->theta1 = fr.theta1, m->channel = fr.channel, m->width = fr.width;
    col_frame_free(&fr);
    col_scene sc;
    COL_TRY(e, col_scene_load_run(&sc, run, NULL, NULL, 0, e));
    m->medium = sc.has_medium, m->beta = sc.beta, m->Lambda = sc.medium_thickness;
    col_scene_free(&sc);
    const char *const names[] = {"/series/time", m->channel ? "/series/L" : "/series/R"};
    static const size_t widths[] = {1, 1};
    double *v[2] = {NULL, NULL};
    COL_TRY(e, col_h5_read_table(run, names, widths, 2, 0, v, &m->n, e));
    m->t = v[0], m->size = v[1];
    if (m->n == 0) {
        free(v[0]), free(v[1]);
        return COL_FAIL(e, "%s: the run has no series samples to start the theory from", run);
    }
    const double chi = col_chi(m->theta1);
    for (size_t k = 0; k < m->n; k++) m->size[k] /= chi;
    return 0;
}

/* "key": value, (or the last one without the comma), null when not finite */
static void json_num(const char *key, double v, int last) { colony_json_printf("\"%s\": %.10g%s", key, v, last ? "" : ", "); }

int colony_cmd_theory(int argc, char **argv)
{
    const char *what = NULL, *from = NULL;
    double theta1 = 1e-2, beta = 0.75, Lambda = 5, kappa = NAN, R0 = NAN, L0 = NAN, Rs = 8, t_end = NAN, t0 = NAN;
    double lmin = NAN, lmax = NAN, width = 250, yI = 4, from_size = NAN, t_start = NAN;
    int channel = 0, medium = 0, n = 200, json = 0, scene_medium = -1; /* -1: no scene */
    const char *medium_opt = NULL; /* the first of --beta, --Lambda, --kappa given */
    const char *model_opt = NULL;  /* the first of --theta1, --R0, --L0, --channel, --scene given: --from sets them */
    int kappa_given = 0;
    col_err e = {0};
    colony_opts o;
    colony_opts_init(&o, "colony theory", argc, argv);
    while (colony_opts_next(&o)) {
        /* the numbers: all positive */
        const int is_medium = colony_opt(&o, "--beta", NULL) || colony_opt(&o, "--Lambda", NULL) || colony_opt(&o, "--kappa", NULL);
        if (is_medium && !medium_opt) medium_opt = o.name;
        if (colony_opt(&o, "--kappa", NULL)) kappa_given = 1;
        if (!model_opt && (colony_opt(&o, "--theta1", NULL) || colony_opt(&o, "--R0", NULL) || colony_opt(&o, "--L0", NULL) ||
                           colony_opt(&o, "--channel", NULL) || colony_opt(&o, "--scene", NULL)))
            model_opt = o.name;
        double *dst = colony_opt(&o, "--theta1", NULL) ? &theta1 : colony_opt(&o, "--beta", NULL) ? &beta
                    : colony_opt(&o, "--Lambda", NULL) ? &Lambda : colony_opt(&o, "--kappa", NULL) ? &kappa
                    : colony_opt(&o, "--R0", NULL) ? &R0 : colony_opt(&o, "--L0", NULL) ? &L0
                    : colony_opt(&o, "--R", NULL) || colony_opt(&o, "--L", NULL) ? &Rs
                    : colony_opt(&o, "--t-end", NULL) ? &t_end : colony_opt(&o, "--lambda-min", NULL) ? &lmin
                    : colony_opt(&o, "--lambda-max", NULL) ? &lmax : colony_opt(&o, "--yI", NULL) ? &yI : NULL;
        if (dst) {
            colony_opt_num(&o, dst, COLONY_POSITIVE);
        } else if (colony_opt(&o, "--t0", NULL)) {
            colony_opt_num(&o, &t0, COLONY_NONNEG);
        } else if (colony_opt(&o, "--from-size", NULL)) {
            colony_opt_num(&o, &from_size, COLONY_POSITIVE);
        } else if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "--json", NULL)) {
            json = 1;
        } else if (colony_opt(&o, "--channel", NULL)) {
            channel = 1;
        } else if (colony_opt(&o, "--medium", NULL)) {
            medium = 1;
        } else if (colony_opt(&o, "--points", NULL)) {
            colony_opt_int(&o, &n, 2, 10000000);
        } else if (colony_opt(&o, "--from", NULL)) {
            from = colony_opt_str(&o);
        } else if (colony_opt(&o, "--scene", NULL)) {
            const char *path = colony_opt_str(&o);
            col_scene sc;
            if (!path) break;
            if (col_scene_load(&sc, path, NULL, 0, &e)) {
                col_err_print(&e, "colony");
                return 2;
            }
            theta1 = sc.theta1;
            scene_medium = sc.has_medium;
            if (sc.has_medium) medium = 1, beta = sc.beta, Lambda = sc.medium_thickness > 0 ? sc.medium_thickness : Lambda;
            if (sc.geometry == COL_GEOM_CHANNEL) width = sc.width, channel = 1;
            if (sc.t_end > 0 && isnan(t_end)) t_end = sc.t_end;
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
    const int t_end_given = !isnan(t_end); /* --t-end (with --from no scene can set it) */
    static const char *const whats[] = {"front", "channel", "profiles", "dispersion", "dispersion-eta", "growth", "fields", NULL};
    int wi = 0;
    while (whats[wi] && strcmp(whats[wi], what)) wi++;
    if (!whats[wi]) {
        fprintf(stderr, "colony theory: unknown WHAT '%s' (front, channel, profiles, dispersion, dispersion-eta, growth, fields)\n", what);
        return 2;
    }
    /* fields, like the dispersion relations, is the theory of a front against a medium: its options always apply */
    const int is_front = wi == 0, is_channel = wi == 1, is_disp = wi == 3 || wi == 4 || wi == 6, is_growth = wi == 5;
    /* --from: the run's model, and the theory started at its size and time */
    run_model rm = {0};
    size_t k0 = 0;
    if (kappa_given && wi != 4 && wi != 6) {
        fprintf(stderr, "colony theory %s: --kappa is Eq. (15)'s contrast: it goes with dispersion-eta and fields only\n", what);
        return 2;
    }
    if (from && model_opt) {
        fprintf(stderr, "colony theory: %s and --from: the run sets Theta1, its geometry, its initial size and its "
                        "medium; give one or the other\n", model_opt);
        return 2;
    }
    if (from && wi == 3) { /* dispersion: the run's Theta1, medium and width (the band a .. w) */
        if (colony_check_in("colony theory", &from, 1)) return 2;
        if (read_run_model(from, &rm, &e)) {
            return colony_fail(&e, "colony");
        }
        free(rm.t), free(rm.size);
        if (!rm.channel) {
            fprintf(stderr, "colony theory dispersion: %s is a free colony: Eq. (12) is the dispersion relation of a flat "
                            "front; give --theta1, --beta, --Lambda and the band (--lambda-max) instead\n", from);
            return 2;
        }
        if (!rm.medium) {
            fprintf(stderr, "colony theory dispersion: %s has no [medium]: Eq. (12) is the instability of a front pushing "
                            "one\n", from);
            return 2;
        }
        theta1 = rm.theta1, width = rm.width, channel = 1, scene_medium = 1, medium = 1, beta = rm.beta, Lambda = rm.Lambda;
    } else if (from) {
        if (!is_front && !is_channel && !is_growth) {
            fprintf(stderr, "colony theory: --from applies to front, channel, growth (a size against time) and dispersion "
                            "(a channel run's Eq. 12), not %s\n", what);
            return 2;
        }
        if (colony_check_in("colony theory", &from, 1)) return 2;
        if (read_run_model(from, &rm, &e)) {
            return colony_fail(&e, "colony");
        }
        if (rm.channel != (is_channel || is_growth)) {
            fprintf(stderr, "colony theory: %s is a %s run: use colony theory %s --from it\n", from, rm.channel ? "channel" : "free",
                    rm.channel ? "channel (or growth)" : "front");
            free(rm.t), free(rm.size);
            return 2;
        }
        theta1 = rm.theta1, width = rm.channel ? rm.width : width, channel = rm.channel;
        scene_medium = rm.medium;
        if (rm.medium) medium = 1, beta = rm.beta, Lambda = rm.Lambda;
        if (!isnan(t0) && !isnan(from_size)) {
            fprintf(stderr, "colony theory: --t0 and --from-size both name the point to match the run at: give one\n");
            free(rm.t), free(rm.size);
            return 2;
        }
        if (!isnan(t0)) {
            for (size_t k = 0; k < rm.n; k++)
                if (fabs(rm.t[k] - t0) < fabs(rm.t[k0] - t0)) k0 = k;
        } else { /* the first sample at the size asked (default 1 chi), or the last when the run never got there */
            const double want = isnan(from_size) ? 1 : from_size;
            while (k0 + 1 < rm.n && rm.size[k0] < want) k0++;
            if (rm.size[k0] < want)
                fprintf(stderr, "# %s never reaches %g chi (its largest size is %.4g chi): matched at its last sample\n", from,
                        want, rm.size[k0]);
        }
        t0 = rm.t[k0], t_start = rm.t[0];
        if (is_front) R0 = rm.size[k0];
        else L0 = rm.size[k0];
        if (isnan(t_end)) t_end = rm.t[rm.n - 1];
        if (rm.medium && (is_channel || is_growth)) colony_slab_warning(from);
        free(rm.t), free(rm.size);
    } else if (!isnan(t0) || !isnan(from_size)) {
        fprintf(stderr, "colony theory: %s needs --from RUN.h5 (the run whose size and clock it matches)\n",
                !isnan(t0) ? "--t0" : "--from-size");
        return 2;
    }
    /* the medium's options describe a passive medium: they mean nothing for a prediction without one */
    if (medium_opt && is_front) {
        fprintf(stderr, "colony theory front: %s describes a passive medium, and the free colony's theory has none (a "
                        "free colony in a medium has no closed form, SPEC section 5): leave %s out\n", medium_opt, medium_opt);
        return 2;
    }
    if (medium_opt && !is_disp && !medium) {
        if (scene_medium == 0)
            fprintf(stderr, "colony theory: %s describes a passive medium, and %s has no [medium]: leave %s out\n", medium_opt,
                    from ? from : "the scene", medium_opt);
        else
            fprintf(stderr, "colony theory: %s describes a passive medium, and this %s prediction has none: give --medium "
                            "(channel, growth) or leave %s out\n", medium_opt, what, medium_opt);
        return 2;
    }
    if (scene_medium == 0 && is_disp) {
        fprintf(stderr, "colony theory %s: the scene has no [medium]: Eq. (12) is the instability of a front pushing "
                        "one\n", what);
        return 2;
    }
    if (medium && scene_medium == 0) {
        fprintf(stderr, "colony theory: --medium: %s has no [medium] section\n", from ? from : "the scene");
        return 2;
    }
    if (medium && is_front) {
        fprintf(stderr, "colony theory front: a free colony in a passive medium has no closed form here (SPEC section 5)%s\n",
                scene_medium == 1 ? ": the scene has a [medium]" : "");
        return 2;
    }
    if (medium && wi == 2) {
        fprintf(stderr, "colony theory profiles: the profiles are those without a medium; --medium does not apply\n");
        return 2;
    }
    if (isnan(t_end)) t_end = 10;
    if (isnan(t0)) t0 = 0;
    if (isnan(t_start)) t_start = t0;
    if (!(t_end > t_start)) {
        if (from)
            fprintf(stderr, "colony theory: the run's first sample t = %g is not before the end t = %g (%s)\n", t_start,
                    t_end, t_end_given ? "--t-end" : "the run's last sample");
        else
            fprintf(stderr, "colony theory: --t-end %g is not after the start t0 = %g\n", t_end, t0);
        return 2;
    }
    const double chi = col_chi(theta1);
    if (isnan(R0)) R0 = 0.5 / chi;               /* the single initial cell: R = (1/2)(1 + 1)/2 a (Methods) */
    if (isnan(L0)) L0 = COL_A_DAUGHTER / chi;     /* the initial row's centres */
    if (isnan(lmin)) lmin = 1 / chi;              /* lambda_min ~ a */
    if (isnan(lmax)) lmax = width / chi;          /* lambda_max ~ w */
    if (isnan(kappa)) kappa = 1 / beta;
    /* stdout is pure CSV (header, rows) or one JSON object; parameters and summaries go to stderr */
    fprintf(stderr, "# colony theory %s: theta1 = %g (chi = %g a, u0 = %g a/t*)%s", what, theta1, chi, col_u0(theta1),
            medium || is_disp ? "" : "\n");
    if ((wi == 4 || wi == 6) && kappa_given) /* the contrast given: beta does not enter */
        fprintf(stderr, ", kappa = %g, Lambda = %g\n", kappa, Lambda);
    else if (medium || is_disp)
        fprintf(stderr, ", beta = %g, Lambda = %g\n", beta, Lambda);
    if (from && wi == 3) fprintf(stderr, "# from %s: its Theta1, medium and width (%g a)\n", from, width);
    else if (from)
        fprintf(stderr, "# from %s: matched at its size %.6g chi at t = %.6g t*, drawn over t = %.6g .. %.6g\n", from,
                is_front ? R0 : L0, t0, t_start, t_end);
    int rc = 0;
    double *t = malloc(n * sizeof *t), *tau = malloc(n * sizeof *tau), *S = malloc(n * sizeof *S);
    if (!t || !tau || !S) {
        free(t), free(tau), free(S);
        fprintf(stderr, "colony theory: out of memory for %d points\n", n);
        return 1;
    }
    for (int k = 0; k < n; k++) t[k] = t_start + (t_end - t_start) * k / (n - 1), tau[k] = t[k] - t0;
    if (is_front) {
        if (col_th_front(R0, tau, (size_t)n, S, &e)) rc = 1;
        else if (json) {
            printf("{\"what\": \"front\", \"geometry\": \"free\", "), json_num("theta1", theta1, 0), json_num("chi", chi, 0);
            json_num("u0", col_u0(theta1), 0), json_num("t0", t0, 0), json_num("size0", R0, 0), json_num("t_final", t_end, 0);
            json_num("size_final", S[n - 1], 0), json_num("speed_final", col_th_front_speed(S[n - 1]), 0);
            printf("\"units\": {\"theta1\": \"1\", \"chi\": \"a\", \"u0\": \"a/t*\", \"t0\": \"t*\", \"size0\": \"chi\", "
                   "\"t_final\": \"t*\", \"size_final\": \"chi\", \"speed_final\": \"u0\"}}\n");
        } else {
            printf("t[t*],size[chi],speed[u0]\n");
            for (int k = 0; k < n; k++) printf("%.10g,%.10g,%.10g\n", t[k], S[k], col_th_front_speed(S[k]));
        }
    } else if (is_channel || is_growth) {
        /* L(t): the closed form, or with a passive slab the ODE dL/dt = u0 (1 - q_I) tanh(L/chi) */
        for (int k = 0; k < n; k++) S[k] = col_th_channel_L(L0, tau[k]);
        col_th_band b = {0};
        if (medium && col_th_channel_medium(L0, beta, Lambda, tau, (size_t)n, S, &e)) rc = 1;
        else if (is_growth && medium && col_th_band_max(beta, Lambda, lmin, lmax, &b, &e)) rc = 1;
        else if (json) {
            printf("{\"what\": \"%s\", \"geometry\": \"channel\", \"medium\": %s, ", what, medium ? "true" : "false");
            json_num("theta1", theta1, 0), json_num("chi", chi, 0), json_num("u0", col_u0(theta1), 0);
            if (medium) json_num("beta", beta, 0), json_num("Lambda", Lambda, 0);
            json_num("t0", t0, 0), json_num("size0", L0, 0), json_num("t_final", t_end, 0), json_num("size_final", S[n - 1], 0);
            const double v = medium ? col_th_channel_speed_medium(S[n - 1], beta, Lambda) : col_th_channel_speed(S[n - 1]);
            json_num("speed_final", v, 0);
            if (is_growth) {
                json_num("g_final", col_th_g_flat(S[n - 1], beta, Lambda, medium), 0);
                json_num("two_sigma_max", medium ? 2 * b.sigma_max : NAN, 0);
                printf("\"regime\": \"%s\", ", medium ? col_th_regime_name(b.regime) : "no medium");
            }
            printf("\"units\": {\"theta1\": \"1\", \"chi\": \"a\", \"u0\": \"a/t*\", %s\"t0\": \"t*\", \"size0\": \"chi\", "
                   "\"t_final\": \"t*\", \"size_final\": \"chi\", \"speed_final\": \"u0\"%s}}\n",
                   medium ? "\"beta\": \"1\", \"Lambda\": \"chi\", " : "", is_growth ? ", \"g_final\": \"nu/a\", \"two_sigma_max\": \"nu/a\"" : "");
        } else if (is_channel) {
            printf("t[t*],size[chi],speed[u0]\n");
            for (int k = 0; k < n; k++)
                printf("%.10g,%.10g,%.10g\n", t[k], S[k], medium ? col_th_channel_speed_medium(S[k], beta, Lambda) : col_th_channel_speed(S[k]));
        } else {
            printf("t[t*],size[chi],g[nu/a],enhancement\n");
            for (int k = 0; k < n; k++)
                printf("%.10g,%.10g,%.10g,%.10g\n", t[k], S[k], col_th_g_flat(S[k], beta, Lambda, medium),
                       medium ? exp(2 * b.sigma_max * tau[k]) : 1.0);
        }
        if (!rc && is_growth && medium)
            fprintf(stderr, "# Delta g ~ exp(2 sigma_max t) with 2 sigma_max = %.6g nu/a (%s)\n", 2 * b.sigma_max,
                    col_th_regime_name(b.regime));
        else if (!rc && is_growth)
            fprintf(stderr, "# no medium: a flat front has no unstable mode (enhancement 1); give --medium or a scene with one\n");
    } else if (wi == 2) {
        if (json) {
            printf("{\"what\": \"profiles\", \"geometry\": \"%s\", ", channel ? "channel" : "free"), json_num("size", Rs, 0);
            double pc, uc, pe, ue;
            if (channel) col_th_profile_channel(0, Rs, &pc, &uc), col_th_profile_channel(Rs, Rs, &pe, &ue);
            else col_th_profile_free(0, Rs, &pc, &uc), col_th_profile_free(Rs, Rs, &pe, &ue);
            json_num("p_centre", pc, 0), json_num("u_front", ue, 0);
            printf("\"units\": {\"size\": \"chi\", \"p_centre\": \"p_c\", \"u_front\": \"u0\"}}\n");
        } else {
            printf("r[chi],p[p_c],u[u0],d[d_c]\n");
            for (int k = 0; k < n; k++) {
                const double r = Rs * k / (n - 1);
                double p, u;
                if (channel) col_th_profile_channel(r, Rs, &p, &u);
                else col_th_profile_free(r, Rs, &p, &u);
                printf("%.10g,%.10g,%.10g,%.10g\n", r, p, u, p); /* linear closure: d/d_c = p/p_c (Eq. (7)) */
            }
        }
    } else if (wi == 6) {
        col_th_fields f0;
        col_th_interface_fields(yI, yI, Lambda, kappa, &f0);
        const double y0 = yI > 4 ? yI - 4 : 0, y1 = yI + Lambda;
        if (json) {
            printf("{\"what\": \"fields\", "), json_num("kappa", kappa, 0), json_num("Lambda", Lambda, 0);
            json_num("yI", yI, 0), json_num("q_interface", f0.q_interface, 0);
            printf("\"units\": {\"kappa\": \"1\", \"Lambda\": \"chi\", \"yI\": \"chi\", \"q_interface\": \"q_c\"}}\n");
        } else {
            printf("y[chi],q[q_c],p_mech[q_c],p_nutrient[q_c],n[n0]\n");
            for (int k = 0; k < n; k++) {
                const double y = y0 + (y1 - y0) * k / (n - 1);
                col_th_fields f;
                col_th_interface_fields(y, yI, Lambda, kappa, &f);
                if (isnan(f.p_nutrient)) printf("%.10g,%.10g,%.10g,,%.10g\n", y, f.q, f.p_mech, f.n);
                else printf("%.10g,%.10g,%.10g,%.10g,%.10g\n", y, f.q, f.p_mech, f.p_nutrient, f.n);
            }
        }
        fprintf(stderr, "# interface at y_I = %g chi, Lambda = %g chi beyond it, kappa = %g: q_I = %.6g q_c\n", yI, Lambda, kappa,
                f0.q_interface);
    } else {
        const int eta = wi == 4;
        col_th_band b;
        if (col_th_band_max(beta, Lambda, lmin, lmax, &b, &e)) {
            rc = 1;
        } else if (json) {
            printf("{\"what\": \"%s\", ", what), json_num("theta1", theta1, 0), json_num("chi", chi, 0);
            json_num("beta", beta, 0), json_num("Lambda", Lambda, 0);
            if (eta) json_num("kappa", kappa, 0);
            json_num("lambda_min", b.lam_min, 0), json_num("lambda_max", b.lam_max, 0);
            json_num("sigma_max", b.sigma_max, 0), json_num("lambda_star", b.lam_star, 0);
            json_num("lambda_star_a", b.lam_star * chi, 0);
            printf("\"regime\": \"%s\", \"units\": {\"theta1\": \"1\", \"chi\": \"a\", \"beta\": \"1\", \"Lambda\": \"chi\", %s"
                   "\"lambda_min\": \"chi\", \"lambda_max\": \"chi\", \"sigma_max\": \"nu/a\", \"lambda_star\": \"chi\", "
                   "\"lambda_star_a\": \"a\"}}\n", col_th_regime_name(b.regime), eta ? "\"kappa\": \"1\", " : "");
        } else {
            printf(eta ? "lambda[chi],sigma_eta0[nu/a],sigma_eta1[nu/a]\n" : "lambda[chi],sigma[nu/a]\n");
            for (int k = 0; k < n; k++) {
                const double lam = lmin * pow(lmax / lmin, (double)k / (n - 1));
                if (eta) printf("%.10g,%.10g,%.10g\n", lam, col_th_sigma_eta(lam, 1 / beta, Lambda, 0), col_th_sigma_eta(lam, kappa, Lambda, 1));
                else printf("%.10g,%.10g\n", lam, col_th_sigma(lam, beta, Lambda));
            }
        }
        if (!rc)
            fprintf(stderr, "# band lambda' in (%g, %g): sigma_max = %.6g nu/a at lambda' = %.6g (lambda = %.4g a): %s%s\n",
                    b.lam_min, b.lam_max, b.sigma_max, b.lam_star, b.lam_star * chi, col_th_regime_name(b.regime),
                    eta ? " (Eq. (12))" : "");
    }
    if (rc) col_err_print(&e, "colony");
    free(t), free(tau), free(S);
    return rc;
}
