/* colony analyze: measure from a run what the theory predicts, in the theory's units (chi, u0, d_c, p_c),
 * with the prediction beside each measurement; CSV on stdout, or the headline numbers as JSON. */
#include "app.h"
#include "colony_theory.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *f)
{
    fprintf(f,
            "usage: colony analyze RUN.h5 WHAT [--json] [--frame K | --at X] [--window T]\n"
            "\n"
            "WHAT:\n"
            "  front     R(t)/chi (free) or L(t)/chi (channel) and its smoothed derivative / u0, with the theory's\n"
            "            speed u0 I1/I0(R/chi) or u0 tanh(L/chi) at the same size: t, size, speed, speed_theory\n"
            "  growth    A(t), dA/dt and g = dA/dt / (w chi) (channel; nu/a): t, A, dAdt, g, g_theory\n"
            "  profiles  binned d/d_c, u/u0, p/p_c and sigma/p_c of one frame against the Bessel (free) or\n"
            "            cosh (channel) solution at the frame's size: r, count, d, u, p, sxx, sxy, syy, d_theory,\n"
            "            u_theory. Needs [output] profiles.\n"
            "  rings     ring spacing of the radial cell-size modulation in the last frame (periodogram peak of\n"
            "            the mean radius in 0.5 a annuli over 0.3 R .. R - 1 a) and the cycle time t_c of front\n"
            "            cells from the division log (cells born within 1 a of the front): spacing, u0 t_c and\n"
            "            both over chi (1 - 1/sqrt 2) (free colonies)\n"
            "  fingers   front height along x (channel: highest active centre in 1 a columns) or front radius\n"
            "            along the angle (free: 1 a arcs), its Fourier modes: mode, wavelength, amplitude; --json:\n"
            "            the selected mode (number of fingers; 0 when no mode of wavelength >= 4 a exceeds 3 x the\n"
            "            median amplitude), its wavelength in a and chi, amplitude, roughness\n"
            "\n"
            "  --json      print the headline numbers as one JSON object instead of the CSV\n"
            "  --frame K   profiles: frame index (negative from the end; default last)\n"
            "  --at X      profiles: the frame whose R/chi (L/chi) is closest to X\n"
            "  --window T  front/growth: half-width in t* of the local linear fit for derivatives (default 0.2)\n");
}

/* Print one JSON object; values that are not finite become null (JSON has no NaN). */
static void json_out(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void json_out(const char *fmt, ...)
{
    char buf[4096], out[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    size_t o = 0;
    for (const char *p = buf; *p && o + 8 < sizeof out;) {
        const char *q = p[0] == ':' && p[1] == ' ' ? p + 2 : NULL;
        if (q && *q == '-') q++;
        if (q && (!strncmp(q, "nan", 3) || !strncmp(q, "inf", 3))) {
            memcpy(out + o, ": null", 6), o += 6;
            p = q + 3;
            continue;
        }
        out[o++] = *p++;
    }
    out[o] = 0;
    fputs(out, stdout);
}

/* slope of y(t) by least squares over |t - t_k| <= w */
static double local_slope(const double *t, const double *y, size_t n, size_t k, double w)
{
    double s0 = 0, st = 0, sy = 0, stt = 0, sty = 0;
    for (size_t j = 0; j < n; j++) {
        if (fabs(t[j] - t[k]) > w) continue;
        s0++, st += t[j], sy += y[j], stt += t[j] * t[j], sty += t[j] * y[j];
    }
    const double den = s0 * stt - st * st;
    return s0 >= 3 && den > 0 ? (s0 * sty - st * sy) / den : NAN;
}

/* Periodogram peak wavelength of y (n samples spaced h), Hann window, over wavelengths [lmin, lmax]. */
double colony_spectral_peak(const double *y, size_t n, double h, double lmin, double lmax)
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

static int analyze_rings(const char *run, double chi, double u0, int json, col_err *e)
{
    col_frame fr;
    if (col_h5_read_frame(run, -1, &fr, e)) {
        col_err_print(e, "colony");
        return 1;
    }
    if (fr.channel) {
        fprintf(stderr, "colony analyze rings: free colonies only\n");
        col_frame_free(&fr);
        return 2;
    }
    double cx = 0, cy = 0, R = 0;
    size_t na = 0;
    for (size_t i = 0; i < fr.n; i++)
        if (!fr.type[i]) cx += fr.pos[2 * i], cy += fr.pos[2 * i + 1], na++;
    cx /= na, cy /= na;
    for (size_t i = 0; i < fr.n; i++)
        if (!fr.type[i]) R = fmax(R, hypot(fr.pos[2 * i] - cx, fr.pos[2 * i + 1] - cy));
    const double h = 0.5, r0 = 0.3 * R, r1 = R - 1;
    const size_t nb = r1 > r0 + 8 * h ? (size_t)((r1 - r0) / h) : 0;
    double *sum = calloc(nb + 1, sizeof *sum), *cnt = calloc(nb + 1, sizeof *cnt);
    int rc = 1;
    if (!sum || !cnt || nb == 0) {
        fprintf(stderr, "colony analyze rings: colony too small (R = %.3g a)\n", R);
        goto out;
    }
    for (size_t i = 0; i < fr.n; i++) {
        if (fr.type[i]) continue;
        const double r = hypot(fr.pos[2 * i] - cx, fr.pos[2 * i + 1] - cy);
        if (r < r0 || r >= r0 + nb * h) continue;
        const size_t b = (size_t)((r - r0) / h);
        sum[b] += fr.radius[i], cnt[b]++;
    }
    size_t m = 0;
    for (size_t b = 0; b < nb; b++)
        if (cnt[b] > 0) sum[m++] = sum[b] / cnt[b]; /* empty annuli are rare and only near r0 of tiny colonies */
    const double spacing = colony_spectral_peak(sum, m, h, 2.0, 0.5 * (r1 - r0));
    /* cycle times of front cells: a cell born within 1 a of the front, t_c = its daughters' birth - its birth */
    double *dt = NULL, *did = NULL, *dpar = NULL, *dpos = NULL, *st = NULL, *sR = NULL;
    size_t nd, ns, w;
    if (col_h5_read_dataset(run, "/divisions/time", &dt, &nd, &w, e) || col_h5_read_dataset(run, "/divisions/id", &did, &nd, &w, e) ||
        col_h5_read_dataset(run, "/divisions/parent", &dpar, &nd, &w, e) ||
        col_h5_read_dataset(run, "/divisions/position", &dpos, &nd, &w, e) || col_h5_read_dataset(run, "/series/time", &st, &ns, &w, e) ||
        col_h5_read_dataset(run, "/series/R", &sR, &ns, &w, e)) {
        col_err_print(e, "colony");
        goto out2;
    }
    /* ids are dense integers: index the birth rows by id */
    double maxid = 0;
    for (size_t k = 0; k < nd; k++) maxid = fmax(maxid, did[k]);
    long *row = malloc(((size_t)maxid + 2) * sizeof *row);
    if (!row) goto out2;
    for (size_t k = 0; k <= (size_t)maxid + 1; k++) row[k] = -1;
    for (size_t k = 0; k < nd; k++) row[(size_t)did[k]] = (long)k;
    double tsum = 0;
    size_t tn = 0, j = 0;
    for (size_t k = 0; k < nd; k += 2) { /* two rows per division: the first daughter's */
        const double p = dpar[k];
        if (p < 0 || p > maxid || row[(size_t)p] < 0) continue;
        const size_t b = (size_t)row[(size_t)p]; /* the mother's own birth row */
        const double tb = dt[b], rb = hypot(dpos[2 * b] - cx, dpos[2 * b + 1] - cy);
        while (j + 1 < ns && st[j + 1] <= tb) j++;
        if (rb >= sR[j] - 1 && sR[j] > 2 * chi) tsum += dt[k] - tb, tn++; /* front cells, once R > 2 chi */
    }
    free(row);
    const double tc = tn ? tsum / tn : NAN, ref = chi * (1 - COL_A_DAUGHTER);
    if (json)
        json_out("{\"what\": \"rings\", \"R\": %.10g, \"chi\": %.10g, \"spacing\": %.10g, \"t_c\": %.10g, \"cycles\": %zu, "
               "\"u0_tc\": %.10g, \"spacing_over_ref\": %.10g, \"u0_tc_over_ref\": %.10g, \"spacing_over_u0_tc\": %.10g}\n",
               R, chi, spacing, tc, tn, u0 * tc, spacing / ref, u0 * tc / ref, spacing / (u0 * tc));
    else
        printf("R,chi,spacing,t_c,cycles,u0_tc,spacing_over_ref,u0_tc_over_ref\n%.10g,%.10g,%.10g,%.10g,%zu,%.10g,%.10g,%.10g\n", R, chi,
               spacing, tc, tn, u0 * tc, spacing / ref, u0 * tc / ref);
    rc = 0;
out2:
    free(dt), free(did), free(dpar), free(dpos), free(st), free(sR);
out:
    free(sum), free(cnt);
    col_frame_free(&fr);
    return rc;
}

static int analyze_fingers(const char *run, long frame, double chi, int json, col_err *e)
{
    col_frame fr;
    if (col_h5_read_frame(run, frame, &fr, e)) {
        col_err_print(e, "colony");
        return 1;
    }
    double cx = 0, cy = 0, R = 0;
    size_t na = 0;
    for (size_t i = 0; i < fr.n; i++)
        if (!fr.type[i]) cx += fr.pos[2 * i], cy += fr.pos[2 * i + 1], na++;
    if (na) cx /= na, cy /= na;
    for (size_t i = 0; i < fr.n; i++)
        if (!fr.type[i]) R = fmax(R, hypot(fr.pos[2 * i] - cx, fr.pos[2 * i + 1] - cy));
    /* the front: per column (channel) or arc (free) of about 1 a, the outermost active centre */
    const double span = fr.channel ? fr.width : 2 * M_PI * R;
    const size_t nb = span >= 8 ? (size_t)span : 8;
    double *h = malloc(nb * sizeof *h);
    int rc = 1;
    if (!h || na == 0) goto out;
    for (size_t b = 0; b < nb; b++) h[b] = NAN;
    for (size_t i = 0; i < fr.n; i++) {
        if (fr.type[i]) continue;
        const double x = fr.pos[2 * i], y = fr.pos[2 * i + 1];
        double u, v;
        if (fr.channel) u = x / fr.width, v = y;
        else u = (atan2(y - cy, x - cx) + M_PI) / (2 * M_PI), v = hypot(x - cx, y - cy);
        size_t b = (size_t)(u * nb);
        if (b >= nb) b = nb - 1;
        if (!(h[b] >= v)) h[b] = v;
    }
    /* empty columns (narrow gaps between fingers) take the lowest height seen: they are troughs */
    double hmin = INFINITY, mean = 0;
    for (size_t b = 0; b < nb; b++)
        if (!isnan(h[b])) hmin = fmin(hmin, h[b]);
    for (size_t b = 0; b < nb; b++) mean += (h[b] = isnan(h[b]) ? hmin : h[b]);
    mean /= nb;
    double rough = 0;
    for (size_t b = 0; b < nb; b++) rough += (h[b] - mean) * (h[b] - mean);
    rough = sqrt(rough / nb);
    if (!json) printf("mode,wavelength,amplitude\n");
    /* Fourier modes of the periodic front; a finger pattern is a mode with a wavelength of at least 4 a
     * (shorter ones are the cells themselves) standing clear of the rest: above 3 times the median
     * amplitude (for white noise the largest of N modes exceeds the median by about sqrt(ln N / ln 2),
     * 2.4 for N = 100; 3 leaves a margin). Otherwise the front has no selected mode: fingers = 0. */
    const size_t nm = nb / 2;
    double *amps = malloc((nm + 1) * sizeof *amps), *sorted = malloc((nm + 1) * sizeof *sorted);
    if (!amps || !sorted) {
        free(amps), free(sorted);
        goto out;
    }
    for (size_t m = 1; m <= nm; m++) {
        double re = 0, im = 0;
        for (size_t b = 0; b < nb; b++) re += (h[b] - mean) * cos(2 * M_PI * m * b / nb), im += (h[b] - mean) * sin(2 * M_PI * m * b / nb);
        amps[m] = sorted[m - 1] = 2 * hypot(re, im) / nb;
        if (!json) printf("%zu,%.10g,%.10g\n", m, span / m, amps[m]);
    }
    for (size_t i = 1; i < nm; i++) /* insertion sort: nm is small */
        for (size_t j = i; j > 0 && sorted[j - 1] > sorted[j]; j--) {
            const double tmpv = sorted[j];
            sorted[j] = sorted[j - 1], sorted[j - 1] = tmpv;
        }
    const double median = nm ? sorted[nm / 2] : 0;
    int best = 0;
    double abest = 0;
    for (size_t m = 1; m <= nm; m++)
        if (span / m >= 4 && amps[m] > abest) abest = amps[m], best = (int)m;
    if (!(abest > 3 * median)) best = 0;
    free(amps), free(sorted);
    if (json)
        json_out("{\"what\": \"fingers\", \"geometry\": \"%s\", \"t\": %.10g, \"front_mean\": %.10g, \"roughness\": %.10g, "
               "\"fingers\": %d, \"wavelength\": %.10g, \"wavelength_chi\": %.10g, \"amplitude\": %.10g, \"median_amplitude\": %.10g}\n",
               fr.channel ? "channel" : "free", fr.t, mean, rough, best, best ? span / best : NAN, best ? span / best / chi : NAN,
               best ? abest : NAN, median);
    else if (best)
        fprintf(stderr, "# selected mode %d: wavelength %.4g a = %.4g chi, amplitude %.4g a (median of all modes %.3g a), roughness %.4g a\n",
                best, span / best, span / best / chi, abest, median, rough);
    else
        fprintf(stderr, "# no selected mode: the largest mode of wavelength >= 4 a is within 3 x the median amplitude %.3g a "
                        "(roughness %.4g a)\n", median, rough);
    rc = 0;
out:
    free(h);
    col_frame_free(&fr);
    return rc;
}

int colony_cmd_analyze(int argc, char **argv)
{
    const char *args[2] = {NULL, NULL}; /* RUN.h5 WHAT */
    int json = 0;
    long frame = -1;
    double at = NAN, window = 0.2;
    colony_opts o;
    colony_opts_init(&o, "colony analyze", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "--json", NULL)) json = 1;
        else if (colony_opt(&o, "--frame", NULL)) colony_opt_frame(&o, &frame);
        else if (colony_opt(&o, "--at", NULL)) colony_opt_num(&o, &at, COLONY_NONNEG);
        else if (colony_opt(&o, "--window", NULL)) colony_opt_num(&o, &window, COLONY_POSITIVE);
        else if (!colony_opt_operand(&o, args, 2, "RUN.h5 WHAT")) colony_opt_unknown(&o);
    }
    if (o.err) return 2;
    if (!args[1]) {
        usage(stderr);
        return 2;
    }
    const char *run = args[0], *what = args[1];
    col_err e = {0};
    col_frame last;
    if (col_h5_read_frame(run, -1, &last, &e)) {
        col_err_print(&e, "colony");
        return 1;
    }
    const double chi = col_chi(last.theta1), u0 = col_u0(last.theta1);
    const int channel = last.channel;
    const double width = last.width;
    col_frame_free(&last);
    /* the medium's parameters come from the run's own scene */
    int medium = 0;
    double mbeta = 1, mLambda = 1;
    {
        char *src = NULL, *ov = NULL;
        col_scene sc;
        if (col_h5_read_scene(run, &src, &ov, &e) == 0 && col_scene_load_text(&sc, run, src, ov, NULL, 0, &e) == 0) {
            medium = sc.has_medium, mbeta = sc.beta, mLambda = sc.medium_thickness;
            col_scene_free(&sc);
        }
        free(src), free(ov);
    }
    if (medium && !channel)
        fprintf(stderr, "# this free colony has a passive medium: the theory columns are left empty (no closed form here)\n");
    int rc = 1;
    double *t = NULL, *S = NULL, *A = NULL;
    size_t n = 0, n2 = 0, wdt = 1;
    if (!strcmp(what, "front") || !strcmp(what, "growth")) {
        if (col_h5_read_dataset(run, "/series/time", &t, &n, &wdt, &e) ||
            col_h5_read_dataset(run, channel ? "/series/L" : "/series/R", &S, &n2, &wdt, &e) ||
            col_h5_read_dataset(run, "/series/area", &A, &n2, &wdt, &e)) {
            col_err_print(&e, "colony");
            goto done;
        }
        if (!strcmp(what, "front")) {
            double smax = 0;
            for (size_t k = 0; k < n; k++) smax = fmax(smax, S[k] / chi);
            /* late speed: one fit over the last third of the size range, theory averaged over the same samples */
            double s0 = 0, st = 0, sy = 0, stt = 0, sty = 0, th = 0;
            if (!json) printf("t,size,speed,speed_theory\n");
            for (size_t k = 0; k < n; k++) {
                const double s = S[k] / chi, v = local_slope(t, S, n, k, window) / u0;
                const double vt = medium ? (channel ? col_th_channel_speed_medium(s, mbeta, mLambda) : NAN)
                                         : channel ? col_th_channel_speed(s) : col_th_front_speed(s);
                if (!json) printf("%.10g,%.10g,%.10g,%.10g\n", t[k], s, v, vt);
                if (s >= 2 * smax / 3) s0++, st += t[k], sy += S[k], stt += t[k] * t[k], sty += t[k] * S[k], th += vt;
            }
            const double late = s0 >= 3 ? (s0 * sty - st * sy) / (s0 * stt - st * st) / u0 : NAN;
            if (json)
                json_out("{\"what\": \"front\", \"geometry\": \"%s\", \"chi\": %.10g, \"u0\": %.10g, \"t_final\": %.10g, "
                       "\"size_final\": %.10g, \"late_speed\": %.10g, \"late_speed_theory\": %.10g, \"late_from_size\": %.10g}\n",
                       channel ? "channel" : "free", chi, u0, n ? t[n - 1] : 0.0, n ? S[n - 1] / chi : 0.0, late,
                       s0 ? th / s0 : NAN, 2 * smax / 3);
            else
                fprintf(stderr, "# late speed (size >= %.3g chi): %.4f u0, theory %.4f u0\n", 2 * smax / 3, late, s0 ? th / s0 : NAN);
        } else {
            double gsum = 0, gth = 0;
            size_t gn = 0;
            if (!json) printf("t,A,dAdt,g,g_theory\n");
            for (size_t k = 0; k < n; k++) {
                const double dA = local_slope(t, A, n, k, window);
                const double g = channel ? dA / (width * chi) : NAN, gt = channel ? col_th_g_flat(S[k] / chi, mbeta, mLambda, medium) : NAN;
                if (!json) printf("%.10g,%.10g,%.10g,%.10g,%.10g\n", t[k], A[k], dA, g, gt);
                if (channel && isfinite(g) && k >= 2 * n / 3) gsum += g, gth += gt, gn++;
            }
            if (json)
                json_out("{\"what\": \"growth\", \"geometry\": \"%s\", \"A_final\": %.10g, \"g_late\": %.10g, \"g_late_theory\": %.10g}\n",
                       channel ? "channel" : "free", n ? A[n - 1] : 0.0, gn ? gsum / gn : NAN, gn ? gth / gn : NAN);
        }
        rc = 0;
    } else if (!strcmp(what, "profiles")) {
        double *po = NULL, *lo = NULL, *hi = NULL, *cnt = NULL, *ov = NULL, *ve = NULL, *sxx = NULL, *sxy = NULL, *syy = NULL, *pr = NULL,
               *ft = NULL;
        size_t np, nb, nf, w1;
        int bad = col_h5_read_dataset(run, "/profiles/offset", &po, &np, &w1, &e) || col_h5_read_dataset(run, "/profiles/lo", &lo, &nb, &w1, &e) ||
                  col_h5_read_dataset(run, "/profiles/hi", &hi, &nb, &w1, &e) || col_h5_read_dataset(run, "/profiles/count", &cnt, &nb, &w1, &e) ||
                  col_h5_read_dataset(run, "/frames/time", &ft, &nf, &w1, &e);
        if (!bad) {
            /* optional fields: missing ones print as NaN */
            col_err ig;
            if (col_h5_read_dataset(run, "/profiles/overlap", &ov, &nb, &w1, &ig)) ov = NULL;
            if (col_h5_read_dataset(run, "/profiles/velocity", &ve, &nb, &w1, &ig)) ve = NULL;
            if (col_h5_read_dataset(run, "/profiles/sigma_xx", &sxx, &nb, &w1, &ig)) sxx = NULL;
            if (col_h5_read_dataset(run, "/profiles/sigma_xy", &sxy, &nb, &w1, &ig)) sxy = NULL;
            if (col_h5_read_dataset(run, "/profiles/sigma_yy", &syy, &nb, &w1, &ig)) syy = NULL;
            if (col_h5_read_dataset(run, "/profiles/pressure", &pr, &nb, &w1, &ig)) pr = NULL;
        }
        long K = frame < 0 ? (long)np - 1 + frame : frame;
        col_frame fr = {0};
        if (bad) {
            col_err_print(&e, "colony");
        } else if (!isnan(at)) { /* the frame whose size is closest to at chi */
            double best = INFINITY;
            for (long k = 0; k + 1 < (long)np; k++) {
                col_frame f2;
                if (col_h5_read_frame(run, k, &f2, &e)) break;
                const double sz = colony_frame_size(&f2) / chi;
                if (fabs(sz - at) < best) best = fabs(sz - at), K = k;
                col_frame_free(&f2);
            }
        }
        if (!bad && (K < 0 || K + 1 >= (long)np)) {
            fprintf(stderr, "colony analyze: frame %ld has no profiles (%zu frames)\n", K, np ? np - 1 : 0);
            bad = 1;
        }
        if (!bad && col_h5_read_frame(run, K, &fr, &e)) {
            col_err_print(&e, "colony");
            bad = 1;
        }
        if (!bad) {
            const double size = colony_frame_size(&fr) / chi;
            const double pc = 1 / (2 * M_PI * fr.theta2); /* p_c = K rho d_c / (2 pi a rho0), Eq. (7), K = a = 1 */
            double ed = 0, eu = 0;
            int ne = 0;
            if (!json) printf("r,count,d,u,p,sxx,sxy,syy,d_theory,u_theory\n");
            for (size_t b = (size_t)po[K]; b < (size_t)po[K + 1]; b++) {
                const double r = 0.5 * (lo[b] + hi[b]) / chi;
                double pt, ut;
                if (channel) col_th_profile_channel(r, size, &pt, &ut);
                else col_th_profile_free(r, size, &pt, &ut);
                const double d = ov ? ov[b] * fr.theta2 : NAN, u = ve ? ve[b] / u0 : NAN;
                if (!json)
                    printf("%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", r, cnt[b], d, u, pr ? pr[b] / pc : NAN,
                           sxx ? sxx[b] / pc : NAN, sxy ? sxy[b] / pc : NAN, syy ? syy[b] / pc : NAN, pt, ut);
                if (cnt[b] >= 5 && r <= size) ed += (d - pt) * (d - pt), eu += (u - ut) * (u - ut), ne++;
            }
            if (json)
                json_out("{\"what\": \"profiles\", \"frame\": %ld, \"t\": %.10g, \"size\": %.10g, \"bins\": %d, \"rms_d\": %.10g, "
                       "\"rms_u\": %.10g}\n", K, fr.t, size, ne, ne ? sqrt(ed / ne) : NAN, ne ? sqrt(eu / ne) : NAN);
            else
                fprintf(stderr, "# frame %ld, t = %.4g, size %.3f chi: rms(d/d_c - theory) = %.4f, rms(u/u0 - theory) = %.4f over %d bins\n", K,
                        fr.t, size, ne ? sqrt(ed / ne) : NAN, ne ? sqrt(eu / ne) : NAN, ne);
            rc = 0;
        }
        col_frame_free(&fr);
        free(po), free(lo), free(hi), free(cnt), free(ov), free(ve), free(sxx), free(sxy), free(syy), free(pr), free(ft);
    } else if (!strcmp(what, "rings")) {
        rc = analyze_rings(run, chi, u0, json, &e);
    } else if (!strcmp(what, "fingers")) {
        rc = analyze_fingers(run, frame, chi, json, &e);
    } else {
        fprintf(stderr, "colony analyze: unknown WHAT '%s' (front, growth, profiles, rings, fingers)\n", what);
        rc = 2;
    }
done:
    free(t), free(S), free(A);
    return rc;
}
