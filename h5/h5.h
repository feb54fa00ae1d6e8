/* colony: the file format (h5/): a run's HDF5 file written and read back, joined, described in XDMF; schema in docs/file-format.md. */
#ifndef COL_H5_H
#define COL_H5_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include "scene/scene.h"
#include "sim/frame.h"

/* ---------- HDF5 output (h5/writer.c, h5/checkpoint.c); schema in docs/file-format.md ---------- */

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
/* Fault injection for the tests of killed runs (tests/test_h5_kill.sh through colony's COLONY_FAULT_KILL_FLUSH):
 * every file this process writes calls window(n, ctx) inside the window of its n-th superblock write (counted
 * per file), between the superblock and the metadata it covers; with hdf5_order the metadata is written first,
 * HDF5's own order, to show that order's window. The library itself never kills: the program's window does. */
typedef struct col_h5_fault {
    void (*window)(long n, void *ctx);
    void *ctx;
    int hdf5_order;
} col_h5_fault;
void col_h5_set_fault(const col_h5_fault *f);
/* Read the file at path from buf (size bytes, an HDF5 file image, which must outlive its use) instead of from
 * disk, through HDF5's core driver, until called again (NULL: none): for the fuzz harness of the readers, which
 * mutates run files in memory (tests/fuzz/fuzz_h5.c). While the caller holds a core-driver file of that name
 * open, HDF5 opens that file instead (the same name: one shared file), whatever buf holds. */
void col_h5_set_image(const char *path, const void *buf, size_t size);
/* The run this output continues (a restart): its wall time (s) and number of parts so far, which /run's wall_s
 * and parts then add to (0, 0 for a new run). */
void col_h5_set_history(col_h5 *h, double wall_s, int64_t parts);
/* The wall time (s) and parts recorded in a run's /run (0 and 1 for files written before colony kept them). */
int col_h5_read_history(const char *path, double *wall_s, int64_t *parts, col_err *e);
/* 1 when col_h5_create replaced a killed run's OUT.part that held no complete frame (nothing to continue). */
int col_h5_replaced_part(const col_h5 *h);
/* Close without writing anything more and remove the file being written (OUT.part); an earlier OUT stays. */
void col_h5_abandon(col_h5 *h);
/* Number of frames written so far. */
size_t col_h5_nframes(const col_h5 *h);

/* ---------- reading runs back (h5/reader.c; the checkpoint: h5/checkpoint.c) ---------- */

/* The "scene_source" and "scene_overrides" attributes of a run, malloc'ed. */
int col_h5_read_scene(const char *path, char **source, char **overrides, col_err *e);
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
 * part supersedes the one before from its restart point on (h5/join.c). OUT is written as OUT.part and
 * renamed when complete; a failure leaves an earlier OUT as it was. */
int col_h5_join(const char *const *parts, int nparts, const char *out, col_h5_join_info *info, col_err *e);

/* XDMF of a run for ParaView, VisIt and meshio (h5/xdmf.c): XMF, a temporal collection of point sets,
 * one a frame (positions as geometry and as an attribute, radius, type, id, clone and the stored fields),
 * and XMF.hdf5 (not .h5: globs of runs must not take it), HDF5 virtual datasets that are views of each frame's rows of RUN: nothing is copied. The pair
 * stays valid beside RUN (the views name it relative to their folder when it is the same). Both are
 * written as .part and renamed when complete. */
int col_h5_write_xdmf(const char *run, const char *xmf, col_err *e);
/* 1 when path is an XDMF companion colony wrote (its mark, a root attribute "colony"). */
int col_h5_xdmf_companion_is_ours(const char *path);

/* Frame k of a run (k < 0 counts from the end: -1 is the last). Opens and closes the file: to read many
 * frames, use a col_h5_reader. */
int col_h5_read_frame(const char *path, long k, col_frame *fr, col_err *e);

/* A run opened for reading frames: the file stays open, and its frame index (/frames/time, /frames/offset)
 * and parameters are read once, at open. A run still being written (or killed) has the complete frames it
 * had at open. */
typedef struct col_h5_reader col_h5_reader;
/* Open path; *r is NULL after a failure (a file that is not a colony run, or HDF5's reason). */
int col_h5_reader_open(col_h5_reader **r, const char *path, col_err *e);
/* Complete frames of the run (0 for r NULL). */
size_t col_h5_reader_nframes(const col_h5_reader *r);
/* The frame index, checked at open: nframes times (finite, never decreasing); offsets k = 0..nframes (from 0,
 * never decreasing, within rows, the rows of every /cells dataset); the step of frame k (whole, never
 * decreasing; -1 when the file stores none). */
const double *col_h5_reader_times(const col_h5_reader *r);
long long col_h5_reader_offset(const col_h5_reader *r, size_t k);
long long col_h5_reader_step(const col_h5_reader *r, size_t k);
unsigned long long col_h5_reader_rows(const col_h5_reader *r);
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
/* An offsets dataset (rank 1) into a table of rows rows, read and checked (col_offsets_check): /profiles/offset. */
int col_h5_read_offsets(const char *path, const char *name, size_t rows, double **off, size_t *n, col_err *e);
/* For col_out_begin: 1 (e says why) when an OUT.part holds complete frames, a killed run's work to continue;
 * 0 when it holds none (killed in its first moments, or not a run: a failed join's or export's). */
int col_h5_part_keep(const char *part, col_err *e);
/* The times of all frames, malloc'ed. */
int col_h5_frames(const char *path, double **times, size_t *n, col_err *e);

#ifdef __cplusplus
}
#endif

#endif
