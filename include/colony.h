/* colony: the library's public interface.
 *
 * A two-dimensional colony of proliferating cells whose growth is inhibited by mechanical stress (SPEC.md;
 * the model of the paper in shared/paper, Eqs. (1)-(2)), simulated from a scene (scenes/README.md documents
 * every key), in dimensionless units: a (division radius) = nu (growth speed) = 1, time in t* = a/nu.
 *
 *     colony_sim *sim;
 *     col_err e = {0};
 *     if (colony_open(&sim, "scenes/default.ini", NULL, &e) || colony_run(sim, &e)) ...
 *     colony_close(sim, &e);
 *
 * Handles are opaque: a simulation (colony_sim) and a stored run (colony_file) with its frames (colony_frame).
 * Every call that can fail returns 0, or -1 with e filled (e->msg for the user, e->where the call chain;
 * colony_err.h); the library prints nothing (col_reporter routes its messages). Scene files, overrides and
 * the HDF5 runs are the ones `colony run` reads and writes: a program's run of a scene is bit for bit the
 * command's (same scene, seed and thread count).
 */
#ifndef COLONY_H
#define COLONY_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include "colony_err.h"

#include <limits.h>
#include <stddef.h>
#include <stdint.h>

#define COLONY_VERSION "0.1.0"

/* ---------- reporting: the library prints nothing ---------- */

/* What a message is: a warning, a fact about the set-up (e.g. the medium's relaxation), or the statistics
 * that close a run. An application routes or drops each (colony run -q drops warnings and summaries). */
typedef enum { COL_LOG_WARNING = 0, COL_LOG_INFO = 1, COL_LOG_SUMMARY = 2 } col_log_level;

/* A progress report of a long task, now and then (a run: every half second of wall time; the medium: every 200
 * relaxation steps), then once with final = 1. */
typedef struct col_progress {
    const char *task;      /* "medium" (relaxing a passive medium) or "run" (stepping) */
    int final;             /* 1: the task is over (a terminal printer ends its line) */
    /* run */
    double t;              /* time (t*) */
    size_t active;         /* active cells */
    int channel;           /* 1: size is L/chi (channel), else R/chi */
    double size_chi;       /* colony size in chi */
    double steps_per_s;    /* steps per wall second since the start */
    double eta;            /* seconds to the first stop condition, NaN while unknown */
    const char *eta_basis; /* NULL, or what the ETA rests on while it is uncertain (early in a run) */
    /* medium */
    size_t particles;      /* passive particles being relaxed */
    int step;              /* relaxation steps so far */
    double overlap, target;/* largest overlap and the target (a) */
} col_progress;

typedef struct col_reporter {
    void (*log)(col_log_level level, const char *msg, void *user); /* one message, no newline; NULL: silence */
    void (*progress)(const col_progress *p, void *user);           /* NULL: no progress reports */
    void *user;
} col_reporter;

/* ---------- a simulation ---------- */

typedef struct colony_sim colony_sim;

/* How a simulation is opened; a zeroed struct (or NULL) is the defaults. */
typedef struct colony_options {
    const char *const *sets;       /* "section.key=value" overrides of the scene (colony run --set), nsets of them */
    int nsets;
    const char *scene_name;        /* the scene's name in messages and in the run's file; NULL: colony_open's path
                                    * (or "<text>"), colony_restart's RUN[scene_source] */
    const char *output;            /* the HDF5 run to write, as colony run -o does (frames on the scene's
                                    * [output] schedule, series, checkpoints); NULL: none (colony_save still works) */
    int threads;                   /* OpenMP threads: > 0 exactly this many; 0 chosen while the run goes by
                                    * measured speed (never slower than one thread on a busy machine) */
    const char *threads_from;      /* who fixed threads, for the summary ("--threads"); NULL: "the caller" */
    col_reporter report;           /* warnings, set-up facts, progress, the closing summary (zero: silence) */
    const volatile int *interrupt; /* when it turns non-zero, colony_run/advance/step return between steps */
    /* called with each frame the output stores (and the initial and final states), e.g. to render in situ */
    int (*on_frame)(const colony_sim *sim, void *ctx, col_err *e);
    void *on_frame_ctx;
} colony_options;

/* Open a simulation of a scene: SCENE is a file's path, or INI text when it holds a newline. The overrides
 * are applied, the initial state built, the integrator and its step chosen (dt = auto and every other
 * default inside), the output created with its first frame. *sim is NULL after a failure. */
int colony_open(colony_sim **sim, const char *scene, const colony_options *o, col_err *e);
/* The same from a scene's text, named NAME in messages and in the run's file. */
int colony_open_text(colony_sim **sim, const char *name, const char *text, const colony_options *o, col_err *e);
#define COLONY_LATEST LONG_MIN /* the restart point furthest on: the checkpoint or the last frame */
/* Continue a stored run from frame FRAME (< 0 counts from the end) or COLONY_LATEST, with the scene it
 * carries (o->sets applied over it): the continuation is bit for bit the uninterrupted run. */
int colony_restart(colony_sim **sim, const char *run, long frame, const colony_options *o, col_err *e);

/* Step to the scene's first stop condition ([run] t_end, stop_R_chi, stop_L_chi, max_cells, wall_time). */
int colony_run(colony_sim *sim, col_err *e);
/* Step until time t (t*; the first step that reaches it, within a millionth of a step), whatever the
 * scene's stop conditions. */
int colony_advance(colony_sim *sim, double t, col_err *e);
/* Take n steps. */
int colony_step(colony_sim *sim, long n, col_err *e);
/* After colony_run, advance or step: the stop condition reached, "interrupted" (o->interrupt; calling again
 * goes on), or NULL (the time or steps asked for). A failed step leaves a simulation that can only be closed. */
const char *colony_stopped(const colony_sim *sim);

/* The scene's setting NAME ("section.key", as scenes/README.md lists them: "run.stop_R_chi", "model.theta1",
 * "geometry.type") as text a scene could give ("3", "auto", "channel"): the file's value, an override's, or the
 * default. */
int colony_get(const colony_sim *sim, const char *name, char *value, size_t n, col_err *e);
/* The scene as the run stores it: the file's text, then the overrides as comments. */
const char *colony_scene_text(const colony_sim *sim);

/* The state's observables. */
typedef struct colony_state {
    double t;             /* time (t*) */
    int64_t steps;        /* steps since the scene's initial state */
    double dt;            /* the current step */
    size_t n;             /* particles: cells and passive medium */
    size_t active;        /* active (growing, dividing) cells */
    int channel;          /* 0: free colony, 1: channel (periodic in x, wall at y = 0) */
    double size;          /* free: R, the mean distance of the outermost cells (a); channel: L, the front's mean height */
    double size_chi;      /* size / chi */
    double area;          /* the active cells' area, sum pi a_i^2 */
    double theta1, theta2;/* the scene's Theta1, Theta2 */
    double chi;           /* the growth layer's thickness Theta1^(-1/2) / 2 (a) */
    double width;         /* channel width (a), 0 for a free colony */
    double beta;          /* the medium's mu_out / mu, NaN without one */
    double wall_seconds;  /* since the simulation was opened */
} colony_state;
void colony_observe(const colony_sim *sim, colony_state *st);

/* A per-cell field, read-only: n rows of width values of type. */
typedef enum { COLONY_F64 = 0, COLONY_I64 = 1, COLONY_I32 = 2, COLONY_U8 = 3 } colony_type;
typedef struct colony_array {
    const void *data;     /* n x width values, row-major; valid until the simulation steps or closes (or the frame is freed) */
    colony_type type;
    size_t n, width;
    const char *units;    /* "a", "a/t*", "1", ... */
} colony_array;
/* The readable per-cell fields, k = 0, 1, ...; NULL past the last. The names are the datasets' of a run's
 * frames: position (n x 2), radius, type (0 active, 1 passive), id, clone, velocity (n x 2), overlap,
 * generation, growth. */
const char *colony_field_name(size_t k);
/* Field NAME of the simulation's current cells (velocity, overlap and growth are the rates of this state). */
int colony_cells(const colony_sim *sim, const char *name, colony_array *out, col_err *e);

/* The current state as a frame of the output (beside the schedule's; the run goes on as without it). */
int colony_write_frame(colony_sim *sim, col_err *e);
/* The output's restart point (its checkpoint) overwritten with the current state. */
int colony_write_restart(colony_sim *sim, col_err *e);
/* A run file at PATH of the current state alone: the scene, one frame and its restart point, readable by
 * colony_file_open, `colony render` and `colony run --restart` as any run. Without an output, the way to keep a
 * program's simulation. */
int colony_save(colony_sim *sim, const char *path, col_err *e);
/* Finish the output (the last state as a frame, the restart point, /run/status: the stop condition, or
 * "interrupted" before one, or the error), report the summary and free sim (NULL is harmless). The first
 * error of the run, if any, is returned again. */
int colony_close(colony_sim *sim, col_err *e);

/* ---------- stored runs ---------- */

typedef struct colony_file colony_file;
typedef struct colony_frame colony_frame;
/* Open a run (colony run's HDF5) for reading; one still being written has the frames complete at open. */
int colony_file_open(colony_file **f, const char *path, col_err *e);
size_t colony_file_frames(const colony_file *f);
/* /run/status: "running" (being written, or killed), the stop condition, "interrupted", "error: ...". */
const char *colony_file_status(const colony_file *f);
/* What a run's /run/status says of it. */
typedef enum {
    COLONY_RUN_DONE = 0,        /* a stop condition of the scene: t_end, stop_R_chi, stop_L_chi, max_cells */
    COLONY_RUN_WALL_TIME = 1,   /* stopped by [run] wall_time: it can go on (colony_restart) */
    COLONY_RUN_INTERRUPTED = 2, /* by a signal or its program before a stop condition: it can go on */
    COLONY_RUN_RUNNING = 3,     /* being written, or killed: its complete frames can go on */
    COLONY_RUN_FAILED = 4       /* "error: ..." or a status this version does not know */
} colony_outcome;
colony_outcome colony_status_outcome(const char *status);
/* The scene file's text the run carries, and the "section.key=value" overrides it ran with (one a line; ""). */
const char *colony_file_scene(const colony_file *f);
const char *colony_file_overrides(const colony_file *f);
/* Frame k (k < 0 counts from the end), which the caller frees. */
int colony_file_frame(colony_file *f, long k, colony_frame **fr, col_err *e);
void colony_file_close(colony_file *f);
/* The frame's observables (steps, dt and wall_seconds are 0: a frame does not store them). */
void colony_frame_observe(const colony_frame *fr, colony_state *st);
/* Field NAME of the frame (colony_field_name); a field the run did not store is an error naming it. */
int colony_frame_cells(const colony_frame *fr, const char *name, colony_array *out, col_err *e);
void colony_frame_free(colony_frame *fr);

#ifdef __cplusplus
}
#endif

#endif
