/* In-situ rendering for colony run: each stored frame (and the initial and final states) is drawn while
 * the run goes, to an MP4 and/or numbered PNGs, without storing every frame in HDF5 (frames can be
 * rendered even with --no-output). The view follows the colony, since its final extent is not known yet. */
#include "app.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <errno.h>
#include <string.h>
#include <sys/stat.h>

int colony_insitu_open(colony_insitu *r, const char *movie, const char *frames_dir, const char *field, int w, int h,
                       int fps, const char *scene_text, col_err *e)
{
    memset(r, 0, sizeof *r);
    r->field = field;
    r->frames_dir = frames_dir;
    r->scene = scene_text;
    r->w = w + (w & 1), r->h = h + (h & 1);
    if (frames_dir && mkdir(frames_dir, 0777) != 0 && errno != EEXIST)
        return COL_FAIL(e, "%s: cannot create the frames folder: %s", frames_dir, strerror(errno));
    COL_TRY(e, colr_ctx_create(&r->ctx, r->w, r->h, e));
    COL_TRY(e, colr_image_alloc(&r->im, r->w, r->h, e));
    if (movie) COL_TRY(e, colr_mp4_open(&r->mp4, movie, r->w, r->h, fps, 20, "veryfast", e));
    return 0;
}

int colony_insitu_frame(const col_sim *s, void *ctx, col_err *e)
{
    colony_insitu *r = ctx;
    const size_t n = s->n;
    col_frame fr = {0};
    fr.t = s->t, fr.n = n, fr.index = r->count;
    fr.theta1 = s->theta1, fr.theta2 = s->theta2, fr.width = s->width, fr.channel = s->geometry == COL_GEOM_CHANNEL;
    fr.type = s->type, fr.radius = s->a, fr.clone = s->clone, fr.overlap = s->d;
    double *pos = malloc((2 * n + 1) * sizeof *pos), *vel = malloc((2 * n + 1) * sizeof *vel);
    float *buf = malloc((4 * n + 1) * sizeof *buf);
    unsigned char *rgb = malloc(3 * n + 1);
    int rc = -1;
    if (!pos || !vel || !buf || !rgb) {
        COL_FAIL(e, "out of memory rendering %zu cells", n);
        goto done;
    }
    for (size_t i = 0; i < n; i++) {
        pos[2 * i] = s->x[i], pos[2 * i + 1] = s->y[i], vel[2 * i] = s->vx[i], vel[2 * i + 1] = s->vy[i];
        buf[i] = (float)s->x[i], buf[n + i] = (float)s->y[i], buf[2 * n + i] = (float)s->a[i];
    }
    fr.pos = pos, fr.velocity = vel;
    double lo, hi;
    const char *mapname;
    const int cat = colony_field_values(&fr, r->field, buf + 3 * n, rgb, &lo, &hi, &mapname, e);
    if (cat < 0) goto done;
    const colr_cmap *cm = colr_cmap_find(mapname);
    colr_view v;
    const int bp = colony_band_px(r->h);
    colony_fit_view_bands(&fr, r->w, r->h, 2 * bp, 4 * bp, &v);
    colr_discs d = {n, buf, buf + n, buf + 2 * n, cat ? NULL : buf + 3 * n, cat ? rgb : NULL};
    colr_style st = {cm, lo, hi, {255, 255, 255}, {40, 40, 40}, 0};
    if (colr_draw_discs(r->ctx, &d, &v, &st, &r->im, e) || colony_decorate(&r->im, &fr, r->field, cm, lo, hi, &v, e))
        goto done;
    if (r->mp4 && colr_mp4_add(r->mp4, &r->im, e)) goto done;
    if (r->frames_dir) {
        char path[1400], tbuf[64];
        snprintf(path, sizeof path, "%s/frame_%05zu.png", r->frames_dir, r->count);
        snprintf(tbuf, sizeof tbuf, "%.17g", s->t);
        const char *keys[] = {"Software", "colony:scene", "colony:time", "colony:color"};
        const char *vals[] = {"colony " COL_VERSION, r->scene ? r->scene : "", tbuf, r->field};
        if (colr_png_write(path, &r->im, keys, vals, 4, e)) goto done;
    }
    r->count++;
    rc = 0;
done:
    free(pos), free(vel), free(buf), free(rgb);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

int colony_insitu_close(colony_insitu *r, col_err *e)
{
    int rc = r->mp4 ? colr_mp4_close(r->mp4, e) : 0;
    r->mp4 = NULL;
    colr_image_free(&r->im);
    colr_ctx_free(r->ctx);
    r->ctx = NULL;
    return rc;
}
