/* colony bench render: milliseconds per frame to draw N discs and read the image back, and the H.264
 * encode rate, at a given size. Discs are a dense random packing of radii in [0.7, 1] filling the view,
 * as a colony of N cells would. */
#include "bench.h"
#include "render/render.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int colony_bench_render(int argc, char **argv)
{
    long sizes[8] = {10000, 100000, 1000000};
    int nsizes = 3, given = 0, w = 1920, h = 1080, reps = 5;
    const char *preset = "veryfast";
    colony_opts o;
    colony_opts_init(&o, "colony bench render", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            printf("usage: colony bench render [--discs N]... [--size WxH] [--reps R] [--preset P]\n\n"
                   "Draw N discs (default 1e4, 1e5, 1e6) at WxH (default 1920x1080) R times (default 5) and\n"
                   "print the mean time per frame (draw + read back), then encode R frames to H.264 and\n"
                   "print that rate with x264 preset P (default veryfast, colony movie's default).\n"
                   "One line per case, ending in ms_per_frame=VALUE.\n");
            return 0;
        } else if (colony_opt(&o, "--discs", NULL)) {
            if (!given) nsizes = 0;
            given = 1;
            if (nsizes == 8) colony_opts_fail(&o, "--discs: at most 8 sizes");
            else if (colony_opt_long(&o, &sizes[nsizes], 1, 20000000) == 0) nsizes++;
        } else if (colony_opt(&o, "--size", NULL)) {
            colony_opt_size(&o, &w, &h, COLONY_SIZE_EVEN);
        } else if (colony_opt(&o, "--preset", NULL)) {
            preset = colony_opt_str(&o);
        } else if (colony_opt(&o, "--reps", NULL)) {
            colony_opt_int(&o, &reps, 1, 1000);
        } else {
            colony_opt_unknown(&o);
        }
    }
    if (o.err) return 2;
    col_err e;
    colr_ctx *c = NULL;
    colr_image im = {0};
    if (colr_ctx_create(&c, w, h, &e) || colr_image_alloc(&im, w, h, &e)) goto fail;
    printf("# %s, %d threads\n", colr_ctx_describe(c), omp_get_max_threads());
    for (int q = 0; q < nsizes; q++) {
        const size_t n = (size_t)sizes[q];
        float *buf = malloc(n * 4 * sizeof *buf);
        if (!buf) {
            fprintf(stderr, "colony bench render: out of memory\n");
            break;
        }
        float *x = buf, *y = buf + n, *r = buf + 2 * n, *v = buf + 3 * n;
        /* area fraction ~0.9 in a box of the image's aspect */
        const double area = n * M_PI * 0.73 / 0.9, side_y = sqrt(area * h / w), side_x = side_y * w / h;
        for (size_t i = 0; i < n; i++) {
            x[i] = (float)(side_x * col_rng_uniform(3, i, 1)), y[i] = (float)(side_y * col_rng_uniform(3, i, 2));
            r[i] = (float)(0.7 + 0.3 * col_rng_uniform(3, i, 3)), v[i] = r[i];
        }
        colr_discs d = {n, x, y, r, v, NULL};
        colr_view view = {0, 0, side_x, side_y, 0};
        colr_style st = {colr_cmap_find("viridis"), 0.7, 1.0, {255, 255, 255}, {40, 40, 40}, 0, 0};
        double ms[2];
        for (int mode = 0; mode < 2; mode++) { /* 0: instanced quads only, 1: point sprites where they fit */
            st.quads_only = mode == 0;
            if (colr_draw_discs(c, &d, &view, &st, &im, &e)) goto fail; /* warm-up */
            const double t0 = omp_get_wtime();
            for (int k = 0; k < reps; k++)
                if (colr_draw_discs(c, &d, &view, &st, &im, &e)) goto fail;
            ms[mode] = 1e3 * (omp_get_wtime() - t0) / reps;
        }
        printf("case=draw_quads discs=%zu size=%dx%d px_per_a=%.2f ms_per_frame=%.1f\n", n, w, h, w / side_x, ms[0]);
        printf("case=draw discs=%zu size=%dx%d px_per_a=%.2f speedup_over_quads=%.2f ms_per_frame=%.1f\n", n, w, h, w / side_x,
               ms[0] / ms[1], ms[1]);
        fflush(stdout);
        free(buf);
    }
    /* encoding: the last image, R times */
    colr_mp4 *m = NULL;
    const char *path = "/tmp/colony_bench_render.mp4";
    if (colr_mp4_open(&m, path, w, h, 30, 20, preset, &e)) goto fail;
    const double t0 = omp_get_wtime();
    for (int k = 0; k < reps; k++) {
        im.rgb[3 * k] ^= 0xff; /* frames differ a little, as movie frames do */
        if (colr_mp4_add(m, &im, &e)) goto fail;
    }
    if (colr_mp4_close(m, &e)) goto fail;
    const double ms = 1e3 * (omp_get_wtime() - t0) / reps;
    printf("case=encode codec=libx264 preset=%s crf=20 size=%dx%d frames=%d ms_per_frame=%.1f\n", preset, w, h, reps, ms);
    remove(path);
    colr_image_free(&im);
    colr_ctx_free(c);
    return 0;
fail:
    col_err_print(&e, "colony bench render");
    colr_image_free(&im);
    colr_ctx_free(c);
    return 1;
}
