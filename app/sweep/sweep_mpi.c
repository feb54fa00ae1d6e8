/* colony sweep under MPI (mpirun, srun): rank 0 keeps the manifest and hands out one run at a time, in the
 * longest-first order, to whichever rank asks; the other ranks run them in their own process with their
 * OpenMP threads (colony_sweep_execute, the same as a local sweep's run), all into one shared folder. No
 * scheduler of our own on the network: MPI is the transport, the batch system the allocator. */
#include "sweep.h"

#include <stdlib.h>
#include <string.h>

int colony_sweep_under_mpi(void)
{
    static const char *const vars[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK", "MPI_LOCALNRANKS"};
    for (size_t k = 0; k < sizeof vars / sizeof *vars; k++)
        if (getenv(vars[k])) return 1;
    return 0;
}

#ifndef COLONY_HAVE_MPI
int colony_sweep_has_mpi(void) { return 0; }
int colony_sweep_mpi(colony_sweep *sw, const char *dir, int retry, int threads, double every)
{
    (void)sw, (void)dir, (void)retry, (void)threads, (void)every;
    return 2;
}
#else
#include <errno.h>
#include <fcntl.h>
#include <mpi.h>
#include <omp.h>
#include <signal.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

int colony_sweep_has_mpi(void) { return 1; }

enum { TAG_ASK = 1, TAG_JOB = 2 };


/* rank 0: the jobs to ranks 1..size-1 as they ask, results into the manifest */
static int coordinate(colony_sweep *sw, const char *dir, const int *order, int retry, int size, double every)
{
    col_err e = {0};
    const double t0 = colony_sweep_now();
    double last = t0;
    int next = 0, active = size - 1, rc = 0;
    while (active > 0) {
        colony_job_result r;
        MPI_Status st;
        MPI_Request req;
        int got = 0;
        /* polled, not a blocking receive: MPI implementations spin in one, and rank 0 would take a core
         * from the runs on its node */
        MPI_Irecv(&r, (int)sizeof r, MPI_BYTE, MPI_ANY_SOURCE, TAG_ASK, MPI_COMM_WORLD, &req);
        while (MPI_Test(&req, &got, &st), !got) {
            struct timespec ts = {0, 20 * 1000 * 1000};
            nanosleep(&ts, NULL);
            if (every > 0 && colony_sweep_now() - last >= every) {
                colony_sweep_progress(sw, colony_sweep_now() - t0, size - 1, 0);
                last = colony_sweep_now();
            }
        }
        if (r.job >= 0) colony_sweep_record(sw, &r); /* a result (job -1: a first request) */
        if (r.leaving) { /* a rank stopped by its own signal: it asks for nothing more */
            active--;
            if (colony_sweep_write_manifest(sw, dir, &e)) col_err_print(&e, "colony sweep"), rc = 1;
            continue;
        }
        int j = -1;
        while (!colony_sweep_stop && next < sw->njobs && j < 0) {
            const int k = order[next++];
            if (colony_sweep_needs_run(sw, k, retry)) j = k;
        }
        if (j >= 0) colony_sweep_start(sw, j);
        else active--;
        MPI_Send(&j, 1, MPI_INT, st.MPI_SOURCE, TAG_JOB, MPI_COMM_WORLD);
        if (colony_sweep_write_manifest(sw, dir, &e)) col_err_print(&e, "colony sweep"), rc = 1;
        if (r.job >= 0 && active > 0) colony_sweep_progress(sw, colony_sweep_now() - t0, size - 1, 0), last = colony_sweep_now();
    }
    colony_sweep_progress(sw, colony_sweep_now() - t0, size - 1, 1);
    return rc;
}

/* ranks 1..: ask, run, report, until told -1 */
static void work(colony_sweep *sw, const char *dir, int retry)
{
    colony_job_result r = {.job = -1};
    for (;;) {
        int j;
        r.leaving = colony_sweep_stop != 0; /* stopped: report, then ask for nothing more */
        MPI_Send(&r, (int)sizeof r, MPI_BYTE, 0, TAG_ASK, MPI_COMM_WORLD);
        if (r.leaving) break;
        MPI_Recv(&j, 1, MPI_INT, 0, TAG_JOB, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (j < 0) break;
        colony_sweep_execute(sw, j, dir, retry, &colony_sweep_stop, &r);
    }
}

int colony_sweep_mpi(colony_sweep *sw, const char *dir, int retry, int threads, double every)
{
    int provided, rank, size;
    if (MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        fprintf(stderr, "colony sweep: MPI_Init_thread failed\n");
        return 1;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    colony_sweep_catch_signals();
    omp_set_num_threads(threads);
    int *order = malloc((size_t)sw->njobs * sizeof *order);
    int rc = 0, setup = 0; /* rank 0's set-up: 0 fine, else the exit status every rank returns */
    if (!order) setup = 1;
    else colony_sweep_order(sw, order);
    int lock = -1;
    if (rank == 0 && !setup) {
        char *lockp = col_str_cat(dir, "/.lock");
        if (!lockp || colony_sweep_mkdirs(dir)) {
            if (!lockp) fprintf(stderr, "colony sweep: out of memory\n");
            setup = 2;
        } else if ((lock = open(lockp, O_CREAT | O_RDWR, 0666)) < 0 || flock(lock, LOCK_EX | LOCK_NB)) {
            fprintf(stderr, "colony sweep: %s: another colony sweep is running in this folder\n", dir);
            setup = 2;
        } else {
            for (int j = 0; j < sw->njobs; j++) colony_sweep_probe(sw, j, dir);
            colony_sweep_take_manifest(sw, dir);
            double sec = 0;
            col_err e = {0};
            if (col_measure_eval_seconds(&sec, &e)) sec = 0;
            for (int j = 0; j < sw->njobs; j++) sw->jobs[j].predicted_s = sw->jobs[j].work * sec;
            char what[256];
            colony_sweep_plan_text(sw, retry, what, sizeof what);
            fprintf(stderr, "colony sweep: %d runs of %s: %s, on %d MPI rank%s (rank 0 hands them out) "
                            "with %d thread%s each\n", sw->njobs, sw->path, what, size > 1 ? size - 1 : 1,
                    size > 2 ? "s" : "", threads, threads > 1 ? "s" : "");
        }
        free(lockp);
    }
    MPI_Bcast(&setup, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (setup) {
        free(order);
        MPI_Finalize();
        return setup;
    }
    if (size == 1) { /* no other rank: rank 0 runs them itself, in order */
        col_err e = {0};
        const double t0 = colony_sweep_now();
        for (int k = 0; k < sw->njobs && !colony_sweep_stop; k++) {
            const int j = order[k];
            if (!colony_sweep_needs_run(sw, j, retry)) continue;
            colony_sweep_start(sw, j);
            if (colony_sweep_write_manifest(sw, dir, &e)) col_err_print(&e, "colony sweep"), rc = 1;
            colony_job_result r;
            colony_sweep_execute(sw, j, dir, retry, &colony_sweep_stop, &r);
            colony_sweep_record(sw, &r);
            if (colony_sweep_write_manifest(sw, dir, &e)) col_err_print(&e, "colony sweep"), rc = 1;
            colony_sweep_progress(sw, colony_sweep_now() - t0, 1, 0);
        }
    } else if (rank == 0) {
        rc = coordinate(sw, dir, order, retry, size, every);
    } else {
        work(sw, dir, retry);
    }
    /* every rank's status: rank 0's view of the sweep, and a signal wherever it arrived */
    int sig = colony_sweep_stop, any_sig = 0;
    MPI_Allreduce(&sig, &any_sig, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (rank == 0 && !rc) rc = colony_sweep_exit_status(sw);
    MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (any_sig) rc = COLONY_EXIT_SIGNAL + any_sig;
    if (lock >= 0) close(lock);
    free(order);
    MPI_Finalize();
    return rc;
}
#endif
