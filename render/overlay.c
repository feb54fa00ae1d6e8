/* Figure furniture drawn on the read-back image: a colour legend with ticks and a title, a scale bar,
 * and lines of text. Sizes scale with the image height so that panels and movies stay legible. */
#include "colony_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const unsigned char INK[3] = {20, 20, 20};

void colr_legend(colr_image *im, colr_font *f, const colr_cmap *m, double lo, double hi, const char *title, int x, int y,
                 int len, int thick)
{
    /* a horizontal bar from (x, y) (top-left), len pixels long, with 3 ticks: lo, middle, hi */
    for (int i = 0; i < len; i++) {
        unsigned char c[3];
        colr_cmap_rgb(m, (i + 0.5) / len, c);
        colr_fill_rect(im, x + i, y, x + i + 1, y + thick, c);
    }
    colr_fill_rect(im, x, y + thick, x + len, y + thick + 1, INK);
    const int th = colr_text_height(f);
    for (int k = 0; k < 3; k++) {
        const int tx = x + (int)lround(k * (len - 1) / 2.0);
        colr_fill_rect(im, tx, y + thick, tx + 1, y + thick + th / 3, INK);
        char lab[32];
        snprintf(lab, sizeof lab, "%.3g", lo + k * (hi - lo) / 2);
        const int w = colr_text_width(f, lab);
        colr_text_draw(im, f, tx - w / 2, y + thick + th / 3 + th, lab, INK);
    }
    if (title) colr_text_draw(im, f, x, y - th / 3, title, INK);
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
