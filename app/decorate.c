/* Figure furniture for a rendered frame: time and colony size, a colour legend for the field, a scale bar
 * in a and in chi. Shared by colony render and colony movie. */
#include "app.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static void veil(colr_image *im, int x0, int y0, int x1, int y1)
{
    /* a light box behind text so it reads over discs */
    if (x0 < 0) x0 = 0;
    if (y0 < 0) y0 = 0;
    if (x1 > im->w) x1 = im->w;
    if (y1 > im->h) y1 = im->h;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) {
            unsigned char *p = im->rgb + 3 * ((size_t)y * im->w + x);
            for (int k = 0; k < 3; k++) p[k] = (unsigned char)(255 - (255 - p[k]) / 5);
        }
}

/* 1, 2 or 5 times a power of ten, at most x */
static double nice_below(double x)
{
    const double p = pow(10, floor(log10(x)));
    return x >= 5 * p ? 5 * p : x >= 2 * p ? 2 * p : p;
}

double colony_scalebar_length(const colr_view *v) { return nice_below(0.2 * (v->x1 - v->x0)); }
double colony_scalebar_length_chi(const colr_view *v, double chi) { return chi * nice_below(0.2 * (v->x1 - v->x0) / chi); }

int colony_default_height(const col_frame *fr, int w)
{
    colr_view v0;
    colony_fit_view(fr, w, w, &v0);
    double xs = v0.x1 - v0.x0, ys = v0.y1 - v0.y0;
    if (fr->channel) {
        double y1 = 0;
        for (size_t i = 0; i < fr->n; i++) y1 = fmax(y1, fr->position[2 * i + 1] + fr->radius[i]);
        xs = fr->width, ys = fmax(y1, 1) * 1.04;
    }
    return (int)lround(w * fmin(2.0, fmax(0.25, ys / xs)));
}

static const char *field_title(const char *field, int channel)
{
    if (!strcmp(field, "vradial") && channel) return "velocity v_y / u0";
    if (!strcmp(field, "size")) return "cell radius a_i / a";
    if (!strcmp(field, "overlap")) return "overlap d_i / d_c";
    if (!strcmp(field, "speed")) return "speed |v| / u0";
    if (!strcmp(field, "vradial")) return "velocity v_r / u0";
    return NULL;
}

void colony_draw_wall(colr_image *im, const col_frame *fr, const colr_view *v, const unsigned char bg[3])
{
    static const unsigned char dark[3] = {60, 60, 60}, light[3] = {200, 200, 200};
    const unsigned char *wall = bg[0] + bg[1] + bg[2] < 384 ? light : dark; /* seen on either background */
    if (!fr->channel || !(v->y0 < 0 && v->y1 > 0)) return; /* the wall at y = 0, when in view */
    const int wy = (int)lround(v->y1 / (v->y1 - v->y0) * im->h), t = im->h / 300 > 1 ? im->h / 300 : 1;
    const int x0 = (int)lround(-v->x0 / (v->x1 - v->x0) * im->w), x1 = (int)lround((fr->width - v->x0) / (v->x1 - v->x0) * im->w);
    colr_fill_rect(im, x0 < 0 ? 0 : x0, wy, x1 > im->w ? im->w : x1, wy + 2 * t, wall);
}

size_t colony_legend_keys(const col_frame *fr, int passive, const char *field, unsigned char *rgb, char (*lab)[24],
                          const char **title)
{
    size_t nk = 0;
    for (size_t i = 0; fr && i < fr->n; i++) passive |= fr->type[i] != COL_ACTIVE;
    if (!strcmp(field, "type")) {
        colony_type_rgb(COL_ACTIVE, rgb), snprintf(lab[nk++], 24, "active");
        *title = "particle type";
    } else if (fr && !fr->clone) {
        *title = "clone: the run stored no clone labels";
    } else {
        /* the clones present, if their colours are all distinct (at most 10, none the same mod 10): one swatch
         * each, labelled with the founder's id; else (or without a frame) the ten colours, labelled id mod 10 */
        int64_t seen[11];
        size_t ns = 0;
        int distinct = fr != NULL;
        for (size_t i = 0; fr && i < fr->n && distinct; i++) {
            if (fr->type[i] != COL_ACTIVE || !fr->clone) continue;
            size_t q = 0;
            while (q < ns && seen[q] != fr->clone[i]) q++;
            if (q < ns) continue;
            for (size_t r = 0; r < ns; r++) distinct &= colony_clone_colour(seen[r]) != colony_clone_colour(fr->clone[i]);
            if (ns == 10) distinct = 0;
            else seen[ns++] = fr->clone[i];
        }
        if (distinct) {
            for (size_t a = 1; a < ns; a++) /* ascending ids */
                for (size_t b = a; b > 0 && seen[b - 1] > seen[b]; b--) {
                    const int64_t tmp = seen[b];
                    seen[b] = seen[b - 1], seen[b - 1] = tmp;
                }
            for (; nk < ns; nk++)
                memcpy(rgb + 3 * nk, colr_palette[colony_clone_colour(seen[nk])], 3), snprintf(lab[nk], 24, "%lld", (long long)seen[nk]);
            *title = "clone (founder id)";
        } else {
            for (; nk < 10; nk++) memcpy(rgb + 3 * nk, colr_palette[nk], 3), snprintf(lab[nk], 24, "%zu", nk);
            *title = "clone (founder id mod 10)";
        }
    }
    if (passive) colony_type_rgb(COL_PASSIVE, rgb + 3 * nk), snprintf(lab[nk++], 24, "passive");
    return nk;
}

int colony_decorate(colr_image *im, const col_frame *fr, const char *field, const colony_discset *ds, const colr_view *v,
                    col_err *e)
{
    const colr_cmap *cm = ds->st.cmap;
    const double lo = ds->st.vmin, hi = ds->st.vmax;
    const int px = colony_band_px(im->h);
    colr_font *f;
    COL_TRY(e, colr_font_open(&f, px, e));
    static const unsigned char ink[3] = {20, 20, 20};
    const double chi = 0.5 / sqrt(fr->theta1);
    const col_cells cells = col_cells_of_frame(fr);
    char line[160];
    snprintf(line, sizeof line, "t = %.2f t*    %s = %.2f \xcf\x87", fr->t, fr->channel ? "L" : "R", col_cells_size(&cells) / chi);
    const int m = px / 2;
    veil(im, 0, 0, colr_text_width(f, line) + 2 * m, px + 2 * m);
    colr_text_draw(im, f, m, m + px * 4 / 5, line, ink);
    /* legend, bottom left */
    const char *title = field_title(field, fr->channel);
    const int len = im->w / 4, thick = px * 2 / 3;
    if (title) {
        const int ly = im->h - m - 2 * px - thick - px / 3;
        /* passive particles are drawn grey, outside the colour map: a swatch of their own right of the bar */
        int passive = 0;
        for (size_t i = 0; i < fr->n && !passive; i++) passive = fr->type[i] != COL_ACTIVE;
        unsigned char grey[3];
        colony_type_rgb(COL_PASSIVE, grey);
        const char *plab[1] = {"passive"};
        const int sx = m + 2 * px + len + 2 * px;
        const int pw = passive ? colr_legend_swatches(NULL, f, 1, grey, plab, NULL, 0, 0, thick) + px : 0;
        veil(im, 0, ly - px - m / 2, (passive ? sx + pw : len + 4 * px) + m, im->h);
        colr_legend(im, f, cm, lo, hi, title, m + 2 * px, ly, len, thick, /* room for the first tick label */
                    (ds->below ? 1u : 0u) | (ds->above ? 2u : 0u));
        if (passive) colr_legend_swatches(im, f, 1, grey, plab, NULL, sx, ly, thick);
    } else if (!strcmp(field, "type") || !strcmp(field, "clone")) {
        unsigned char rgb[3 * 12];
        char lab[12][24];
        const char *labels[12];
        const size_t nk = colony_legend_keys(fr, 0, field, rgb, lab, &title);
        for (size_t k = 0; k < nk; k++) labels[k] = lab[k];
        const int sz = px * 4 / 5, ly = im->h - m - 2 * px - sz - px / 3;
        const int wdt = colr_legend_swatches(NULL, f, nk, rgb, labels, title, 0, 0, sz); /* the veil goes under it */
        veil(im, 0, ly - px - m / 2, m + wdt + 2 * m, im->h);
        colr_legend_swatches(im, f, nk, rgb, labels, title, m, ly, sz);
    }
    /* scale bar, bottom right */
    const double sw = colony_scalebar_length(v);
    const int spx = (int)lround(sw * im->w / (v->x1 - v->x0));
    snprintf(line, sizeof line, "%g a = %.3g \xcf\x87", sw, sw / chi);
    const int tw = colr_text_width(f, line), bw = spx > tw ? spx : tw;
    const int bx = im->w - m - bw, by = im->h - m;
    veil(im, bx - m / 2, by - 2 * px - m, im->w, im->h);
    colr_scalebar(im, f, bx, by, spx, px / 3 > 2 ? px / 3 : 2, line);
    colony_draw_wall(im, fr, v, ds->st.bg); /* last: over the veils of the bottom band */
    colr_font_free(f);
    return 0;
}

int colony_draw_front_mode(colr_image *im, const col_frame *fr, const colr_view *v, col_err *e)
{
    const col_cells c = col_cells_of_frame(fr);
    col_fingers f;
    if (col_fingers_analyze(&c, &f, e)) return col_err_push(e, __func__, __LINE__);
    double cx = 0, cy = 0;
    (void)col_cells_centroid(&c, &cx, &cy); /* fingers found active cells, so there is a centroid */
    enum { NP = 721 };
    double x[NP], y[NP];
    const int drawn = f.mode > 0;
    for (int k = 0; drawn && k < NP; k++) {
        const double u = (double)k / (NP - 1); /* along the front, 0..1 */
        const double h = f.mean + f.mode_amplitude * cos(2 * M_PI * f.mode * u - f.phase[f.mode - 1]);
        if (fr->channel) x[k] = u * fr->width, y[k] = h;
        else x[k] = cx + h * cos(2 * M_PI * u - M_PI), y[k] = cy + h * sin(2 * M_PI * u - M_PI);
    }
    if (drawn) {
        const double wpx = im->h / 250.0 > 2 ? im->h / 250.0 : 2;
        static const unsigned char halo[3] = {255, 255, 255}, line[3] = {214, 39, 40}; /* tab10 red on white */
        colr_polyline(im, v, x, y, NP, 2.2 * wpx, halo);
        colr_polyline(im, v, x, y, NP, wpx, line);
    }
    col_fingers_free(&f);
    return drawn ? 0 : 1;
}

int colony_picture_draw(const col_frame *fr, colony_picture_opts *pic, colr_ctx **c, colr_image *im, colony_discset *ds,
                        colr_view *v, int *sinusoid_rc, col_err *e)
{
    if (!pic->h) pic->h = colony_default_height(fr, pic->w); /* from the colony's aspect */
    pic->w += pic->w & 1, pic->h += pic->h & 1; /* even sizes: movies need them, images do not mind */
    COL_TRY(e, colony_discset_fill(ds, fr, pic->field, pic->cmap, pic->rangep, pic->outline ? 1.0f : 0.0f, e));
    const int bp = pic->bare ? 0 : colony_band_px(pic->h);
    colony_fit_view_bands(fr, pic->w, pic->h, 2 * bp, 5 * bp, v);
    if (pic->black) memset(ds->st.bg, 0, 3), memset(ds->st.outline_rgb, 0, 3);
    *sinusoid_rc = 0;
    if (!*c) COL_TRY(e, colr_ctx_create(c, pic->w, pic->h, e));
    COL_TRY(e, colr_image_alloc(im, pic->w, pic->h, e));
    COL_TRY(e, colr_draw_discs(*c, &ds->d, v, &ds->st, im, e));
    if (pic->sinusoid && (*sinusoid_rc = colony_draw_front_mode(im, fr, v, e)) < 0) return col_err_push(e, __func__, __LINE__);
    if (!pic->bare) COL_TRY(e, colony_decorate(im, fr, pic->field, ds, v, e));
    return 0;
}
