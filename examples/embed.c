/* Embedding colony: run a scene from a C program with its own reporting, then read the run back and
 * compare its front with the continuum theory. usage: embed SCENE.ini OUT.h5
 *
 * The library prints nothing: this program chooses what to show (here: warnings, the closing statistics
 * and a progress line every half second, all on stdout). The output file is the same, bit for bit, as
 * `colony run SCENE.ini -o OUT.h5` writes (ctest checks it: tests/test_example.sh). */
#include <colony.h>
#include <colony_theory.h>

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

static int fail(col_err *e)
{
    col_err_print(e, "embed");
    return 1;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: embed SCENE.ini OUT.h5\n");
        return 2;
    }
    col_err e = {0};
    colony_sim *sim;
    const colony_options o = {.output = argv[2], .report = {.log = on_log, .progress = on_progress}};
    if (colony_open(&sim, argv[1], &o, &e)) return fail(&e);
    if (colony_run(sim, &e)) {
        colony_close(sim, NULL); /* the file keeps what was written, and the error */
        return fail(&e);
    }
    colony_state st;
    colony_observe(sim, &st);
    printf("stopped by %s at t = %.4g after %lld steps: %zu cells, %s = %.3f chi\n", colony_stopped(sim), st.t,
           (long long)st.steps, st.n, st.channel ? "L" : "R", st.size_chi);
    if (colony_close(sim, &e)) return fail(&e);

    /* read the frames back and compare the colony's growth with the continuum front (Eq. 10), no fit: from
     * the first frame with R >= chi to the last */
    colony_file *f;
    if (colony_file_open(&f, argv[2], &e)) return fail(&e);
    double R0 = 0, t0 = 0, R1 = 0, t1 = 0;
    int channel = 0;
    for (size_t k = 0; k < colony_file_frames(f); k++) {
        colony_frame *fr;
        if (colony_file_frame(f, (long)k, &fr, &e)) {
            colony_file_close(f);
            return fail(&e);
        }
        colony_frame_observe(fr, &st);
        channel = st.channel;
        if (R0 == 0 && st.size_chi >= 1) R0 = st.size_chi, t0 = st.t;
        R1 = st.size_chi, t1 = st.t;
        colony_frame_free(fr);
    }
    colony_file_close(f);
    if (!channel && R0 > 0 && t1 > t0) {
        const double dt = t1 - t0;
        double Rth;
        if (col_th_front(R0, &dt, 1, &Rth, &e)) return fail(&e);
        printf("from R = %.3f chi at t = %.3f, the continuum front (Eq. 10) reaches %.3f chi at t = %.3f: measured %.3f "
               "chi (%+.1f %%)\n", R0, t0, Rth, t1, R1, 100 * (R1 / Rth - 1));
    }
    return 0;
}
