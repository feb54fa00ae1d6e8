/* colony sweep: a grid of runs of one scene (app/sweep/sweep.c: the sweep file, its runs, their files and the
 * manifest; app/sweep/sweep_cmd.c: the command and its local scheduler; app/sweep/sweep_mpi.c: the scheduler under MPI).
 * Each run is decided by its files alone, so any scheduler, an interrupted sweep and a rerun agree on it. */
#ifndef COLONY_SWEEP_H
#define COLONY_SWEEP_H
#include "app/app.h"

/* A list of values of one scene key: [grid] or [zip] (several) or [set] (one). */
typedef struct colony_sweep_key {
    char *key;             /* "model.theta1" */
    char **values;         /* as written in the sweep file */
    int nvalues;
    int line;              /* where it was given */
    int zip;               /* from [zip]: varies together with the other [zip] keys (lists of one length) */
} colony_sweep_key;

/* Where a run stands. */
typedef enum {
    COLONY_JOB_PENDING,    /* not run yet (or its file is missing) */
    COLONY_JOB_RUNNING,
    COLONY_JOB_DONE,       /* a stop condition of the scene */
    COLONY_JOB_FAILED,     /* an error (rerun with --retry-failed) */
    COLONY_JOB_INTERRUPTED /* stopped by a signal, wall_time or a kill: the next sweep continues it */
} colony_job_status;
const char *colony_job_status_name(colony_job_status s);

/* What a run's execution ended with (sent between MPI ranks as bytes: plain data only). */
typedef struct colony_job_result {
    int job;
    colony_job_status status;
    int exit;              /* colony run's exit status for the same outcome (docs/running.md, "Batch runs") */
    double wall_s;         /* this execution's wall time */
    double t, cells, size_chi;
    int leaving;           /* MPI: the rank that sends this stops asking for runs (it was signalled) */
    char message[480];
} colony_job_result;

typedef struct colony_sweep_job {
    int *value;            /* the index of each grid key's value */
    char seed[32];         /* its seed, as text */
    char name[512];        /* the file's name in DIR/runs without .h5 */
    char **sets;           /* "section.key=value": [set], then the grid's values, then the seed */
    int nsets;
    double work;           /* the predicted particle force evaluations (col_scene_estimate) */
    double predicted_s;    /* and wall seconds, from a measured evaluation */
    double started;        /* when it started running (CLOCK_MONOTONIC seconds; the scheduler's process) */
    colony_job_result r;   /* what it is now */
} colony_sweep_job;

typedef struct colony_sweep {
    char path[1024];       /* the sweep file */
    char scene[2048];      /* its [sweep] scene, relative to the sweep file's folder */
    char **seeds;          /* [sweep] seeds, NULL: the scene's own */
    int nseeds;
    colony_sweep_key *grid, *set; /* grid: the keys of [grid] and [zip] (zip set), in the file's order */
    int ngrid, nset;
    colony_sweep_job *jobs;
    int njobs;
} colony_sweep;

/* Read and check a sweep file, then load every run's scene (col_scene_load with its overrides) and estimate
 * it: an error names file:line and the key. e->status is 2 for a bad sweep or scene. */
int colony_sweep_load(colony_sweep *sw, const char *path, col_err *e);
void colony_sweep_free(colony_sweep *sw);
/* Makes dir, its missing parents (as mkdir -p) and dir/runs; 0, or -1 with a message on stderr naming the
 * folder that could not be made and why. */
int colony_sweep_mkdirs(const char *dir);
/* The state of job j from its files in dir (DIR/runs/NAME.h5 and its pieces), into sw->jobs[j].r. */
void colony_sweep_probe(colony_sweep *sw, int j, const char *dir);
/* Run job j to its end, or continue it: from its killed file, or an interrupted one; retry: a failed run
 * again from its start. Writes DIR/runs/NAME.h5 (continuations are joined into it) and nothing else that
 * stays. Stops cleanly when *interrupt turns non-zero. quiet: no summary lines. */
void colony_sweep_execute(const colony_sweep *sw, int j, const char *dir, int retry, const volatile int *interrupt,
                          colony_job_result *r);
/* DIR/manifest.csv, rewritten whole through a temporary file and a rename (always readable). */
int colony_sweep_write_manifest(const colony_sweep *sw, const char *dir, col_err *e);
/* The order to run the jobs in: the longest predicted first. idx gets sw->njobs indices. */
void colony_sweep_order(const colony_sweep *sw, int *idx);
/* One whole-sweep progress line on stderr: done / running / failed / interrupted / pending and the ETA. */
void colony_sweep_progress(const colony_sweep *sw, double elapsed, int jobs_at_once, int final);

/* What the schedulers share: a monotonic clock (seconds); whether job j has something to do (pending,
 * interrupted, or failed and retry); the signal that stops the sweep (0 while none), set once SIGINT and
 * SIGTERM are caught; the sweep's exit status from its runs' states (docs/sweeps.md, "Sweeps"). */
double colony_sweep_now(void);
int colony_sweep_needs_run(const colony_sweep *sw, int j, int retry);
/* What a start of the sweep does, for its first line: "3 done, continuing 2 (interrupted: ...), 4 to start" (the
 * runs done stay, the interrupted go on from their last frame, failed ones are retried with retry) into buf. */
void colony_sweep_plan_text(const colony_sweep *sw, int retry, char *buf, size_t n);
extern volatile int colony_sweep_stop;
void colony_sweep_catch_signals(void);
int colony_sweep_exit_status(const colony_sweep *sw);

/* The MPI scheduler (app/sweep/sweep_mpi.c): 1 when this process was started by mpirun/srun (a launcher's
 * environment), and whether this build has MPI. */
int colony_sweep_under_mpi(void);
int colony_sweep_has_mpi(void);
/* Rank 0 hands out the jobs in order, the other ranks run them (rank 0 alone runs them itself when there is
 * no other); the exit status of the sweep. */
int colony_sweep_mpi(colony_sweep *sw, const char *dir, int retry, int threads, double every);

/* ---------- the manifest read back (colony panel --sweep, and a rerun's wall times) ---------- */
typedef struct colony_manifest {
    char **head;           /* column names */
    int ncols;
    char ***rows;          /* rows[r][c] */
    int nrows;
} colony_manifest;
/* DIR/manifest.csv; e names the file and line of a malformed row. */
int colony_manifest_read(colony_manifest *m, const char *dir, col_err *e);
/* The column named name, or -1. */
int colony_manifest_col(const colony_manifest *m, const char *name);
void colony_manifest_free(colony_manifest *m);
/* Carry an earlier manifest in dir over to sw's jobs of the same file: their wall times, and the failure
 * of a run that failed before it wrote its file (its file would say pending). */
void colony_sweep_take_manifest(colony_sweep *sw, const char *dir);
/* Job j starts running (a continued run keeps its earlier wall time). */
void colony_sweep_start(colony_sweep *sw, int j);
/* Record an execution's result: a continued run's wall time adds to its earlier one. */
void colony_sweep_record(colony_sweep *sw, const colony_job_result *r);
#endif
