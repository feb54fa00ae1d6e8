/* colony render: one stored frame to a PNG. This is where cells become discs: the colour field of each
 * cell is computed here, in the scaled units of the theory, and handed to the renderer as values. */
#include "app.h"
#include "render/render.h"
#include "api/run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *f)
{
    const colony_picture_opts p = colony_picture_defaults("colony render", COLONY_PIC_IMAGE | COLONY_PIC_FRAME);
    fprintf(f,
            "usage: colony render RUN.h5 [-o OUT.png] [--force] [--frame K | --at X] [--color FIELD] [--cmap MAP]\n"
            "                     [--range LO:HI] [--size W[xH]] [--outline] [--bare] [--background white|black]\n"
            "                     [--sinusoid]\n"
            "\n"
            "Render one frame of a run to an 8-bit RGB PNG (scene, time and field in its text chunks). The picture\n"
            "options are those of colony movie, colony panel and colony run --movie.\n"
            "\n");
    colony_picture_usage(f, &p);
    fprintf(f, "  -o FILE          output, a .png (default: RUN_frameK.png, RUN's name without its folder)\n"
               "  --force          replace an existing file that is not a colony picture (a colony PNG is\n"
               "                   replaced; the run never)\n");
}

int colony_cmd_render(int argc, char **argv)
{
    const char *run = NULL, *out = NULL;
    int force = 0;
    colony_picture_opts pic = colony_picture_defaults("colony render", COLONY_PIC_IMAGE | COLONY_PIC_FRAME);
    colony_opts o;
    colony_opts_init(&o, "colony render", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "-o", NULL)) out = colony_opt_file(&o, ".png");
        else if (colony_opt(&o, "--force", NULL)) force = 1;
        else if (colony_opt_picture(&o, &pic)) continue;
        else if (!colony_opt_operand(&o, &run, 1, "run")) colony_opt_unknown(&o);
    }
    if (o.err) return 2;
    if (!run) {
        usage(stderr);
        return 2;
    }
    if (colony_check_in("colony render", &run, 1)) return 2;
    col_err e = {0};
    col_frame fr;
    col_h5_reader *rd = NULL;
    long frame = -1;
    const int bad = col_h5_reader_open(&rd, run, &e) || colony_picture_frame(&pic, rd, &frame, &e) ||
                    col_h5_reader_frame(rd, frame, &fr, &e);
    col_h5_reader_close(rd);
    if (bad) return colony_fail(&e, "colony");
    char *defout = NULL;
    if (!out) {
        const char *base = strrchr(run, '/');
        char *stem = strdup(base ? base + 1 : run), *dot = stem ? strrchr(stem, '.') : NULL;
        if (dot) *dot = 0;
        char num[48];
        snprintf(num, sizeof num, "_frame%zu.png", fr.index);
        out = defout = stem ? col_str_cat(stem, num) : NULL;
        free(stem);
        if (!out) {
            fprintf(stderr, "colony render: out of memory\n");
            col_frame_free(&fr);
            return 1;
        }
    }
    if (colony_check_out("colony render", out, force, COLONY_OUT_PNG, &run, 1)) {
        free(defout);
        col_frame_free(&fr);
        return 2;
    }
    int rc = 1;
    colony_discset ds = {0};
    colr_ctx *c = NULL;
    colr_image im = {0};
    colr_view v;
    int sin_rc = 0;
    if (colony_picture_draw(&fr, &pic, &c, &im, &ds, &v, &sin_rc, &e)) {
        col_err_print(&e, "colony");
        goto done;
    }
    if (sin_rc == 1)
        fprintf(stderr, "colony: --sinusoid: the front has no selected mode (colony analyze %s fingers): none drawn\n", run);
    char tbuf[64], fbuf[64];
    snprintf(tbuf, sizeof tbuf, "%.17g", fr.t);
    snprintf(fbuf, sizeof fbuf, "%zu", fr.index);
    char vbuf[160], sbuf[64];
    snprintf(vbuf, sizeof vbuf, "%.17g %.17g %.17g %.17g", v.x0, v.y0, v.x1, v.y1);
    snprintf(sbuf, sizeof sbuf, "%g", pic.bare ? 0.0 : colony_scalebar_length(&v));
    const char *keys[] = {"Software", "colony:scene", "colony:time", "colony:frame", "colony:color", "colony:run",
                          "colony:view", "colony:scalebar_a"};
    const char *vals[] = {"colony " COL_VERSION, fr.scene ? fr.scene : "", tbuf, fbuf, pic.field, run, vbuf, sbuf};
    colony_remove_parts_on_signal();
    if (colony_png_out(out, &im, keys, vals, 8, &e)) {
        col_err_print(&e, "colony");
        goto done;
    }
    char clipped[160] = "";
    if (ds.below || ds.above)
        snprintf(clipped, sizeof clipped, "; clipped to the range [%g, %g]: %.3g %% of the discs below, %.3g %% above",
                 ds.st.vmin, ds.st.vmax, 100.0 * ds.below / fr.n, 100.0 * ds.above / fr.n);
    fprintf(stderr, "colony: frame %zu of %zu (t = %.4g, %zu discs, %s%s) -> %s (%dx%d; %s)\n", fr.index, fr.nframes,
            fr.t, fr.n, pic.field, clipped, out, pic.w, pic.h, colr_ctx_describe(c));
    rc = 0;
done:
    colr_image_free(&im);
    colr_ctx_free(c);
    colony_discset_free(&ds);
    col_frame_free(&fr);
    free(defout);
    return rc && e.status ? e.status : rc; /* 2: an output in the way (col_out_begin) */
}
