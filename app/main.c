/* colony: command-line front. Subcommand dispatch only; the work lives in sim/ (and render/). */
#include "colony_run.h"
#include "app.h"
#include "bench.h"

#include <gsl/gsl_errno.h>

#include <errno.h>
#include <omp.h>
#include <signal.h>
#include <sys/stat.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void usage_main(FILE *f)
{
    fprintf(f,
            "usage: colony COMMAND [options]\n"
            "\n"
            "Simulator of 2D proliferating cell colonies with growth inhibited by mechanical stress.\n"
            "\n"
            "commands:\n"
            "  run SCENE      simulate a scene, write an HDF5 file\n"
            "  render RUN.h5  render a stored frame to PNG\n"
            "  movie RUN.h5   encode all stored frames as an MP4 (H.264)\n"
            "  panel RUN...   a grid of runs by two parameters, one colour scale, to PNG\n"
            "  theory WHAT    continuum predictions as CSV (front, channel, profiles, dispersion, ...)\n"
            "  analyze RUN.h5 WHAT   measure front, growth, profiles against the theory (CSV or --json)\n"
            "  bench NAME     benchmarks: throughput (particle-steps/s), accuracy (time vs error), render (ms per frame)\n"
            "  version        print the version\n"
            "  help [CMD]     this text, or a command's help\n"
            "\n"
            "Every command takes --help. Scene keys: scenes/README.md.\n");
}

static void usage_run(FILE *f)
{
    fprintf(f,
            "usage: colony run SCENE [-o OUT.h5] [--set section.key=value]... [--threads N] [--quiet]\n"
            "       colony run --restart RUN.h5 [-o OUT.h5] [--set section.key=value]...\n"
            "\n"
            "Simulate SCENE (an INI file, keys in scenes/README.md) until its first stop condition.\n"
            "With --restart, continue RUN.h5 from its checkpoint with its own scene (overrides apply on top,\n"
            "e.g. --set run.t_end=20): the result is the same, bit for bit, as one uninterrupted run.\n"
            "\n"
            "  -o, --output FILE     HDF5 output (default: the scene's name with .h5, in the current folder)\n"
            "  --set S.K=V           override a scene key, e.g. --set run.seed=7 (repeatable)\n"
            "  --threads N           OpenMP threads (default: OMP_NUM_THREADS or all cores); results do not\n"
            "                        depend on it\n"
            "  --restart RUN.h5      continue a finished run (default output: RUN_restart.h5)\n"
            "  --no-output           run without writing a file\n"
            "  --movie FILE.mp4      render every stored frame into an MP4 while running\n"
            "  --frames DIR          render every stored frame to DIR/frame_NNNNN.png while running\n"
            "  --color FIELD         field of the in-situ renders (size, overlap, speed, vradial, type, clone)\n"
            "  --size WxH            size of the in-situ renders (default 1024x1024); the view is fixed to the\n"
            "                        extent of stop_R_chi / stop_L_chi when the scene has one, else it follows\n"
            "  --fps N               frame rate of --movie (default 10)\n"
            "  -q, --quiet           no progress line and no summary\n"
            "  -h, --help            this text\n"
            "\n"
            "Progress (t, N, R/chi or L/chi, steps/s, ETA) goes to stderr when it is a terminal; a summary line\n"
            "ends every run. SIGINT or SIGTERM (Ctrl-C) stops the run cleanly: the last state is stored as a frame\n"
            "and as the checkpoint, /run/status says \"interrupted\", and --restart continues it.\n"
            "Exit status 0 on success, 1 on a failed run, 2 on bad usage or a bad scene, 130 if interrupted.\n");
}

static volatile int interrupted;
static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

static int parse_int(const char *s, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < 1 || v > 4096) return -1;
    *out = (int)v;
    return 0;
}

static int cmd_run(int argc, char **argv)
{
    const char *scene = NULL, *out = NULL, *restart = NULL, *movie = NULL, *frames = NULL, *field = "size";
    int rw = 1024, rh = 1024, fps = 10;
    char **sets = calloc((size_t)argc + 1, sizeof *sets);
    int nsets = 0, quiet = 0, no_output = 0, threads = 0;
    if (!sets) return 1;
    for (int k = 0; k < argc; k++) {
        const char *a = argv[k];
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            usage_run(stdout);
            free(sets);
            return 0;
        } else if ((!strcmp(a, "-o") || !strcmp(a, "--output")) && k + 1 < argc) {
            out = argv[++k];
        } else if (!strcmp(a, "--set") && k + 1 < argc) {
            sets[nsets++] = argv[++k];
        } else if (!strncmp(a, "--set=", 6)) {
            sets[nsets++] = (char *)a + 6;
        } else if (!strcmp(a, "--threads") && k + 1 < argc) {
            if (parse_int(argv[++k], &threads)) {
                fprintf(stderr, "colony run: --threads: expected a positive integer, got '%s'\n", argv[k]);
                free(sets);
                return 2;
            }
        } else if (!strcmp(a, "--movie") && k + 1 < argc) {
            movie = argv[++k];
        } else if (!strcmp(a, "--frames") && k + 1 < argc) {
            frames = argv[++k];
        } else if (!strcmp(a, "--color") && k + 1 < argc) {
            field = argv[++k];
        } else if (!strcmp(a, "--size") && k + 1 < argc) {
            if (sscanf(argv[++k], "%dx%d", &rw, &rh) != 2 || rw < 16 || rh < 16 || rw > 8192 || rh > 8192) {
                fprintf(stderr, "colony run: --size: expected WxH with 16..8192 pixels, got '%s'\n", argv[k]);
                free(sets);
                return 2;
            }
        } else if (!strcmp(a, "--fps") && k + 1 < argc) {
            if (parse_int(argv[++k], &fps) || fps > 240) {
                fprintf(stderr, "colony run: --fps: expected 1..240, got '%s'\n", argv[k]);
                free(sets);
                return 2;
            }
        } else if (!strcmp(a, "--restart") && k + 1 < argc) {
            restart = argv[++k];
        } else if (!strcmp(a, "--no-output")) {
            no_output = 1;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            quiet = 1;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "colony run: unknown or incomplete option '%s' (see colony run --help)\n", a);
            free(sets);
            return 2;
        } else if (!scene) {
            scene = a;
        } else {
            fprintf(stderr, "colony run: more than one scene given ('%s' and '%s')\n", scene, a);
            free(sets);
            return 2;
        }
    }
    if (!scene && !restart) {
        usage_run(stderr);
        free(sets);
        return 2;
    }
    if (scene && restart) {
        fprintf(stderr, "colony run: give a scene or --restart RUN.h5, not both (the run carries its scene)\n");
        free(sets);
        return 2;
    }
    if (threads > 0) omp_set_num_threads(threads);
    char defout[1100];
    if (!out && !no_output) {
        const char *src = restart ? restart : scene;
        const char *base = strrchr(src, '/');
        base = base ? base + 1 : src;
        snprintf(defout, sizeof defout, "%s", base);
        char *dot = strrchr(defout, '.');
        if (dot) *dot = 0;
        strncat(defout, restart ? "_restart.h5" : ".h5", sizeof defout - strlen(defout) - 1);
        out = defout;
    }
    struct stat st_in, st_out;
    if (restart && out && stat(restart, &st_in) == 0 && stat(out, &st_out) == 0 && st_in.st_dev == st_out.st_dev &&
        st_in.st_ino == st_out.st_ino) {
        fprintf(stderr, "colony run: the output must not be the run being restarted (%s)\n", out);
        free(sets);
        return 2;
    }
    col_scene sc;
    col_err e = {0};
    int lrc;
    if (restart) {
        char *text = NULL, *ov = NULL, name[1100];
        snprintf(name, sizeof name, "%s[scene_source]", restart);
        lrc = col_h5_read_scene(restart, &text, &ov, &e) || col_scene_load_text(&sc, name, text, ov, sets, nsets, &e);
        free(text);
        free(ov);
    } else {
        lrc = col_scene_load(&sc, scene, sets, nsets, &e);
    }
    if (lrc) {
        col_err_print(&e, "colony");
        free(sets);
        return 2;
    }
    struct sigaction sa = {0};
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    col_run_opts o = {.out_path = no_output ? NULL : out, .report = colony_terminal_reporter(&quiet),
                      .restart = restart, .interrupt = &interrupted};
    colony_insitu ins;
    int have_ins = 0;
    if (movie || frames) {
        const double chi_sc = col_chi(sc.theta1);
        const double final_size = sc.geometry == COL_GEOM_CHANNEL ? sc.stop_L_chi * chi_sc : sc.stop_R_chi * chi_sc;
        if (colony_insitu_open(&ins, movie, frames, field, rw, rh, fps, sc.text, final_size, &e)) {
            col_err_print(&e, "colony");
            colony_insitu_close(&ins, &e);
            col_scene_free(&sc);
            free(sets);
            return 1;
        }
        have_ins = 1;
        o.on_frame = colony_insitu_frame;
        o.on_frame_ctx = &ins;
    }
    col_run_result r;
    int rc = col_run(&sc, &o, &r, &e);
    if (rc) col_err_print(&e, "colony");
    if (have_ins) {
        col_err e2 = {0};
        if (colony_insitu_close(&ins, &e2)) {
            col_err_print(&e2, "colony");
            if (!rc) rc = -1;
        } else if (!quiet) {
            fprintf(stderr, "colony: rendered %zu frames%s%s%s%s\n", ins.count, movie ? " -> " : "", movie ? movie : "",
                    frames ? " and PNGs in " : "", frames ? frames : "");
        }
    }
    col_scene_free(&sc);
    free(sets);
    return interrupted ? 130 : rc ? (e.status ? e.status : 1) : 0;
}

int main(int argc, char **argv)
{
    col_init(); /* HDF5 and GSL report errors to us instead of printing or aborting */
    if (argc < 2) {
        usage_main(stderr);
        return 2;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "run")) return cmd_run(argc - 2, argv + 2);
    if (!strcmp(cmd, "render")) return colony_cmd_render(argc - 2, argv + 2);
    if (!strcmp(cmd, "movie")) return colony_cmd_movie(argc - 2, argv + 2);
    if (!strcmp(cmd, "panel")) return colony_cmd_panel(argc - 2, argv + 2);
    if (!strcmp(cmd, "theory")) return colony_cmd_theory(argc - 2, argv + 2);
    if (!strcmp(cmd, "analyze")) return colony_cmd_analyze(argc - 2, argv + 2);
    if (!strcmp(cmd, "bench")) {
        if (argc > 2 && !strcmp(argv[2], "throughput")) return col_bench_throughput(argc - 3, argv + 3);
        if (argc > 2 && !strcmp(argv[2], "render")) return col_bench_render(argc - 3, argv + 3);
        if (argc > 2 && !strcmp(argv[2], "accuracy")) return col_bench_accuracy(argc - 3, argv + 3);
        const int help = argc > 2 && (!strcmp(argv[2], "--help") || !strcmp(argv[2], "-h"));
        if (argc > 2 && !help) fprintf(stderr, "colony bench: unknown benchmark '%s'\n", argv[2]);
        fprintf(help ? stdout : stderr, "usage: colony bench NAME [options]\n\nbenchmarks:\n"
                "  throughput   particle-steps per second: the mechanics alone and whole growth steps, 1 and 2 threads\n"
                "  accuracy     wall time against error for each integrator and step, stiff and mild colonies\n"
                "  render       milliseconds per frame to draw discs and to encode H.264\n\n"
                "colony bench NAME --help describes each.\n");
        return help ? 0 : 2;
    }
    if (!strcmp(cmd, "version") || !strcmp(cmd, "--version")) {
        printf("colony %s\n", COL_VERSION);
        return 0;
    }
    if (!strcmp(cmd, "help") || !strcmp(cmd, "-h") || !strcmp(cmd, "--help")) {
        if (argc > 2 && strcmp(argv[2], "run") && strcmp(argv[2], "render") && strcmp(argv[2], "movie") &&
            strcmp(argv[2], "panel") && strcmp(argv[2], "theory") && strcmp(argv[2], "analyze") && strcmp(argv[2], "bench")) {
            fprintf(stderr, "colony help: unknown command '%s'\n", argv[2]);
            usage_main(stderr);
            return 2;
        }
        if (argc > 2 && !strcmp(argv[2], "run")) usage_run(stdout);
        else if (argc > 2) {
            char *h[] = {"--help"};
            return !strcmp(argv[2], "render") ? colony_cmd_render(1, h)
                   : !strcmp(argv[2], "movie") ? colony_cmd_movie(1, h)
                   : !strcmp(argv[2], "panel") ? colony_cmd_panel(1, h)
                   : !strcmp(argv[2], "theory") ? colony_cmd_theory(1, h)
                   : !strcmp(argv[2], "analyze") ? colony_cmd_analyze(1, h)
                                               : col_bench_throughput(1, h);
        } else usage_main(stdout);
        return 0;
    }
    fprintf(stderr, "colony: unknown command '%s'\n\n", cmd);
    usage_main(stderr);
    return 2;
}
