/* colony analyze: measure from a run what the theory predicts, in the theory's units (chi, u0, d_c, p_c),
 * with the prediction beside each measurement; CSV on stdout, or the headline numbers as JSON. */
#include "app.h"
#include "sim/analysis.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *f)
{
    fprintf(f,
            "usage: colony analyze RUN.h5 WHAT [--json] [--frame K | --at X | --time T] [--window T] [--spectrum] [--boundaries]\n"
            "                             [--sizes]\n"
            "\n"
            "CSV on stdout: a header line names the columns, each with its unit in brackets (t[t*], size[chi] = R/chi\n"
            "or L/chi, speed[u0], g[nu/a], p[p_c], ...; none for counts and ratios), the names colony theory uses.\n"
            "\n"
            "WHAT:\n"
            "  front     R(t)/chi (free) or L(t)/chi (channel) and its smoothed derivative / u0, with the theory's\n"
            "            speed u0 I1/I0(R/chi) or u0 tanh(L/chi) at the same size:\n"
            "            t[t*], size[chi], speed[u0], speed_theory[u0]\n"
            "  growth    A(t), dA/dt and g = dA/dt / (w chi) (channel):\n"
            "            t[t*], A[a^2], dAdt[a^2/t*], g[nu/a], g_theory[nu/a]\n"
            "  profiles  binned d/d_c, u/u0, p/p_c and sigma/p_c of one frame against the Bessel (free) or\n"
            "            cosh (channel) solution at the frame's size: r[chi], count, d[d_c], u[u0], p[p_c],\n"
            "            sxx[p_c], sxy[p_c], syy[p_c], d_theory[d_c], u_theory[u0]. Needs [output] profiles.\n"
            "  rings     ring spacing of the radial cell-size modulation in the last frame (periodogram peak of\n"
            "            the mean radius in 0.5 a annuli over 0.3 R .. R - 1 a) and the cycle time t_c of front\n"
            "            cells from the division log (cells born within 1 a of the front): R[a], chi[a],\n"
            "            spacing[a], t_c[t*], cycles, u0_tc[a], and both over chi (1 - 1/sqrt 2) (free colonies)\n"
            "  fingers   front height along x (channel: highest active centre in 1 a columns) or front radius\n"
            "            along the angle (free: 1 a arcs), its Fourier modes: mode, wavelength[a], amplitude[a];\n"
            "            --json: the selected mode (number of fingers; 0 when no mode of wavelength >= 4 a exceeds\n"
            "            3 x the median amplitude), its wavelength in a and chi, amplitude, roughness; with a medium,\n"
            "            the passive particles infiltrated: centre more than 1 a below the front of its column\n"
            "  clones    lineages at the front in every frame (clone = the founder's id; [init] cells = disc, row or\n"
            "            block found a clone per cell): frame, t[t*], size[chi], clones (among all active cells; none\n"
            "            dies, so the founders), front_clones (of the outermost active cell of each 1 a column or\n"
            "            arc), sectors (neighbouring occupied columns of different clones, periodic; 1 when there\n"
            "            are none): sector coarsening as the front advances (gene surfing)\n"
            "\n"
            "  --json      print the headline numbers as one JSON object instead of the CSV (a \"units\" member\n"
            "              names each one's unit)\n"
            "  --frame K   profiles, fingers: frame index (negative from the end; default last)\n"
            "  --at X      profiles: the frame whose R/chi (L/chi) is closest to X\n"
            "  --time T    profiles: the frame whose time is closest to T t* (Fig. 1f: parameter sets at t = 5)\n"
            "  --window T  front/growth: half-width in t* of the local linear fit for derivatives (default 0.2)\n"
            "  --spectrum  fingers: the mode spectrum of every stored frame, for growth rates of the front's modes:\n"
            "              frame, t[t*], size[chi], mode, wavelength[a], wavelength[chi], amplitude[a], phase[rad]\n"
            "              (height ~ mean + sum amplitude cos(2 pi mode x / span - phase), x the columns' centres:\n"
            "              a seeded cosine, [init] cells = block, starts at phase pi mode / ncols)\n"
            "  --boundaries  clones: where the sectors meet, one row per boundary: frame, t[t*], size[chi],\n"
            "              position[a] (along the front: x in the channel, the arc from the angle -pi when free)\n"
            "  --sizes     rings: the radial profile of cell size in the last frame instead (Fig. 1d): the active\n"
            "              cells' mean radius in 0.5 a annuli about their centroid: r[a], r[chi], radius[a], count\n");
}

/* The last frame of a free colony for rings (and --sizes): 0, or the exit status with the message printed
 * (1 an unreadable run, 2 a channel run). */
static int read_free_frame(const char *run, col_frame *fr, col_err *e)
{
    if (col_h5_read_frame(run, -1, fr, e)) {
        return colony_fail(e, "colony");
    }
    if (fr->channel) {
        fprintf(stderr, "colony analyze rings: free colonies only\n");
        col_frame_free(fr);
        return 2;
    }
    return 0;
}

static int analyze_rings(const char *run, double chi, double u0, int json, col_err *e)
{
    col_frame fr;
    const int st = read_free_frame(run, &fr, e);
    if (st) return st;
    const col_cells cells = col_cells_of_frame(&fr);
    col_rings rg;
    double *dv[4] = {NULL}, *sv[2] = {NULL};
    int rc = 1;
    if (col_rings_spacing(&cells, &rg, e)) {
        fprintf(stderr, "colony analyze rings: %s\n", e->msg);
        goto out;
    }
    /* cycle times of front cells: a cell born within 1 a of the front, t_c = its daughters' birth - its birth */
    size_t nd, ns;
    static const char *const dn[] = {"/divisions/time", "/divisions/id", "/divisions/parent", "/divisions/position"};
    static const char *const sn[] = {"/series/time", "/series/R"};
    static const size_t dw[] = {1, 1, 1, 2}, sw[] = {1, 1};
    if (col_h5_read_table(run, dn, dw, 4, 0, dv, &nd, e) || col_h5_read_table(run, sn, sw, 2, 0, sv, &ns, e) ||
        col_rings_cycle_time(&(col_division_log){nd, dv[0], dv[1], dv[2], dv[3]}, sv[0], sv[1], ns, chi, &rg, e)) {
        col_err_print(e, "colony");
        goto out;
    }
    const double R = rg.R, spacing = rg.spacing, tc = rg.t_c, ref = chi * (1 - COL_A_DAUGHTER);
    const size_t tn = rg.cycles;
    if (json)
        colony_json_printf("{\"what\": \"rings\", \"R\": %.10g, \"chi\": %.10g, \"spacing\": %.10g, \"t_c\": %.10g, \"cycles\": %zu, "
               "\"u0_tc\": %.10g, \"spacing_over_ref\": %.10g, \"u0_tc_over_ref\": %.10g, \"spacing_over_u0_tc\": %.10g, "
               "\"units\": {\"R\": \"a\", \"chi\": \"a\", \"spacing\": \"a\", \"t_c\": \"t*\", \"u0_tc\": \"a\"}}\n",
               R, chi, spacing, tc, tn, u0 * tc, spacing / ref, u0 * tc / ref, spacing / (u0 * tc));
    else
        printf("R[a],chi[a],spacing[a],t_c[t*],cycles,u0_tc[a],spacing_over_ref,u0_tc_over_ref\n%.10g,%.10g,%.10g,%.10g,%zu,%.10g,%.10g,%.10g\n", R, chi,
               spacing, tc, tn, u0 * tc, spacing / ref, u0 * tc / ref);
    rc = 0;
out:
    for (int q = 0; q < 4; q++) free(dv[q]);
    free(sv[0]), free(sv[1]);
    col_frame_free(&fr);
    return rc;
}

/* colony analyze RUN rings --sizes: the radial profile of cell size (Fig. 1d) */
static int analyze_sizes(const char *run, double chi, col_err *e)
{
    col_frame fr;
    const int st = read_free_frame(run, &fr, e);
    if (st) return st;
    const col_cells cells = col_cells_of_frame(&fr);
    col_size_profile p;
    if (col_size_profile_analyze(&cells, 0.5, &p, e)) {
        fprintf(stderr, "colony analyze rings: %s\n", e->msg);
        col_frame_free(&fr);
        return 1;
    }
    printf("r[a],r[chi],radius[a],count\n");
    for (size_t k = 0; k < p.n; k++) printf("%.10g,%.10g,%.10g,%.10g\n", p.r[k], p.r[k] / chi, p.mean[k], p.count[k]);
    col_size_profile_free(&p);
    col_frame_free(&fr);
    return 0;
}

void colony_slab_warning(const char *run)
{
    col_err e = {0};
    col_frame fr;
    if (col_h5_read_frame(run, -1, &fr, &e)) return; /* the command's own reading says what is wrong */
    const col_cells cells = col_cells_of_frame(&fr);
    col_fingers f;
    if (fr.channel && col_fingers_analyze(&cells, &f, &e) == 0) {
        const double q = f.passive ? (double)f.infiltrated / f.passive : 0;
        if (q > COLONY_SLAB_PASSED)
            fprintf(stderr, "colony: warning: %s: at its last frame (t = %.4g) the front has passed its slab: %.0f %% of the passive "
                            "particles are behind it (colony analyze %s fingers --json: infiltrated_fraction), so the "
                            "theory's slab ahead of a flat front no longer describes the run\n",
                    run, fr.t, 100 * q, run);
        col_fingers_free(&f);
    }
    col_frame_free(&fr);
}

static int analyze_fingers(const char *run, long frame, double chi, int json, col_err *e)
{
    col_frame fr;
    if (col_h5_read_frame(run, frame, &fr, e)) {
        return colony_fail(e, "colony");
    }
    const col_cells cells = col_cells_of_frame(&fr);
    col_fingers f;
    if (col_fingers_analyze(&cells, &f, e)) {
        col_err_print(e, "colony");
        col_frame_free(&fr);
        return 1;
    }
    if (!json) {
        printf("mode,wavelength[a],amplitude[a]\n");
        for (size_t m = 1; m <= f.nmodes; m++) printf("%zu,%.10g,%.10g\n", m, f.wavelength[m - 1], f.amplitude[m - 1]);
    }
    const int best = f.mode;
    if (json)
        colony_json_printf("{\"what\": \"fingers\", \"geometry\": \"%s\", \"t\": %.10g, \"front_mean\": %.10g, \"roughness\": %.10g, "
               "\"fingers\": %d, \"wavelength\": %.10g, \"wavelength_chi\": %.10g, \"amplitude\": %.10g, \"median_amplitude\": %.10g, "
               "\"passive\": %zu, \"infiltrated\": %zu, \"infiltrated_fraction\": %.10g, "
               "\"units\": {\"t\": \"t*\", \"front_mean\": \"a\", \"roughness\": \"a\", \"wavelength\": \"a\", "
               "\"wavelength_chi\": \"chi\", \"amplitude\": \"a\", \"median_amplitude\": \"a\"}}\n",
               fr.channel ? "channel" : "free", fr.t, f.mean, f.roughness, best, f.mode_wavelength, f.mode_wavelength / chi,
               f.mode_amplitude, f.median, f.passive, f.infiltrated, f.passive ? (double)f.infiltrated / f.passive : NAN);
    else if (best)
        fprintf(stderr, "# selected mode %d: wavelength %.4g a = %.4g chi, amplitude %.4g a (median of all modes %.3g a), roughness %.4g a\n",
                best, f.mode_wavelength, f.mode_wavelength / chi, f.mode_amplitude, f.median, f.roughness);
    else
        fprintf(stderr, "# no selected mode: the largest mode of wavelength >= 4 a is within 3 x the median amplitude %.3g a "
                        "(roughness %.4g a)\n", f.median, f.roughness);
    if (!json && f.passive)
        fprintf(stderr, "# passive particles: %zu, %zu of them infiltrated (more than 1 a below the front): %.4g\n", f.passive,
                f.infiltrated, (double)f.infiltrated / f.passive);
    col_fingers_free(&f);
    col_frame_free(&fr);
    return 0;
}

/* Call row(k, frame, its cells, its size / chi, ctx) for every stored frame of run, with one reader; the first
 * failure is printed and ends the walk (1). */
typedef int frame_row_fn(size_t k, const col_frame *fr, const col_cells *c, double size, void *ctx, col_err *e);
static int each_frame(const char *run, double chi, frame_row_fn *row, void *ctx, col_err *e)
{
    col_h5_reader *rd;
    if (col_h5_reader_open(&rd, run, e)) {
        return colony_fail(e, "colony");
    }
    int rc = 0;
    for (size_t k = 0; k < col_h5_reader_nframes(rd) && !rc; k++) {
        col_frame fr;
        if (col_h5_reader_frame(rd, (long)k, &fr, e)) {
            rc = 1;
            break;
        }
        const col_cells cells = col_cells_of_frame(&fr);
        rc = row(k, &fr, &cells, col_cells_size(&cells) / chi, ctx, e) ? 1 : 0;
        col_frame_free(&fr);
    }
    if (rc) col_err_print(e, "colony");
    col_h5_reader_close(rd);
    return rc;
}

/* colony analyze RUN clones: the clones at the front in every frame (--boundaries: where their sectors meet). */
typedef struct clones_ctx {
    int boundaries;
    size_t first, last; /* sectors in the first and last frame */
} clones_ctx;

static int clones_row(size_t k, const col_frame *fr, const col_cells *cells, double size, void *ctx, col_err *e)
{
    clones_ctx *x = ctx;
    col_clones c;
    COL_TRY(e, col_clones_analyze(cells, &c, e));
    if (x->boundaries)
        for (size_t q = 0; q < c.boundaries; q++) printf("%zu,%.10g,%.10g,%.10g\n", k, fr->t, size, c.boundary[q]);
    else
        printf("%zu,%.10g,%.10g,%zu,%zu,%zu\n", k, fr->t, size, c.clones, c.front_clones, c.sectors);
    if (k == 0) x->first = c.sectors;
    x->last = c.sectors;
    col_clones_free(&c);
    return 0;
}

static int analyze_clones(const char *run, double chi, int boundaries, col_err *e)
{
    clones_ctx x = {.boundaries = boundaries};
    printf(boundaries ? "frame,t[t*],size[chi],position[a]\n" : "frame,t[t*],size[chi],clones,front_clones,sectors\n");
    const int rc = each_frame(run, chi, clones_row, &x, e);
    if (!rc) fprintf(stderr, "# sectors at the front: %zu in the first frame, %zu in the last\n", x.first, x.last);
    return rc;
}

/* colony analyze RUN fingers --spectrum: the front's modes in every frame. */
static int spectrum_row(size_t k, const col_frame *fr, const col_cells *cells, double size, void *ctx, col_err *e)
{
    const double chi = *(const double *)ctx;
    col_fingers f;
    COL_TRY(e, col_fingers_analyze(cells, &f, e));
    for (size_t m = 1; m <= f.nmodes; m++)
        printf("%zu,%.10g,%.10g,%zu,%.10g,%.10g,%.10g,%.10g\n", k, fr->t, size, m, f.wavelength[m - 1], f.wavelength[m - 1] / chi,
               f.amplitude[m - 1], f.phase[m - 1]);
    col_fingers_free(&f);
    return 0;
}

static int analyze_spectrum(const char *run, double chi, col_err *e)
{
    printf("frame,t[t*],size[chi],mode,wavelength[a],wavelength[chi],amplitude[a],phase[rad]\n");
    return each_frame(run, chi, spectrum_row, &chi, e);
}

int colony_cmd_analyze(int argc, char **argv)
{
    const char *args[2] = {NULL, NULL}; /* RUN.h5 WHAT */
    int json = 0, spectrum = 0, boundaries = 0, sizes = 0, frame_set = 0, window_set = 0;
    long frame = -1;
    double at = NAN, at_time = NAN, window = 0.2;
    colony_opts o;
    colony_opts_init(&o, "colony analyze", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "--json", NULL)) json = 1;
        else if (colony_opt(&o, "--spectrum", NULL)) spectrum = 1;
        else if (colony_opt(&o, "--boundaries", NULL)) boundaries = 1;
        else if (colony_opt(&o, "--sizes", NULL)) sizes = 1;
        else if (colony_opt(&o, "--frame", NULL)) frame_set = 1, colony_opt_frame(&o, &frame);
        else if (colony_opt(&o, "--at", NULL)) colony_opt_num(&o, &at, COLONY_NONNEG);
        else if (colony_opt(&o, "--time", NULL)) colony_opt_num(&o, &at_time, COLONY_NONNEG);
        else if (colony_opt(&o, "--window", NULL)) window_set = 1, colony_opt_num(&o, &window, COLONY_POSITIVE);
        else if (!colony_opt_operand(&o, args, 2, "RUN.h5 WHAT")) colony_opt_unknown(&o);
    }
    if (o.err) return 2;
    if (!args[1]) {
        usage(stderr);
        return 2;
    }
    const char *run = args[0], *what = args[1];
    if (colony_check_in("colony analyze", &run, 1)) return 2;
    /* an option that this WHAT does not read is a mistake, not something to ignore */
    if ((!isnan(at) || !isnan(at_time)) && strcmp(what, "profiles")) {
        fprintf(stderr, "colony analyze: --%s applies to profiles only (%s: use --frame K)\n", isnan(at) ? "time" : "at", what);
        return 2;
    }
    if (!isnan(at) + !isnan(at_time) + frame_set > 1) {
        fprintf(stderr, "colony analyze: --frame, --at and --time each choose the frame: give one\n");
        return 2;
    }
    if (sizes && (strcmp(what, "rings") || json)) {
        fprintf(stderr, "colony analyze: --sizes applies to rings only, and prints CSV (not --json)%s%s\n",
                strcmp(what, "rings") ? ", not " : "", strcmp(what, "rings") ? what : "");
        return 2;
    }
    if (spectrum && strcmp(what, "fingers")) {
        fprintf(stderr, "colony analyze: --spectrum applies to fingers only, not %s\n", what);
        return 2;
    }
    /* which WHAT reads --frame and --window */
    const int frame_given = frame_set, reads_frame = !strcmp(what, "profiles") || (!strcmp(what, "fingers") && !spectrum);
    if (frame_given && !reads_frame) {
        fprintf(stderr, "colony analyze: --frame applies to profiles and fingers (without --spectrum), not %s%s\n", what,
                !strcmp(what, "fingers") ? " --spectrum (every frame)" : "");
        return 2;
    }
    if (window_set && strcmp(what, "front") && strcmp(what, "growth")) {
        fprintf(stderr, "colony analyze: --window applies to front and growth, not %s\n", what);
        return 2;
    }
    if (boundaries && strcmp(what, "clones")) {
        fprintf(stderr, "colony analyze: --boundaries applies to clones only, not %s\n", what);
        return 2;
    }
    if (json && !strcmp(what, "clones")) {
        fprintf(stderr, "colony analyze: clones prints CSV (one row per frame), not --json\n");
        return 2;
    }
    col_err e = {0};
    col_frame last;
    if (col_h5_read_frame(run, -1, &last, &e)) {
        return colony_fail(&e, "colony");
    }
    const double chi = col_chi(last.theta1), u0 = col_u0(last.theta1);
    const int channel = last.channel;
    /* the medium's parameters come from the run's own scene */
    col_run_model model = {.theta1 = last.theta1, .channel = channel, .width = last.width, .beta = 1, .Lambda = 1};
    col_frame_free(&last);
    {
        col_scene sc;
        if (col_scene_load_run(&sc, run, NULL, NULL, 0, &e) == 0) {
            model.medium = sc.has_medium, model.beta = sc.beta, model.Lambda = sc.medium_thickness;
            col_scene_free(&sc);
        }
        memset(&e, 0, sizeof e); /* a scene that does not load leaves no medium, not a status for what follows */
    }
    if (model.medium && !channel)
        fprintf(stderr, "# this free colony has a passive medium: the theory columns are left empty (no closed form here)\n");
    if (model.medium && channel && (!strcmp(what, "front") || !strcmp(what, "growth"))) colony_slab_warning(run);
    int rc = 1;
    double *tsa[3] = {NULL}, *t = NULL, *S = NULL, *A = NULL;
    size_t n = 0;
    if (!strcmp(what, "front") || !strcmp(what, "growth")) {
        const char *const names[] = {"/series/time", channel ? "/series/L" : "/series/R", "/series/area"};
        static const size_t widths[] = {1, 1, 1};
        const int bad = col_h5_read_table(run, names, widths, 3, 0, tsa, &n, &e);
        t = tsa[0], S = tsa[1], A = tsa[2];
        if (bad) {
            col_err_print(&e, "colony");
            goto done;
        }
        if (!strcmp(what, "front")) {
            col_front f;
            if (col_front_analyze(t, S, n, window, &model, &f, &e)) {
                col_err_print(&e, "colony");
                goto done;
            }
            /* the rows with a slope: at the ends the smoothing window holds too few samples for one */
            size_t kl = n, skipped = 0;
            for (size_t k = 0; k < n; k++)
                if (isfinite(f.speed[k])) kl = k;
            if (!json) {
                printf("t[t*],size[chi],speed[u0],speed_theory[u0]\n");
                for (size_t k = 0; k < n; k++)
                    if (isfinite(f.speed[k])) printf("%.10g,%.10g,%.10g,%.10g\n", t[k], f.size[k], f.speed[k], f.speed_theory[k]);
                    else skipped++;
                if (skipped)
                    fprintf(stderr, "# %zu samples without a speed left out (the smoothing window holds too few samples at the "
                                    "ends; --window)\n", skipped);
            }
            if (json)
                colony_json_printf("{\"what\": \"front\", \"geometry\": \"%s\", \"chi\": %.10g, \"u0\": %.10g, \"t_final\": %.10g, "
                       "\"size_final\": %.10g, \"speed_final\": %.10g, \"speed_theory_final\": %.10g, \"late_speed\": %.10g, "
                       "\"late_speed_theory\": %.10g, \"late_from_size\": %.10g, "
                       "\"units\": {\"chi\": \"a\", \"u0\": \"a/t*\", \"t_final\": \"t*\", \"size_final\": \"chi\", "
                       "\"speed_final\": \"u0\", \"speed_theory_final\": \"u0\", "
                       "\"late_speed\": \"u0\", \"late_speed_theory\": \"u0\", \"late_from_size\": \"chi\"}}\n",
                       channel ? "channel" : "free", chi, u0, n ? t[n - 1] : 0.0, n ? f.size[n - 1] : 0.0,
                       kl < n ? f.speed[kl] : NAN, kl < n ? f.speed_theory[kl] : NAN, f.late_speed, f.late_speed_theory,
                       f.late_from_size);
            else
                fprintf(stderr, "# late speed (size >= %.3g chi): %.4f u0, theory %.4f u0\n", f.late_from_size, f.late_speed,
                        f.late_speed_theory);
            col_front_free(&f);
        } else {
            col_growth g;
            if (col_growth_analyze(t, A, S, n, window, &model, &g, &e)) {
                col_err_print(&e, "colony");
                goto done;
            }
            size_t kl = n, skipped = 0; /* as front: the samples with a slope */
            for (size_t k = 0; k < n; k++)
                if (isfinite(g.dAdt[k])) kl = k;
            if (!json && channel) {
                printf("t[t*],A[a^2],dAdt[a^2/t*],g[nu/a],g_theory[nu/a]\n");
                for (size_t k = 0; k < n; k++)
                    if (isfinite(g.dAdt[k])) printf("%.10g,%.10g,%.10g,%.10g,%.10g\n", t[k], A[k], g.dAdt[k], g.g[k], g.g_theory[k]);
                    else skipped++;
            } else if (!json) { /* g = dA/dt / (w chi) is a channel's: a free colony has no width */
                printf("t[t*],A[a^2],dAdt[a^2/t*]\n");
                for (size_t k = 0; k < n; k++)
                    if (isfinite(g.dAdt[k])) printf("%.10g,%.10g,%.10g\n", t[k], A[k], g.dAdt[k]);
                    else skipped++;
            }
            if (skipped)
                fprintf(stderr, "# %zu samples without dA/dt left out (the smoothing window holds too few samples at the "
                                "ends; --window)\n", skipped);
            if (json)
                colony_json_printf("{\"what\": \"growth\", \"geometry\": \"%s\", \"A_final\": %.10g, \"g_final\": %.10g, "
                       "\"g_theory_final\": %.10g, \"g_late\": %.10g, \"g_late_theory\": %.10g, "
                       "\"units\": {\"A_final\": \"a^2\", \"g_final\": \"nu/a\", \"g_theory_final\": \"nu/a\", "
                       "\"g_late\": \"nu/a\", \"g_late_theory\": \"nu/a\"}}\n",
                       channel ? "channel" : "free", n ? A[n - 1] : 0.0, kl < n && channel ? g.g[kl] : NAN,
                       kl < n && channel ? g.g_theory[kl] : NAN, g.g_late, g.g_late_theory);
            col_growth_free(&g);
        }
        rc = 0;
    } else if (!strcmp(what, "profiles")) {
        /* the per-bin datasets, checked against each other and against the offsets; missing optional fields
         * print as NaN */
        static const char *const bn[] = {"/profiles/lo", "/profiles/hi", "/profiles/count", "/profiles/overlap",
                                         "/profiles/velocity", "/profiles/sigma_xx", "/profiles/sigma_xy",
                                         "/profiles/sigma_yy", "/profiles/pressure"};
        static const size_t bw[] = {1, 1, 1, 1, 1, 1, 1, 1, 1};
        double *bv[9] = {NULL}, *po = NULL;
        size_t np = 0, nb = 0;
        int bad = col_h5_read_table(run, bn, bw, 9, 0x1f8u, bv, &nb, &e) ||
                  col_h5_read_offsets(run, "/profiles/offset", nb, &po, &np, &e);
        double *lo = bv[0], *hi = bv[1], *cnt = bv[2], *ov = bv[3], *ve = bv[4], *sxx = bv[5], *sxy = bv[6], *syy = bv[7],
               *pr = bv[8];
        long K = frame < 0 ? (long)np - 1 + frame : frame;
        col_frame fr = {0};
        if (bad) {
            col_err_print(&e, "colony");
        } else if (!isnan(at) || !isnan(at_time)) { /* the frame whose size (chi) or time (t*) is closest */
            double best = INFINITY;
            col_h5_reader *rd = NULL;
            if (col_h5_reader_open(&rd, run, &e)) {
                col_err_print(&e, "colony");
                bad = 1;
            }
            for (long k = 0; rd && k + 1 < (long)np; k++) {
                col_frame f2;
                if (col_h5_reader_frame(rd, k, &f2, &e)) {
                    col_err_print(&e, "colony");
                    bad = 1;
                    break;
                }
                const col_cells c2 = col_cells_of_frame(&f2);
                const double off = isnan(at) ? fabs(f2.t - at_time) : fabs(col_cells_size(&c2) / chi - at);
                if (off < best) best = off, K = k;
                col_frame_free(&f2);
            }
            col_h5_reader_close(rd);
        }
        if (!bad && (K < 0 || K + 1 >= (long)np)) {
            fprintf(stderr, "colony analyze: frame %ld has no profiles (%zu frames)\n", K, np ? np - 1 : 0);
            bad = 1, e.status = 2;
        }
        if (!bad && col_h5_read_frame(run, K, &fr, &e)) {
            col_err_print(&e, "colony");
            bad = 1;
        }
        col_profiles p = {0};
        if (!bad) {
            const size_t b0 = (size_t)po[K];
#define ROWS(q) ((q) ? (q) + b0 : NULL) /* this frame's bins of a field, NULL if not stored */
            const col_profile_bins bins = {.n = (size_t)po[K + 1] - b0, .lo = lo + b0, .hi = hi + b0, .count = cnt + b0,
                                           .overlap = ROWS(ov), .velocity = ROWS(ve), .sxx = ROWS(sxx), .sxy = ROWS(sxy),
                                           .syy = ROWS(syy), .pressure = ROWS(pr)};
#undef ROWS
            const col_cells cells = col_cells_of_frame(&fr);
            if (col_profiles_analyze(&cells, &bins, &p, &e)) {
                col_err_print(&e, "colony");
                bad = 1;
            }
        }
        if (!bad) {
            if (!json) {
                printf("r[chi],count,d[d_c],u[u0],p[p_c],sxx[p_c],sxy[p_c],syy[p_c],d_theory[d_c],u_theory[u0]\n");
                for (size_t k = 0; k < p.n; k++)
                    printf("%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", p.r[k], cnt[(size_t)po[K] + k], p.d[k], p.u[k],
                           p.p[k], p.sxx[k], p.sxy[k], p.syy[k], p.d_theory[k], p.u_theory[k]);
            }
            if (json)
                colony_json_printf("{\"what\": \"profiles\", \"frame\": %ld, \"t\": %.10g, \"size\": %.10g, \"bins\": %d, \"rms_d\": %.10g, "
                       "\"rms_u\": %.10g, \"units\": {\"t\": \"t*\", \"size\": \"chi\", \"rms_d\": \"d_c\", \"rms_u\": \"u0\"}}\n", K, fr.t, p.size, p.bins, p.rms_d, p.rms_u);
            else
                fprintf(stderr, "# frame %ld, t = %.4g, size %.3f chi: rms(d/d_c - theory) = %.4f, rms(u/u0 - theory) = %.4f over %d bins\n", K,
                        fr.t, p.size, p.rms_d, p.rms_u, p.bins);
            rc = 0;
        }
        col_profiles_free(&p);
        col_frame_free(&fr);
        free(po);
        for (int q = 0; q < 9; q++) free(bv[q]);
    } else if (!strcmp(what, "rings")) {
        rc = sizes ? analyze_sizes(run, chi, &e) : analyze_rings(run, chi, u0, json, &e);
    } else if (!strcmp(what, "fingers")) {
        if (spectrum && json) {
            fprintf(stderr, "colony analyze: --spectrum prints CSV (one row per frame and mode), not --json\n");
            rc = 2;
        } else {
            rc = spectrum ? analyze_spectrum(run, chi, &e) : analyze_fingers(run, frame, chi, json, &e);
        }
    } else if (!strcmp(what, "clones")) {
        rc = analyze_clones(run, chi, boundaries, &e);
    } else {
        fprintf(stderr, "colony analyze: unknown WHAT '%s' (front, growth, profiles, rings, fingers, clones)\n", what);
        rc = 2;
    }
done:
    free(tsa[0]), free(tsa[1]), free(tsa[2]);
    return rc == 1 && e.status ? e.status : rc; /* 2: the run is not one to analyze so (the library's e.status) */
}
