/* colony: the run driver (api/run.c) under the public API: a scene run to its stop condition with frames, series and checkpoints, in one call (col_run) or in parts (col_runner). */
#ifndef COL_API_RUN_H
#define COL_API_RUN_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include "h5/h5.h"
#include "scene/scene.h"

/* The scene a run carries, loaded as col_scene_load_text does (named NAME in messages and in what a run of it
 * stores; NULL: the run's path), its stored overrides and then sets applied: the run's scene as it ran. */
int col_scene_load_run(col_scene *sc, const char *run, const char *name, char *const *sets, int nsets, col_err *e);

/* ---------- run driver (api/run.c) ---------- */

typedef struct col_run_opts {
    const char *out_path;   /* HDF5 output, NULL for none */
    col_reporter report;    /* warnings, set-up facts, progress and the closing statistics (zero: silence) */
    /* called at every stored frame and at the initial and final states (e.g. in situ rendering) */
    int (*on_frame)(const col_sim *s, void *ctx, col_err *e);
    void *on_frame_ctx;
    const char *restart;    /* continue from this run's restart point instead of the scene's initial state */
    long restart_frame;     /* which: a frame (< 0 from the end) or COL_RESTART_LATEST */
    const volatile int *interrupt; /* when it becomes non-zero the run stops cleanly (SIGINT, SIGTERM) */
    /* OpenMP threads. > 0: exactly this many, named in the summary by threads_from ("--threads",
     * "OMP_NUM_THREADS"; NULL: "the caller"). 0: up to omp_get_max_threads(), the count chosen while the run goes
     * by measured speed, so that a busy machine never makes the run slower than on one thread (api/threads.c) */
    int threads;
    const char *threads_from;
} col_run_opts;

typedef struct col_run_result {
    char stop_reason[64];   /* which condition ended the run */
    double t, wall_seconds;
    int64_t steps;
    size_t n;
    double particle_steps;  /* sum over steps of the cell count */
} col_run_result;

/* A run in parts (what col_run does in one; the public API's colony_sim, api/simulation.c): opened, advanced as
 * often as wanted, closed. The same scene and options give the same steps and file however it is cut. */
typedef struct col_runner col_runner;
typedef enum { COL_UNTIL_STOP = 0, COL_UNTIL_T = 1, COL_UNTIL_STEPS = 2 } col_until;
/* The initial state (or the restart point of o->restart), its integrator and dt, the output file with its
 * first frame. o is copied; sc must outlive the runner. *r is NULL after a failure that left nothing to close;
 * when the first frame fails to write, *r is set and the run can only be closed (its file records the error). */
int col_runner_open(col_runner **r, const col_scene *sc, const col_run_opts *o, col_err *e);
/* Step until the scene's first stop condition (COL_UNTIL_STOP), time value (COL_UNTIL_T, within a millionth
 * of a step) or value more steps (COL_UNTIL_STEPS), writing frames, series and checkpoints on the scene's
 * schedule; o->interrupt stops it between steps (col_runner_stopped: "interrupted"; advancing again goes on).
 * OpenMP's thread count is the caller's again on return. A failed step leaves a run that can only be closed. */
int col_runner_advance(col_runner *r, col_until until, double value, col_err *e);
/* The stop condition reached ("t_end", "stop_R_chi", ...), "interrupted", "error", or NULL. */
const char *col_runner_stopped(const col_runner *r);
col_sim *col_runner_sim(col_runner *r);
const col_sim *col_runner_sim_const(const col_runner *r);
/* Wall seconds since the runner was opened. */
double col_runner_wall(const col_runner *r);
/* The current state as a frame of the output (not one of the schedule's: the run goes on as without it). */
int col_runner_frame(col_runner *r, col_err *e);
/* The output's checkpoint (its restart point) overwritten with the current state. */
int col_runner_checkpoint(col_runner *r, col_err *e);
/* A run file at path of the current state alone (the scene, one frame, its series sample and checkpoint),
 * status the stop condition or "interrupted"; the run and its own output go on as without it. */
int col_runner_save(col_runner *r, const char *path, col_err *e);
/* Write the last state as a frame (unless it is one), the checkpoint and /run/status (the stop condition,
 * "interrupted" when closed before one, or the error), report the summary, free r (NULL is harmless). res
 * may be NULL. */
int col_runner_close(col_runner *r, col_run_result *res, col_err *e);

/* Run the scene to its first stop condition. A failure (instability, I/O) still closes the output with
 * what it had written, plus the final state as a frame. */
int col_run(const col_scene *sc, const col_run_opts *o, col_run_result *r, col_err *e);

#ifdef __cplusplus
}
#endif

#endif
