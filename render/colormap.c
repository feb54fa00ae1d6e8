/* Colour maps: lookup and interpolation over the generated 256-entry tables. */
#include "render.h"

#include <math.h>
#include <string.h>

const colr_cmap *colr_cmap_find(const char *name)
{
    for (const colr_cmap *m = colr_cmaps; m->name; m++)
        if (!strcmp(m->name, name)) return m;
    return NULL;
}

void colr_cmap_rgb(const colr_cmap *m, double t, unsigned char out[3])
{
    if (!(t > 0)) t = 0; /* NaN too */
    if (t > 1) t = 1;
    const double u = t * 255;
    const int k = (int)u < 255 ? (int)u : 254;
    const double f = u - k;
    for (int c = 0; c < 3; c++) out[c] = (unsigned char)lround((1 - f) * m->rgb[k][c] + f * m->rgb[k + 1][c]);
}
