/* colony movie: every stored frame of a run to an H.264 MP4, with one view and one colour range for all
 * frames (the final extent, so growth is visible), unless told otherwise. */
#include "app.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void usage(FILE *f)
{
    fprintf(f,
            "usage: colony movie RUN.h5 [-o OUT.mp4] [--color FIELD] [--cmap MAP] [--range LO:HI]\n"
            "                    [--size W[xH]] [--fps N] [--crf Q] [--preset P] [--follow] [--outline] [--sinusoid]\n"
            "\n"
            "Encode every frame of a run as an H.264 MP4 (yuv420p, BT.709, faststart).\n"
            "\n"
            "  --color FIELD   as in colony render: size (default), overlap, speed, vradial, type, clone\n"
            "  --range LO:HI   colour range for all frames (default: the field's fixed range)\n"
            "  --size W[xH]    frame size (default 1024 wide, height from the final frame's aspect; even)\n"
            "  --fps N         frames per second (default 10)\n"
            "  --crf Q         x264 quality, 0..51, lower is better (default 20)\n"
            "  --preset P      x264 preset (default veryfast: encodes faster than llvmpipe renders)\n"
            "  --follow        refit the view to each frame instead of the final extent\n"
            "  --bare          no legend, scale bar or text\n"
            "  --sinusoid      each frame's selected front mode drawn over the front (frames without one: none)\n"
            "  -o FILE         output (default: RUN.mp4)\n");
}

int colony_cmd_movie(int argc, char **argv)
{
    const char *run = NULL, *out = NULL, *preset = "veryfast";
    int fps = 10, crf = 20, follow = 0;
    colony_picture_opts pic = colony_picture_defaults();
    colony_opts o;
    colony_opts_init(&o, "colony movie", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "-o", NULL)) out = colony_opt_str(&o);
        else if (colony_opt_picture(&o, &pic)) continue;
        else if (colony_opt(&o, "--fps", NULL)) colony_opt_int(&o, &fps, 1, 240);
        else if (colony_opt(&o, "--crf", NULL)) colony_opt_int(&o, &crf, 0, 51);
        else if (colony_opt(&o, "--preset", NULL)) preset = colony_opt_str(&o);
        else if (colony_opt(&o, "--follow", NULL)) follow = 1;
        else if (!colony_opt_operand(&o, &run, 1, "run")) colony_opt_unknown(&o);
    }
    if (o.err) return 2;
    if (!run) {
        usage(stderr);
        return 2;
    }
    col_err e = {0};
    col_h5_reader *rd = NULL; /* opened once for every frame */
    col_frame last;
    if (col_h5_reader_open(&rd, run, &e) || col_h5_reader_frame(rd, -1, &last, &e)) {
        col_err_print(&e, "colony");
        col_h5_reader_close(rd);
        return 1;
    }
    const size_t nframes = last.nframes;
    if (!pic.h) pic.h = colony_default_height(&last, pic.w); /* from the colony's aspect */
    pic.w += pic.w & 1, pic.h += pic.h & 1;
    colr_view fixed;
    const int bp = pic.bare ? 0 : colony_band_px(pic.h);
    colony_fit_view_bands(&last, pic.w, pic.h, 2 * bp, 4 * bp, &fixed);
    col_frame_free(&last);

    char defout[1200];
    if (!out) {
        const char *base = strrchr(run, '/');
        snprintf(defout, sizeof defout, "%s", base ? base + 1 : run);
        char *dot = strrchr(defout, '.');
        if (dot) *dot = 0;
        strncat(defout, ".mp4", sizeof defout - strlen(defout) - 1);
        out = defout;
    }
    int rc = 1;
    colr_ctx *c = NULL;
    colr_mp4 *m = NULL;
    colr_image im = {0};
    colony_discset ds = {0};
    if (colr_ctx_create(&c, pic.w, pic.h, &e) || colr_image_alloc(&im, pic.w, pic.h, &e) || colr_mp4_open(&m, out, pic.w, pic.h, fps, crf, preset, &e)) {
        col_err_print(&e, "colony");
        goto done;
    }
    for (size_t k = 0; k < nframes; k++) {
        col_frame fr;
        if (col_h5_reader_frame(rd, (long)k, &fr, &e)) {
            col_err_print(&e, "colony");
            goto done;
        }
        colr_view v = fixed;
        if (follow) colony_fit_view_bands(&fr, pic.w, pic.h, 2 * bp, 4 * bp, &v);
        const int bad = colony_discset_fill(&ds, &fr, pic.field, pic.cmap, pic.rangep, pic.outline ? 1.0f : 0.0f, &e) ||
                        colr_draw_discs(c, &ds.d, &v, &ds.st, &im, &e) ||
                        (pic.sinusoid && colony_draw_front_mode(&im, &fr, &v, &e) < 0) ||
                        (!pic.bare && colony_decorate(&im, &fr, pic.field, ds.st.cmap, ds.st.vmin, ds.st.vmax, &v, &e)) ||
                        colr_mp4_add(m, &im, &e);
        col_frame_free(&fr);
        if (bad) {
            col_err_print(&e, "colony");
            goto done;
        }
        if (isatty(2)) fprintf(stderr, "\r  frame %zu / %zu", k + 1, nframes);
    }
    if (isatty(2)) fprintf(stderr, "\n");
    colr_mp4 *mm = m;
    m = NULL;
    if (colr_mp4_close(mm, &e)) {
        col_err_print(&e, "colony");
        goto done;
    }
    fprintf(stderr, "colony: %zu frames at %d fps (%dx%d, %s) -> %s\n", nframes, fps, pic.w, pic.h, pic.field, out);
    rc = 0;
done:
    col_h5_reader_close(rd);
    if (m) colr_mp4_close(m, &e);
    colr_image_free(&im);
    colr_ctx_free(c);
    colony_discset_free(&ds);
    return rc;
}
