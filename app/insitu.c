/* In-situ rendering for colony run: each stored frame (and the initial and final states) is drawn while
 * the run goes, to an MP4 and/or numbered PNGs, without storing every frame in HDF5 (frames can be
 * rendered even with --no-output). The view is fixed to the extent the stop condition implies (stop_R_chi or
 * stop_L_chi) and every particle drawn, when the scene has one, so the scale stays put; otherwise it follows the
 * colony. */
#include "app.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <errno.h>
#include <string.h>
#include <sys/stat.h>

int colony_insitu_open(colony_insitu *r, const char *movie, const char *frames_dir, const colony_picture_opts *pic,
                       int force, col_err *e)
{
    memset(r, 0, sizeof *r);
    r->force = force;
    r->pic = *pic;
    if (pic->rangep) r->pic.rangep = r->pic.range; /* its own copy, not the caller's */
    r->movie = movie;
    r->frames_dir = frames_dir;
    if (frames_dir && mkdir(frames_dir, 0777) != 0 && errno != EEXIST)
        return COL_FAIL(e, "%s: cannot create the frames folder: %s", frames_dir, strerror(errno));
    return 0;
}

/* At the first frame: the picture's size and view from the simulation's scene (its stop condition fixes the
 * extent), the GL context, the image and the movie. */
static int start(colony_insitu *r, const colony_sim *sim, col_err *e)
{
    colony_state st;
    colony_observe(sim, &st);
    char v[64];
    COL_TRY(e, colony_get(sim, st.channel ? "run.stop_L_chi" : "run.stop_R_chi", v, sizeof v, e));
    const double final_size = strtod(v, NULL) * st.chi;
    const colony_picture_opts *pic = &r->pic;
    r->final_size = pic->follow ? 0 : final_size;
    r->scene = colony_scene_text(sim);
    int h = pic->h;
    if (!h) /* W alone: the final extent's aspect, as colony render takes the colony's (square without one) */
        h = st.channel && final_size > 0 ? (int)lround(pic->w * fmin(2.0, fmax(0.25, 1.04 * final_size / st.width))) : pic->w;
    r->w = pic->w + (pic->w & 1), r->h = h + (h & 1);
    COL_TRY(e, colr_ctx_create(&r->ctx, r->w, r->h, e));
    COL_TRY(e, colr_image_alloc(&r->im, r->w, r->h, e));
    if (r->movie) COL_TRY(e, colony_movie_open(&r->mv, r->movie, r->w, r->h, pic, e));
    return 0;
}

int colony_insitu_frame(const colony_sim *sim, void *ctx, col_err *e)
{
    colony_insitu *r = ctx;
    if (!r->ctx) COL_TRY(e, start(r, sim, e));
    colony_state st;
    colony_observe(sim, &st);
    col_frame fr = {0};
    fr.t = st.t, fr.n = st.n, fr.index = r->count;
    fr.theta1 = st.theta1, fr.theta2 = st.theta2, fr.width = st.width, fr.channel = st.channel;
    colony_array pos, vel, rad, typ, clone, ovl;
    int rc = -1;
    if (colony_cells(sim, "position", &pos, e) || colony_cells(sim, "velocity", &vel, e) ||
        colony_cells(sim, "radius", &rad, e) || colony_cells(sim, "type", &typ, e) ||
        colony_cells(sim, "clone", &clone, e) || colony_cells(sim, "overlap", &ovl, e))
        goto done;
    fr.position = (double *)pos.data, fr.velocity = (double *)vel.data, fr.radius = (double *)rad.data;
    fr.type = (uint8_t *)typ.data, fr.clone = (int64_t *)clone.data, fr.overlap = (double *)ovl.data;
    const colony_picture_opts *p = &r->pic;
    if (colony_discset_fill(&r->ds, &fr, p->field, p->cmap, p->rangep, p->outline ? 1.0f : 0.0f, e)) goto done;
    if (p->black) memset(r->ds.st.bg, 0, 3), memset(r->ds.st.outline_rgb, 0, 3);
    colr_view v;
    const int bp = p->bare ? 0 : colony_band_px(r->h);
    if (r->final_size > 0) {
        /* fixed view: the final extent (a disc of radius R about the first frame's centre, or the channel's width up
         * to L) together with every particle drawn so far, a passive medium beyond R too, fitted like a real frame
         * (colony movie fits the last frame, whole): the scale stays put while the colony grows into it, and grows
         * only if a particle would leave it */
        if (!r->have_box) {
            double cx, cy;
            const col_cells cells = col_cells_of_frame(&fr);
            col_cells_centroid(&cells, &cx, &cy);
            const double R = r->final_size + 1;
            if (fr.channel) r->box[0] = 0, r->box[1] = 0, r->box[2] = fr.width, r->box[3] = R;
            else r->box[0] = cx - R, r->box[1] = cy - R, r->box[2] = cx + R, r->box[3] = cy + R;
            r->have_box = 1;
        }
        for (size_t i = 0; i < fr.n; i++) {
            const double x = fr.position[2 * i], y = fr.position[2 * i + 1], a = fr.radius[i];
            if (!fr.channel) r->box[0] = fmin(r->box[0], x - a), r->box[2] = fmax(r->box[2], x + a);
            r->box[1] = fmin(r->box[1], y - a), r->box[3] = fmax(r->box[3], y + a);
        }
        /* the box's corners as two unit discs just inside it: the fit adds their radius back */
        double corners[4] = {r->box[0] + 1, r->box[1] + 1, r->box[2] - 1, r->box[3] - 1};
        const double rad[2] = {1, 1};
        const uint8_t typ[2] = {0, 0};
        col_frame ext = fr;
        ext.n = 2;
        ext.position = corners;
        ext.radius = (double *)rad;
        ext.type = (uint8_t *)typ;
        colony_fit_view_bands(&ext, r->w, r->h, 2 * bp, 5 * bp, &v);
    } else {
        colony_fit_view_bands(&fr, r->w, r->h, 2 * bp, 5 * bp, &v);
    }
    if (colr_draw_discs(r->ctx, &r->ds.d, &v, &r->ds.st, &r->im, e) ||
        (p->sinusoid && colony_draw_front_mode(&r->im, &fr, &v, e) < 0) ||
        (!p->bare && colony_decorate(&r->im, &fr, p->field, &r->ds, &v, e)))
        goto done;
    if (r->mv.mp4 && colony_movie_add(&r->mv, &r->im, e)) goto done;
    if (r->frames_dir) {
        char name[48], tbuf[64], vbuf[160];
        snprintf(name, sizeof name, "/frame_%05zu.png", r->count);
        char *path = col_str_cat(r->frames_dir, name);
        snprintf(tbuf, sizeof tbuf, "%.17g", fr.t);
        snprintf(vbuf, sizeof vbuf, "%.17g %.17g %.17g %.17g", v.x0, v.y0, v.x1, v.y1); /* as colony render's */
        const char *keys[] = {"Software", "colony:scene", "colony:time", "colony:color", "colony:view"};
        const char *vals[] = {"colony " COL_VERSION, r->scene ? r->scene : "", tbuf, p->field, vbuf};
        /* the rules of every output: a file in the way that is not colony's picture stays, unless --force */
        const col_out_rules rules = {.force = r->force, .ours = col_out_png_is_ours, .what = "the picture"};
        const int bad = !path ? COL_FAIL(e, "out of memory") : col_out_check(path, &rules, e) ||
                                                                colony_png_out(path, &r->im, keys, vals, 5, e);
        free(path);
        if (bad) goto done;
    }
    r->count++;
    rc = 0;
done:
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

int colony_insitu_close(colony_insitu *r, col_err *e)
{
    int rc = colony_movie_close(&r->mv, e);
    colr_image_free(&r->im);
    colony_discset_free(&r->ds);
    colr_ctx_free(r->ctx);
    r->ctx = NULL;
    return rc;
}
