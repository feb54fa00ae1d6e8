/* colony: command-line front. Subcommand dispatch only; the work lives in sim/ (and render/). */
#include "colony_run.h"
#include "bench.h"

#include <errno.h>
#include <omp.h>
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
            "  bench NAME     benchmarks: throughput (particle-steps per second)\n"
            "  version        print the version\n"
            "  help [CMD]     this text, or a command's help\n"
            "\n"
            "Every command takes --help. Scene keys: scenes/README.md.\n");
}

static void usage_run(FILE *f)
{
    fprintf(f,
            "usage: colony run SCENE [-o OUT.h5] [--set section.key=value]... [--threads N] [--quiet]\n"
            "\n"
            "Simulate SCENE (an INI file, keys in scenes/README.md) until its first stop condition.\n"
            "\n"
            "  -o, --output FILE     HDF5 output (default: the scene's name with .h5, in the current folder)\n"
            "  --set S.K=V           override a scene key, e.g. --set run.seed=7 (repeatable)\n"
            "  --threads N           OpenMP threads (default: OMP_NUM_THREADS or all cores); results do not\n"
            "                        depend on it\n"
            "  --no-output           run without writing a file\n"
            "  -q, --quiet           no progress line and no summary\n"
            "  -h, --help            this text\n"
            "\n"
            "Progress (t, N, R/chi or L/chi, steps/s, ETA) goes to stderr when it is a terminal; a summary line\n"
            "ends every run. Exit status 0 on success, 1 on a failed run, 2 on bad usage or a bad scene.\n");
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
    const char *scene = NULL, *out = NULL;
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
    if (!scene) {
        usage_run(stderr);
        free(sets);
        return 2;
    }
    if (threads > 0) omp_set_num_threads(threads);
    char defout[1100];
    if (!out && !no_output) {
        const char *base = strrchr(scene, '/');
        base = base ? base + 1 : scene;
        snprintf(defout, sizeof defout, "%s", base);
        char *dot = strrchr(defout, '.');
        if (dot) *dot = 0;
        strncat(defout, ".h5", sizeof defout - strlen(defout) - 1);
        out = defout;
    }
    col_scene sc;
    col_err e = {{0}};
    if (col_scene_load(&sc, scene, sets, nsets, &e)) {
        fprintf(stderr, "colony: error: %s\n", e.msg);
        free(sets);
        return 2;
    }
    col_run_opts o = {.out_path = no_output ? NULL : out, .progress = !quiet && isatty(2), .quiet = quiet};
    col_run_result r;
    int rc = col_run(&sc, &o, &r, &e);
    if (rc) fprintf(stderr, "colony: error: %s\n", e.msg);
    col_scene_free(&sc);
    free(sets);
    return rc ? 1 : 0;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage_main(stderr);
        return 2;
    }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "run")) return cmd_run(argc - 2, argv + 2);
    if (!strcmp(cmd, "bench")) {
        if (argc > 2 && !strcmp(argv[2], "throughput")) return col_bench_throughput(argc - 3, argv + 3);
        fprintf(stderr, "usage: colony bench throughput [--help]\n");
        return argc > 2 && (!strcmp(argv[2], "--help") || !strcmp(argv[2], "-h")) ? 0 : 2;
    }
    if (!strcmp(cmd, "version") || !strcmp(cmd, "--version")) {
        printf("colony %s\n", COL_VERSION);
        return 0;
    }
    if (!strcmp(cmd, "help") || !strcmp(cmd, "-h") || !strcmp(cmd, "--help")) {
        if (argc > 2 && !strcmp(argv[2], "run")) usage_run(stdout);
        else usage_main(stdout);
        return 0;
    }
    fprintf(stderr, "colony: unknown command '%s'\n\n", cmd);
    usage_main(stderr);
    return 2;
}
