/* colony panel: many runs in one figure, a grid ordered by two parameters (Theta1 x Theta2 as in Fig. 1a,
 * chi x beta as in Fig. 2), with row and column labels, one shared colour scale and a legend. */
#include "app.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *f)
{
    fprintf(f,
            "usage: colony panel RUN.h5... -o OUT.png [--cols PARAM] [--rows PARAM] [--color FIELD] [--cmap MAP]\n"
            "                    [--range LO:HI] [--tile PX] [--frame K] [--title TEXT] [--sinusoid]\n"
            "\n"
            "Lay out the given runs (one frame each, default the last) on a grid: columns by the values of\n"
            "--cols (default theta1), rows by --rows (default theta2). PARAM is theta1, theta2, chi, beta or\n"
            "width. Every tile uses the same colour range (default: the field's), so colours compare across\n"
            "runs; each tile has its own scale bar (the runs' sizes differ).\n"
            "\n"
            "  --tile PX       tile size in pixels (default 360)\n"
            "  --color FIELD   size (default), overlap, speed, vradial, type, clone\n"
            "  --sinusoid      each tile's selected front mode drawn over its front (Fig. 4b)\n");
}

static double param_of(const col_frame *fr, const char *p)
{
    if (!strcmp(p, "theta1")) return fr->theta1;
    if (!strcmp(p, "theta2")) return fr->theta2;
    if (!strcmp(p, "chi")) return 0.5 / sqrt(fr->theta1);
    if (!strcmp(p, "beta")) return fr->beta;
    if (!strcmp(p, "width")) return fr->width;
    return NAN;
}

static const char *param_label(const char *p)
{
    if (!strcmp(p, "theta1")) return "\xce\x98\xe2\x82\x81"; /* Theta_1 */
    if (!strcmp(p, "theta2")) return "\xce\x98\xe2\x82\x82";
    if (!strcmp(p, "chi")) return "\xcf\x87 / a";
    if (!strcmp(p, "beta")) return "\xce\xb2";
    return "w / a";
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* distinct values (to a relative 1e-9), sorted */
static int distinct(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    int m = 0;
    for (int i = 0; i < n; i++)
        if (m == 0 || fabs(v[i] - v[m - 1]) > 1e-9 * fabs(v[i])) v[m++] = v[i];
    return m;
}

static int index_of(const double *v, int n, double x)
{
    for (int i = 0; i < n; i++)
        if (fabs(v[i] - x) <= 1e-9 * fabs(x) || (isnan(v[i]) && isnan(x))) return i;
    return -1;
}

int colony_cmd_panel(int argc, char **argv)
{
    static const char *const params[] = {"theta1", "theta2", "chi", "beta", "width", NULL};
    const char *out = NULL, *field = "size", *cmap_name = NULL, *cols = "theta1", *rows = "theta2";
    const char *title = NULL;
    int tile = 360, sinusoid = 0;
    long frame = -1;
    double range[2], *rangep = NULL;
    const char **runs = calloc((size_t)argc + 1, sizeof *runs);
    int nruns = 0;
    if (!runs) return 1;
    colony_opts o;
    colony_opts_init(&o, "colony panel", argc, argv);
    while (colony_opts_next(&o)) {
        int i;
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            free(runs);
            return 0;
        } else if (colony_opt(&o, "-o", NULL)) out = colony_opt_str(&o);
        else if (colony_opt(&o, "--cols", NULL)) {
            if ((i = colony_opt_choice(&o, params)) >= 0) cols = params[i];
        } else if (colony_opt(&o, "--rows", NULL)) {
            if ((i = colony_opt_choice(&o, params)) >= 0) rows = params[i];
        } else if (colony_opt(&o, "--color", NULL)) colony_opt_field(&o, &field);
        else if (colony_opt(&o, "--cmap", NULL)) colony_opt_cmap(&o, &cmap_name);
        else if (colony_opt(&o, "--range", NULL)) rangep = colony_opt_pair(&o, range) ? NULL : range;
        else if (colony_opt(&o, "--title", NULL)) title = colony_opt_str(&o);
        else if (colony_opt(&o, "--tile", NULL)) colony_opt_int(&o, &tile, 64, 4096);
        else if (colony_opt(&o, "--sinusoid", NULL)) sinusoid = 1;
        else if (colony_opt(&o, "--frame", NULL)) colony_opt_frame(&o, &frame);
        else if (colony_opt_is_operand(&o)) runs[nruns++] = o.arg;
        else colony_opt_unknown(&o);
    }
    if (o.err || !nruns || !out || colony_check_io("colony panel", out, runs, nruns)) {
        if (!o.err && (!nruns || !out)) usage(stderr);
        free(runs);
        return 2;
    }
    tile += tile & 1;
    col_err e = {0};
    int rc = 1;
    col_frame *fr = calloc((size_t)nruns, sizeof *fr);
    double *cv = malloc(nruns * sizeof *cv), *rv = malloc(nruns * sizeof *rv);
    colr_ctx *c = NULL;
    colr_image im = {0}, panel = {0};
    colr_font *font = NULL, *big = NULL;
    colony_discset ds = {0};
    int nc = 0, nr = 0, loaded = 0;
    if (!fr || !cv || !rv) goto done;
    for (; loaded < nruns; loaded++) {
        if (col_h5_read_frame(runs[loaded], frame, &fr[loaded], &e)) {
            col_err_print(&e, "colony");
            goto done;
        }
        cv[loaded] = param_of(&fr[loaded], cols), rv[loaded] = param_of(&fr[loaded], rows);
        if (isnan(cv[loaded]) || isnan(rv[loaded])) {
            fprintf(stderr, "colony panel: %s has no %s (beta needs a run with a medium; width a channel)\n", runs[loaded],
                    isnan(cv[loaded]) ? cols : rows);
            goto done;
        }
        for (int q = 0; q < loaded; q++)
            if (fabs(cv[q] - cv[loaded]) <= 1e-9 * fabs(cv[q]) && fabs(rv[q] - rv[loaded]) <= 1e-9 * fabs(rv[q])) {
                fprintf(stderr, "colony panel: %s and %s have the same %s and %s: they would share a tile (choose other "
                                "--cols/--rows)\n", runs[q], runs[loaded], cols, rows);
                loaded++;
                goto done;
            }
    }
    double *cd = malloc(nruns * sizeof *cd), *rd = malloc(nruns * sizeof *rd);
    if (!cd || !rd) {
        free(cd), free(rd);
        goto done;
    }
    memcpy(cd, cv, nruns * sizeof *cd), memcpy(rd, rv, nruns * sizeof *rd);
    nc = distinct(cd, nruns), nr = distinct(rd, nruns);
    const int px = tile / 18 > 12 ? tile / 18 : 12;
    const int left = 4 * px, top = 5 * px / 2 + (title ? 2 * px : 0), bottom = 4 * px;
    const int W = left + nc * tile, H = top + nr * tile + bottom;
    if (colr_ctx_create(&c, tile, tile, &e) || colr_image_alloc(&im, tile, tile, &e) ||
        colr_image_alloc(&panel, W + (W & 1), H + (H & 1), &e) || colr_font_open(&font, px, &e) ||
        colr_font_open(&big, px * 5 / 4, &e)) {
        col_err_print(&e, "colony");
        free(cd), free(rd);
        goto done;
    }
    memset(panel.rgb, 255, (size_t)panel.w * panel.h * 3);
    static const unsigned char ink[3] = {20, 20, 20};
    const colr_cmap *cm = NULL;
    double lo = 0, hi = 1;
    int categorical = 0;
    for (int q = 0; q < nruns; q++) {
        const int ci = index_of(cd, nc, cv[q]), ri = index_of(rd, nr, rv[q]);
        if (colony_discset_fill(&ds, &fr[q], field, cmap_name, rangep, 0, &e)) {
            col_err_print(&e, "colony");
            free(cd), free(rd);
            goto done;
        }
        categorical = ds.categorical, cm = ds.st.cmap, lo = ds.st.vmin, hi = ds.st.vmax;
        colr_view v;
        colony_fit_view(&fr[q], tile, tile, &v);
        if (colr_draw_discs(c, &ds.d, &v, &ds.st, &im, &e) || (sinusoid && colony_draw_front_mode(&im, &fr[q], &v, &e) < 0)) {
            col_err_print(&e, "colony");
            free(cd), free(rd);
            goto done;
        }
        /* the tile's scale bar, in chi */
        const double chi = 0.5 / sqrt(fr[q].theta1), sw = colony_scalebar_length(&v);
        char lab[64];
        snprintf(lab, sizeof lab, "%.3g \xcf\x87", sw / chi);
        const int spx = (int)lround(sw * tile / (v.x1 - v.x0)), tw = colr_text_width(font, lab);
        colr_scalebar(&im, font, tile - (spx > tw ? spx : tw) - px / 2, tile - px / 2, spx, px / 4 > 2 ? px / 4 : 2, lab);
        const int x0 = left + ci * tile, y0 = top + ri * tile;
        for (int y = 0; y < tile; y++)
            memcpy(panel.rgb + 3 * ((size_t)(y0 + y) * panel.w + x0), im.rgb + 3 * (size_t)y * tile, 3 * (size_t)tile);
    }
    /* labels: columns on top, rows on the left (rotated text is not needed: short labels) */
    char lab[96];
    for (int i = 0; i < nc; i++) {
        snprintf(lab, sizeof lab, "%s = %.3g", param_label(cols), cd[i]);
        colr_text_draw(&panel, big, left + i * tile + (tile - colr_text_width(big, lab)) / 2, top - px / 2, lab, ink);
    }
    for (int j = 0; j < nr; j++) {
        snprintf(lab, sizeof lab, "%s", param_label(rows));
        colr_text_draw(&panel, font, px / 3, top + j * tile + tile / 2 - px / 2, lab, ink);
        snprintf(lab, sizeof lab, "%.3g", rd[j]);
        colr_text_draw(&panel, font, px / 3, top + j * tile + tile / 2 + px, lab, ink);
    }
    if (title) colr_text_draw(&panel, big, left, px * 3 / 2, title, ink);
    if (!categorical && cm) {
        static const char *titles[][2] = {{"size", "cell radius a_i / a"}, {"overlap", "overlap d_i / d_c"},
                                          {"speed", "speed |v| / u0"}, {"vradial", "velocity v_r / u0"}};
        const char *t = field;
        for (int i = 0; i < 4; i++)
            if (!strcmp(field, titles[i][0])) t = titles[i][1];
        colr_legend(&panel, font, cm, lo, hi, t, left + 2 * px, top + nr * tile + 3 * px / 2, panel.w / 3, px * 2 / 3);
    }
    free(cd), free(rd);
    const char *keys[] = {"Software", "colony:color", "colony:cols", "colony:rows"};
    const char *vals[] = {"colony " COL_VERSION, field, cols, rows};
    colony_remove_part_on_signal(out);
    if (colr_png_write(out, &panel, keys, vals, 4, &e)) {
        col_err_print(&e, "colony");
        goto done;
    }
    fprintf(stderr, "colony: panel of %d runs (%d x %d, %s by %s) -> %s (%dx%d)\n", nruns, nr, nc, rows, cols, out, panel.w, panel.h);
    rc = 0;
done:
    for (int q = 0; q < loaded; q++) col_frame_free(&fr[q]);
    free(fr), free(cv), free(rv), free(runs);
    colr_font_free(font), colr_font_free(big);
    colony_discset_free(&ds);
    colr_image_free(&im), colr_image_free(&panel);
    colr_ctx_free(c);
    return rc;
}
