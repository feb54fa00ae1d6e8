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
    const colony_picture_opts p = colony_picture_defaults("colony movie", COLONY_PIC_IMAGE | COLONY_PIC_MOVIE);
    fprintf(f,
            "usage: colony movie RUN.h5 [RESTART.h5]... [-o OUT.mp4] [--force] [--color FIELD] [--cmap MAP] [--range LO:HI]\n"
            "                    [--size W[xH]] [--outline] [--bare] [--background B] [--sinusoid]\n"
            "                    [--fps N] [--crf Q] [--preset P] [--follow]\n"
            "\n"
            "Encode every frame of a run as an H.264 MP4 (yuv420p, BT.709, faststart). Several files are one run\n"
            "continued (colony run --restart), given in order: their frames follow each other, a frame at or before\n"
            "the previous file's last time is skipped, and the view is the last file's final extent. The picture\n"
            "options are those of colony render, colony panel and colony run --movie.\n"
            "\n");
    colony_picture_usage(f, &p);
    fprintf(f, "  -o FILE          output, an .mp4 (default: RUN.mp4, from the first file, without its folder)\n"
               "  --force          replace an existing file that is not a colony movie (a colony MP4 is\n"
               "                   replaced; a run never)\n");
}

int colony_cmd_movie(int argc, char **argv)
{
    enum { MAX_RUNS = 64 };
    const char *runs[MAX_RUNS] = {0}, *out = NULL;
    int nruns = 0, force = 0;
    colony_picture_opts pic = colony_picture_defaults("colony movie", COLONY_PIC_IMAGE | COLONY_PIC_MOVIE);
    colony_opts o;
    colony_opts_init(&o, "colony movie", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "-o", NULL)) out = colony_opt_file(&o, ".mp4");
        else if (colony_opt(&o, "--force", NULL)) force = 1;
        else if (colony_opt_picture(&o, &pic)) continue;
        else if (!colony_opt_operand(&o, runs, MAX_RUNS, "run")) colony_opt_unknown(&o);
    }
    if (o.err) return 2;
    while (nruns < MAX_RUNS && runs[nruns]) nruns++;
    if (!nruns) {
        usage(stderr);
        return 2;
    }
    if (colony_check_in("colony movie", runs, nruns)) return 2;
    const char *run = runs[0];
    char *defout = NULL;
    if (!out) {
        const char *base = strrchr(run, '/');
        char *stem = strdup(base ? base + 1 : run), *dot = stem ? strrchr(stem, '.') : NULL;
        if (dot) *dot = 0;
        out = defout = stem ? col_str_cat(stem, ".mp4") : NULL;
        free(stem);
        if (!out) return fprintf(stderr, "colony movie: out of memory\n"), 1;
    }
    if (colony_check_out("colony movie", out, force, COLONY_OUT_MP4, runs, nruns)) return free(defout), 2;
    col_err e = {0};
    col_h5_reader *rd = NULL; /* the file being encoded, opened once for all its frames */
    col_frame last;
    size_t nframes = 0, counts[MAX_RUNS]; /* frames of each file, and over all files before skipping repeats */
    for (int q = 0; q < nruns; q++) {
        /* only the last file's last frame is read here (the view); the others need their frame count, and a file
         * without frames fails on reading its last one, as before */
        if (col_h5_reader_open(&rd, runs[q], &e)) {
            free(defout);
            return colony_fail(&e, "colony");
        }
        counts[q] = col_h5_reader_nframes(rd);
        if ((q + 1 == nruns || counts[q] == 0) && col_h5_reader_frame(rd, -1, &last, &e)) {
            col_h5_reader_close(rd);
            free(defout);
            return colony_fail(&e, "colony");
        }
        nframes += counts[q];
        col_h5_reader_close(rd);
        rd = NULL;
    }
    if (!pic.h) pic.h = colony_default_height(&last, pic.w); /* from the colony's aspect */
    pic.w += pic.w & 1, pic.h += pic.h & 1;
    colr_view fixed;
    const int bp = pic.bare ? 0 : colony_band_px(pic.h);
    colony_fit_view_bands(&last, pic.w, pic.h, 2 * bp, 5 * bp, &fixed);
    col_frame_free(&last);

    colony_remove_parts_on_signal();
    int rc = 1;
    colr_ctx *c = NULL;
    colony_movie m = {0};
    colr_image im = {0};
    colony_discset ds = {0};
    if (colr_ctx_create(&c, pic.w, pic.h, &e) || colr_image_alloc(&im, pic.w, pic.h, &e)) {
        col_err_print(&e, "colony");
        goto done;
    }
    size_t done_frames = 0, seen = 0;
    double t_prev = -INFINITY;
    for (int q = 0; q < nruns; q++) {
        col_h5_reader_close(rd);
        rd = NULL;
        if (col_h5_reader_open(&rd, runs[q], &e)) {
            col_err_print(&e, "colony");
            goto done;
        }
        double t_file = t_prev;
        for (size_t k = 0; k < counts[q]; k++) {
            col_frame fr;
            if (col_h5_reader_frame(rd, (long)k, &fr, &e)) {
                col_err_print(&e, "colony");
                goto done;
            }
            seen++;
            if (fr.t <= t_prev) { /* the restart's first frame repeats the checkpoint's state */
                col_frame_free(&fr);
                continue;
            }
            t_file = fr.t;
            colr_view v = fixed;
            if (pic.follow) colony_fit_view_bands(&fr, pic.w, pic.h, 2 * bp, 5 * bp, &v);
            int bad = colony_discset_fill(&ds, &fr, pic.field, pic.cmap, pic.rangep, pic.outline ? 1.0f : 0.0f, &e);
            if (!bad && pic.black) memset(ds.st.bg, 0, 3), memset(ds.st.outline_rgb, 0, 3);
            bad = bad || colr_draw_discs(c, &ds.d, &v, &ds.st, &im, &e) ||
                            (pic.sinusoid && colony_draw_front_mode(&im, &fr, &v, &e) < 0) ||
                            (!pic.bare && colony_decorate(&im, &fr, pic.field, &ds, &v, &e)) ||
                            /* the file is opened once the first frame drew: a bad --color leaves an old movie alone */
                            (!m.mp4 && colony_movie_open(&m, out, pic.w, pic.h, &pic, &e)) ||
                            colony_movie_add(&m, &im, &e);
            col_frame_free(&fr);
            if (bad) {
                col_err_print(&e, "colony");
                goto done;
            }
            done_frames++;
            if (isatty(2)) fprintf(stderr, "\r  frame %zu / %zu", seen, nframes);
        }
        t_prev = t_file;
    }
    if (isatty(2)) fprintf(stderr, "\n");
    if (colony_movie_close(&m, &e)) {
        col_err_print(&e, "colony");
        goto done;
    }
    fprintf(stderr, "colony: %zu frames at %d fps (%dx%d, %s)%s -> %s (%s)\n", done_frames, pic.fps, pic.w, pic.h, pic.field,
            nruns > 1 ? " from a run and its restarts" : "", out, colr_ctx_describe(c));
    rc = 0;
done:
    col_h5_reader_close(rd);
    colony_movie_abort(&m); /* a movie that failed half-way: an earlier one of that name stays */
    colr_image_free(&im);
    colr_ctx_free(c);
    colony_discset_free(&ds);
    free(defout);
    return rc && e.status ? e.status : rc; /* 2: an output in the way (col_out_begin) */
}
