/* What every picture command shares (render, movie, panel, run --movie, and the decorations): the colour of a
 * cell by its type or lineage, the values of a colour field in the theory's scaled units, a frame's discs for
 * the renderer, and the view that fits a frame. They were in render_cmd.c, and decorate.c called into it
 * while render_cmd.c called decorate.c: a circle; both now call this file. */
#include "app.h"
#include "render/render.h"
#include "api/run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

colony_picture_opts colony_picture_defaults(const char *cmd, unsigned groups)
{
    return (colony_picture_opts){.groups = groups, .cmd = cmd, .field = "size", .w = 1024, .fps = 10, .crf = 20,
                                 .preset = "veryfast", .frame = -1, .at = NAN};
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
                const double dx = fr->position[2 * i] - cx, dy = fr->position[2 * i + 1] - cy, r = hypot(dx, dy);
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
    for (size_t i = 0; i < n; i++) x[i] = (float)fr->position[2 * i], y[i] = (float)fr->position[2 * i + 1], r[i] = (float)fr->radius[i];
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
        const double x = fr->position[2 * i], y = fr->position[2 * i + 1], r = fr->radius[i];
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
