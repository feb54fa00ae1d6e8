/* RGB images in memory. */
#include "render.h"

#include <stdlib.h>
#include <string.h>

int colr_image_alloc(colr_image *im, int w, int h, col_err *e)
{
    memset(im, 0, sizeof *im);
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384) return COL_FAIL(e, "image size %dx%d out of range (1..16384)", w, h);
    im->rgb = calloc((size_t)w * h * 3, 1);
    if (!im->rgb) return COL_FAIL(e, "out of memory for a %dx%d image", w, h);
    im->w = w, im->h = h;
    return 0;
}

void colr_image_free(colr_image *im)
{
    free(im->rgb);
    memset(im, 0, sizeof *im);
}
