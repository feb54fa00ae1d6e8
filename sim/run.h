/* colony: scenes, HDF5 output and the run driver (public interface).
 * Data flows one way: scene -> simulation -> frames -> (renderer, in app/) -> files. */
#ifndef COL_RUN_H
#define COL_RUN_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include "sim.h"

#include <limits.h>

/* ---------- scene (sim/scene.c); every key documented in scenes/README.md, generated from its table ---------- */

enum { COL_INIT_DEFAULT = 0, COL_INIT_SINGLE = 1, COL_INIT_ROW = 2, COL_INIT_BLOCK = 3, COL_INIT_DISC = 4 };

typedef struct col_scene {
    char path[1024];        /* file it was read from */
    char *text;             /* the file's full text followed by the --set overrides as comments (attribute) */
    char *source;           /* the file's text alone */
    char *overrides;        /* the --set overrides applied, one "section.key=value" per line */

    /* [model] */
    double theta1, theta2;
    /* [geometry] */
    col_geometry geometry;
    double width;           /* channel width (a) */
    /* [medium] (optional) */
    int has_medium;
    double beta;            /* mu_out / mu */
    double medium_thickness;/* channel: slab thickness in chi (the paper's Lambda) */
    double medium_radius;   /* free: outer radius of the annulus in chi */
    double medium_gap;      /* distance (a) between the initial colony and the medium's inner edge */
    double medium_packing;  /* area fraction of the random placement */
    double medium_frac_large;
    /* [init] */
    int init_cells;         /* COL_INIT_* */
    double init_depth;      /* block: mean height of the front (chi) */
    double init_amplitude;  /* block: amplitude of the seeded sinusoid (a) */
    long init_mode;         /* block: its mode number (wavelength = width / mode) */
    long init_founders;     /* disc: the number of founder cells */
    /* [run] */
    uint64_t seed;
    int dt_auto;            /* dt = auto */
    double dt;              /* explicit dt (when !dt_auto) */
    int allow_unstable_dt;  /* accept an explicit dt above the stability bound (experiments) */
    char integrator[32];
    int relax_local;        /* [run] relax = local: RKC methods relax only around divisions (col_rkc_state) */
    double t_end;           /* stop conditions; <= 0 means unused */
    double stop_R_chi, stop_L_chi;
    long max_cells;
    double wall_time;       /* seconds */
    /* [output] */
    double frame_dt;        /* time between stored frames; 0: initial and final only */
    double series_dt;       /* time between time-series samples; 0: every step */
    unsigned fields;        /* COL_FIELD_* */
    unsigned profiles;      /* COL_PROF_* */
    double profile_width;   /* bin width (a); 0: the Methods' default */
    double checkpoint_wall; /* seconds of wall time between checkpoints (0: only at the end) */
    int restart_frames;     /* 1: every frame is a restart point (/restart); 0: only the checkpoint */
} col_scene;

/* Read and validate a scene file, then apply "section.key=value" overrides. Errors name file:line and
 * the key (or "--set" and the override). */
int col_scene_load(col_scene *sc, const char *path, char *const *sets, int nsets, col_err *e);
/* The same from a scene's text (a run's "scene_source" attribute), named NAME in messages, with the
 * overrides OVERRIDES (one "section.key=value" per line, or NULL) and then sets applied. */
int col_scene_load_text(col_scene *sc, const char *name, const char *text, const char *overrides, char *const *sets,
                        int nsets, col_err *e);
void col_scene_free(col_scene *sc);
/* The value of key NAME ("section.key") as the scene holds it, as text a scene could give ("3", "auto",
 * "channel", "velocity, overlap", "true"): the file's, an override's or the default. */
int col_scene_get(const col_scene *sc, const char *name, char *buf, size_t n, col_err *e);
/* The integrator the scene's run uses: [run] integrator, or for `auto` the one with the lowest predicted cost
 * at the scene's Theta1, Theta2, beta (with a medium) and dt (col_integrator_auto), with why into why (the
 * method was named, or each method's prediction). NULL for an unknown name. */
const col_integrator *col_scene_integrator(const col_scene *sc, char *why, size_t n);
/* The smallest Theta1_i / Theta1 the scene's particles have: beta with a medium of beta < 1, else 1. */
double col_scene_beta_min(const col_scene *sc);
/* The particles (cells and medium) of the scene's initial state, estimated from its geometry. */
double col_scene_initial_particles(const col_scene *sc);
/* Of them, the active cells (an upper bound: a row's width, a block's area at the densest, a disc's founders). */
double col_scene_initial_cells(const col_scene *sc);
/* cells = disc: the radius (a) of the disc its founders fill, sqrt(2 sqrt 3 N / pi) (one lattice site per 2 sqrt 3 a^2). */
double col_scene_disc_radius(const col_scene *sc);
/* The documentation of every scene key, from the table that parses them: markdown (the key section of
 * scenes/README.md, which tests/test_scene_doc.sh compares) or plain text for a terminal. malloc'ed; NULL
 * when out of memory. */
char *col_scene_doc(int markdown);

/* The numbers a value may take: lo to hi, each end included or not; -INFINITY or INFINITY for no bound. */
typedef struct col_range {
    double lo, hi;
    int lo_closed, hi_closed;
} col_range;
/* Read v as a number within r, the rule of scene values and of command-line options: the whole string is
 * one finite number (strtod: no blanks around it, no trailing text, no inf or nan). 0, or -1 with why =
 * "expected a number > 0, got 'abc'". */
int col_parse_number(const char *v, const col_range *r, double *out, char *why, size_t n);
/* Build the initial state the scene describes (cells, medium) into an initialised-empty sim. The medium's
 * preparation reports its progress and outcome through report (NULL: silent) and stops early when *interrupt
 * turns non-zero (interrupt may be NULL). */
int col_scene_setup(const col_scene *sc, col_sim *s, const col_reporter *report, const volatile int *interrupt,
                    col_err *e);

/* ---------- what a run will cost (sim/estimate.c) ---------- */

/* Active cells per a^2 of a grown colony: soft cells (a large d_c = 1/Theta2) overlap more and pack more
 * densely. 0.395 + 0.105 d_c fits N / (pi R^2) of the twelve free colonies of scenes/fig1a.sweep at
 * R = 8 chi (Theta1 1e-1 to 1e-4, Theta2 0.1, 1, 10: 0.40, 0.45-0.51, 1.40-1.51) within 12 %: README,
 * "Sweeps"; the channel uses it per w L. */
double col_colony_density(double theta2);
typedef struct col_estimate {
    const char *integrator; /* the method the run takes (auto resolved) */
    double dt;              /* its step (t*): the scene's, or dt = auto's for that method */
    const char *stop;       /* the stop condition reached first: "t_end", "stop_R_chi", "stop_L_chi",
                             * "max_cells", or "wall_time" when only the wall clock stops the run */
    double t;               /* when (t*); INFINITY for "wall_time" (the rest then stays 0) */
    double size_chi;        /* R/chi (free) or L/chi (channel) then, from the continuum front (Eqs. (10), (11)) */
    double cells;           /* active cells then: col_colony_density x the colony's area */
    double particles;       /* with the passive medium */
    double steps;           /* t / dt */
    double particle_time;   /* the time integral of the particle count (particles x t*), the cells' weighted by
                             * their density over the measured packing's (contacts per cell) */
    double work;            /* particle force evaluations: the integrator's cost per t* (col_integrator.cost)
                             * x particle_time; NaN for a method without a cost */
} col_estimate;
/* The estimate of sc's run, from the scene alone (no state is built). The front of a free colony ignores a
 * passive annulus (the estimate is then short). */
int col_scene_estimate(const col_scene *sc, col_estimate *est, col_err *e);
/* What is left of a run now at time t, size size_chi (R/chi or L/chi) with `cells` active cells and `passive`
 * particles, its front moving at `speed` x the continuum's (the run's own measured ratio; 1 without one): the
 * time until the first stop condition (*t_left) and the time integral of the particles until then
 * (*particle_time, particles x t*), the active cells following the continuum's growth scaled to the cells
 * counted now. 0 when no condition can be reached (only wall_time, or a front the theory stops), else 1. */
int col_estimate_remaining(const col_scene *sc, double t, double size_chi, double cells, double passive, double speed,
                           double *particle_time, double *t_left);
/* The continuum front's d(size/chi)/dt at size lam chi (chi per t*; Eqs. (10), (11), a slab's Supplement S4). */
double col_estimate_front_rate(const col_scene *sc, double lam);
/* Wall seconds per particle-t* of whole steps of sc's integrator and step at sc's Theta1 (times its stiffest
 * beta) and Theta2, measured on the dense packing of col_sim_pack_disks (4000 disks) over COL_MEASURE_STEPS
 * steps (~0.1-0.5 s) at OpenMP's current thread count: what a dense colony's t* costs, stages, relaxation
 * substeps, list builds and stiffness estimates included (colony run --check: x est.particle_time). */
#define COL_MEASURE_STEPS 100
int col_measure_step_seconds(const col_scene *sc, double *seconds, col_err *e);
/* Seconds per particle force evaluation through a Verlet list at OpenMP's current thread count, measured
 * on a dense packing of 4000 disks (col_sim_pack_disks) over 40 evaluations (~0.1 s in all). */
int col_measure_eval_seconds(double *seconds, col_err *e);
/* The packing of ../shared/bench/lammps/in.disks: n disks, radii uniform in [0.7, 1.0], uniform in a square
 * at packing fraction 0.95 (side from <r^2> = 0.73), Theta1 = Theta2 = 1, then 100 Euler steps of dt = 0.02
 * with radii fixed. g is initialised here (free it also after a failure). */
int col_sim_pack_disks(col_sim *g, long n, col_err *e);

/* ---------- HDF5 output (sim/h5_frames.c, sim/h5_checkpoint.c); schema in README.md ---------- */

typedef struct col_h5 col_h5;

/* Create OUT (truncating), write the root attributes and create every dataset the scene asks for. */
int col_h5_create(col_h5 **h, const char *path, const col_scene *sc, const col_sim *s, col_err *e);
/* Append a frame of the current state (rates must be current: call col_forces first), its profiles p
 * (computed by the caller at col_h5_profile_width; NULL when the scene stores none), the pending division log
 * (which the caller clears when it is the run's own output: writing changes nothing of s), and flush to disk. */
int col_h5_frame(col_h5 *h, const col_sim *s, const col_profile *p, col_err *e);
/* The profiles' bin width (a) of this output: [output] profile_width, or the Methods' default for the state
 * it was created with. */
double col_h5_profile_width(const col_h5 *h);
/* Append one time-series sample of the current state. */
int col_h5_series(col_h5 *h, const col_sim *s, col_err *e);
/* Overwrite the checkpoint group with the current state. */
int col_h5_checkpoint(col_h5 *h, const col_sim *s, col_err *e);
/* Record why the run ended ("t_end", "stop_R_chi", ..., or an error message) and close. Close writes the
 * pending division log and, unless it is current, the checkpoint of the last col_sim given to col_h5_frame or
 * col_h5_checkpoint: that col_sim must still be alive (col_run closes before it frees its state). */
int col_h5_close(col_h5 *h, const char *status, col_err *e);
/* Number of frames written so far. */
size_t col_h5_nframes(const col_h5 *h);

/* ---------- reading runs back (sim/h5_reader.c; the checkpoint: sim/h5_checkpoint.c) ---------- */

/* The "scene_source" and "scene_overrides" attributes of a run, malloc'ed. */
int col_h5_read_scene(const char *path, char **source, char **overrides, col_err *e);
/* The scene a run carries, loaded as col_scene_load_text does (named NAME in messages and in what a run of it
 * stores; NULL: the run's path), its stored overrides and then sets applied: the run's scene as it ran. */
int col_scene_load_run(col_scene *sc, const char *run, const char *name, char *const *sets, int nsets, col_err *e);
/* /run/status of a run into status (n bytes, cut to fit): "running" (being written, or killed), the stop
 * condition ("t_end", "stop_R_chi", ..., "interrupted", "wall_time") or "error: " and the message. */
int col_h5_read_status(const char *path, char *status, size_t n, col_err *e);
/* Where a restart continues from. */
typedef struct col_restart_point {
    long frame;             /* the frame, or -1: the checkpoint */
    double t;
    int64_t step;
    size_t n;               /* cells */
} col_restart_point;
#define COL_RESTART_LATEST LONG_MIN /* the restart point furthest on: the checkpoint or the last frame */
/* Replace the cells, time, step and dt state of s (initialised from the same scene) by a restart point of
 * the run: frame k (k < 0 counts from the end) or COL_RESTART_LATEST. Continuing from it reproduces the
 * uninterrupted run bit for bit. Set s's integrator first (col_sim_set_integrator): the scalars of the
 * running method are read into its state. *at says which point it was. */
int col_h5_read_restart(const char *path, long frame, col_sim *s, col_restart_point *at, col_err *e);

/* What colony join made. */
typedef struct col_h5_join_info {
    size_t frames;          /* frames of the joined file */
    double t_end;           /* the time of its last */
} col_h5_join_info;
/* One file OUT from a run and its continuations (colony run --restart), given in the order they ran: each
 * part supersedes the one before from its restart point on (sim/h5_join.c). OUT is written as OUT.part and
 * renamed when complete; a failure leaves an earlier OUT as it was. */
int col_h5_join(const char *const *parts, int nparts, const char *out, col_h5_join_info *info, col_err *e);

/* XDMF of a run for ParaView, VisIt and meshio (sim/h5_xdmf.c): XMF, a temporal collection of point sets,
 * one a frame (positions as geometry and as an attribute, radius, type, id, clone and the stored fields),
 * and XMF.hdf5 (not .h5: globs of runs must not take it), HDF5 virtual datasets that are views of each frame's rows of RUN: nothing is copied. The pair
 * stays valid beside RUN (the views name it relative to their folder when it is the same). Both are
 * written as .part and renamed when complete. */
int col_h5_write_xdmf(const char *run, const char *xmf, col_err *e);

/* One stored frame with the run's parameters (what renderers and analyses need). */
typedef struct col_frame {
    size_t index, nframes;  /* this frame, and how many complete frames the file has */
    double t;
    size_t n;
    double *pos;            /* n x 2 */
    double *radius;
    uint8_t *type;
    int64_t *id, *clone;    /* NULL if absent */
    double *velocity;       /* n x 2, NULL unless the run stored it */
    double *overlap;        /* NULL unless stored */
    int32_t *generation;    /* NULL unless stored */
    double *growth;         /* da_i/dt, NULL unless stored */
    double theta1, theta2, width;
    double beta;            /* NaN without a medium */
    int channel;
    char *scene;            /* the scene text */
} col_frame;

/* Frame k of a run (k < 0 counts from the end: -1 is the last). Opens and closes the file: to read many
 * frames, use a col_h5_reader. */
int col_h5_read_frame(const char *path, long k, col_frame *fr, col_err *e);
void col_frame_free(col_frame *fr);

/* A run opened for reading frames: the file stays open, and its frame index (/frames/time, /frames/offset)
 * and parameters are read once, at open. A run still being written (or killed) has the complete frames it
 * had at open. */
typedef struct col_h5_reader col_h5_reader;
/* Open path; *r is NULL after a failure (a file that is not a colony run, or HDF5's reason). */
int col_h5_reader_open(col_h5_reader **r, const char *path, col_err *e);
/* Complete frames of the run (0 for r NULL). */
size_t col_h5_reader_nframes(const col_h5_reader *r);
/* Frame k (k < 0 counts from the end: -1 is the last) into fr, which the caller frees (col_frame_free). */
int col_h5_reader_frame(col_h5_reader *r, long k, col_frame *fr, col_err *e);
/* Close the file and free r (NULL is harmless). */
void col_h5_reader_close(col_h5_reader *r);
/* A whole 1-D or 2-D dataset as doubles (n rows of width values), malloc'ed. */
int col_h5_read_dataset(const char *path, const char *name, double **data, size_t *n, size_t *width, col_err *e);
/* The k datasets names of a run read whole as doubles into out[q] (malloc'ed), checked against each other
 * (the same number of rows, *rows) and against widths[q] values a row; a dataset whose bit is set in optional
 * may be absent (out[q] = NULL). The companions of one table: /series, /divisions, the per-bin /profiles. */
int col_h5_read_table(const char *path, const char *const *names, const size_t *widths, int k, unsigned optional,
                      double **out, size_t *rows, col_err *e);
/* n offsets (as doubles) into a table of rows rows: integers from 0, never decreasing, at most rows;
 * what names them in the message. */
int col_offsets_check(const double *off, size_t n, size_t rows, const char *what, col_err *e);
/* The times of all frames, malloc'ed. */
int col_h5_frames(const char *path, double **times, size_t *n, col_err *e);

/* ---------- run driver (sim/run.c) ---------- */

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
     * by measured speed, so that a busy machine never makes the run slower than on one thread (sim/threads.c) */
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
