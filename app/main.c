/* colony: command-line front. Dispatch only: every command comes from the table below, which also makes
 * `colony --help` and `colony help CMD`; the commands live in app/ (NAME_cmd.c) and bench/, the work in sim/ and
 * render/. */
#include "app.h"
#include "bench.h"


#ifdef __GLIBC__
#include <errno.h>
#include <malloc.h>
#endif
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct colony_command {
    const char *name;
    int (*run)(int argc, char **argv); /* the arguments after the name; "--help" prints the command's help */
    const char *args;                  /* what follows the name in the overview: "SCENE" */
    const char *summary;
} colony_command;

/* A table of commands with its overview: colony's, and colony bench's benchmarks. */
typedef struct colony_group {
    const char *prog, *noun, *usage, *about, *foot;
    const colony_command *cmds;
    size_t n;
} colony_group;

static int cmd_bench(int argc, char **argv);
static int cmd_version(int argc, char **argv);
static int cmd_help(int argc, char **argv);

static const colony_command commands[] = {
    {"run", colony_cmd_run, "SCENE", "simulate a scene, write an HDF5 file"},
    {"sweep", colony_cmd_sweep, "FILE -o DIR", "a grid of runs in parallel, resumable, locally or under MPI"},
    {"join", colony_cmd_join, "RUN.h5 RESTART.h5...", "one file from a run and its continuations (run --restart)"},
    {"export", colony_cmd_export, "RUN.h5", "frames as extended XYZ (OVITO, ASE) or a LAMMPS dump"},
    {"render", colony_cmd_render, "RUN.h5", "render a stored frame to PNG"},
    {"movie", colony_cmd_movie, "RUN.h5", "encode all stored frames as an MP4 (H.264)"},
    {"panel", colony_cmd_panel, "RUN...", "a grid of runs by two parameters, one colour scale, to PNG"},
    {"theory", colony_cmd_theory, "WHAT", "continuum predictions as CSV (front, channel, profiles, dispersion, ...)"},
    {"analyze", colony_cmd_analyze, "RUN.h5 WHAT", "measure front, growth, profiles against the theory (CSV or --json)"},
    {"bench", cmd_bench, "NAME", "benchmarks: throughput (particle-steps/s), accuracy (time vs error), render (ms per frame)"},
    {"version", cmd_version, "", "print the version"},
    {"help", cmd_help, "[CMD|scene]", "this text, a command's help, or every scene key"},
};

static const colony_command benchmarks[] = {
    {"throughput", colony_bench_throughput, "",
     "particle-steps per second: the mechanics alone and whole growth steps, 1 and 2 threads"},
    {"accuracy", colony_bench_accuracy, "", "wall time against error for each integrator and step, stiff and mild colonies"},
    {"render", colony_bench_render, "", "milliseconds per frame to draw discs and to encode H.264"},
};

static const colony_group colony = {
    "colony", "command", "colony COMMAND [options]",
    "Simulator of 2D proliferating cell colonies with growth inhibited by mechanical stress.\n\ncommands:\n",
    "Every command takes --help. Scene keys: colony help scene, or scenes/README.md.\n"
    "--debug (anywhere, or COLONY_DEBUG=1): error messages with colony's call chain (function:line).\n"
    "Exit status, every command: 0 done, 1 a failure while running (an instability, a full disk, ...), 2 bad input\n"
    "or options (a scene's key, a file that is not a run, a frame it does not have, ...).\n", commands,
    sizeof commands / sizeof *commands};
static const colony_group bench = {
    "colony bench", "benchmark", "colony bench NAME [options]", "benchmarks:\n",
    "colony bench NAME --help describes each.\n", benchmarks, sizeof benchmarks / sizeof *benchmarks};

static void overview(const colony_group *g, FILE *f)
{
    int width = 0;
    for (size_t i = 0; i < g->n; i++) {
        const int w = (int)(strlen(g->cmds[i].name) + strlen(g->cmds[i].args)) + 1;
        if (w > width) width = w;
    }
    fprintf(f, "usage: %s\n\n%s", g->usage, g->about);
    for (size_t i = 0; i < g->n; i++)
        fprintf(f, "  %s%s%-*s  %s\n", g->cmds[i].name, *g->cmds[i].args ? " " : "",
                width - (int)strlen(g->cmds[i].name) - (*g->cmds[i].args ? 1 : 0), g->cmds[i].args, g->cmds[i].summary);
    fprintf(f, "\n%s", g->foot);
}

static const colony_command *find(const colony_group *g, const char *name)
{
    for (size_t i = 0; i < g->n; i++)
        if (!strcmp(g->cmds[i].name, name)) return &g->cmds[i];
    return NULL;
}

/* argv[0] names a command of g; the rest are its arguments. */
static int dispatch(const colony_group *g, int argc, char **argv)
{
    const int help = argc > 0 && (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h"));
    const colony_command *c = argc > 0 && !help ? find(g, argv[0]) : NULL;
    if (c) return c->run(argc - 1, argv + 1);
    if (argc > 0 && !help) fprintf(stderr, "%s: unknown %s '%s'\n\n", g->prog, g->noun, argv[0]);
    overview(g, help ? stdout : stderr);
    return help ? 0 : 2;
}

static int cmd_bench(int argc, char **argv) { return dispatch(&bench, argc, argv); }

static int cmd_version(int argc, char **argv)
{
    if (argc > 0 && (!strcmp(argv[0], "--help") || !strcmp(argv[0], "-h"))) {
        printf("usage: colony version\n\nPrint the version.\n");
        return 0;
    }
    if (argc > 0) {
        fprintf(stderr, "colony version: unexpected argument '%s'\n", argv[0]);
        return 2;
    }
    printf("colony %s\n", COL_VERSION);
    return 0;
}

/* colony help [CMD [SUB]]: CMD [SUB] --help; colony help scene [--markdown]: every scene key */
static int cmd_help(int argc, char **argv)
{
    if (argc == 0 || !strcmp(argv[0], "--help") || !strcmp(argv[0], "-h")) {
        overview(&colony, stdout);
        return 0;
    }
    if (!strcmp(argv[0], "scene")) {
        const int markdown = argc > 1 && !strcmp(argv[1], "--markdown");
        if (argc > 1 + markdown) {
            fprintf(stderr, "colony help scene: unexpected argument '%s' (only --markdown)\n", argv[1 + markdown]);
            return 2;
        }
        char *doc = col_scene_doc(markdown);
        if (!doc) {
            fprintf(stderr, "colony help scene: out of memory\n");
            return 1;
        }
        if (!markdown) printf("Every key of a scene file (syntax, examples and shipped scenes: scenes/README.md).\n\n");
        fputs(doc, stdout);
        free(doc);
        return 0;
    }
    const colony_command *c = find(&colony, argv[0]);
    if (!c) {
        fprintf(stderr, "colony help: unknown command '%s'\n\n", argv[0]);
        overview(&colony, stderr);
        return 2;
    }
    char **args = calloc((size_t)argc + 1, sizeof *args);
    if (!args) return 1;
    for (int i = 1; i < argc; i++) args[i - 1] = argv[i];
    static char help_opt[] = "--help";
    args[argc - 1] = help_opt;
    const int rc = c->run(argc, args);
    free(args);
    return rc;
}

/* COLONY_FAULT_KILL_FLUSH=N [COLONY_FAULT_HDF5_ORDER=1]: tests/test_h5_kill.sh kills the run inside the window of
 * the N-th superblock write of a file (h5/vfd.c calls this at each) */
static long fault_kill_at;
static void fault_window(long n, void *ctx)
{
    (void)ctx;
    if (n == fault_kill_at) raise(SIGKILL);
}

int main(int argc, char **argv)
{
    /* Keep freed memory instead of returning it to the system at once: zlib's deflate (HDF5's compression of
     * every chunk a run writes) allocates ~0.3 MB a chunk and frees it, and with glibc's default 128 KiB trim
     * threshold each free gave the heap back and the next chunk faulted it in again (measured: 159,509 brk calls
     * in a local sweep of scenes/ci_fig1a.sweep, which ran 1.23x slower than under mpirun, whose runtime keeps
     * the heap). Fixed thresholds end glibc's adaptive one, so allocations up to 32 MB (the most it allows:
     * the cell arrays of 4e6 cells) come from the heap too, and up to 64 MB of free heap are kept. */
#if defined(__GLIBC__) && defined(M_MMAP_THRESHOLD) && defined(M_TRIM_THRESHOLD)
    if (!mallopt(M_MMAP_THRESHOLD, sizeof(long) >= 8 ? 32 << 20 : 512 << 10) || !mallopt(M_TRIM_THRESHOLD, 64 << 20))
        fprintf(stderr, "colony: warning: mallopt refused the heap's thresholds: runs that write files may be slower\n");
#endif
    col_err e = {0};
    if (col_init(&e)) { /* HDF5 and GSL report errors to us instead of printing or aborting */
        return colony_fail(&e, "colony");
    }
    const char *fk = getenv("COLONY_FAULT_KILL_FLUSH"), *fo = getenv("COLONY_FAULT_HDF5_ORDER");
    if (fk) {
        fault_kill_at = strtol(fk, NULL, 10);
        col_h5_set_fault(&(col_h5_fault){.window = fault_window, .hdf5_order = fo && !strcmp(fo, "1")});
    }
    /* COLONY_KERNEL=avx512|avx2|scalar: the force kernel's instruction set (all give the same bits; for
     * timing them side by side and for checking that they agree) */
    const char *kernel = getenv("COLONY_KERNEL");
    if (kernel && *kernel && col_pair_kernel_set(kernel)) {
        fprintf(stderr, "colony: COLONY_KERNEL=%s: expected avx512, avx2 or scalar, one this CPU has (the widest is %s)\n",
                kernel, col_pair_kernel());
        return 2;
    }
    /* --debug anywhere (taken out before the command sees its options), or COLONY_DEBUG=1, which a sweep's runs
     * inherit: the call chain after each error message */
    int k = 1;
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "--debug")) argv[k++] = argv[i];
        else setenv("COLONY_DEBUG", "1", 1);
    argc = k, argv[argc] = NULL;
    const char *dbg = getenv("COLONY_DEBUG");
    col_err_debug(dbg && *dbg && strcmp(dbg, "0"));
    if (argc > 1 && !strcmp(argv[1], "--version")) return cmd_version(0, NULL);
    const int rc = dispatch(&colony, argc - 1, argv + 1);
    /* what went to stdout (CSV, JSON) reached its file whole, or the command failed: a full disk is not a success */
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "colony: error: cannot write the output on stdout: %s\n", strerror(errno));
        return rc ? rc : 1;
    }
    return rc;
}
