/* colony sweep FILE -o DIR: every run of a grid, in parallel on this machine (one process a run, so that a
 * crash or a kill takes one run, never the sweep) or under MPI (app/sweep/sweep_mpi.c); rerunning it continues it. */
#include "sweep.h"

#include <errno.h>
#include <fcntl.h>
#include <omp.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

static void usage(FILE *f)
{
    fprintf(f,
            "usage: colony sweep FILE -o DIR [--jobs N] [--threads T] [--retry-failed] [--dry-run]\n"
            "       mpirun -np K colony sweep FILE -o DIR [--threads T] [--retry-failed]\n"
            "\n"
            "Run every combination of a sweep file's [grid] lists (times its seeds) from one scene, each into\n"
            "DIR/runs/NAME.h5 (NAME from its values, e.g. theta1=1e-4_theta2=0.1), with DIR/manifest.csv listing\n"
            "them: a column per grid and zip key, seed, file, status (done, failed, running, interrupted,\n"
            "pending), exit (colony run's status for it), wall[s], t[t*], cells, size[chi] (R/chi or L/chi) and\n"
            "message. The manifest is rewritten whole (a temporary file, then a rename) whenever a run starts or\n"
            "ends.\n"
            "\n"
            "The sweep file (INI):\n"
            "  [sweep]\n"
            "  scene = fig1_free.ini       ; relative to the sweep file\n"
            "  seeds = 1, 2, 3             ; optional (default: the scene's seed)\n"
            "  [grid]                      ; the product of these lists; any scene key\n"
            "  model.theta1 = 1e-4, 1e-3, 1e-2, 1e-1\n"
            "  model.theta2 = 0.1, 1, 10\n"
            "  [zip]                       ; optional: lists of one length that vary together, position\n"
            "  geometry.width = 20, 64     ; by position, as one more axis of the grid\n"
            "  init.amplitude = 1, 3.2\n"
            "  [set]                       ; optional overrides of every run\n"
            "  run.stop_R_chi = 8\n"
            "Every run's scene is checked before the first starts (errors: FILE:LINE and the key).\n"
            "\n"
            "Running a sweep again redoes nothing done (its files are not touched), continues interrupted and\n"
            "killed runs from their last frame (the continuation is joined into the run's file: the same, bit\n"
            "for bit, as an uninterrupted run), redoes a run whose file is missing, adds the runs of new values,\n"
            "and reruns failed runs only with --retry-failed. Runs go longest predicted first (colony run\n"
            "--check's estimate).\n"
            "\n"
            "  -o DIR            the sweep's folder (created, with its parents)\n"
            "  --jobs N          runs at once on this machine (default: the cores / --threads)\n"
            "  --threads T       OpenMP threads a run (default: OMP_NUM_THREADS, else SLURM_CPUS_PER_TASK, else 1)\n"
            "  --retry-failed    run failed runs again from their start\n"
            "  --dry-run         list the runs in the order they would go, with their state and prediction; write\n"
            "                    nothing\n"
            "  --progress-every S  a whole-sweep progress line at least every S seconds (default 60; also\n"
            "                    whenever a run ends)\n"
            "  -h, --help        this text\n"
            "\n"
            "Under mpirun or srun (a build with MPI), rank 0 hands the runs out one at a time and the other ranks\n"
            "run them with --threads each, all writing into DIR (a shared file system): -np K gives K - 1\n"
            "workers. The files are the same, bit for bit, as a local sweep's. Ctrl-C (SIGINT) or SIGTERM stops\n"
            "every run cleanly (each keeps its last state; the next sweep continues it).\n"
            "Exit status: 0 all done; 1 a run failed; 2 bad usage or a bad sweep or scene; 75 runs remain\n"
            "interrupted (stopped by wall_time, or killed: run the sweep again); 128 + the signal if stopped.\n");
}


/* Seconds per particle force evaluation at t threads, measured in a child process: the sweep's own process
 * must not start OpenMP's threads before it forks its runs (libgomp's pool does not survive a fork). */
static double measure_in_child(int threads)
{
    int fd[2];
    if (pipe(fd)) return 0;
    const pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        omp_set_num_threads(threads);
        double s = 0;
        col_err e = {0};
        if (col_measure_eval_seconds(&s, &e)) s = 0;
        if (write(fd[1], &s, sizeof s) != (ssize_t)sizeof s) _exit(1);
        _exit(0);
    }
    close(fd[1]);
    double s = 0;
    if (pid < 0 || read(fd[0], &s, sizeof s) != (ssize_t)sizeof s) s = 0;
    close(fd[0]);
    if (pid > 0) waitpid(pid, NULL, 0);
    return s;
}

typedef struct child {
    pid_t pid;
    int fd;                /* its result comes through this pipe */
    int job;
} child;

static volatile int child_stop; /* in a run's process: the signal that stops it */
static void child_on_signal(int sig) { child_stop = sig; }

static pid_t launch(colony_sweep *sw, int j, const char *dir, int retry, int threads, child *c)
{
    int fd[2];
    if (pipe(fd)) return -1;
    /* SIGINT and SIGTERM wait until the child has its own handler: one that came between the fork and that
     * would run the sweep's handler in the child, and the run would not stop */
    sigset_t block, old;
    sigemptyset(&block), sigaddset(&block, SIGINT), sigaddset(&block, SIGTERM);
    sigprocmask(SIG_BLOCK, &block, &old);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
        sigprocmask(SIG_SETMASK, &old, NULL);
        close(fd[0]), close(fd[1]);
        return -1;
    }
    if (pid == 0) { /* the run: its own signal flag, stops cleanly on SIGINT / SIGTERM */
        close(fd[0]);
        child_stop = colony_sweep_stop; /* a stop that came before the fork */
        struct sigaction sa = {0};
        sa.sa_handler = child_on_signal;
        sigaction(SIGINT, &sa, NULL), sigaction(SIGTERM, &sa, NULL);
        /* the run dies with the sweep: its parent killed (even by SIGKILL), the run gets SIGTERM and stops
         * cleanly, its file "interrupted", and the next sweep continues it (else it went on alone, and the
         * resume was refused until it ended); a parent gone before this line is caught by getppid */
        prctl(PR_SET_PDEATHSIG, SIGTERM);
        if (getppid() != parent) child_stop = SIGTERM;
        sigprocmask(SIG_SETMASK, &old, NULL);
        omp_set_num_threads(threads);
        colony_job_result r;
        colony_sweep_execute(sw, j, dir, retry, &child_stop, &r);
        const ssize_t w = write(fd[1], &r, sizeof r);
        _exit(w == (ssize_t)sizeof r ? 0 : 1);
    }
    sigprocmask(SIG_SETMASK, &old, NULL);
    close(fd[1]);
    c->pid = pid, c->fd = fd[0], c->job = j;
    return pid;
}

/* the result of child c, which has ended with wait status st */
static void reap(colony_sweep *sw, child *c, int st)
{
    colony_job_result r;
    ssize_t got = 0, k;
    while (got < (ssize_t)sizeof r && (k = read(c->fd, (char *)&r + got, sizeof r - (size_t)got)) > 0) got += k;
    close(c->fd);
    if (got != (ssize_t)sizeof r) { /* it died without a word: a kill, an out-of-memory, a crash */
        memset(&r, 0, sizeof r);
        r.job = c->job;
        const int sig = WIFSIGNALED(st) ? WTERMSIG(st) : 0;
        r.status = COLONY_JOB_INTERRUPTED;
        r.exit = sig ? COLONY_EXIT_SIGNAL + sig : WEXITSTATUS(st);
        snprintf(r.message, sizeof r.message, "the run's process ended by %s %d without a result: the next sweep "
                 "continues its file", sig ? "signal" : "exit status", sig ? sig : WEXITSTATUS(st));
    }
    colony_sweep_record(sw, &r);
}

static int local_sweep(colony_sweep *sw, const char *dir, const int *order, int jobs, int threads, int retry,
                       double every)
{
    child *kids = calloc((size_t)jobs, sizeof *kids);
    if (!kids) return 1;
    col_err e = {0};
    const double t0 = colony_sweep_now();
    double last = t0;
    int next = 0, running = 0, forwarded = 0, rc = 0, report = 0;
    for (;;) {
        int changed = 0;
        while (!colony_sweep_stop && running < jobs && next < sw->njobs) {
            const int j = order[next++];
            if (!colony_sweep_needs_run(sw, j, retry)) continue;
            int slot = 0;
            while (kids[slot].pid) slot++;
            colony_sweep_start(sw, j);
            if (launch(sw, j, dir, retry, threads, &kids[slot]) < 0) {
                sw->jobs[j].r.status = COLONY_JOB_FAILED, sw->jobs[j].r.exit = COLONY_EXIT_FAILED;
                snprintf(sw->jobs[j].r.message, sizeof sw->jobs[j].r.message, "fork: %s", strerror(errno));
                changed = 1;
                continue;
            }
            running++;
            if (colony_sweep_write_manifest(sw, dir, &e)) col_err_print(&e, "colony sweep"), rc = 1;
        }
        if (report && running > 0) { /* a run ended: say so once its slot is filled again ("2 running", not 1) */
            colony_sweep_progress(sw, colony_sweep_now() - t0, jobs, 0);
            last = colony_sweep_now(), report = 0;
        }
        if (colony_sweep_stop && !forwarded) { /* a kill -INT of this process alone: tell the runs */
            for (int s = 0; s < jobs; s++)
                if (kids[s].pid) kill(kids[s].pid, colony_sweep_stop);
            forwarded = 1;
        }
        if (running == 0) break;
        int st;
        const pid_t pid = waitpid(-1, &st, WNOHANG);
        if (pid > 0) {
            for (int s = 0; s < jobs; s++)
                if (kids[s].pid == pid) {
                    reap(sw, &kids[s], st);
                    kids[s].pid = 0;
                    running--, changed = 1;
                }
        } else if (pid < 0 && errno == ECHILD) { /* reaped by someone else: each says what its pipe says */
            for (int s = 0; s < jobs; s++)
                if (kids[s].pid) {
                    reap(sw, &kids[s], 0);
                    kids[s].pid = 0;
                    running--, changed = 1;
                }
        } else {
            struct timespec ts = {0, 50 * 1000 * 1000};
            nanosleep(&ts, NULL);
        }
        const double now = colony_sweep_now();
        if (changed) {
            if (colony_sweep_write_manifest(sw, dir, &e)) col_err_print(&e, "colony sweep"), rc = 1;
        }
        if (changed && (running > 0 || next < sw->njobs)) report = 1;
        else if (every > 0 && now - last >= every) {
            colony_sweep_progress(sw, now - t0, jobs, 0);
            last = now;
        }
    }
    free(kids);
    if (colony_sweep_write_manifest(sw, dir, &e)) col_err_print(&e, "colony sweep"), rc = 1;
    colony_sweep_progress(sw, colony_sweep_now() - t0, jobs, 1);
    return rc;
}

int colony_cmd_sweep(int argc, char **argv)
{
    const char *file = NULL, *dir = NULL;
    int jobs = 0, threads = 0, retry = 0, dry = 0;
    double every = 60;
    colony_opts o;
    colony_opts_init(&o, "colony sweep", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "--output", "-o")) dir = colony_opt_str(&o);
        else if (colony_opt(&o, "--jobs", "-j")) colony_opt_int(&o, &jobs, 1, 4096);
        else if (colony_opt(&o, "--threads", NULL)) colony_opt_int(&o, &threads, 1, 4096);
        else if (colony_opt(&o, "--retry-failed", NULL)) retry = 1;
        else if (colony_opt(&o, "--dry-run", NULL)) dry = 1;
        else if (colony_opt(&o, "--progress-every", NULL)) colony_opt_num(&o, &every, COLONY_NONNEG);
        else if (!colony_opt_operand(&o, &file, 1, "sweep file")) colony_opt_unknown(&o);
    }
    if (o.err) return 2;
    if (!file || !dir) {
        if (!file) fprintf(stderr, "colony sweep: no sweep file\n");
        else fprintf(stderr, "colony sweep: -o DIR is required (the sweep's folder)\n");
        fprintf(stderr, "usage: colony sweep FILE -o DIR [--jobs N] [--threads T] [--retry-failed] (--help for more)\n");
        return 2;
    }
    const int mpi = colony_sweep_under_mpi();
    if (mpi && !colony_sweep_has_mpi()) {
        fprintf(stderr, "colony sweep: started by an MPI launcher, but this colony was built without MPI (every rank "
                        "would run the whole sweep): rebuild with OpenMPI installed (libopenmpi-dev), or run it without "
                        "mpirun\n");
        return 2;
    }
    if (mpi && dry) {
        fprintf(stderr, "colony sweep: --dry-run writes nothing and needs no ranks: run it without mpirun\n");
        return 2;
    }
    if (mpi && jobs) {
        fprintf(stderr, "colony sweep: --jobs is for a sweep on one machine; under MPI the ranks are the jobs\n");
        return 2;
    }
    if (threads <= 0) {
        const char *env = getenv("OMP_NUM_THREADS");
        if (!env) env = getenv("SLURM_CPUS_PER_TASK");
        threads = env && atoi(env) > 0 ? atoi(env) : 1;
    }
    if (!jobs) {
        const long cores = sysconf(_SC_NPROCESSORS_ONLN);
        jobs = cores > threads ? (int)(cores / threads) : 1;
    }
    colony_sweep sw;
    col_err e = {0};
    if (colony_sweep_load(&sw, file, &e)) {
        col_err_print(&e, "colony sweep");
        colony_sweep_free(&sw);
        return e.status ? e.status : 1;
    }
    if (mpi) {
        const int rc = colony_sweep_mpi(&sw, dir, retry, threads, every);
        colony_sweep_free(&sw);
        return rc;
    }
    int *order = malloc((size_t)sw.njobs * sizeof *order);
    if (!order) return 1;
    colony_sweep_order(&sw, order);
    const int dir_exists = access(dir, F_OK) == 0;
    for (int j = 0; j < sw.njobs; j++) colony_sweep_probe(&sw, j, dir);
    colony_sweep_take_manifest(&sw, dir);
    const double sec = measure_in_child(threads);
    for (int j = 0; j < sw.njobs; j++) sw.jobs[j].predicted_s = sw.jobs[j].work * sec;
    if (dry) {
        printf("# %d runs of %s (scene %s), in the order they would go; predicted wall at %d thread%s\n", sw.njobs, file,
               sw.scene, threads, threads > 1 ? "s" : "");
        printf("# status, predicted_s, file\n");
        for (int k = 0; k < sw.njobs; k++) {
            const colony_sweep_job *job = &sw.jobs[order[k]];
            printf("%-11s %10.1f  %s/runs/%s.h5%s\n", colony_job_status_name(job->r.status), job->predicted_s, dir,
                   job->name, dir_exists ? "" : "");
        }
        free(order);
        colony_sweep_free(&sw);
        return 0;
    }
    char *lockp = col_str_cat(dir, "/.lock");
    if (!lockp || colony_sweep_mkdirs(dir)) {
        if (!lockp) fprintf(stderr, "colony sweep: out of memory\n");
        free(order), free(lockp);
        colony_sweep_free(&sw);
        return 2;
    }
    const int lock = open(lockp, O_CREAT | O_RDWR, 0666);
    free(lockp);
    if (lock < 0 || flock(lock, LOCK_EX | LOCK_NB)) {
        fprintf(stderr, "colony sweep: %s: %s\n", dir,
                lock < 0 ? strerror(errno) : "another colony sweep is running in this folder");
        free(order);
        colony_sweep_free(&sw);
        return 2;
    }
    char what[256];
    colony_sweep_plan_text(&sw, retry, what, sizeof what);
    fprintf(stderr, "colony sweep: %d runs of %s: %s, %d at once with %d thread%s each\n", sw.njobs, file, what, jobs,
            threads, threads > 1 ? "s" : "");
    colony_sweep_catch_signals();
    signal(SIGCHLD, SIG_DFL); /* an ignored SIGCHLD (inherited) would reap the runs before the sweep can */
    const int mrc = local_sweep(&sw, dir, order, jobs, threads, retry, every);
    int rc = colony_sweep_exit_status(&sw);
    if (mrc && !rc) rc = COLONY_EXIT_FAILED; /* a manifest that could not be written */
    close(lock);
    free(order);
    colony_sweep_free(&sw);
    return rc;
}
