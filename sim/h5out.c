/* HDF5 output: one file per run, readable with h5py and h5dump, that stays readable if the run is killed.
 *
 * Layout (every dataset carries "units" and "description" attributes; the root carries the parameters,
 * the scene text and the version):
 *   /frames/{time,step,n}       one row per stored frame (T rows)
 *   /frames/offset              T+1 rows: frame k is rows offset[k] .. offset[k+1]-1 of every /cells dataset
 *   /cells/{position,radius,type,id,clone[,velocity,overlap,generation,growth]}   ragged per-cell rows
 *   /profiles/{offset,lo,hi,count[,overlap,velocity,radius,sigma_*,pressure][,centre]}  ragged per-bin rows
 *   /series/{time,step,N,n_total,R|L,area}                    time series
 *   /divisions/{time,id,parent,position,generation}           one row per daughter
 *   /checkpoint/{position,radius,type,id,clone,parent,generation,birth} + attributes t, step, next_id, dt
 *   /run/status                 "running" until col_h5_close() records why the run ended
 *
 * Crash safety (a run killed with SIGKILL leaves a file h5py and h5dump read, with every complete frame):
 * - the default library version bounds, no SWMR: a killed SWMR/latest-format writer leaves consistency
 *   flags that make plain opens fail;
 * - a frame is complete exactly when its /frames/offset entry exists: the frame's data is flushed first,
 *   then the offsets are appended and flushed (col_h5_frame);
 * - freed file space is never reused (file space strategy NONE, which moves the superblock to version 2,
 *   readable by HDF5 >= 1.10). Each flush rewrites the last, partial chunk of every growing dataset;
 *   compressed, it no longer fits its old place and moves. With the default strategy the old place, which
 *   the flushed metadata on disk still points to, is handed to the next chunk written, so a kill before
 *   the following flush left chunks that fail to inflate (seen in every killed run). HDF5 makes the same
 *   choice for SWMR writers. The price is the abandoned old tails, kept small by small chunks (below);
 * - after each flush the end of the file moves past a small gap, so that HDF5 cannot reclaim the last
 *   flushed block by shrinking the file either, and the file never shrinks (sync_file);
 * - the file is created as OUT.part and renamed to OUT once its skeleton is on disk, so OUT is never a
 *   file killed before its first flush (and an earlier OUT survives a run that dies that early).
 * Known limit (HDF5 1.10 without SWMR): a flush writes the metadata before the superblock, which records
 * the end of the allocated space, so a kill inside that window (well under a millisecond per frame) leaves
 * metadata pointing past the recorded end: readers then fail with "addr overflow" on the datasets
 * concerned, and `h5clear --increment FILE` (hdf5-tools) repairs the file, losing nothing (the complete
 * frames were intact in every killed file checked). Measured: 4 in 1000 kills of a tiny colony writing a
 * frame every few milliseconds, where flushes are much of the run time; rarer as stepping dominates.
 * Reproducibility: object modification times are switched off and nothing host- or time-dependent is
 * stored, so the same scene and seed give identical files. */
#include "colony_run.h"

#include <errno.h>
#include <hdf5.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define STATUS_LEN 4096          /* bytes of the fixed-length /run/status string: a whole error message */
#define SERIES_BUF 4096          /* series samples buffered in memory between writes */
/* Rows per chunk. Every frame rewrites the last, partial chunk of each dataset, and the space it had is not
 * reused (see above), so chunks are kept small: 1024 rows cost ~+20% of file size on scenes/default.ini
 * against +34% for 4096 and x4 for 65536. */
#define CHUNK_CELLS 1024
#define CHUNK_FRAMES 256
#define CHUNK_SERIES 1024
#define CHUNK_BINS 1024
#define CHUNK_DIV 1024
#define CHUNK_CKPT 4096
#define CHUNK_INDEX 4096 /* the uncompressed offset datasets: 32 KiB chunks rewritten in place */
#define DEFLATE_LEVEL 4

/* ---------- the datasets ---------- */

enum { K_F64, K_I64, K_I32, K_U8, K_U16 };

enum {
    D_FR_TIME, D_FR_STEP, D_FR_N, D_FR_OFFSET,
    D_C_POS, D_C_RAD, D_C_TYPE, D_C_ID, D_C_CLONE, D_C_VEL, D_C_OVL, D_C_GEN, D_C_GROWTH,
    D_P_OFFSET, D_P_LO, D_P_HI, D_P_COUNT, D_P_OVL, D_P_VEL, D_P_RAD, D_P_SXX, D_P_SXY, D_P_SYY,
    D_P_PRES, D_P_CENTRE,
    D_S_TIME, D_S_STEP, D_S_N, D_S_NTOT, D_S_R, D_S_L, D_S_AREA,
    D_V_TIME, D_V_ID, D_V_PARENT, D_V_POS, D_V_GEN,
    D_K_POS, D_K_RAD, D_K_TYPE, D_K_ID, D_K_CLONE, D_K_PARENT, D_K_GEN, D_K_BIRTH, D_K_NLPOS, D_K_NLRAD,
    D_K_PVEL, D_K_FLIPS,
    D_COUNT
};

typedef struct dspec {
    const char *path;
    int kind, cols;
    hsize_t chunk;
    const char *units, *desc;
    int plain; /* no filters, fill value -1: the commit records of a frame (col_h5_frame) */
} dspec;

static const dspec SPECS[D_COUNT] = {
    [D_FR_TIME] = {"/frames/time", K_F64, 1, CHUNK_FRAMES, "t* = a/nu", "time of frame k"},
    [D_FR_STEP] = {"/frames/step", K_I64, 1, CHUNK_FRAMES, "1", "integration steps taken before frame k"},
    [D_FR_N] = {"/frames/n", K_I64, 1, CHUNK_FRAMES, "cells",
                "cells (active and passive) in frame k = offset[k+1] - offset[k]"},
    [D_FR_OFFSET] = {"/frames/offset", K_I64, 1, CHUNK_INDEX, "rows",
                     "T+1 entries: frame k is rows offset[k] .. offset[k+1]-1 of every /cells dataset; "
                     "offset[0] = 0; a frame is complete once offset[k+1] exists (written and flushed "
                     "after the rest of the frame). Stored without compression, so that appending rewrites "
                     "the last chunk in place; -1 marks an entry whose write a kill interrupted",
                     1},

    [D_C_POS] = {"/cells/position", K_F64, 2, CHUNK_CELLS, "a",
                 "cell centre (x, y), all frames concatenated (rows per /frames/offset); channel: x in "
                 "[0, width) periodic, wall at y = 0"},
    [D_C_RAD] = {"/cells/radius", K_F64, 1, CHUNK_CELLS, "a", "cell radius a_i"},
    [D_C_TYPE] = {"/cells/type", K_U8, 1, CHUNK_CELLS, "1", "0 = active (grows, divides), 1 = passive (medium)"},
    [D_C_ID] = {"/cells/id", K_I64, 1, CHUNK_CELLS, "1", "unique cell id, never reused"},
    [D_C_CLONE] = {"/cells/clone", K_I64, 1, CHUNK_CELLS, "1",
                   "lineage label, inherited on division (id of the founding cell)"},
    [D_C_VEL] = {"/cells/velocity", K_F64, 2, CHUNK_CELLS, "a/t*",
                 "velocity dr_i/dt (vx, vy) of the stored state; scale by u0 = 1/sqrt(theta1)"},
    [D_C_OVL] = {"/cells/overlap", K_F64, 1, CHUNK_CELLS, "a",
                 "total overlap d_i = sum_j d_ij H(d_ij) (+ wall overlap); scale by d_c = 1/theta2"},
    [D_C_GEN] = {"/cells/generation", K_I32, 1, CHUNK_CELLS, "1", "generation: 0 for initial cells, mother's + 1"},
    [D_C_GROWTH] = {"/cells/growth", K_F64, 1, CHUNK_CELLS, "a/t*",
                    "growth rate da_i/dt = 1 - theta2 d_i (active cells; 0 for passive)"},

    [D_P_OFFSET] = {"/profiles/offset", K_I64, 1, CHUNK_INDEX, "rows",
                    "T+1 entries: the bins of frame k are rows offset[k] .. offset[k+1]-1 of every per-bin "
                    "/profiles dataset; offset[0] = 0. Stored like /frames/offset (no compression, -1 for "
                    "an interrupted entry)",
                    1},
    [D_P_LO] = {"/profiles/lo", K_F64, 1, CHUNK_BINS, "a",
                "inner bin edge: distance from /profiles/centre (annuli, free) or y (slabs, channel)"},
    [D_P_HI] = {"/profiles/hi", K_F64, 1, CHUNK_BINS, "a",
                "outer bin edge: distance from /profiles/centre (annuli, free) or y (slabs, channel)"},
    [D_P_COUNT] = {"/profiles/count", K_F64, 1, CHUNK_BINS, "cells", "active cells whose centre lies in the bin"},
    [D_P_OVL] = {"/profiles/overlap", K_F64, 1, CHUNK_BINS, "a",
                 "mean total overlap d_i of the bin's active cells; scale by d_c = 1/theta2"},
    [D_P_VEL] = {"/profiles/velocity", K_F64, 1, CHUNK_BINS, "a/t*",
                 "mean velocity of the bin's active cells: radial component (free) or y component (channel); "
                 "scale by u0 = 1/sqrt(theta1)"},
    [D_P_RAD] = {"/profiles/radius", K_F64, 1, CHUNK_BINS, "a", "mean radius a_i of the bin's active cells"},
    [D_P_SXX] = {"/profiles/sigma_xx", K_F64, 1, CHUNK_BINS, "K (= 1)",
                 "virial stress sigma^xx = -(K/(2 A_bin)) sum_{i in bin} sum_j (a_i + a_j - d_ij) d_ij "
                 "rhat^x rhat^x H(d_ij)"},
    [D_P_SXY] = {"/profiles/sigma_xy", K_F64, 1, CHUNK_BINS, "K (= 1)",
                 "virial stress sigma^xy = -(K/(2 A_bin)) sum_{i in bin} sum_j (a_i + a_j - d_ij) d_ij "
                 "rhat^x rhat^y H(d_ij)"},
    [D_P_SYY] = {"/profiles/sigma_yy", K_F64, 1, CHUNK_BINS, "K (= 1)",
                 "virial stress sigma^yy = -(K/(2 A_bin)) sum_{i in bin} sum_j (a_i + a_j - d_ij) d_ij "
                 "rhat^y rhat^y H(d_ij)"},
    [D_P_PRES] = {"/profiles/pressure", K_F64, 1, CHUNK_BINS, "K (= 1)", "pressure p = -(sigma^xx + sigma^yy)/2"},
    [D_P_CENTRE] = {"/profiles/centre", K_F64, 2, CHUNK_FRAMES, "a",
                    "centre (cx, cy) of the annuli of frame k: the centroid of the active cells"},

    [D_S_TIME] = {"/series/time", K_F64, 1, CHUNK_SERIES, "t* = a/nu", "time of the sample"},
    [D_S_STEP] = {"/series/step", K_I64, 1, CHUNK_SERIES, "1", "integration steps taken"},
    [D_S_N] = {"/series/N", K_I64, 1, CHUNK_SERIES, "cells", "number of active cells"},
    [D_S_NTOT] = {"/series/n_total", K_I64, 1, CHUNK_SERIES, "cells", "number of cells, active and passive"},
    [D_S_R] = {"/series/R", K_F64, 1, CHUNK_SERIES, "a",
               "colony size R = (max(1, max x - min x) + max(1, max y - min y))/4 over active centres; "
               "scale by chi"},
    [D_S_L] = {"/series/L", K_F64, 1, CHUNK_SERIES, "a",
               "colony length L = max(1, max y_i) over active cells; scale by chi"},
    [D_S_AREA] = {"/series/area", K_F64, 1, CHUNK_SERIES, "a^2", "A = sum over active cells of pi a_i^2"},

    [D_V_TIME] = {"/divisions/time", K_F64, 1, CHUNK_DIV, "t* = a/nu",
                  "time of the division; one row per daughter, two per division"},
    [D_V_ID] = {"/divisions/id", K_I64, 1, CHUNK_DIV, "1", "the daughter's id"},
    [D_V_PARENT] = {"/divisions/parent", K_I64, 1, CHUNK_DIV, "1", "the mother's id"},
    [D_V_POS] = {"/divisions/position", K_F64, 2, CHUNK_DIV, "a", "the daughter's birth position (x, y)"},
    [D_V_GEN] = {"/divisions/generation", K_I32, 1, CHUNK_DIV, "1", "the daughter's generation (mother's + 1)"},

    [D_K_POS] = {"/checkpoint/position", K_F64, 2, CHUNK_CKPT, "a", "checkpoint: cell centre (x, y)"},
    [D_K_RAD] = {"/checkpoint/radius", K_F64, 1, CHUNK_CKPT, "a", "checkpoint: cell radius"},
    [D_K_TYPE] = {"/checkpoint/type", K_U8, 1, CHUNK_CKPT, "1", "checkpoint: 0 = active, 1 = passive"},
    [D_K_ID] = {"/checkpoint/id", K_I64, 1, CHUNK_CKPT, "1", "checkpoint: unique cell id"},
    [D_K_CLONE] = {"/checkpoint/clone", K_I64, 1, CHUNK_CKPT, "1", "checkpoint: lineage label"},
    [D_K_PARENT] = {"/checkpoint/parent", K_I64, 1, CHUNK_CKPT, "1", "checkpoint: mother's id, -1 for initial cells"},
    [D_K_GEN] = {"/checkpoint/generation", K_I32, 1, CHUNK_CKPT, "1", "checkpoint: generation"},
    [D_K_BIRTH] = {"/checkpoint/birth", K_F64, 1, CHUNK_CKPT, "t* = a/nu", "checkpoint: time of birth"},
    [D_K_NLPOS] = {"/checkpoint/nlist_position", K_F64, 2, CHUNK_CKPT, "a",
                   "checkpoint: cell centres at the last neighbour-list build (restart rebuilds the same list)"},
    [D_K_NLRAD] = {"/checkpoint/nlist_radius", K_F64, 1, CHUNK_CKPT, "a",
                   "checkpoint: cell radii at the last neighbour-list build"},
    [D_K_PVEL] = {"/checkpoint/health_velocity", K_F64, 2, CHUNK_CKPT, "a/t*",
                  "checkpoint: velocity at the previous step start (rattling test)"},
    [D_K_FLIPS] = {"/checkpoint/health_reversals", K_U16, 1, CHUNK_CKPT, "1",
                   "checkpoint: consecutive growing velocity reversals (rattling test; under rkc a rattle raises "
                   "the stage margin, so an exact restart needs them)"},

};

struct col_h5 {
    hid_t file;
    char path[1024];
    char part[1040];        /* path + ".part" until the skeleton is on disk, then "" */
    int channel;
    unsigned fields, profiles;
    double prof_width;
    hid_t ds[D_COUNT];      /* H5I_INVALID_HID for datasets the scene does not ask for */
    hid_t ckpt;             /* /checkpoint group (its attributes are overwritten) */
    hid_t status;           /* /run/status */

    hsize_t nframes;        /* complete frames */
    hsize_t ncellrows;      /* rows of /cells of the complete frames */
    hsize_t nbinrows;       /* rows of the per-bin /profiles datasets */
    hsize_t nseries;        /* rows written to /series */
    hsize_t ndiv;           /* rows written to /divisions */

    /* buffered series samples */
    size_t sb_n, sb_cap;
    double *sb_time, *sb_size, *sb_area;
    int64_t *sb_step, *sb_N, *sb_ntot;

    double *xy;             /* n x 2 gather buffer */
    size_t xy_cap;
    col_profile prof;

    const col_sim *sim;     /* last state seen: close writes its division log and checkpoint */
    struct {                /* the state the checkpoint holds (close skips an identical rewrite) */
        const col_sim *sim;
        double t;
        int64_t step, next_id;
        size_t n;
    } ck;
};

/* ---------- errors ---------- */

typedef struct walk_ctx {
    char msg[1024];
} walk_ctx;

static herr_t walk_cb(unsigned n, const H5E_error2_t *err, void *ctx)
{
    walk_ctx *w = ctx;
    if (n == 0) { /* innermost: where the library detected the problem */
        char minor[256] = "";
        if (H5Eget_msg(err->min_num, NULL, minor, sizeof minor) < 0) minor[0] = 0;
        snprintf(w->msg, sizeof w->msg, "%s (%s: %s)", minor, err->func_name ? err->func_name : "?",
                 err->desc ? err->desc : "");
    }
    return 0;
}

/* The library's innermost reason for the failure just reported (any later API call clears the stack, so
 * this must run right after the failing call), then clear the stack. */
static void h5why(char *buf, size_t n)
{
    walk_ctx w = {{0}};
    hid_t st = H5Eget_current_stack();
    if (st >= 0) {
        H5Ewalk2(st, H5E_WALK_UPWARD, walk_cb, &w);
        H5Eclose_stack(st);
    }
    H5Eclear2(H5E_DEFAULT);
    snprintf(buf, n, "%s", w.msg);
}

/* A failed HDF5 call on object obj: name the call, the object and the reason. */
static int h5report(col_err *e, const char *func, int line, const char *call, const char *obj, const char *why)
{
    return col_err_set(e, func, line, "HDF5: %s failed on %s%s%s", call, obj, why[0] ? ": " : "", why);
}

static int h5fail(col_err *e, const char *func, int line, const char *call, const char *obj)
{
    char why[1024];
    h5why(why, sizeof why);
    return h5report(e, func, line, call, obj, why);
}

/* Immediate check: report a failing call at once (nothing to clean up). */
#define H5CHK(expr, call, obj)                                                                     \
    do {                                                                                           \
        if ((expr) < 0) return h5fail(e, __func__, __LINE__, (call), (obj));                       \
    } while (0)

/* A chain of calls with cleanup: each RUN only runs while nothing has failed, and the first failure keeps
 * its call name and reason for H5OP_FAIL after the cleanup. */
typedef struct h5op {
    const char *call;
    char why[1024];
} h5op;
#define RUN(op, name, expr)                                                                        \
    do {                                                                                           \
        if (!(op)->call && (expr) < 0) {                                                           \
            (op)->call = (name);                                                                   \
            h5why((op)->why, sizeof (op)->why);                                                    \
        }                                                                                          \
    } while (0)
#define H5OP_FAIL(op, obj) h5report(e, __func__, __LINE__, (op)->call, (obj), (op)->why)

/* ---------- small helpers ---------- */

static hid_t ftype_of(int kind)
{
    switch (kind) {
    case K_F64: return H5T_IEEE_F64LE;
    case K_I64: return H5T_STD_I64LE;
    case K_I32: return H5T_STD_I32LE;
    case K_U16: return H5T_STD_U16LE;
    default: return H5T_STD_U8LE;
    }
}

static hid_t mtype_of(int kind)
{
    switch (kind) {
    case K_F64: return H5T_NATIVE_DOUBLE;
    case K_I64: return H5T_NATIVE_INT64;
    case K_I32: return H5T_NATIVE_INT32;
    case K_U16: return H5T_NATIVE_UINT16;
    default: return H5T_NATIVE_UINT8;
    }
}

static void close_id(hid_t *id)
{
    if (*id >= 0) H5Oclose(*id);
    *id = H5I_INVALID_HID;
}

/* Write (creating if needed) an attribute of type ftype from memory of type mtype; scalar when n == 0. */
static int put_attr(hid_t loc, const char *obj, const char *name, hid_t ftype, hid_t mtype, hsize_t n,
                    const void *buf, col_err *e)
{
    char what[512];
    snprintf(what, sizeof what, "attribute %s of %s", name, obj);
    h5op op = {0};
    htri_t ex = 0;
    hid_t a = H5I_INVALID_HID, sp = H5I_INVALID_HID;
    RUN(&op, "H5Aexists", ex = H5Aexists(loc, name));
    if (ex > 0) {
        RUN(&op, "H5Aopen", a = H5Aopen(loc, name, H5P_DEFAULT));
    } else {
        RUN(&op, "H5Screate", sp = n ? H5Screate_simple(1, &n, NULL) : H5Screate(H5S_SCALAR));
        RUN(&op, "H5Acreate2", a = H5Acreate2(loc, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT));
    }
    RUN(&op, "H5Awrite", H5Awrite(a, mtype, buf));
    if (sp >= 0) H5Sclose(sp);
    if (a >= 0) RUN(&op, "H5Aclose", H5Aclose(a));
    if (op.call) return H5OP_FAIL(&op, what);
    return 0;
}

static int attr_f64(hid_t loc, const char *obj, const char *name, double v, col_err *e)
{
    return put_attr(loc, obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, &v, e);
}

static int attr_i64(hid_t loc, const char *obj, const char *name, int64_t v, col_err *e)
{
    return put_attr(loc, obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, 0, &v, e);
}

static int attr_u64(hid_t loc, const char *obj, const char *name, uint64_t v, col_err *e)
{
    return put_attr(loc, obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, 0, &v, e);
}

/* Variable-length UTF-8 string attribute (h5py reads it as str). */
static int attr_str(hid_t loc, const char *obj, const char *name, const char *v, col_err *e)
{
    char what[512];
    snprintf(what, sizeof what, "attribute %s of %s", name, obj);
    h5op op = {0};
    hid_t t = H5I_INVALID_HID;
    RUN(&op, "H5Tcopy", t = H5Tcopy(H5T_C_S1));
    RUN(&op, "H5Tset_size", H5Tset_size(t, H5T_VARIABLE));
    RUN(&op, "H5Tset_cset", H5Tset_cset(t, H5T_CSET_UTF8));
    if (op.call) {
        if (t >= 0) H5Tclose(t);
        return H5OP_FAIL(&op, what);
    }
    const char *p = v ? v : "";
    int rc = put_attr(loc, obj, name, t, t, 0, &p, e);
    H5Tclose(t);
    return rc;
}

/* Growable scratch: make *buf hold at least n elements of size sz. */
static int grow(void **buf, size_t *cap, size_t n, size_t sz, const char *what, col_err *e)
{
    if (n <= *cap) return 0;
    size_t nc = *cap ? *cap : 1024;
    while (nc < n) nc *= 2;
    void *p = realloc(*buf, nc * sz);
    if (!p) return COL_FAIL(e, "out of memory growing the %s buffer to %zu", what, nc);
    *buf = p;
    *cap = nc;
    return 0;
}

/* Interleave x and y into the n x 2 gather buffer. */
static int gather_xy(col_h5 *h, const double *x, const double *y, size_t n, col_err *e)
{
    COL_TRY(e, grow((void **)&h->xy, &h->xy_cap, 2 * n, sizeof(double), "position", e));
    for (size_t i = 0; i < n; i++) {
        h->xy[2 * i] = x[i];
        h->xy[2 * i + 1] = y[i];
    }
    return 0;
}

/* ---------- dataset creation and appends ---------- */

static int make_group(hid_t file, const char *path, hid_t gcpl, hid_t *out, col_err *e)
{
    hid_t g = H5Gcreate2(file, path, H5P_DEFAULT, gcpl, H5P_DEFAULT);
    H5CHK(g, "H5Gcreate2", path);
    if (out) *out = g;
    else H5CHK(H5Gclose(g), "H5Gclose", path);
    return 0;
}

/* Create the extendible, chunked, shuffled and deflated dataset k (0 rows) with its units/description. */
static int make_ds(col_h5 *h, int k, col_err *e)
{
    const dspec *sp = &SPECS[k];
    const int rank = sp->cols > 1 ? 2 : 1;
    hsize_t dims[2] = {0, (hsize_t)sp->cols}, maxd[2] = {H5S_UNLIMITED, (hsize_t)sp->cols};
    hsize_t chunk[2] = {sp->chunk, (hsize_t)sp->cols};
    static const unsigned char zero[16] = {0};
    static const int64_t minus_one = -1;

    h5op op = {0};
    hid_t space = H5I_INVALID_HID, dcpl = H5I_INVALID_HID, d = H5I_INVALID_HID;
    RUN(&op, "H5Screate_simple", space = H5Screate_simple(rank, dims, maxd));
    RUN(&op, "H5Pcreate", dcpl = H5Pcreate(H5P_DATASET_CREATE));
    RUN(&op, "H5Pset_chunk", H5Pset_chunk(dcpl, rank, chunk));
    if (!sp->plain) {
        RUN(&op, "H5Pset_shuffle", H5Pset_shuffle(dcpl));
        RUN(&op, "H5Pset_deflate", H5Pset_deflate(dcpl, DEFLATE_LEVEL));
    }
    /* explicit fill: the unwritten part of a partial chunk is deterministic */
    RUN(&op, "H5Pset_fill_value",
        H5Pset_fill_value(dcpl, mtype_of(sp->kind), sp->plain ? (const void *)&minus_one : (const void *)zero));
    RUN(&op, "H5Pset_obj_track_times", H5Pset_obj_track_times(dcpl, 0));
    RUN(&op, "H5Dcreate2",
        d = H5Dcreate2(h->file, sp->path, ftype_of(sp->kind), space, H5P_DEFAULT, dcpl, H5P_DEFAULT));
    if (dcpl >= 0) H5Pclose(dcpl);
    if (space >= 0) H5Sclose(space);
    if (op.call) return H5OP_FAIL(&op, sp->path);
    h->ds[k] = d;
    COL_TRY(e, attr_str(d, sp->path, "units", sp->units, e));
    COL_TRY(e, attr_str(d, sp->path, "description", sp->desc, e));
    return 0;
}

/* Set dataset k's extent to cur + n rows and write rows cur .. cur+n-1 from buf (one hyperslab write). */
static int put_rows(col_h5 *h, int k, hsize_t cur, hsize_t n, const void *buf, col_err *e)
{
    const dspec *sp = &SPECS[k];
    hid_t d = h->ds[k];
    if (d < 0) return COL_FAIL(e, "dataset %s is not open", sp->path);
    const int rank = sp->cols > 1 ? 2 : 1;
    hsize_t dims[2] = {cur + n, (hsize_t)sp->cols};
    H5CHK(H5Dset_extent(d, dims), "H5Dset_extent", sp->path);
    if (n == 0) return 0;
    hsize_t start[2] = {cur, 0}, count[2] = {n, (hsize_t)sp->cols};
    h5op op = {0};
    hid_t fs = H5I_INVALID_HID, ms = H5I_INVALID_HID;
    RUN(&op, "H5Dget_space", fs = H5Dget_space(d));
    RUN(&op, "H5Sselect_hyperslab", H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL));
    RUN(&op, "H5Screate_simple", ms = H5Screate_simple(rank, count, NULL));
    RUN(&op, "H5Dwrite", H5Dwrite(d, mtype_of(sp->kind), ms, fs, H5P_DEFAULT, buf));
    if (ms >= 0) H5Sclose(ms);
    if (fs >= 0) H5Sclose(fs);
    if (op.call) return H5OP_FAIL(&op, sp->path);
    return 0;
}

/* Comma-separated names of the set bits, "none" when empty. */
static void flag_list(char *out, size_t sz, unsigned flags, const char *const *names, const unsigned *bits,
                      int nb)
{
    out[0] = 0;
    for (int i = 0; i < nb; i++) {
        if (!(flags & bits[i])) continue;
        size_t l = strlen(out);
        snprintf(out + l, sz - l, "%s%s", l ? "," : "", names[i]);
    }
    if (!out[0]) snprintf(out, sz, "none");
}

/* Write the fixed-length status string, truncated to fit without splitting a UTF-8 sequence. */
static int write_status(col_h5 *h, const char *status, col_err *e)
{
    char buf[STATUS_LEN];
    memset(buf, 0, sizeof buf);
    const char *st = status ? status : "";
    size_t l = strlen(st);
    if (l > STATUS_LEN - 1) {
        l = STATUS_LEN - 1;
        while (l > 0 && ((unsigned char)st[l] & 0xC0) == 0x80) l--; /* st[l] would start the cut-off part */
    }
    memcpy(buf, st, l);
    h5op op = {0};
    hid_t t = H5I_INVALID_HID;
    RUN(&op, "H5Tcopy", t = H5Tcopy(H5T_C_S1));
    RUN(&op, "H5Tset_size", H5Tset_size(t, STATUS_LEN));
    RUN(&op, "H5Tset_strpad", H5Tset_strpad(t, H5T_STR_NULLTERM));
    RUN(&op, "H5Dwrite", H5Dwrite(h->status, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf));
    if (t >= 0) H5Tclose(t);
    if (op.call) return H5OP_FAIL(&op, "/run/status");
    return 0;
}

static int make_status(col_h5 *h, col_err *e)
{
    h5op op = {0};
    hid_t t = H5I_INVALID_HID, sp = H5I_INVALID_HID, dcpl = H5I_INVALID_HID;
    RUN(&op, "H5Tcopy", t = H5Tcopy(H5T_C_S1));
    RUN(&op, "H5Tset_size", H5Tset_size(t, STATUS_LEN));
    RUN(&op, "H5Tset_strpad", H5Tset_strpad(t, H5T_STR_NULLTERM));
    RUN(&op, "H5Screate", sp = H5Screate(H5S_SCALAR));
    RUN(&op, "H5Pcreate", dcpl = H5Pcreate(H5P_DATASET_CREATE));
    RUN(&op, "H5Pset_alloc_time", H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_EARLY));
    RUN(&op, "H5Pset_obj_track_times", H5Pset_obj_track_times(dcpl, 0));
    RUN(&op, "H5Dcreate2", h->status = H5Dcreate2(h->file, "/run/status", t, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT));
    if (dcpl >= 0) H5Pclose(dcpl);
    if (sp >= 0) H5Sclose(sp);
    if (t >= 0) H5Tclose(t);
    if (op.call) return H5OP_FAIL(&op, "/run/status");
    COL_TRY(e, attr_str(h->status, "/run/status", "units", "text", e));
    COL_TRY(e, attr_str(h->status, "/run/status", "description",
                        "why the run ended: \"running\" while it runs (a killed run keeps it), then the stop "
                        "condition (t_end, stop_R_chi, ...) or \"error: \" and the message",
                        e));
    COL_TRY(e, write_status(h, "running", e));
    return 0;
}

/* ---------- writers ---------- */

/* Make everything written so far durable, then move the end of the file past a small gap: the block that
 * ends the file now is referenced by the flushed metadata, and were it freed before the next flush (its
 * chunk rewritten), HDF5 would shrink the file over it and put the new data in its place. The file only
 * ever grows (a shrinking file meets the superblock that still records the larger size, "truncated
 * file", if killed in between). */
static int sync_file(col_h5 *h, col_err *e)
{
    H5CHK(H5Fflush(h->file, H5F_SCOPE_GLOBAL), "H5Fflush", h->path);
    H5CHK(H5Fincrement_filesize(h->file, 8), "H5Fincrement_filesize", h->path);
    return 0;
}

static int flush_series(col_h5 *h, col_err *e)
{
    if (h->sb_n == 0) return 0;
    const hsize_t cur = h->nseries, n = h->sb_n;
    COL_TRY(e, put_rows(h, D_S_TIME, cur, n, h->sb_time, e));
    COL_TRY(e, put_rows(h, D_S_STEP, cur, n, h->sb_step, e));
    COL_TRY(e, put_rows(h, D_S_N, cur, n, h->sb_N, e));
    COL_TRY(e, put_rows(h, D_S_NTOT, cur, n, h->sb_ntot, e));
    COL_TRY(e, put_rows(h, h->channel ? D_S_L : D_S_R, cur, n, h->sb_size, e));
    COL_TRY(e, put_rows(h, D_S_AREA, cur, n, h->sb_area, e));
    h->nseries += n;
    h->sb_n = 0;
    return 0;
}

/* Append the division log's rows (does not clear it). */
static int write_divlog(col_h5 *h, const col_sim *s, col_err *e)
{
    const size_t n = s->divlog.n;
    if (n == 0) return 0;
    const hsize_t cur = h->ndiv;
    COL_TRY(e, gather_xy(h, s->divlog.x, s->divlog.y, n, e));
    COL_TRY(e, put_rows(h, D_V_TIME, cur, n, s->divlog.time, e));
    COL_TRY(e, put_rows(h, D_V_ID, cur, n, s->divlog.id, e));
    COL_TRY(e, put_rows(h, D_V_PARENT, cur, n, s->divlog.parent, e));
    COL_TRY(e, put_rows(h, D_V_POS, cur, n, h->xy, e));
    COL_TRY(e, put_rows(h, D_V_GEN, cur, n, s->divlog.gen, e));
    h->ndiv += n;
    return 0;
}

static int write_checkpoint(col_h5 *h, const col_sim *s, col_err *e)
{
    const size_t n = s->n;
    COL_TRY(e, gather_xy(h, s->x, s->y, n, e));
    COL_TRY(e, put_rows(h, D_K_POS, 0, n, h->xy, e));
    COL_TRY(e, put_rows(h, D_K_RAD, 0, n, s->a, e));
    COL_TRY(e, put_rows(h, D_K_TYPE, 0, n, s->type, e));
    COL_TRY(e, put_rows(h, D_K_ID, 0, n, s->id, e));
    COL_TRY(e, put_rows(h, D_K_CLONE, 0, n, s->clone, e));
    COL_TRY(e, put_rows(h, D_K_PARENT, 0, n, s->parent, e));
    COL_TRY(e, put_rows(h, D_K_GEN, 0, n, s->gen, e));
    COL_TRY(e, put_rows(h, D_K_BIRTH, 0, n, s->birth, e));
    /* the neighbour list's reference state: list builds (and so cell order and summation order) of a
     * restarted run then happen exactly where the uninterrupted run's do */
    const int nl_ok = s->nl.valid && s->nl.n == n;
    COL_TRY(e, gather_xy(h, nl_ok ? s->nl.x0 : s->x, nl_ok ? s->nl.y0 : s->y, n, e));
    COL_TRY(e, put_rows(h, D_K_NLPOS, 0, n, h->xy, e));
    COL_TRY(e, put_rows(h, D_K_NLRAD, 0, n, nl_ok ? s->nl.a0 : s->a, e));
    COL_TRY(e, gather_xy(h, s->pvx, s->pvy, n, e));
    COL_TRY(e, put_rows(h, D_K_PVEL, 0, n, h->xy, e));
    COL_TRY(e, put_rows(h, D_K_FLIPS, 0, n, s->flips, e));
    const char *g = "/checkpoint";
    const col_state_field *f;
    COL_TRY(e, attr_i64(h->ckpt, g, "nlist_valid", nl_ok, e));
    COL_TRY(e, attr_i64(h->ckpt, g, "nlist_since_sort", s->nl.since_sort, e));
    COL_TRY(e, attr_i64(h->ckpt, g, "nlist_builds", s->nl.builds, e));
    COL_TRY(e, attr_i64(h->ckpt, g, "nlist_streak", s->nl.streak, e));
    COL_TRY(e, attr_f64(h->ckpt, g, "nlist_skin", s->nl.skin, e));
    COL_TRY(e, attr_f64(h->ckpt, g, "t", s->t, e));
    COL_TRY(e, attr_i64(h->ckpt, g, "step", s->step, e));
    COL_TRY(e, attr_i64(h->ckpt, g, "next_id", s->next_id, e));
    COL_TRY(e, attr_f64(h->ckpt, g, "dt", s->dt, e));
    COL_TRY(e, attr_f64(h->ckpt, g, "dt_bound", s->dt_bound, e));
    COL_TRY(e, attr_f64(h->ckpt, g, "dt_lambda", s->dtctl.lambda, e));
    COL_TRY(e, attr_i64(h->ckpt, g, "dt_last_step", s->dtctl.last_step, e));
    COL_TRY(e, attr_i64(h->ckpt, g, "dt_last_n", (int64_t)s->dtctl.last_n, e));
    double vf = 0;
    int64_t vi = 0;
    for (size_t k = 0; (f = col_integrator_field(s, k, &vf, &vi)); k++) /* the integrators' own scalars */
        COL_TRY(e, f->type == COL_STATE_F64 ? attr_f64(h->ckpt, g, f->name, vf, e) : attr_i64(h->ckpt, g, f->name, vi, e));
    COL_TRY(e, attr_i64(h->ckpt, g, "n", (int64_t)n, e));
    h->ck.sim = s, h->ck.t = s->t, h->ck.step = s->step, h->ck.next_id = s->next_id, h->ck.n = n;
    return 0;
}

static int checkpoint_current(const col_h5 *h, const col_sim *s)
{
    return h->ck.sim == s && h->ck.t == s->t && h->ck.step == s->step && h->ck.next_id == s->next_id &&
           h->ck.n == s->n;
}

/* Close every handle and free everything, without writing. */
static void destroy(col_h5 *h)
{
    for (int k = 0; k < D_COUNT; k++) close_id(&h->ds[k]);
    close_id(&h->ckpt);
    close_id(&h->status);
    if (h->file >= 0) H5Fclose(h->file);
    h->file = H5I_INVALID_HID;
    free(h->sb_time);
    free(h->sb_size);
    free(h->sb_area);
    free(h->sb_step);
    free(h->sb_N);
    free(h->sb_ntot);
    free(h->xy);
    col_profile_free(&h->prof);
    free(h);
}

static int create_all(col_h5 *h, const char *path, const col_scene *sc, col_err *e)
{
    /* file: default library version bounds, no SWMR (the NONE strategy alone moves the superblock to
     * version 2); no timestamps on the root group */
    h5op op = {0};
    hid_t fcpl = H5I_INVALID_HID, fapl = H5I_INVALID_HID;
    RUN(&op, "H5Pcreate", fcpl = H5Pcreate(H5P_FILE_CREATE));
    RUN(&op, "H5Pcreate", fapl = H5Pcreate(H5P_FILE_ACCESS));
    RUN(&op, "H5Pset_obj_track_times", H5Pset_obj_track_times(fcpl, 0));
    /* never reuse freed file space (see the top of this file) */
    RUN(&op, "H5Pset_file_space_strategy", H5Pset_file_space_strategy(fcpl, H5F_FSPACE_STRATEGY_NONE, 0, 1));
    /* chunk cache of each dataset: holds the trailing partial chunk(s) between frames */
    RUN(&op, "H5Pset_cache", H5Pset_cache(fapl, 0, 521, (size_t)1 << 20, 1.0));
    RUN(&op, "H5Fcreate", h->file = H5Fcreate(h->part, H5F_ACC_TRUNC, fcpl, fapl));
    if (fcpl >= 0) H5Pclose(fcpl);
    if (fapl >= 0) H5Pclose(fapl);
    if (op.call) return H5OP_FAIL(&op, h->part);

    /* root attributes */
    const hid_t r = h->file;
    const char *R = "/";
    COL_TRY(e, attr_f64(r, R, "theta1", sc->theta1, e));
    COL_TRY(e, attr_f64(r, R, "theta2", sc->theta2, e));
    if (sc->has_medium) COL_TRY(e, attr_f64(r, R, "beta", sc->beta, e));
    COL_TRY(e, attr_f64(r, R, "chi", 0.5 / sqrt(sc->theta1), e));
    COL_TRY(e, attr_f64(r, R, "u0", 1.0 / sqrt(sc->theta1), e));
    COL_TRY(e, attr_f64(r, R, "d_c", 1.0 / sc->theta2, e));
    COL_TRY(e, attr_str(r, R, "geometry", h->channel ? "channel" : "free", e));
    if (h->channel) COL_TRY(e, attr_f64(r, R, "width", sc->width, e));
    COL_TRY(e, attr_u64(r, R, "seed", sc->seed, e));
    COL_TRY(e, attr_f64(r, R, "dt", sc->dt_auto ? NAN : sc->dt, e));
    COL_TRY(e, attr_str(r, R, "dt_mode", sc->dt_auto ? "auto" : "fixed", e));
    COL_TRY(e, attr_str(r, R, "integrator", sc->integrator, e));
    COL_TRY(e, attr_str(r, R, "scene", sc->text, e));
    COL_TRY(e, attr_str(r, R, "scene_source", sc->source ? sc->source : sc->text, e));
    COL_TRY(e, attr_str(r, R, "scene_overrides", sc->overrides ? sc->overrides : "", e));
    COL_TRY(e, attr_str(r, R, "scene_path", sc->path, e));
    COL_TRY(e, attr_str(r, R, "version", COL_VERSION, e));
    char list[256];
    static const char *const fnames[] = {"velocity", "overlap", "generation", "growth"};
    static const unsigned fbits[] = {COL_FIELD_VELOCITY, COL_FIELD_OVERLAP, COL_FIELD_GENERATION,
                                     COL_FIELD_GROWTH};
    flag_list(list, sizeof list, sc->fields, fnames, fbits, 4);
    COL_TRY(e, attr_str(r, R, "fields", list, e));
    static const char *const pnames[] = {"overlap", "velocity", "stress", "radius"};
    static const unsigned pbits[] = {COL_PROF_OVERLAP, COL_PROF_VELOCITY, COL_PROF_STRESS, COL_PROF_RADIUS};
    flag_list(list, sizeof list, sc->profiles, pnames, pbits, 4);
    COL_TRY(e, attr_str(r, R, "profiles", list, e));

    /* groups */
    hid_t gcpl = H5I_INVALID_HID;
    RUN(&op, "H5Pcreate", gcpl = H5Pcreate(H5P_GROUP_CREATE));
    RUN(&op, "H5Pset_obj_track_times", H5Pset_obj_track_times(gcpl, 0));
    if (op.call) {
        if (gcpl >= 0) H5Pclose(gcpl);
        return H5OP_FAIL(&op, "group creation properties");
    }
    int grc = 0;
    static const char *const groups[] = {"/frames", "/cells", "/series", "/divisions", "/run"};
    for (size_t i = 0; i < sizeof groups / sizeof *groups && !grc; i++)
        grc = make_group(r, groups[i], gcpl, NULL, e);
    if (!grc && h->profiles) grc = make_group(r, "/profiles", gcpl, NULL, e);
    if (!grc) grc = make_group(r, "/checkpoint", gcpl, &h->ckpt, e);
    H5Pclose(gcpl);
    if (grc) return col_err_push(e, __func__, __LINE__);

    /* frames and cells */
    for (int k = D_FR_TIME; k <= D_C_CLONE; k++) COL_TRY(e, make_ds(h, k, e));
    if (h->fields & COL_FIELD_VELOCITY) COL_TRY(e, make_ds(h, D_C_VEL, e));
    if (h->fields & COL_FIELD_OVERLAP) COL_TRY(e, make_ds(h, D_C_OVL, e));
    if (h->fields & COL_FIELD_GENERATION) COL_TRY(e, make_ds(h, D_C_GEN, e));
    if (h->fields & COL_FIELD_GROWTH) COL_TRY(e, make_ds(h, D_C_GROWTH, e));
    const int64_t zero = 0;
    COL_TRY(e, put_rows(h, D_FR_OFFSET, 0, 1, &zero, e));

    /* profiles */
    if (h->profiles) {
        hid_t g = H5Gopen2(r, "/profiles", H5P_DEFAULT);
        H5CHK(g, "H5Gopen2", "/profiles");
        int arc = attr_f64(g, "/profiles", "bin_width", h->prof_width, e);
        if (!arc)
            arc = attr_str(g, "/profiles", "centre",
                           h->channel ? "none: slabs in y measured from the wall at y = 0"
                                      : "annuli about the centroid of the active cells; each frame's (cx, cy) "
                                        "is in /profiles/centre (T x 2)",
                           e);
        if (!arc) arc = attr_str(g, "/profiles", "kind", h->channel ? "slabs" : "annuli", e);
        if (!arc)
            arc = attr_str(g, "/profiles", "description",
                           "profiles of the active cells at every frame; ragged per-bin rows indexed by "
                           "/profiles/offset (T+1 entries, aligned with /frames)",
                           e);
        H5Gclose(g);
        if (arc) return col_err_push(e, __func__, __LINE__);
        for (int k = D_P_OFFSET; k <= D_P_COUNT; k++) COL_TRY(e, make_ds(h, k, e));
        if (h->profiles & COL_PROF_OVERLAP) COL_TRY(e, make_ds(h, D_P_OVL, e));
        if (h->profiles & COL_PROF_VELOCITY) COL_TRY(e, make_ds(h, D_P_VEL, e));
        if (h->profiles & COL_PROF_RADIUS) COL_TRY(e, make_ds(h, D_P_RAD, e));
        if (h->profiles & COL_PROF_STRESS)
            for (int k = D_P_SXX; k <= D_P_PRES; k++) COL_TRY(e, make_ds(h, k, e));
        if (!h->channel) COL_TRY(e, make_ds(h, D_P_CENTRE, e));
        COL_TRY(e, put_rows(h, D_P_OFFSET, 0, 1, &zero, e));
    }

    /* series, divisions, checkpoint, status */
    COL_TRY(e, make_ds(h, D_S_TIME, e));
    COL_TRY(e, make_ds(h, D_S_STEP, e));
    COL_TRY(e, make_ds(h, D_S_N, e));
    COL_TRY(e, make_ds(h, D_S_NTOT, e));
    COL_TRY(e, make_ds(h, h->channel ? D_S_L : D_S_R, e));
    COL_TRY(e, make_ds(h, D_S_AREA, e));
    for (int k = D_V_TIME; k <= D_V_GEN; k++) COL_TRY(e, make_ds(h, k, e));
    for (int k = D_K_POS; k <= D_K_FLIPS; k++) COL_TRY(e, make_ds(h, k, e));
    COL_TRY(e, attr_str(h->ckpt, "/checkpoint", "description",
                        "the latest checkpoint: the whole per-cell state (datasets) and the scalars t, step, "
                        "next_id, dt, dt_bound, dt_lambda, dt_last_step, dt_last_n, n (attributes); "
                        "parameters and seed are the root attributes. step = -1 and n = 0: none written yet "
                        "(a run killed before it ended; restart from the scene)",
                        e));
    /* no checkpoint yet (the initial state is the scene's): step = -1 until col_h5_checkpoint or close */
    const char *ck = "/checkpoint";
    COL_TRY(e, attr_f64(h->ckpt, ck, "t", NAN, e));
    COL_TRY(e, attr_i64(h->ckpt, ck, "step", -1, e));
    COL_TRY(e, attr_i64(h->ckpt, ck, "next_id", -1, e));
    COL_TRY(e, attr_f64(h->ckpt, ck, "dt", NAN, e));
    COL_TRY(e, attr_f64(h->ckpt, ck, "dt_bound", NAN, e));
    COL_TRY(e, attr_f64(h->ckpt, ck, "dt_lambda", NAN, e));
    COL_TRY(e, attr_i64(h->ckpt, ck, "dt_last_step", -1, e));
    COL_TRY(e, attr_i64(h->ckpt, ck, "dt_last_n", 0, e));
    COL_TRY(e, attr_i64(h->ckpt, ck, "n", 0, e));
    COL_TRY(e, make_status(h, e));

    COL_TRY(e, sync_file(h, e));
    if (rename(h->part, path) != 0)
        return COL_FAIL(e, "cannot rename %s to %s: %s", h->part, path, strerror(errno));
    h->part[0] = 0;
    return 0;
}

/* ---------- public ---------- */

int col_h5_create(col_h5 **hp, const char *path, const col_scene *sc, const col_sim *s, col_err *e)
{
    *hp = NULL;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* errors are reported through e */
    col_h5 *h = calloc(1, sizeof *h);
    if (!h) return COL_FAIL(e, "out of memory");
    h->file = h->ckpt = h->status = H5I_INVALID_HID;
    for (int k = 0; k < D_COUNT; k++) h->ds[k] = H5I_INVALID_HID;
    if (strlen(path) >= sizeof h->path) {
        free(h);
        return COL_FAIL(e, "output path too long (%zu bytes): %s", strlen(path), path);
    }
    snprintf(h->path, sizeof h->path, "%s", path);
    snprintf(h->part, sizeof h->part, "%s.part", path);
    h->channel = sc->geometry == COL_GEOM_CHANNEL;
    h->fields = sc->fields;
    h->profiles = sc->profiles;
    h->prof_width = sc->profile_width > 0 ? sc->profile_width : col_profile_default_width(s);
    h->sim = s;
    if (create_all(h, path, sc, e)) {
        char part[sizeof h->part];
        snprintf(part, sizeof part, "%s", h->part);
        destroy(h);
        if (part[0]) remove(part); /* a skeleton never renamed to its name */
        return col_err_push(e, __func__, __LINE__);
    }
    *hp = h;
    return 0;
}

int col_h5_frame(col_h5 *h, col_sim *s, col_err *e)
{
    if (!h || h->file < 0) return COL_FAIL(e, "HDF5 output is not open");
    h->sim = s;
    COL_TRY(e, flush_series(h, e));

    /* per-cell rows */
    const size_t n = s->n;
    const hsize_t cur = h->ncellrows;
    COL_TRY(e, gather_xy(h, s->x, s->y, n, e));
    COL_TRY(e, put_rows(h, D_C_POS, cur, n, h->xy, e));
    COL_TRY(e, put_rows(h, D_C_RAD, cur, n, s->a, e));
    COL_TRY(e, put_rows(h, D_C_TYPE, cur, n, s->type, e));
    COL_TRY(e, put_rows(h, D_C_ID, cur, n, s->id, e));
    COL_TRY(e, put_rows(h, D_C_CLONE, cur, n, s->clone, e));
    if (h->fields & COL_FIELD_VELOCITY) {
        COL_TRY(e, gather_xy(h, s->vx, s->vy, n, e));
        COL_TRY(e, put_rows(h, D_C_VEL, cur, n, h->xy, e));
    }
    if (h->fields & COL_FIELD_OVERLAP) COL_TRY(e, put_rows(h, D_C_OVL, cur, n, s->d, e));
    if (h->fields & COL_FIELD_GENERATION) COL_TRY(e, put_rows(h, D_C_GEN, cur, n, s->gen, e));
    if (h->fields & COL_FIELD_GROWTH) COL_TRY(e, put_rows(h, D_C_GROWTH, cur, n, s->da, e));

    /* profiles */
    hsize_t nb = 0;
    if (h->profiles) {
        col_profile *p = &h->prof;
        COL_TRY(e, col_profile_compute(s, h->prof_width, p, e));
        nb = p->nbins;
        const hsize_t bc = h->nbinrows;
        COL_TRY(e, put_rows(h, D_P_LO, bc, nb, p->lo, e));
        COL_TRY(e, put_rows(h, D_P_HI, bc, nb, p->hi, e));
        COL_TRY(e, put_rows(h, D_P_COUNT, bc, nb, p->count, e));
        if (h->profiles & COL_PROF_OVERLAP) COL_TRY(e, put_rows(h, D_P_OVL, bc, nb, p->overlap, e));
        if (h->profiles & COL_PROF_VELOCITY) COL_TRY(e, put_rows(h, D_P_VEL, bc, nb, p->velocity, e));
        if (h->profiles & COL_PROF_RADIUS) COL_TRY(e, put_rows(h, D_P_RAD, bc, nb, p->radius, e));
        if (h->profiles & COL_PROF_STRESS) {
            COL_TRY(e, put_rows(h, D_P_SXX, bc, nb, p->sxx, e));
            COL_TRY(e, put_rows(h, D_P_SXY, bc, nb, p->sxy, e));
            COL_TRY(e, put_rows(h, D_P_SYY, bc, nb, p->syy, e));
            COL_TRY(e, put_rows(h, D_P_PRES, bc, nb, p->pressure, e));
        }
        if (!h->channel) {
            const double c[2] = {p->cx, p->cy};
            COL_TRY(e, put_rows(h, D_P_CENTRE, h->nframes, 1, c, e));
        }
    }

    /* divisions since the last frame */
    COL_TRY(e, write_divlog(h, s, e));
    col_divlog_clear(s);

    const hsize_t f = h->nframes;
    const int64_t step = s->step, nn = (int64_t)n;
    COL_TRY(e, put_rows(h, D_FR_TIME, f, 1, &s->t, e));
    COL_TRY(e, put_rows(h, D_FR_STEP, f, 1, &step, e));
    COL_TRY(e, put_rows(h, D_FR_N, f, 1, &nn, e));

    /* Commit in two flushes. A flush writes its metadata in address order, not in the order of the calls,
     * so a kill inside one can leave some datasets extended and others not. The first makes the frame's
     * data durable; the second appends the offsets that make it complete. Those are uncompressed, their
     * last chunk rewritten in place: that flush changes little more than their extents. */
    COL_TRY(e, sync_file(h, e));
    const int64_t off = (int64_t)(cur + n), poff = (int64_t)(h->nbinrows + nb);
    if (h->profiles) COL_TRY(e, put_rows(h, D_P_OFFSET, f + 1, 1, &poff, e));
    COL_TRY(e, put_rows(h, D_FR_OFFSET, f + 1, 1, &off, e));
    COL_TRY(e, sync_file(h, e));
    h->ncellrows = cur + n;
    h->nbinrows += nb;
    h->nframes = f + 1;
    return 0;
}

int col_h5_series(col_h5 *h, const col_sim *s, col_err *e)
{
    if (!h || h->file < 0) return COL_FAIL(e, "HDF5 output is not open");
    h->sim = s;
    if (h->sb_n == h->sb_cap) {
        size_t nc = h->sb_cap ? h->sb_cap * 2 : 256;
        if (nc > SERIES_BUF) nc = SERIES_BUF;
        if (h->sb_n == nc) { /* full: write out */
            COL_TRY(e, flush_series(h, e));
        } else {
#define SB_GROW(f)                                                                                 \
    {                                                                                              \
        void *p_ = realloc(h->f, nc * sizeof *h->f);                                               \
        if (!p_) return COL_FAIL(e, "out of memory growing the series buffer");                    \
        h->f = p_;                                                                                 \
    }
            SB_GROW(sb_time) SB_GROW(sb_size) SB_GROW(sb_area) SB_GROW(sb_step) SB_GROW(sb_N) SB_GROW(sb_ntot)
#undef SB_GROW
            h->sb_cap = nc;
        }
    }
    const size_t i = h->sb_n++;
    h->sb_time[i] = s->t;
    h->sb_step[i] = s->step;
    h->sb_N[i] = (int64_t)col_count_active(s);
    h->sb_ntot[i] = (int64_t)s->n;
    h->sb_size[i] = h->channel ? col_length_L(s) : col_radius_R(s);
    h->sb_area[i] = col_area(s);
    return 0;
}

int col_h5_checkpoint(col_h5 *h, const col_sim *s, col_err *e)
{
    if (!h || h->file < 0) return COL_FAIL(e, "HDF5 output is not open");
    h->sim = s;
    COL_TRY(e, flush_series(h, e));
    COL_TRY(e, write_checkpoint(h, s, e));
    COL_TRY(e, sync_file(h, e));
    return 0;
}

int col_h5_close(col_h5 *h, const char *status, col_err *e)
{
    if (!h) return 0;
    int rc = 0;
    col_err tmp;
    /* each step is tried whatever failed before; e keeps the first failure */
#define CLOSE_STEP(call)                                                                           \
    do {                                                                                           \
        tmp.msg[0] = 0;                                                                            \
        if ((call) != 0 && rc == 0) {                                                              \
            rc = -1;                                                                               \
            col_err_push(&tmp, __func__, __LINE__);                                                \
            if (e) *e = tmp;                                                                       \
        }                                                                                          \
    } while (0)
    if (h->file >= 0) {
        CLOSE_STEP(flush_series(h, &tmp));
        if (h->sim) {
            CLOSE_STEP(write_divlog(h, h->sim, &tmp));
            if (!checkpoint_current(h, h->sim)) CLOSE_STEP(write_checkpoint(h, h->sim, &tmp));
        }
        if (h->status >= 0) CLOSE_STEP(write_status(h, status, &tmp));
    }
#undef CLOSE_STEP
    for (int k = 0; k < D_COUNT; k++) close_id(&h->ds[k]);
    close_id(&h->ckpt);
    close_id(&h->status);
    if (h->file >= 0 && H5Fclose(h->file) < 0 && rc == 0) {
        rc = -1;
        h5fail(e, __func__, __LINE__, "H5Fclose", h->path);
    }
    h->file = H5I_INVALID_HID;
    destroy(h);
    return rc;
}

size_t col_h5_nframes(const col_h5 *h)
{
    return h ? (size_t)h->nframes : 0;
}
