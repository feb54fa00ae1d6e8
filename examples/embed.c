/* Embedding colony: run a scene from a C program with its own reporting, then read the run back and
 * compare its front with the continuum theory. usage: embed SCENE.ini OUT.h5
 *
 * The library prints nothing: this program chooses what to show (here: warnings, the closing statistics
 * and a progress line every half second, all on stdout). The output file is the same, bit for bit, as
 * `colony run SCENE.ini -o OUT.h5` writes (ctest checks it: tests/test_example.sh). */
#include <colony_analysis.h>
#include <colony_run.h>
#include <colony_theory.h>

#include <math.h>
#include <stdio.h>

static void on_log(col_log_level level, const char *msg, void *user)
{
    (void)user;
    printf("[%s] %s\n", level == COL_LOG_WARNING ? "warning" : level == COL_LOG_INFO ? "info" : "summary", msg);
}

static void on_progress(const col_progress *p, void *user)
{
    (void)user;
    if (!p->final && p->task[0] == 'r') printf("  t = %.3f, %zu cells, size %.3f chi\n", p->t, p->active, p->size_chi);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: embed SCENE.ini OUT.h5\n");
        return 2;
    }
    col_err e = {0};
    if (col_init(&e)) {
        col_err_print(&e, "embed");
        return 1;
    }
    col_scene sc;
    if (col_scene_load(&sc, argv[1], NULL, 0, &e)) {
        col_err_print(&e, "embed");
        return 2;
    }
    const col_run_opts o = {.out_path = argv[2], .report = {.log = on_log, .progress = on_progress}};
    col_run_result r;
    const int rc = col_run(&sc, &o, &r, &e);
    col_scene_free(&sc);
    if (rc) {
        col_err_print(&e, "embed");
        return 1;
    }
    /* read the frames back and compare the colony's growth with the continuum front (Eq. 10), no fit: from
     * the first frame with R >= chi to the last */
    col_h5_reader *rd; /* the file opened once for all its frames */
    if (col_h5_reader_open(&rd, argv[2], &e)) {
        col_err_print(&e, "embed");
        return 1;
    }
    double R0 = 0, t0 = 0, R1 = 0, t1 = 0, chi = 1;
    int channel = 0;
    for (size_t k = 0; k < col_h5_reader_nframes(rd); k++) {
        col_frame fr;
        if (col_h5_reader_frame(rd, (long)k, &fr, &e)) {
            col_err_print(&e, "embed");
            col_h5_reader_close(rd);
            return 1;
        }
        chi = col_chi(fr.theta1), channel = fr.channel;
        const col_cells cells = col_cells_of_frame(&fr);
        const double R = col_cells_size(&cells) / chi; /* the Methods' R (free) or L (channel) */
        if (R0 == 0 && R >= 1) R0 = R, t0 = fr.t;
        R1 = R, t1 = fr.t;
        col_frame_free(&fr);
    }
    col_h5_reader_close(rd);
    printf("stopped by %s at t = %.4g after %lld steps: %zu cells, R = %.3f chi\n", r.stop_reason, r.t,
           (long long)r.steps, r.n, R1);
    if (!channel && R0 > 0 && t1 > t0) {
        const double dt = t1 - t0;
        double Rth;
        if (col_th_front(R0, &dt, 1, &Rth, &e)) {
            col_err_print(&e, "embed");
            return 1;
        }
        printf("from R = %.3f chi at t = %.3f, the continuum front (Eq. 10) reaches %.3f chi at t = %.3f: measured %.3f "
               "chi (%+.1f %%)\n", R0, t0, Rth, t1, R1, 100 * (R1 / Rth - 1));
    }
    return 0;
}
