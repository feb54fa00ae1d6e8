/* colony render: one stored frame to a PNG. This is where cells become discs: the colour field of each
 * cell is computed here, in the scaled units of the theory, and handed to the renderer as values. */
#include "app.h"
#include "colony_render.h"
#include "colony_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *f)
{
    const colony_picture_opts p = colony_picture_defaults("colony render", COLONY_PIC_IMAGE | COLONY_PIC_FRAME);
    fprintf(f,
            "usage: colony render RUN.h5 [-o OUT.png] [--frame K | --at X] [--color FIELD] [--cmap MAP]\n"
            "                     [--range LO:HI] [--size W[xH]] [--outline] [--bare] [--background white|black]\n"
            "                     [--sinusoid]\n"
            "\n"
            "Render one frame of a run to an 8-bit RGB PNG (scene, time and field in its text chunks). The picture\n"
            "options are those of colony movie, colony panel and colony run --movie.\n"
            "\n");
    colony_picture_usage(f, &p);
    fprintf(f, "  -o FILE          output, a .png (default: RUN_frameK.png)\n");
}

void colony_type_rgb(int type, unsigned char rgb[3])
{
    static const unsigned char active[3] = {68, 140, 90}, passive[3] = {190, 190, 190};
    memcpy(rgb, type == COL_ACTIVE ? active : passive, 3);
}

int colony_clone_colour(int64_t clone) { return (int)(clone < 0 ? 0 : clone % 10); }

int colony_field_values(const col_frame *fr, const char *field, float *value, unsigned char *rgb, double *lo,
                        double *hi, const char **cmap, col_err *e)
{
    const double u0 = 1 / sqrt(fr->theta1);
    double cx, cy;
    const col_cells cells = col_cells_of_frame(fr);
    col_cells_centroid(&cells, &cx, &cy);
    *cmap = "viridis";
    if (!strcmp(field, "size")) {
        *lo = 1 / sqrt(2.0), *hi = 1;
        for (size_t i = 0; i < fr->n; i++) value[i] = (float)fr->radius[i];
    } else if (!strcmp(field, "overlap")) {
        if (!fr->overlap) return COL_FAIL(e, "the run stored no overlap: run it with [output] fields = overlap");
        *lo = 0, *hi = 1;
        for (size_t i = 0; i < fr->n; i++) value[i] = (float)(fr->overlap[i] * fr->theta2);
    } else if (!strcmp(field, "speed") || !strcmp(field, "vradial")) {
        if (!fr->velocity) return COL_FAIL(e, "the run stored no velocity: run it with [output] fields = velocity");
        const int radial = !strcmp(field, "vradial");
        *lo = radial ? -1 : 0, *hi = 1;
        if (radial) *cmap = "diverging";
        for (size_t i = 0; i < fr->n; i++) {
            const double vx = fr->velocity[2 * i], vy = fr->velocity[2 * i + 1];
            double v = hypot(vx, vy);
            if (radial) {
                const double dx = fr->pos[2 * i] - cx, dy = fr->pos[2 * i + 1] - cy, r = hypot(dx, dy);
                v = fr->channel ? vy : (r > 0 ? (vx * dx + vy * dy) / r : 0);
            }
            value[i] = (float)(v / u0);
        }
    } else if (!strcmp(field, "type")) {
        for (size_t i = 0; i < fr->n; i++) colony_type_rgb(fr->type[i], rgb + 3 * i);
        return 1;
    } else if (!strcmp(field, "clone")) {
        for (size_t i = 0; i < fr->n; i++) {
            if (fr->type[i] != COL_ACTIVE || !fr->clone) colony_type_rgb(COL_PASSIVE, rgb + 3 * i);
            else memcpy(rgb + 3 * i, colr_palette[colony_clone_colour(fr->clone[i])], 3);
        }
        return 1;
    } else {
        return COL_FAIL(e, "unknown colour field '%s' (size, overlap, speed, vradial, type, clone)", field);
    }
    /* the fields describe cells: passive particles are drawn in the renderer's neutral grey (NaN) */
    for (size_t i = 0; i < fr->n; i++)
        if (fr->type[i]) value[i] = NAN;
    return 0;
}

int colony_discset_fill(colony_discset *ds, const col_frame *fr, const char *field, const char *cmap_name,
                        const double *range, float outline_px, col_err *e)
{
    const size_t n = fr->n;
    if (n + 1 > ds->cap) {
        float *b = realloc(ds->buf, (4 * n + 4) * sizeof *b);
        if (b) ds->buf = b;
        unsigned char *c = b ? realloc(ds->rgb, 3 * n + 3) : NULL;
        if (!b || !c) return COL_FAIL(e, "out of memory for %zu discs", n);
        ds->rgb = c, ds->cap = n + 1;
    }
    float *x = ds->buf, *y = x + n, *r = y + n, *val = r + n;
    for (size_t i = 0; i < n; i++) x[i] = (float)fr->pos[2 * i], y[i] = (float)fr->pos[2 * i + 1], r[i] = (float)fr->radius[i];
    double lo, hi;
    const char *defmap;
    const int cat = colony_field_values(fr, field, val, ds->rgb, &lo, &hi, &defmap, e);
    if (cat < 0) return col_err_push(e, __func__, __LINE__);
    if (range) lo = range[0], hi = range[1];
    const colr_cmap *cm = colr_cmap_find(cmap_name ? cmap_name : defmap);
    if (!cm) return COL_FAIL(e, "--cmap: unknown map '%s' (viridis, magma, cividis, gray, diverging)", cmap_name);
    ds->categorical = cat;
    ds->below = ds->above = 0;
    for (size_t i = 0; !cat && i < n; i++) ds->below += val[i] < lo, ds->above += val[i] > hi;
    ds->d = (colr_discs){n, x, y, r, cat ? NULL : val, cat ? ds->rgb : NULL};
    ds->st = (colr_style){cm, lo, hi, {255, 255, 255}, {40, 40, 40}, outline_px, 0};
    return 0;
}

void colony_discset_free(colony_discset *ds)
{
    free(ds->buf), free(ds->rgb);
    memset(ds, 0, sizeof *ds);
}

void colony_fit_view(const col_frame *fr, int w, int h, colr_view *v) { colony_fit_view_bands(fr, w, h, 0, 0, v); }

int colony_band_px(int h) { return h / 40 > 12 ? h / 40 : 12; }

void colony_fit_view_bands(const col_frame *fr, int w, int h, int top, int bottom, colr_view *v)
{
    /* fit into the image less a top and a bottom band, then widen the view over the bands */
    const int hin = h - top - bottom > h / 4 ? h - top - bottom : h / 4;
    colony_fit_view_inner(fr, w, hin, v);
    const double ppw = hin / (v->y1 - v->y0);
    v->y1 += (h - hin) * (double)top / (top + bottom > 0 ? top + bottom : 1) / ppw;
    v->y0 -= (h - hin) * (double)bottom / (top + bottom > 0 ? top + bottom : 1) / ppw;
}

void colony_fit_view_inner(const col_frame *fr, int w, int h, colr_view *v)
{
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (size_t i = 0; i < fr->n; i++) {
        const double x = fr->pos[2 * i], y = fr->pos[2 * i + 1], r = fr->radius[i];
        x0 = fmin(x0, x - r), x1 = fmax(x1, x + r), y0 = fmin(y0, y - r), y1 = fmax(y1, y + r);
    }
    if (!(x1 > x0)) x0 = -1, x1 = 1, y0 = -1, y1 = 1;
    v->period = 0;
    if (fr->channel) {
        x0 = 0, x1 = fr->width, y0 = fmin(y0, 0);
    } else { /* a 4 % margin */
        const double m = 0.04 * fmax(x1 - x0, y1 - y0);
        x0 -= m, x1 += m, y0 -= m, y1 += m;
    }
    /* pad the short side to the image's aspect, about the centre */
    const double want = (double)w / h, have = (x1 - x0) / (y1 - y0);
    if (have < want) {
        const double pad = 0.5 * ((y1 - y0) * want - (x1 - x0));
        x0 -= pad, x1 += pad;
    } else {
        const double pad = 0.5 * ((x1 - x0) / want - (y1 - y0));
        if (fr->channel) y1 += 2 * pad; /* keep the wall at the bottom */
        else y0 -= pad, y1 += pad;
    }
    if (fr->channel) v->period = fr->width; /* whole periodic width, seam-crossing discs on both sides */
    v->x0 = x0, v->x1 = x1, v->y0 = y0, v->y1 = y1;
}

int colony_cmd_render(int argc, char **argv)
{
    const char *run = NULL, *out = NULL;
    colony_picture_opts pic = colony_picture_defaults("colony render", COLONY_PIC_IMAGE | COLONY_PIC_FRAME);
    colony_opts o;
    colony_opts_init(&o, "colony render", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "-o", NULL)) out = colony_opt_file(&o, ".png");
        else if (colony_opt_picture(&o, &pic)) continue;
        else if (!colony_opt_operand(&o, &run, 1, "run")) colony_opt_unknown(&o);
    }
    if (o.err) return 2;
    if (!run) {
        usage(stderr);
        return 2;
    }
    if (colony_check_io("colony render", out, &run, 1)) return 2;
    col_err e = {0};
    col_frame fr;
    col_h5_reader *rd = NULL;
    long frame = -2;
    if (col_h5_reader_open(&rd, run, &e) == 0 && (frame = colony_picture_frame(&pic, rd, &e)) >= -1)
        frame = col_h5_reader_frame(rd, frame, &fr, &e) ? -2 : frame;
    col_h5_reader_close(rd);
    if (frame < -1) {
        col_err_print(&e, "colony");
        return 1;
    }
    if (!pic.h) pic.h = colony_default_height(&fr, pic.w); /* from the colony's aspect */
    pic.w += pic.w & 1, pic.h += pic.h & 1; /* even sizes: movies need them, images do not mind */
    int rc = 1;
    colony_discset ds = {0};
    colr_ctx *c = NULL;
    colr_image im = {0};
    if (colony_discset_fill(&ds, &fr, pic.field, pic.cmap, pic.rangep, pic.outline ? 1.0f : 0.0f, &e)) {
        col_err_print(&e, "colony");
        goto done;
    }
    colr_view v;
    const int bp = pic.bare ? 0 : colony_band_px(pic.h);
    colony_fit_view_bands(&fr, pic.w, pic.h, 2 * bp, 5 * bp, &v);
    if (pic.black) memset(ds.st.bg, 0, 3), memset(ds.st.outline_rgb, 0, 3);
    int sin_rc = 0;
    if (colr_ctx_create(&c, pic.w, pic.h, &e) || colr_image_alloc(&im, pic.w, pic.h, &e) || colr_draw_discs(c, &ds.d, &v, &ds.st, &im, &e) ||
        (pic.sinusoid && (sin_rc = colony_draw_front_mode(&im, &fr, &v, &e)) < 0) ||
        (!pic.bare && colony_decorate(&im, &fr, pic.field, &ds, &v, &e))) {
        col_err_print(&e, "colony");
        goto done;
    }
    if (sin_rc == 1)
        fprintf(stderr, "colony: --sinusoid: the front has no selected mode (colony analyze %s fingers): none drawn\n", run);
    char defout[1200], tbuf[64], fbuf[64];
    if (!out) {
        const char *base = strrchr(run, '/');
        snprintf(defout, sizeof defout, "%s", base ? base + 1 : run);
        char *dot = strrchr(defout, '.');
        if (dot) *dot = 0;
        snprintf(defout + strlen(defout), sizeof defout - strlen(defout), "_frame%zu.png", fr.index);
        out = defout;
    }
    snprintf(tbuf, sizeof tbuf, "%.17g", fr.t);
    snprintf(fbuf, sizeof fbuf, "%zu", fr.index);
    char vbuf[160], sbuf[64];
    snprintf(vbuf, sizeof vbuf, "%.17g %.17g %.17g %.17g", v.x0, v.y0, v.x1, v.y1);
    snprintf(sbuf, sizeof sbuf, "%g", pic.bare ? 0.0 : colony_scalebar_length(&v));
    const char *keys[] = {"Software", "colony:scene", "colony:time", "colony:frame", "colony:color", "colony:run",
                          "colony:view", "colony:scalebar_a"};
    const char *vals[] = {"colony " COL_VERSION, fr.scene ? fr.scene : "", tbuf, fbuf, pic.field, run, vbuf, sbuf};
    colony_remove_part_on_signal(out);
    if (colr_png_write(out, &im, keys, vals, 8, &e)) {
        col_err_print(&e, "colony");
        goto done;
    }
    char clipped[160] = "";
    if (ds.below || ds.above)
        snprintf(clipped, sizeof clipped, "; clipped to the range [%g, %g]: %.3g %% of the discs below, %.3g %% above",
                 ds.st.vmin, ds.st.vmax, 100.0 * ds.below / fr.n, 100.0 * ds.above / fr.n);
    fprintf(stderr, "colony: frame %zu of %zu (t = %.4g, %zu discs, %s%s) -> %s (%dx%d; %s)\n", fr.index, fr.nframes,
            fr.t, fr.n, pic.field, clipped, out, pic.w, pic.h, colr_ctx_describe(c));
    rc = 0;
done:
    colr_image_free(&im);
    colr_ctx_free(c);
    colony_discset_free(&ds);
    col_frame_free(&fr);
    return rc;
}
