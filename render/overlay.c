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
