/* Figure furniture drawn on the read-back image: a colour legend with ticks and a title, a scale bar,
 * and lines of text. Sizes scale with the image height so that panels and movies stay legible. */
#include "render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const unsigned char INK[3] = {20, 20, 20};

/* Tick values for [lo, hi]: the multiples of a round step (1, 2, 2.5 or 5 x 10^k) giving 3 to 6 ticks; n of them
 * into t (at most 8). */
static int round_ticks(double lo, double hi, double *t)
{
    const double span = hi - lo;
    if (!(span > 0)) {
        t[0] = lo;
        return 1;
    }
    static const double mant[] = {1, 2, 2.5, 5};
    double step = 0;
    for (double p = pow(10, floor(log10(span)) - 1); step == 0; p *= 10)
        for (int k = 0; k < 4 && step == 0; k++)
            if (span / (mant[k] * p) <= 5) step = mant[k] * p;
    int n = 0;
    for (double v = ceil(lo / step - 1e-9) * step; v <= hi * (1 + 1e-12) + 1e-12 * step && n < 8; v += step)
        t[n++] = fabs(v) < 1e-9 * step ? 0 : v;
    return n;
}

void colr_legend(colr_image *im, colr_font *f, const colr_cmap *m, double lo, double hi, const char *title, int x, int y,
                 int len, int thick, unsigned extend)
{
    /* a horizontal bar from (x, y) (top-left), len pixels long; a clipped end (extend bit 1: values below lo,
     * bit 2: above hi) ends in a triangle of its colour, as matplotlib's extend does */
    for (int i = 0; i < len; i++) {
        unsigned char c[3];
        colr_cmap_rgb(m, (i + 0.5) / len, c);
        colr_fill_rect(im, x + i, y, x + i + 1, y + thick, c);
    }
    for (int end = 0; end < 2; end++) {
        if (!(extend & (1u << end))) continue;
        unsigned char c[3];
        colr_cmap_rgb(m, end ? 1.0 : 0.0, c);
        const int tl = thick; /* the triangle's length */
        for (int i = 0; i < tl; i++) {
            const int half = (int)lround(0.5 * thick * (tl - i) / tl), xi = end ? x + len + i : x - 1 - i;
            colr_fill_rect(im, xi, y + thick / 2 - half, xi + 1, y + thick / 2 + half + (thick & 1), c);
        }
    }
    colr_fill_rect(im, x, y + thick, x + len, y + thick + 1, INK);
    const int th = colr_text_height(f);
    double t[8];
    const int nt = round_ticks(lo, hi, t);
    int last_right = -1000000;
    /* the lower end at 1/sqrt 2 (the newborn radius) is labelled so: no round value is near it */
    const int root2 = fabs(lo - M_SQRT1_2) < 1e-9;
    for (int k = -1; k < nt; k++) {
        const double v = k < 0 ? lo : t[k];
        if (k < 0 && !root2) continue;
        if (k >= 0 && root2 && (v - lo) / (hi - lo) < 0.12) continue; /* too close to the 1/sqrt 2 label */
        const int tx = x + (int)lround((v - lo) / (hi - lo) * (len - 1));
        char lab[32];
        if (k < 0) snprintf(lab, sizeof lab, "1/\xe2\x88\x9a" "2"); /* 1/sqrt 2 */
        else snprintf(lab, sizeof lab, "%.4g", v);
        const int w = colr_text_width(f, lab);
        if (tx - w / 2 < last_right + th / 2) continue; /* labels never overlap */
        colr_fill_rect(im, tx, y + thick, tx + 1, y + thick + th / 3, INK);
        colr_text_draw(im, f, tx - w / 2, y + thick + th / 3 + th, lab, INK);
        last_right = tx + w / 2;
    }
    if (title) colr_text_draw(im, f, x, y - th / 3, title, INK);
}

int colr_legend_swatches(colr_image *im, colr_font *f, size_t n, const unsigned char *rgb, const char *const *labels,
                         const char *title, int x, int y, int size)
{
    /* as colr_legend: title above, the swatches on one row from (x, y), each label centred below its swatch */
    /* between two labels at least two thirds of a line's height: "active passive", not "activepassive" */
    const int th = colr_text_height(f), gap = size / 2 > th * 2 / 3 ? size / 2 : th * 2 / 3 > 2 ? th * 2 / 3 : 2;
    int cx = x;
    for (size_t k = 0; k < n; k++) {
        const int lw = colr_text_width(f, labels[k]), cw = lw > size ? lw : size;
        const int sx = cx + (cw - size) / 2;
        if (im) colr_fill_rect(im, sx, y, sx + size, y + size, rgb + 3 * k);
        if (im) colr_text_draw(im, f, cx + (cw - lw) / 2, y + size + th / 3 + th, labels[k], INK);
        cx += cw + gap;
    }
    if (title && im) colr_text_draw(im, f, x, y - th / 3, title, INK);
    const int tw = title ? colr_text_width(f, title) : 0;
    return cx - gap - x > tw ? cx - gap - x : tw;
}

void colr_scalebar(colr_image *im, colr_font *f, int x, int y, int len_px, int thick, const char *label)
{
    /* (x, y) is the bar's bottom-left corner; the label sits above it */
    colr_fill_rect(im, x, y - thick, x + len_px, y, INK);
    if (label) colr_text_draw(im, f, x, y - thick - colr_text_height(f) / 3, label, INK);
}

void colr_polyline(colr_image *im, const colr_view *v, const double *x, const double *y, size_t n, double width_px,
                   const unsigned char rgb[3])
{
    /* world to pixel centres: x to the right, y up (rows run top to bottom) */
    const double sx = im->w / (v->x1 - v->x0), sy = im->h / (v->y1 - v->y0), r = 0.5 * width_px;
    for (size_t k = 0; k + 1 < n; k++) {
        const double ax = (x[k] - v->x0) * sx, ay = (v->y1 - y[k]) * sy;
        const double bx = (x[k + 1] - v->x0) * sx, by = (v->y1 - y[k + 1]) * sy;
        const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
        const int i0 = (int)floor(fmin(ax, bx) - r), i1 = (int)ceil(fmax(ax, bx) + r);
        const int j0 = (int)floor(fmin(ay, by) - r), j1 = (int)ceil(fmax(ay, by) + r);
        for (int j = j0 < 0 ? 0 : j0; j <= j1 && j < im->h; j++)
            for (int i = i0 < 0 ? 0 : i0; i <= i1 && i < im->w; i++) {
                /* distance from the pixel's centre to the segment */
                const double px = i + 0.5 - ax, py = j + 0.5 - ay;
                double t = len2 > 0 ? (px * dx + py * dy) / len2 : 0;
                t = t < 0 ? 0 : t > 1 ? 1 : t;
                const double ex = px - t * dx, ey = py - t * dy;
                if (ex * ex + ey * ey <= r * r) memcpy(im->rgb + 3 * ((size_t)j * im->w + i), rgb, 3);
            }
    }
}
