/* colony panel: many runs in one figure, a grid ordered by two parameters (Theta1 x Theta2 as in Fig. 1a,
 * chi x beta as in Fig. 2), with row and column labels, one shared colour scale and a legend: from run files
 * (their parameters) or from a sweep's folder (any swept key, its manifest's values), as a PNG or, for a sweep,
 * a movie of the whole panel at equal scaled size or equal time. */
#include "sweep/sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void usage(FILE *f)
{
    colony_picture_opts p = colony_picture_defaults("colony panel", COLONY_PIC_IMAGE | COLONY_PIC_FRAME | COLONY_PIC_MOVIE);
    fprintf(f,
            "usage: colony panel RUN.h5... -o OUT.png [--cols PARAM] [--rows PARAM] [options]\n"
            "       colony panel --sweep DIR --cols KEY --rows KEY [--seed S] [--fix KEY=VALUE]... [-o OUT.png]\n"
            "                    [--movie OUT.mp4 [--by size|time] [--movie-frames N] [--fps N]] [options]\n"
            "\n"
            "Lay out runs (one frame each, default the last) on a grid: columns by the values of --cols, rows by\n"
            "--rows, increasing upward (as the paper's Fig. 1a). From run files PARAM is theta1 (default cols),\n"
            "theta2 (default rows), chi, beta or width. From a sweep's folder (colony sweep -o DIR), KEY is any\n"
            "swept key (model.theta1, or its short name theta1) and the labels are the sweep file's values; a\n"
            "run missing, failed, pending or interrupted gets a labelled empty tile. Every tile uses the same\n"
            "colour range (default: the field's), so colours compare across runs; each tile has its own scale bar\n"
            "and its time and size.\n"
            "\n"
            "  --title TEXT     a title line\n"
            "  --tile PX        the same as --size PX (the default 360)\n"
            "  --sweep DIR      the runs of a sweep (its manifest.csv)\n"
            "  --seed S         with --sweep: the runs of seed S (default: the first seed of the manifest)\n"
            "  --fix KEY=VALUE  with --sweep: a value for a swept key that is neither --cols nor --rows\n"
            "  --movie OUT.mp4  with --sweep: the whole panel animated; every tile shows its run at the same R/chi\n"
            "                   (or L/chi) as the others, --by size (default), or at the same time, --by time;\n"
            "                   each tile's view is its run's final extent unless --follow\n"
            "  --movie-frames N frames of the movie (default 100)\n"
            "\n"
            "The picture options, as in colony render, colony movie and colony run --movie (--bare: the tiles'\n"
            "discs alone, no legend; the grid's labels stay; --frame, --at: of every run):\n");
    p.w = 360;
    colony_picture_usage(f, &p);
    fprintf(f, "  -o FILE          output, a .png\n"
               "  --force          replace an existing -o or --movie file that is not colony's picture or movie\n"
               "                   (colony's are replaced; a run never)\n");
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

/* the label of a parameter or of a scene key (model.theta1 is Theta_1 too) */
static const char *param_label(const char *p)
{
    const char *dot = strchr(p, '.');
    const char *k = dot ? dot + 1 : p;
    if (!strcmp(k, "theta1")) return "\xce\x98\xe2\x82\x81"; /* Theta_1 */
    if (!strcmp(k, "theta2")) return "\xce\x98\xe2\x82\x82";
    if (!strcmp(k, "chi")) return "\xcf\x87 / a";
    if (!strcmp(k, "beta")) return "\xce\xb2";
    if (!strcmp(k, "width")) return "w / a";
    return p;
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

/* One tile: a run's frame, or a note in its place. */
typedef struct tile {
    int ci, ri;
    char *path;            /* the run's file (allocated); NULL for none */
    char note[64];         /* drawn instead of the colony when it has no frame: "missing", "failed", ... */
    col_frame fr;
    int loaded;
    /* the movie: the run's frames, their times and sizes (chi), and the one shown */
    col_h5_reader *rd;
    size_t nf;
    double *ft, *fs;
    long shown;
    colr_view fixed;       /* the movie's view of this tile: its run's final extent (unless --follow) */
    int has_fixed;
} tile;

typedef struct panel {
    int nc, nr, tile, px, left, top, bottom;
    char **clab, **rlab;   /* the values as labels */
    const char *cols, *rows, *title;
    colony_picture_opts pic; /* the picture options, as every drawing command takes them */
    colr_ctx *c;
    colr_image im, out;
    colr_font *font, *big;
    colony_discset ds;
    const colr_cmap *cm;   /* the colour map, once a tile has been drawn */
    double lo, hi;
    int categorical;
    int passive;           /* a tile had passive particles: the legend has their key */
    char bars[1024];       /* each tile's scale bar in chi, for the PNG's colony:scalebars_chi */
    int channel;           /* the runs are channels (L, not R) */
    int stamp_band;        /* a title line is kept for the movie's stamp */
    unsigned extend;       /* a tile had values below (1) or above (2) the colour range */
} panel;

static int panel_open(panel *p, col_err *e)
{
    p->px = p->tile / 18 > 12 ? p->tile / 18 : 12;
    p->left = 4 * p->px, p->top = 5 * p->px / 2 + (p->title || p->stamp_band ? 2 * p->px : 0), p->bottom = 4 * p->px;
    const int W = p->left + p->nc * p->tile, H = p->top + p->nr * p->tile + p->bottom;
    COL_TRY(e, colr_ctx_create(&p->c, p->tile, p->tile, e));
    COL_TRY(e, colr_image_alloc(&p->im, p->tile, p->tile, e));
    COL_TRY(e, colr_image_alloc(&p->out, W + (W & 1), H + (H & 1), e));
    COL_TRY(e, colr_font_open(&p->font, p->px, e));
    COL_TRY(e, colr_font_open(&p->big, p->px * 5 / 4, e));
    memset(p->out.rgb, 255, (size_t)p->out.w * p->out.h * 3);
    return 0;
}

static void panel_close(panel *p)
{
    colr_font_free(p->font), colr_font_free(p->big);
    colony_discset_free(&p->ds);
    colr_image_free(&p->im), colr_image_free(&p->out);
    colr_ctx_free(p->c);
}

static const unsigned char ink[3] = {20, 20, 20};

/* Draw tile t into the panel: its colony with scale bar and its time and size, or its note. */
static int draw_tile(panel *p, tile *t, col_err *e)
{
    const int T = p->tile;
    if (t->loaded) {
        const col_frame *fr = &t->fr;
        p->channel = fr->channel;
        const colony_picture_opts *pic = &p->pic;
        COL_TRY(e, colony_discset_fill(&p->ds, fr, pic->field, pic->cmap, pic->rangep, pic->outline ? 1.0f : 0.0f, e));
        if (pic->black) memset(p->ds.st.bg, 0, 3), memset(p->ds.st.outline_rgb, 0, 3);
        p->categorical = p->ds.categorical, p->cm = p->ds.st.cmap, p->lo = p->ds.st.vmin, p->hi = p->ds.st.vmax;
        p->extend |= (p->ds.below ? 1u : 0u) | (p->ds.above ? 2u : 0u);
        colr_view v = t->fixed;
        const int band = pic->bare ? 0 : 2 * p->px;
        if (!t->has_fixed) colony_fit_view_bands(fr, T, T, band, band, &v); /* the stamp above, the scale bar below: off the cells */
        COL_TRY(e, colr_draw_discs(p->c, &p->ds.d, &v, &p->ds.st, &p->im, e));
        if (pic->sinusoid && colony_draw_front_mode(&p->im, fr, &v, e) < 0) return col_err_push(e, __func__, __LINE__);
        colony_draw_wall(&p->im, fr, &v, p->ds.st.bg);
        for (size_t i = 0; i < fr->n && !p->passive; i++) p->passive = fr->type[i] != COL_ACTIVE;
        if (pic->bare) goto place;
        /* round in chi, the unit the tiles share (their a differs in chi) */
        const double chi = 0.5 / sqrt(fr->theta1), sw = colony_scalebar_length_chi(&v, chi);
        char lab[96];
        snprintf(lab, sizeof lab, "%.3g \xcf\x87", sw / chi);
        const size_t nb = strlen(p->bars);
        if (nb + 24 < sizeof p->bars) snprintf(p->bars + nb, sizeof p->bars - nb, "%s%.6g", nb ? " " : "", sw / chi);
        const int spx = (int)lround(sw * T / (v.x1 - v.x0)), tw = colr_text_width(p->font, lab);
        colr_scalebar(&p->im, p->font, T - (spx > tw ? spx : tw) - p->px / 2, T - p->px / 2, spx, p->px / 4 > 2 ? p->px / 4 : 2,
                      lab);
        col_cells c = col_cells_of_frame(fr);
        snprintf(lab, sizeof lab, "t = %.3g, %s = %.3g \xcf\x87", fr->t, fr->channel ? "L" : "R", col_cells_size(&c) / chi);
        /* on a white box: the view fits the colony, whose edge the stamp would cross */
        colr_fill_rect(&p->im, 0, 0, p->px + colr_text_width(p->font, lab), p->px * 7 / 4, (const unsigned char[3]){255, 255, 255});
        colr_text_draw(&p->im, p->font, p->px / 2, p->px * 4 / 3, lab, ink);
    } else {
        static const unsigned char grey[3] = {232, 232, 232};
        colr_fill_rect(&p->im, 0, 0, T, T, grey);
        colr_fill_rect(&p->im, 2, 2, T - 2, T - 2, (const unsigned char[3]){245, 245, 245});
        colr_text_draw(&p->im, p->big, (T - colr_text_width(p->big, t->note)) / 2, T / 2 - p->px / 2, t->note, ink);
    }
place:;
    const int x0 = p->left + t->ci * T, y0 = p->top + (p->nr - 1 - t->ri) * T; /* rows increase upward */
    for (int y = 0; y < T; y++)
        memcpy(p->out.rgb + 3 * ((size_t)(y0 + y) * p->out.w + x0), p->im.rgb + 3 * (size_t)y * T, 3 * (size_t)T);
    return 0;
}

/* the labels, the title (with a stamp for the movie) and the legend */
static void draw_labels(panel *p, const char *stamp)
{
    char lab[256];
    colr_fill_rect(&p->out, 0, 0, p->out.w, p->top, (const unsigned char[3]){255, 255, 255});
    for (int i = 0; i < p->nc; i++) {
        snprintf(lab, sizeof lab, "%s = %s", param_label(p->cols), p->clab[i]);
        colr_text_draw(&p->out, p->big, p->left + i * p->tile + (p->tile - colr_text_width(p->big, lab)) / 2,
                       p->top - p->px / 2, lab, ink);
    }
    for (int j = 0; j < p->nr; j++) {
        const int y = p->top + (p->nr - 1 - j) * p->tile + p->tile / 2;
        colr_text_draw(&p->out, p->font, p->px / 3, y - p->px / 2, param_label(p->rows), ink);
        colr_text_draw(&p->out, p->font, p->px / 3, y + p->px, p->rlab[j], ink);
    }
    if (p->title || stamp) {
        snprintf(lab, sizeof lab, "%s%s%s", p->title ? p->title : "", p->title && stamp ? "   " : "", stamp ? stamp : "");
        colr_text_draw(&p->out, p->big, p->left, p->px * 3 / 2, lab, ink);
    }
    const char *field = p->pic.field;
    if (!p->pic.bare && !p->categorical && p->cm) {
        static const char *titles[][2] = {{"size", "cell radius a_i / a"}, {"overlap", "overlap d_i / d_c"},
                                          {"speed", "speed |v| / u0"}, {"vradial", "velocity v_r / u0"}};
        const char *t = field;
        for (int i = 0; i < 4; i++)
            if (!strcmp(field, titles[i][0])) t = titles[i][1];
        const int lx = p->left + 2 * p->px, ly = p->top + p->nr * p->tile + 3 * p->px / 2;
        colr_legend(&p->out, p->font, p->cm, p->lo, p->hi, t, lx, ly, p->out.w / 3, p->px * 2 / 3, p->extend);
        if (p->passive) { /* drawn grey, outside the colour map: their own swatch right of the bar */
            unsigned char grey[3];
            colony_type_rgb(COL_PASSIVE, grey);
            const char *plab[1] = {"passive"};
            colr_legend_swatches(&p->out, p->font, 1, grey, plab, NULL, lx + p->out.w / 3 + 3 * p->px, ly, p->px * 2 / 3);
        }
    } else if (!p->pic.bare && p->categorical) { /* type, clone: the keys of every run (clones as founder id mod 10) */
        unsigned char rgb[3 * 12];
        char lab[12][24];
        const char *labels[12], *t;
        const size_t nk = colony_legend_keys(NULL, p->passive, field, rgb, lab, &t);
        for (size_t k = 0; k < nk; k++) labels[k] = lab[k];
        colr_legend_swatches(&p->out, p->font, nk, rgb, labels, t, p->left + 2 * p->px, p->top + p->nr * p->tile + 3 * p->px / 2,
                             p->px * 2 / 3);
    }
}

static int write_png(panel *p, const char *out, col_err *e)
{
    const char *keys[] = {"Software", "colony:color", "colony:cols", "colony:rows", "colony:scalebars_chi"};
    const char *vals[] = {"colony " COL_VERSION, p->pic.field, p->cols, p->rows, p->bars};
    colony_remove_parts_on_signal();
    return colony_png_out(out, &p->out, keys, vals, 5, e);
}

/* the frame of a run that --frame or --at picks */
static int read_frame(const char *path, const colony_picture_opts *pic, col_frame *fr, col_err *e)
{
    col_h5_reader *rd;
    COL_TRY(e, col_h5_reader_open(&rd, path, e));
    long k = -1;
    const int rc = colony_picture_frame(pic, rd, &k, e) || col_h5_reader_frame(rd, k, fr, e);
    col_h5_reader_close(rd);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

/* ---------- from a sweep's folder ---------- */

/* distinct values of manifest column c among rows (first appearance), sorted numerically when all are numbers */
static int column_values(const colony_manifest *m, int c, const int *use, char ***vals)
{
    char **v = calloc((size_t)m->nrows + 1, sizeof *v);
    int n = 0, numeric = 1;
    if (!v) return -1;
    for (int r = 0; r < m->nrows; r++) {
        if (!use[r]) continue;
        int seen = 0;
        for (int q = 0; q < n; q++) seen |= !strcmp(v[q], m->rows[r][c]);
        if (!seen) v[n++] = m->rows[r][c];
    }
    for (int q = 0; q < n; q++) {
        char *end;
        strtod(v[q], &end);
        if (*end || !*v[q]) numeric = 0;
    }
    for (int a = 1; a < n; a++) /* insertion sort: a handful of values */
        for (int b = a; b > 0; b--) {
            const int swap = numeric ? strtod(v[b], NULL) < strtod(v[b - 1], NULL) : strcmp(v[b], v[b - 1]) < 0;
            if (!swap) break;
            char *t = v[b];
            v[b] = v[b - 1], v[b - 1] = t;
        }
    *vals = v;
    return n;
}

/* the manifest column of a key given as model.theta1 or as theta1 */
static int key_column(const colony_manifest *m, const char *key, const char *what, const char *dir)
{
    int c = colony_manifest_col(m, key);
    for (int q = 0; c < 0 && !strchr(key, '.') && q < m->ncols; q++) {
        const char *dot = strchr(m->head[q], '.');
        if (dot && !strcmp(dot + 1, key)) c = q;
    }
    if (c < 0 || !strchr(m->head[c], '.')) {
        char known[1024] = "";
        size_t l = 0;
        for (int q = 0; q < m->ncols; q++)
            if (strchr(m->head[q], '.') && l < sizeof known) l += (size_t)snprintf(known + l, sizeof known - l, "%s%s", l ? ", " : "", m->head[q]);
        fprintf(stderr, "colony panel: %s %s: not a swept key of %s (swept: %s)\n", what, key, dir, known);
        return -1;
    }
    return c;
}

/* frame times and sizes of a tile's run, for the movie */
static int tile_index(tile *t, col_err *e)
{
    COL_TRY(e, col_h5_reader_open(&t->rd, t->path, e));
    t->nf = col_h5_reader_nframes(t->rd);
    t->ft = malloc((t->nf + 1) * sizeof *t->ft), t->fs = malloc((t->nf + 1) * sizeof *t->fs);
    if (!t->ft || !t->fs) return COL_FAIL(e, "out of memory");
    for (size_t k = 0; k < t->nf; k++) {
        col_frame fr;
        COL_TRY(e, col_h5_reader_frame(t->rd, (long)k, &fr, e));
        col_cells c = col_cells_of_frame(&fr);
        t->ft[k] = fr.t, t->fs[k] = col_cells_size(&c) / (0.5 / sqrt(fr.theta1));
        col_frame_free(&fr);
    }
    t->shown = -1;
    return 0;
}

static int sweep_movie(panel *p, tile *tiles, int nt, const char *out, int by_time, int nframes, col_err *e)
{
    const int band = p->pic.bare ? 0 : 2 * p->px;
    double lo = INFINITY, hi = -INFINITY;
    for (int q = 0; q < nt; q++) {
        tile *t = &tiles[q];
        if (!t->path) continue;
        if (tile_index(t, e)) return col_err_push(e, __func__, __LINE__);
        if (t->nf == 0) continue;
        if (!p->pic.follow) { /* the view of the run's last frame, held over the movie: the colony grows into it */
            col_frame last;
            if (col_h5_reader_frame(t->rd, -1, &last, e)) return col_err_push(e, __func__, __LINE__);
            colony_fit_view_bands(&last, p->tile, p->tile, band, band, &t->fixed);
            t->has_fixed = 1;
            col_frame_free(&last);
        }
        const double *v = by_time ? t->ft : t->fs;
        lo = fmin(lo, v[0]), hi = fmax(hi, v[t->nf - 1]);
    }
    if (!(hi >= lo)) return COL_FAIL(e, "no run of the panel has a frame: nothing to animate");
    colony_movie m = {0};
    colony_remove_parts_on_signal(); /* before the first frame: an interrupted encoding leaves no .part */
    COL_TRY(e, colony_movie_open(&m, out, p->out.w, p->out.h, &p->pic, e));
    for (int k = 0; k < nframes; k++) {
        const double target = nframes > 1 ? lo + (hi - lo) * k / (nframes - 1) : hi;
        for (int q = 0; q < nt; q++) {
            tile *t = &tiles[q];
            if (!t->rd || t->nf == 0) {
                if (k == 0 && draw_tile(p, t, e)) goto fail;
                continue;
            }
            const double *v = by_time ? t->ft : t->fs;
            long f = 0; /* the last frame at or before the target (the first if none is) */
            while ((size_t)f + 1 < t->nf && v[f + 1] <= target) f++;
            if (f == t->shown) continue;
            if (t->loaded) col_frame_free(&t->fr), t->loaded = 0;
            if (col_h5_reader_frame(t->rd, f, &t->fr, e)) goto fail;
            t->loaded = 1, t->shown = f;
            if (draw_tile(p, t, e)) goto fail;
        }
        char stamp[64];
        if (by_time) snprintf(stamp, sizeof stamp, "t = %.3g", target);
        else snprintf(stamp, sizeof stamp, "%s = %.3g \xcf\x87", p->channel ? "L" : "R", target);
        draw_labels(p, stamp);
        if (colony_movie_add(&m, &p->out, e)) goto fail;
    }
    return colony_movie_close(&m, e);
fail:
    colony_movie_abort(&m);
    return col_err_push(e, __func__, __LINE__);
}

static int from_sweep(panel *p, const char *dir, const char *seed, char **fixes, int nfix, const char *out,
                      const char *movie, int by_time, int nframes)
{
    colony_manifest m;
    col_err e = {0};
    if (colony_manifest_read(&m, dir, &e)) {
        col_err_print(&e, "colony panel");
        return 2;
    }
    int rc = 2, nt = 0;
    int *use = calloc((size_t)m.nrows + 1, sizeof *use);
    tile *tiles = calloc((size_t)m.nrows + 1, sizeof *tiles);
    char **cv = NULL, **rv = NULL;
    const int cc = key_column(&m, p->cols, "--cols", dir), rc_ = key_column(&m, p->rows, "--rows", dir);
    const int cs = colony_manifest_col(&m, "seed"), cf = colony_manifest_col(&m, "file"), cst = colony_manifest_col(&m, "status");
    if (!use || !tiles || cc < 0 || rc_ < 0) goto done;
    if (cs < 0 || cf < 0 || cst < 0) {
        fprintf(stderr, "colony panel: %s/manifest.csv lacks the seed, file or status column\n", dir);
        goto done;
    }
    if (cc == rc_) {
        fprintf(stderr, "colony panel: --cols and --rows are the same key (%s)\n", m.head[cc]);
        goto done;
    }
    p->cols = m.head[cc], p->rows = m.head[rc_];
    for (int r = 0; r < m.nrows; r++) use[r] = 1;
    if (!seed) seed = m.nrows > 0 ? m.rows[0][cs] : ""; /* the sweep file's first seed */
    for (int k = 0; k < nfix; k++) { /* each --fix names a swept key */
        const char *eq = strchr(fixes[k], '=');
        int known = 0;
        for (int q = 0; q < m.ncols; q++) {
            const char *dot = strchr(m.head[q], '.');
            if (!dot) continue;
            const size_t l = (size_t)(eq - fixes[k]);
            known |= (strlen(m.head[q]) == l && !strncmp(fixes[k], m.head[q], l)) ||
                     (strlen(dot + 1) == l && !strncmp(fixes[k], dot + 1, l));
        }
        if (!known) {
            fprintf(stderr, "colony panel: --fix %s: not a swept key of %s\n", fixes[k], dir);
            goto done;
        }
    }
    /* every swept key but the two: one value, from --fix or because the sweep has one */
    for (int q = 0; q < m.ncols; q++) {
        if (!strchr(m.head[q], '.') || q == cc || q == rc_) continue;
        const char *fixed = NULL;
        for (int k = 0; k < nfix; k++) {
            const size_t l = strlen(m.head[q]);
            const char *eq = strchr(fixes[k], '=');
            const char *dot = strchr(m.head[q], '.');
            if (eq && ((size_t)(eq - fixes[k]) == l && !strncmp(fixes[k], m.head[q], l))) fixed = eq + 1;
            else if (eq && !strchr(fixes[k], '.') && (size_t)(eq - fixes[k]) == strlen(dot + 1) &&
                     !strncmp(fixes[k], dot + 1, (size_t)(eq - fixes[k])))
                fixed = eq + 1;
        }
        char **vals;
        const int nv = column_values(&m, q, use, &vals);
        if (!fixed && nv > 1) {
            fprintf(stderr, "colony panel: the sweep also varies %s (%d values): choose one with --fix %s=VALUE\n",
                    m.head[q], nv, m.head[q]);
            free(vals);
            goto done;
        }
        int found = 0;
        for (int r = 0; r < m.nrows; r++)
            if (fixed && strcmp(m.rows[r][q], fixed)) use[r] = 0;
            else found = 1;
        free(vals);
        if (fixed && !found) {
            fprintf(stderr, "colony panel: --fix %s=%s: no run of the sweep has that value\n", m.head[q], fixed);
            goto done;
        }
    }
    int any = 0;
    for (int r = 0; r < m.nrows; r++)
        if (use[r] && strcmp(m.rows[r][cs], seed)) use[r] = 0;
        else any |= use[r];
    if (!any) {
        fprintf(stderr, "colony panel: no run of seed %s in %s\n", seed, dir);
        goto done;
    }
    p->nc = column_values(&m, cc, use, &cv), p->nr = column_values(&m, rc_, use, &rv);
    p->clab = cv, p->rlab = rv;
    for (int r = 0; r < m.nrows; r++) {
        if (!use[r]) continue;
        tile *t = &tiles[nt++];
        for (int i = 0; i < p->nc; i++)
            if (!strcmp(cv[i], m.rows[r][cc])) t->ci = i;
        for (int j = 0; j < p->nr; j++)
            if (!strcmp(rv[j], m.rows[r][rc_])) t->ri = j;
        const char *status = m.rows[r][cst];
        char *slash = col_str_cat(dir, "/");
        t->path = slash ? col_str_cat(slash, m.rows[r][cf]) : NULL;
        free(slash);
        if (!t->path) {
            snprintf(t->note, sizeof t->note, "out of memory");
        } else if (strcmp(status, "done")) {
            snprintf(t->note, sizeof t->note, "%s", status);
            free(t->path), t->path = NULL;
        } else if (access(t->path, F_OK) != 0) {
            snprintf(t->note, sizeof t->note, "missing");
            free(t->path), t->path = NULL;
        } else if (read_frame(t->path, &p->pic, &t->fr, &e)) {
            goto fail; /* a file that is there but unreadable, or no such frame: say so */
        } else {
            t->loaded = 1;
        }
    }
    p->stamp_band = movie != NULL;
    if (panel_open(p, &e)) goto fail;
    for (int q = 0; q < nt; q++)
        if (draw_tile(p, &tiles[q], &e)) goto fail;
    draw_labels(p, NULL);
    if (out) {
        if (write_png(p, out, &e)) goto fail;
        fprintf(stderr, "colony: panel of %d runs of %s (%d x %d, %s by %s, seed %s) -> %s (%dx%d)\n", nt, dir, p->nr,
                p->nc, p->rows, p->cols, seed, out, p->out.w, p->out.h);
    }
    if (movie) {
        for (int q = 0; q < nt; q++)
            if (tiles[q].loaded) col_frame_free(&tiles[q].fr), tiles[q].loaded = 0;
        if (sweep_movie(p, tiles, nt, movie, by_time, nframes, &e)) goto fail;
        fprintf(stderr, "colony: panel movie of %d runs, %d frames at equal %s -> %s\n", nt, nframes,
                by_time ? "time" : "scaled size", movie);
    }
    rc = 0;
    goto done;
fail:
    col_err_print(&e, "colony");
    rc = 1;
done:
    for (int q = 0; q < nt; q++) {
        if (tiles[q].loaded) col_frame_free(&tiles[q].fr);
        col_h5_reader_close(tiles[q].rd);
        free(tiles[q].ft), free(tiles[q].fs), free(tiles[q].path);
    }
    panel_close(p);
    free(tiles), free(use), free(cv), free(rv);
    colony_manifest_free(&m);
    return rc && e.status ? e.status : rc; /* 2: an output in the way (col_out_begin) */
}

/* ---------- from run files ---------- */

static int from_runs(panel *p, const char *const *runs, int nruns, const char *out)
{
    col_err e = {0};
    int rc = 1, loaded = 0;
    tile *tiles = calloc((size_t)nruns, sizeof *tiles);
    double *cv = malloc(nruns * sizeof *cv), *rv = malloc(nruns * sizeof *rv);
    double *cd = malloc(nruns * sizeof *cd), *rd = malloc(nruns * sizeof *rd);
    char **labels = calloc(2 * (size_t)nruns, sizeof *labels);
    if (!tiles || !cv || !rv || !cd || !rd || !labels) goto done;
    for (; loaded < nruns; loaded++) {
        col_frame *fr = &tiles[loaded].fr;
        if (read_frame(runs[loaded], &p->pic, fr, &e)) {
            col_err_print(&e, "colony");
            goto done;
        }
        tiles[loaded].loaded = 1;
        cv[loaded] = param_of(fr, p->cols), rv[loaded] = param_of(fr, p->rows);
        if (isnan(cv[loaded]) || isnan(rv[loaded])) {
            fprintf(stderr, "colony panel: %s has no %s (beta needs a run with a medium; width a channel)\n", runs[loaded],
                    isnan(cv[loaded]) ? p->cols : p->rows);
            loaded++;
            goto done;
        }
        for (int q = 0; q < loaded; q++)
            if (fabs(cv[q] - cv[loaded]) <= 1e-9 * fabs(cv[q]) && fabs(rv[q] - rv[loaded]) <= 1e-9 * fabs(rv[q])) {
                fprintf(stderr, "colony panel: %s and %s have the same %s and %s: they would share a tile (choose other "
                                "--cols/--rows)\n", runs[q], runs[loaded], p->cols, p->rows);
                loaded++;
                goto done;
            }
    }
    memcpy(cd, cv, nruns * sizeof *cd), memcpy(rd, rv, nruns * sizeof *rd);
    p->nc = distinct(cd, nruns), p->nr = distinct(rd, nruns);
    for (int i = 0; i < p->nc + p->nr; i++)
        if (asprintf(&labels[i], "%.3g", i < p->nc ? cd[i] : rd[i - p->nc]) < 0) goto done;
    p->clab = labels, p->rlab = labels + p->nc;
    for (int q = 0; q < nruns; q++) tiles[q].ci = index_of(cd, p->nc, cv[q]), tiles[q].ri = index_of(rd, p->nr, rv[q]);
    if (panel_open(p, &e)) goto fail;
    for (int q = 0; q < nruns; q++)
        if (draw_tile(p, &tiles[q], &e)) goto fail;
    draw_labels(p, NULL);
    if (write_png(p, out, &e)) goto fail;
    fprintf(stderr, "colony: panel of %d runs (%d x %d, %s by %s) -> %s (%dx%d)\n", nruns, p->nr, p->nc, p->rows, p->cols,
            out, p->out.w, p->out.h);
    rc = 0;
    goto done;
fail:
    col_err_print(&e, "colony");
done:
    for (int q = 0; q < loaded; q++) col_frame_free(&tiles[q].fr);
    for (int i = 0; labels && i < 2 * nruns; i++) free(labels[i]);
    panel_close(p);
    free(tiles), free(cv), free(rv), free(cd), free(rd), free(labels);
    return rc && e.status ? e.status : rc; /* 2: an output in the way (col_out_begin) */
}

int colony_cmd_panel(int argc, char **argv)
{
    static const char *const params[] = {"theta1", "theta2", "chi", "beta", "width", NULL};
    static const char *const bys[] = {"size", "time", NULL};
    const char *out = NULL, *sweep = NULL, *seed = NULL, *movie = NULL;
    int nframes = 100, by_time = 0, force = 0;
    panel p = {.cols = NULL, .rows = NULL};
    p.pic = colony_picture_defaults("colony panel", COLONY_PIC_IMAGE | COLONY_PIC_FRAME | COLONY_PIC_MOVIE);
    p.pic.w = 360;
    const char **runs = calloc((size_t)argc + 1, sizeof *runs);
    char **fixes = calloc((size_t)argc + 1, sizeof *fixes);
    int nruns = 0, nfix = 0;
    if (!runs || !fixes) return free(runs), free(fixes), 1;
    colony_opts o;
    colony_opts_init(&o, "colony panel", argc, argv);
    while (colony_opts_next(&o)) {
        int i;
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            free(runs), free(fixes);
            return 0;
        } else if (colony_opt(&o, "-o", NULL)) out = colony_opt_file(&o, ".png");
        else if (colony_opt(&o, "--force", NULL)) force = 1;
        else if (colony_opt(&o, "--cols", NULL) || colony_opt(&o, "--rows", NULL)) {
            const int is_cols = !strcmp(o.name, "--cols");
            const char *v = colony_opt_str(&o);
            if (v && strchr(v, '.')) *(is_cols ? &p.cols : &p.rows) = v; /* a scene key: --sweep's */
            else if (v) {
                for (i = 0; params[i] && strcmp(v, params[i]); i++) continue;
                if (params[i]) *(is_cols ? &p.cols : &p.rows) = params[i];
                else if (sweep || !strchr(v, '.')) *(is_cols ? &p.cols : &p.rows) = v; /* checked once the mode is known */
            }
        } else if (colony_opt(&o, "--title", NULL)) p.title = colony_opt_str(&o);
        else if (colony_opt(&o, "--tile", NULL)) colony_opt_int(&o, &p.pic.w, 64, 4096), p.pic.h = 0;
        else if (colony_opt_picture(&o, &p.pic)) continue;
        else if (colony_opt(&o, "--sweep", NULL)) sweep = colony_opt_str(&o);
        else if (colony_opt(&o, "--seed", NULL)) seed = colony_opt_str(&o);
        else if (colony_opt(&o, "--fix", NULL)) {
            const char *v = colony_opt_str(&o);
            if (v && !strchr(v, '=')) colony_opts_fail(&o, "--fix: expected KEY=VALUE, got '%s'", v);
            else if (v) fixes[nfix++] = (char *)v;
        } else if (colony_opt(&o, "--movie", NULL)) movie = colony_opt_file(&o, ".mp4");
        else if (colony_opt(&o, "--by", NULL)) {
            if ((i = colony_opt_choice(&o, bys)) >= 0) by_time = i == 1;
        } else if (colony_opt(&o, "--movie-frames", NULL)) colony_opt_int(&o, &nframes, 1, 100000);
        else if (colony_opt_is_operand(&o)) runs[nruns++] = o.arg;
        else colony_opt_unknown(&o);
    }
    int bad = o.err;
    if (!bad && p.pic.h && p.pic.h != p.pic.w)
        bad = fprintf(stderr, "colony panel: --size %dx%d: the tiles are square: give --size W (or WxW)\n", p.pic.w, p.pic.h);
    if (!bad && !movie && (p.pic.given_groups & COLONY_PIC_MOVIE))
        bad = fprintf(stderr, "colony panel: --fps, --crf, --preset and --follow go with --movie OUT.mp4\n");
    if (!bad && movie && !out && (p.pic.given_groups & COLONY_PIC_FRAME))
        bad = fprintf(stderr, "colony panel: --frame and --at pick the frame of the PNG (-o): the movie shows every run "
                              "at each size or time\n");
    if (!bad && (p.pic.w < 64 || p.pic.w > 4096))
        bad = fprintf(stderr, "colony panel: --size %d: a tile of 64..4096 pixels\n", p.pic.w);
    p.tile = p.pic.w;
    if (!bad && sweep && nruns) bad = fprintf(stderr, "colony panel: give run files or --sweep DIR, not both\n");
    if (!bad && !sweep && (seed || nfix || movie))
        bad = fprintf(stderr, "colony panel: --seed, --fix and --movie go with --sweep DIR\n");
    for (int q = 0; !bad && !sweep && q < 2; q++) { /* run files: one of their parameters */
        const char *v = q ? p.rows : p.cols;
        int i = 0;
        while (v && params[i] && strcmp(v, params[i])) i++;
        if (v && !params[i])
            bad = fprintf(stderr, "colony panel: %s: expected theta1, theta2, chi, beta or width for run files (a scene key "
                                  "such as model.theta1 goes with --sweep DIR), got '%s'\n", q ? "--rows" : "--cols", v);
    }
    if (!bad && sweep && (!p.cols || !p.rows))
        bad = fprintf(stderr, "colony panel: --sweep needs --cols KEY and --rows KEY (swept keys)\n");
    if (!bad && sweep && !out && !movie) bad = fprintf(stderr, "colony panel: give -o OUT.png, --movie OUT.mp4 or both\n");
    if (!bad && !sweep && (!nruns || !out)) bad = (usage(stderr), 1);
    const int nin = sweep ? 0 : nruns; /* a sweep's runs are its folder's .h5 files: no .png or .mp4 is one */
    if (!bad && !sweep && colony_check_in("colony panel", runs, nruns)) bad = 1;
    if (!bad && out && colony_check_out("colony panel", out, force, COLONY_OUT_PNG, runs, nin)) bad = 1;
    if (!bad && movie && colony_check_out("colony panel", movie, force, COLONY_OUT_MP4, runs, nin)) bad = 1;
    if (bad) {
        free(runs), free(fixes);
        return 2;
    }
    p.tile += p.tile & 1;
    int rc;
    if (sweep) rc = from_sweep(&p, sweep, seed, fixes, nfix, out, movie, by_time, nframes);
    else {
        if (!p.cols) p.cols = "theta1";
        if (!p.rows) p.rows = "theta2";
        rc = from_runs(&p, runs, nruns, out);
    }
    free(runs), free(fixes);
    return rc;
}
