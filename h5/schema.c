/* The schema of a run's HDF5 file and the helpers every part of it shares: the spec of each dataset (the
 * per-cell ones generated from COL_CELL_FIELDS), the stored and memory types, one error idiom (a failing
 * HDF5 call is reported with the call, the file and object, and HDF5's own innermost reason), and the
 * attribute and dataset helpers for writing (h5/writer.c, h5/checkpoint.c) and reading
 * (h5/reader.c, h5/checkpoint.c). The layout is described in h5/writer.c and docs/file-format.md. */
#include "schema.h"

#include "journal.h"
#include "sim/outfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* ---------- the datasets ---------- */

/* /cells/<dataset>, /checkpoint/<dataset> and /restart/<dataset> of each cell field (only those its columns
 * ask for exist); a /restart one is described by the checkpoint's words */
#define CELL_SPECS_(m, cols, kind, units, ds, fdesc, cdesc)                                        \
    [D_CELL + COL_CF_##m] = {"/cells/" #ds, K_##kind, cols, CHUNK_CELLS, units, fdesc, 0},          \
    [D_CKPT + COL_CF_##m] = {"/checkpoint/" #ds, K_##kind, cols, CHUNK_CKPT, units, cdesc, 0},      \
    [D_RST + COL_CF_##m] = {"/restart/" #ds, K_##kind, cols, CHUNK_CELLS, units,            \
                            "every frame's restart point (rows per /frames/offset), as in the " cdesc, 0},
#define CELL_SPECS1(m, ctype, kind, units, comment, flags, divlog, frames, init, ds, fdesc, cdesc)    \
    CELL_SPECS_(m, 1, kind, units, ds, fdesc, cdesc)
#define CELL_SPECS2(m, m2, ctype, kind, units, comment, flags, divlog, frames, init, ds, fdesc, cdesc) \
    CELL_SPECS_(m, 2, kind, units, ds, fdesc, cdesc)

const dspec col_h5i_specs[D_COUNT] = {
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

    [D_P_OFFSET] = {"/profiles/offset", K_I64, 1, CHUNK_INDEX, "rows",
                    "T+1 entries: the bins of frame k are rows offset[k] .. offset[k+1]-1 of every per-bin "
                    "/profiles dataset; offset[0] = 0. Stored like /frames/offset (no compression, -1 for "
                    "an interrupted entry)",
                    1},
#define D_P_SPEC_(m, ds, units, desc, bit) [D_P_##m] = {"/profiles/" #ds, K_F64, 1, CHUNK_BINS, units, desc},
    COL_PROFILE_FIELDS(D_P_SPEC_)
#undef D_P_SPEC_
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

    [D_K_NLPOS] = {"/checkpoint/nlist_position", K_F64, 2, CHUNK_CKPT, "a",
                   "checkpoint: cell centres at the last neighbour-list build (restart rebuilds the same list)"},
    [D_K_NLRAD] = {"/checkpoint/nlist_radius", K_F64, 1, CHUNK_CKPT, "a",
                   "checkpoint: cell radii at the last neighbour-list build"},

    [D_R_SCALARS] = {"/restart/scalars", K_F64, 0, CHUNK_FRAMES, "see columns",
                     "one row per frame: the checkpoint's scalars at that frame, named by the attribute "
                     "columns (integer ones exact: all below 2^53)"},

    COL_CELL_FIELDS(CELL_SPECS1, CELL_SPECS2)
};

#define FIELD1(m, ctype, kind, units, comment, flags, divlog, frames, ...) [COL_CF_##m] = {flags, frames, 1},
#define FIELD2(m, m2, ctype, kind, units, comment, flags, divlog, frames, ...) [COL_CF_##m] = {flags, frames, 2},
const col_h5i_field col_h5i_fields[COL_NCELLFIELDS] = {COL_CELL_FIELDS(FIELD1, FIELD2)};

void *col_h5i_column(const col_sim *s, int f, int c)
{
    switch (f) {
#define COLUMN1(m, ...)                                                                            \
    case COL_CF_##m: return s->m;
#define COLUMN2(m, m2, ...)                                                                        \
    case COL_CF_##m: return c ? (void *)s->m2 : (void *)s->m;
        COL_CELL_FIELDS(COLUMN1, COLUMN2)
    }
    return NULL;
}

hid_t col_h5i_type(int kind, int stored)
{
    switch (kind) {
    case K_F64: return stored ? H5T_IEEE_F64LE : H5T_NATIVE_DOUBLE;
    case K_I64: return stored ? H5T_STD_I64LE : H5T_NATIVE_INT64;
    case K_I32: return stored ? H5T_STD_I32LE : H5T_NATIVE_INT32;
    case K_U16: return stored ? H5T_STD_U16LE : H5T_NATIVE_UINT16;
    default: return stored ? H5T_STD_U8LE : H5T_NATIVE_UINT8;
    }
}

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

void col_h5i_why(char *buf, size_t n)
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

int col_h5i_report(col_err *e, const char *func, int line, const char *call, h5obj o, const char *attr,
                   const char *why)
{
    return col_err_set(e, func, line, "HDF5: %s failed on %s%s%s%s%s%s%s%s", call, attr ? "attribute " : "",
                       attr ? attr : "", attr ? " of " : "", o.file ? o.file : "?", o.path ? ":" : "",
                       o.path ? o.path : "", why[0] ? ": " : "", why);
}

int col_h5i_fail(col_err *e, const char *func, int line, const char *call, h5obj o, const char *attr)
{
    char why[1024];
    col_h5i_why(why, sizeof why);
    return col_h5i_report(e, func, line, call, o, attr, why);
}

const char *col_h5i_file_name(const col_h5 *h)
{
    return h->out.part ? h->out.part : h->out.path;
}

/* ---------- writing ---------- */

void col_h5i_close_id(hid_t *id)
{
    if (*id >= 0) H5Oclose(*id);
    *id = H5I_INVALID_HID;
}

/* Write (creating if needed) an attribute of type ftype from memory of type mtype; scalar when n == 0. */
static int put_attr(h5obj o, const char *name, hid_t ftype, hid_t mtype, hsize_t n, const void *buf, col_err *e)
{
    h5op op = {0};
    htri_t ex = 0;
    hid_t a = H5I_INVALID_HID, sp = H5I_INVALID_HID;
    RUN(&op, "H5Aexists", ex = H5Aexists(o.id, name));
    if (ex > 0) {
        RUN(&op, "H5Aopen", a = H5Aopen(o.id, name, H5P_DEFAULT));
    } else {
        RUN(&op, "H5Screate", sp = n ? H5Screate_simple(1, &n, NULL) : H5Screate(H5S_SCALAR));
        RUN(&op, "H5Acreate2", a = H5Acreate2(o.id, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT));
    }
    RUN(&op, "H5Awrite", H5Awrite(a, mtype, buf));
    if (sp >= 0) H5Sclose(sp);
    if (a >= 0) RUN(&op, "H5Aclose", H5Aclose(a));
    if (op.call) return H5OP_FAIL(&op, o, name);
    return 0;
}

int col_h5i_attr_f64(h5obj o, const char *name, double v, col_err *e)
{
    return put_attr(o, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, &v, e);
}

int col_h5i_attr_i64(h5obj o, const char *name, int64_t v, col_err *e)
{
    return put_attr(o, name, H5T_STD_I64LE, H5T_NATIVE_INT64, 0, &v, e);
}

int col_h5i_attr_u64(h5obj o, const char *name, uint64_t v, col_err *e)
{
    return put_attr(o, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, 0, &v, e);
}

int col_h5i_attr_str(h5obj o, const char *name, const char *v, col_err *e)
{
    h5op op = {0};
    hid_t t = H5I_INVALID_HID;
    RUN(&op, "H5Tcopy", t = H5Tcopy(H5T_C_S1));
    RUN(&op, "H5Tset_size", H5Tset_size(t, H5T_VARIABLE));
    RUN(&op, "H5Tset_cset", H5Tset_cset(t, H5T_CSET_UTF8));
    if (op.call) {
        if (t >= 0) H5Tclose(t);
        return H5OP_FAIL(&op, o, name);
    }
    const char *p = v ? v : "";
    int rc = put_attr(o, name, t, t, 0, &p, e);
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

int col_h5i_gather_xy(col_h5 *h, const double *x, const double *y, size_t n, col_err *e)
{
    COL_TRY(e, grow((void **)&h->xy, &h->xy_cap, 2 * n, sizeof(double), "position", e));
    for (size_t i = 0; i < n; i++) {
        h->xy[2 * i] = x[i];
        h->xy[2 * i + 1] = y[i];
    }
    return 0;
}

int col_h5i_make_group(col_h5 *h, const char *path, hid_t gcpl, hid_t *out, col_err *e)
{
    hid_t g = H5Gcreate2(h->file, path, H5P_DEFAULT, gcpl, H5P_DEFAULT);
    H5CHK(g, "H5Gcreate2", col_h5i_obj(h, h->file, path));
    if (out) *out = g;
    else H5CHK(H5Gclose(g), "H5Gclose", col_h5i_obj(h, g, path));
    return 0;
}

/* Values per row of dataset k (a spec's cols, or the file's own for /restart/scalars). */
static hsize_t width(const col_h5 *h, int k)
{
    return col_h5i_specs[k].cols ? (hsize_t)col_h5i_specs[k].cols : (hsize_t)h->rst_cols;
}

int col_h5i_make_ds(col_h5 *h, int k, col_err *e)
{
    const dspec *sp = &col_h5i_specs[k];
    const hsize_t w = width(h, k);
    const int rank = w > 1 ? 2 : 1;
    hsize_t dims[2] = {0, w}, maxd[2] = {H5S_UNLIMITED, w};
    hsize_t chunk[2] = {sp->chunk, w};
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
        H5Pset_fill_value(dcpl, col_h5i_mtype(sp->kind), sp->plain ? (const void *)&minus_one : (const void *)zero));
    RUN(&op, "H5Pset_obj_track_times", H5Pset_obj_track_times(dcpl, 0));
    RUN(&op, "H5Dcreate2",
        d = H5Dcreate2(h->file, sp->path, col_h5i_ftype(sp->kind), space, H5P_DEFAULT, dcpl, H5P_DEFAULT));
    if (dcpl >= 0) H5Pclose(dcpl);
    if (space >= 0) H5Sclose(space);
    const h5obj o = col_h5i_obj(h, d, sp->path);
    if (op.call) return H5OP_FAIL(&op, o, NULL);
    h->ds[k] = d;
    COL_TRY(e, col_h5i_attr_str(o, "units", sp->units, e));
    COL_TRY(e, col_h5i_attr_str(o, "description", sp->desc, e));
    return 0;
}

int col_h5i_put_rows(col_h5 *h, int k, hsize_t cur, hsize_t n, const void *buf, col_err *e)
{
    const dspec *sp = &col_h5i_specs[k];
    hid_t d = h->ds[k];
    if (d < 0) return COL_FAIL(e, "dataset %s is not open", sp->path);
    const h5obj o = col_h5i_obj(h, d, sp->path);
    const hsize_t w = width(h, k);
    const int rank = w > 1 ? 2 : 1;
    hsize_t dims[2] = {cur + n, w};
    H5CHK(H5Dset_extent(d, dims), "H5Dset_extent", o);
    if (n == 0) return 0;
    hsize_t start[2] = {cur, 0}, count[2] = {n, w};
    h5op op = {0};
    hid_t fs = H5I_INVALID_HID, ms = H5I_INVALID_HID;
    RUN(&op, "H5Dget_space", fs = H5Dget_space(d));
    RUN(&op, "H5Sselect_hyperslab", H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL));
    RUN(&op, "H5Screate_simple", ms = H5Screate_simple(rank, count, NULL));
    RUN(&op, "H5Dwrite", H5Dwrite(d, col_h5i_mtype(sp->kind), ms, fs, H5P_DEFAULT, buf));
    if (ms >= 0) H5Sclose(ms);
    if (fs >= 0) H5Sclose(fs);
    if (op.call) return H5OP_FAIL(&op, o, NULL);
    return 0;
}

int col_h5i_put_field(col_h5 *h, int k, const col_sim *s, int f, hsize_t cur, size_t n, col_err *e)
{
    const void *buf = col_h5i_column(s, f, 0);
    if (col_h5i_fields[f].cols == 2) {
        COL_TRY(e, col_h5i_gather_xy(h, buf, col_h5i_column(s, f, 1), n, e));
        buf = h->xy;
    }
    return col_h5i_put_rows(h, k, cur, n, buf, e);
}

/* ---------- reading ---------- */

/* An in-memory file image read in place of the file at image_path (col_h5_set_image; the fuzz harness's) */
static char *image_path;
static const void *image;
static size_t image_size;


/* HDF5 reads the image where it is: its "copies" of it are the image itself (a read-only open changes nothing) */
static void *share_malloc(size_t n, H5FD_file_image_op_t op, void *u)
{
    (void)n, (void)op, (void)u;
    return (void *)image;
}
static void *share_memcpy(void *dst, const void *src, size_t n, H5FD_file_image_op_t op, void *u)
{
    (void)src, (void)n, (void)op, (void)u;
    return dst;
}
static herr_t share_free(void *p, H5FD_file_image_op_t op, void *u)
{
    (void)p, (void)op, (void)u;
    return 0;
}
static void *share_udata_copy(void *u) { return u; }
static herr_t share_udata_free(void *u)
{
    (void)u;
    return 0;
}

void col_h5_set_image(const char *path, const void *buf, size_t size)
{
    free(image_path);
    image_path = path && buf ? strdup(path) : NULL;
    image = image_path ? buf : NULL;
    image_size = image ? size : 0;
}

/* HDF5's format signature at offset 0 or after a user block (512, 1024, 2048, ... bytes): a file that has it but
 * will not open is a damaged HDF5 file (HDF5 says why: truncated, ...), one without it is not HDF5 at all */
static int has_hdf5_signature(const char *path)
{
    static const unsigned char sig[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    FILE *fp = fopen(path, "rb");
    if (!fp) return 1; /* unreadable: HDF5's message says why */
    unsigned char b[8];
    int found = 0;
    for (long off = 0; !found && off <= (1L << 30); off = off ? 2 * off : 512)
        if (fseek(fp, off, SEEK_SET) || fread(b, 1, 8, fp) != 8) break;
        else found = !memcmp(b, sig, 8);
    fclose(fp);
    return found;
}

int col_h5i_open_read(const char *path, hid_t *f, col_err *e)
{
    COL_TRY(e, col_init(e)); /* HDF5 prints no error stack: errors are reported through e */
    if (image && !strcmp(path, image_path)) { /* HDF5's core driver on the image, no backing store */
        H5FD_file_image_callbacks_t cb = {share_malloc, share_memcpy, NULL, share_free, share_udata_copy,
                                          share_udata_free, NULL};
        const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
        *f = fapl >= 0 && H5Pset_fapl_core(fapl, 1 << 16, 0) >= 0 && H5Pset_file_image_callbacks(fapl, &cb) >= 0 &&
                     H5Pset_file_image(fapl, (void *)image, image_size) >= 0
                 ? H5Fopen(path, H5F_ACC_RDONLY, fapl)
                 : H5I_INVALID_HID;
        if (fapl >= 0) H5Pclose(fapl);
    } else {
        /* a file that is not there, a folder or not HDF5 at all is the user's input: exit status 2 */
        struct stat st;
        if (stat(path, &st)) return COL_FAIL_INPUT(e, "cannot open %s: %s", path, strerror(errno));
        if (S_ISDIR(st.st_mode))
            return COL_FAIL_INPUT(e, "%s is a folder, not a run's .h5 file (a sweep's runs are in DIR/runs/*.h5)", path);
        if (col_h5i_complete_flush(path, e) < 0) return col_err_push(e, __func__, __LINE__);
        *f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
        if (*f < 0 && !has_hdf5_signature(path))
            return COL_FAIL_INPUT(e, "%s is not an HDF5 file (colony's runs are the .h5 files colony run writes)", path);
    }
    if (*f < 0 && !image && col_out_part_in_use(path))
        return COL_FAIL_INPUT(e, "%s is being written by a running colony (HDF5 locks the files it writes): wait until "
                                 "the run ends, or read it now with HDF5_USE_FILE_LOCKING=FALSE", path);
    if (*f < 0) {
        col_h5i_fail(e, __func__, __LINE__, "H5Fopen", (h5obj){H5I_INVALID_HID, path, NULL}, NULL);
        e->status = 2; /* HDF5, but not one it can open: a damaged input */
        return -1;
    }
    return 0;
}

int col_h5i_space_dims(hid_t sp, hsize_t *dims, int max)
{
    const int rank = sp >= 0 ? H5Sget_simple_extent_ndims(sp) : -1;
    hsize_t all[H5S_MAX_RANK];
    if (rank < 0 || rank > H5S_MAX_RANK || (rank > 0 && H5Sget_simple_extent_dims(sp, all, NULL) != rank)) return -1;
    for (int k = 0; k < rank && k < max; k++) dims[k] = all[k];
    return rank;
}

int col_h5i_attr_exists(h5obj o, const char *name, int *exists, col_err *e)
{
    const htri_t r = H5Aexists(o.id, name);
    if (r < 0) return col_h5i_fail(e, __func__, __LINE__, "H5Aexists", o, name);
    *exists = r > 0;
    return 0;
}

int col_h5i_exists(h5obj o, const char *name)
{
    const htri_t r = H5Lexists(o.id, name, H5P_DEFAULT);
    if (r < 0) H5Eclear2(H5E_DEFAULT);
    return r > 0;
}

/* The object name below o, for messages: an absolute name as it is, else o's path and name. */
static h5obj below(h5obj o, hid_t id, const char *name, char *buf, size_t n)
{
    if (name[0] == '/' || !o.path) snprintf(buf, n, "%s", name);
    else snprintf(buf, n, "%s%s%s", o.path, strcmp(o.path, "/") ? "/" : "", name);
    return (h5obj){id, o.file, buf};
}

/* Open attribute name of o after checking that it holds one value of the class wanted (a number, or a
 * string): an array or another type read into one variable would overflow it. */
static int open_scalar_attr(h5obj o, const char *name, int string, hid_t *a, col_err *e)
{
    h5op op = {0};
    hid_t sp = H5I_INVALID_HID, t = H5I_INVALID_HID;
    hssize_t n = -1;
    H5T_class_t cls = H5T_NO_CLASS;
    RUN(&op, "H5Aopen", *a = H5Aopen(o.id, name, H5P_DEFAULT));
    RUN(&op, "H5Aget_space", sp = H5Aget_space(*a));
    RUN(&op, "H5Sget_simple_extent_npoints", n = H5Sget_simple_extent_npoints(sp));
    RUN(&op, "H5Aget_type", t = H5Aget_type(*a));
    RUN(&op, "H5Tget_class", cls = H5Tget_class(t));
    if (sp >= 0) H5Sclose(sp);
    if (t >= 0) H5Tclose(t);
    const char *what = NULL;
    if (op.call) H5OP_FAIL(&op, o, name);
    else if (n != 1) what = "holds %lld values";
    else if (string ? cls != H5T_STRING : cls != H5T_INTEGER && cls != H5T_FLOAT) what = "has another type";
    if (what) {
        char how[64];
        snprintf(how, sizeof how, what, (long long)n);
        COL_FAIL(e, "%s:%s: attribute %s %s, expected one %s", o.file, o.path ? o.path : "/", name, how,
                 string ? "string" : "number");
    }
    if ((op.call || what) && *a >= 0) H5Aclose(*a), *a = H5I_INVALID_HID;
    return op.call || what ? -1 : 0;
}

int col_h5i_read_attr(h5obj o, const char *name, hid_t mtype, void *buf, col_err *e)
{
    hid_t a = H5I_INVALID_HID;
    COL_TRY(e, open_scalar_attr(o, name, 0, &a, e));
    h5op op = {0};
    RUN(&op, "H5Aread", H5Aread(a, mtype, buf));
    H5Aclose(a);
    if (op.call) return H5OP_FAIL(&op, o, name);
    return 0;
}

int col_h5i_read_str_attr(h5obj o, const char *name, char **out, col_err *e)
{
    *out = NULL;
    hid_t a = H5I_INVALID_HID, t = H5I_INVALID_HID, mt = H5I_INVALID_HID;
    COL_TRY(e, open_scalar_attr(o, name, 1, &a, e));
    h5op op = {0};
    htri_t var = 0;
    RUN(&op, "H5Aget_type", t = H5Aget_type(a));
    RUN(&op, "H5Tis_variable_str", var = H5Tis_variable_str(t));
    if (!op.call && var > 0) {
        char *v = NULL;
        H5T_cset_t cs = H5T_CSET_ERROR;
        RUN(&op, "H5Tcopy", mt = H5Tcopy(H5T_C_S1));
        RUN(&op, "H5Tset_size", H5Tset_size(mt, H5T_VARIABLE));
        RUN(&op, "H5Tget_cset", cs = H5Tget_cset(t));
        RUN(&op, "H5Tset_cset", H5Tset_cset(mt, cs)); /* no ASCII <-> UTF-8 conversion exists */
        RUN(&op, "H5Aread", H5Aread(a, mt, &v));
        if (v) {
            *out = strdup(v);
            H5free_memory(v);
        } else if (!op.call) {
            *out = strdup("");
        }
    } else if (!op.call) {
        const size_t n = H5Tget_size(t);
        *out = calloc(n + 1, 1);
        if (*out) RUN(&op, "H5Aread", H5Aread(a, t, *out));
    }
    if (mt >= 0) H5Tclose(mt);
    if (t >= 0) H5Tclose(t);
    if (a >= 0) H5Aclose(a);
    if (op.call) {
        free(*out);
        *out = NULL;
        return H5OP_FAIL(&op, o, name);
    }
    if (!*out) return COL_FAIL(e, "out of memory reading attribute %s of %s:%s", name, o.file, o.path ? o.path : "/");
    return 0;
}

/* Open dataset name of o and get its shape (rank 1 or 2; dims[1] = 1 for rank 1). */
static int open_ds(h5obj o, const char *name, char *pbuf, size_t pn, h5obj *d, hsize_t dims[2], col_err *e)
{
    *d = below(o, H5Dopen2(o.id, name, H5P_DEFAULT), name, pbuf, pn);
    if (d->id < 0) return col_h5i_fail(e, __func__, __LINE__, "H5Dopen2", *d, NULL);
    h5op op = {0};
    hid_t sp = H5I_INVALID_HID;
    int rank = 0;
    dims[0] = 0, dims[1] = 1;
    RUN(&op, "H5Dget_space", sp = H5Dget_space(d->id));
    RUN(&op, "H5Sget_simple_extent_dims", rank = col_h5i_space_dims(sp, dims, 2));
    if (sp >= 0) H5Sclose(sp);
    if (op.call) {
        H5Dclose(d->id);
        return H5OP_FAIL(&op, *d, NULL);
    }
    if (rank < 1 || rank > 2) {
        H5Dclose(d->id);
        return COL_FAIL(e, "%s:%s has rank %d, expected 1 or 2", d->file, d->path, rank);
    }
    if (rank == 1) dims[1] = 1;
    return 0;
}

/* Rows [o0, o0 + n) of dataset name of o; exact: it must have o0 + n rows, no more (the shape, the width and
 * the range are checked by col_h5i_read_rows). */
static int read_part(h5obj o, const char *name, hid_t mtype, hsize_t o0, size_t n, size_t width, int exact, void *buf,
                     col_err *e)
{
    char pbuf[512];
    h5obj d;
    hsize_t dims[2];
    COL_TRY(e, open_ds(o, name, pbuf, sizeof pbuf, &d, dims, e));
    const int rc = exact && dims[0] != o0 + n
                       ? COL_FAIL(e, "%s:%s has %llu rows, expected %llu", d.file, d.path, (unsigned long long)dims[0],
                                  (unsigned long long)(o0 + n))
                       : col_h5i_read_rows(d, mtype, o0, n, width, buf, e);
    H5Dclose(d.id);
    return rc;
}

int col_h5i_read_ds(h5obj o, const char *name, hid_t mtype, size_t n, size_t width, void *buf, col_err *e)
{
    return read_part(o, name, mtype, 0, n, width, 1, buf, e);
}

int col_h5i_read_slice(h5obj o, const char *name, hid_t mtype, hsize_t o0, size_t n, size_t width, void *buf,
                       col_err *e)
{
    return read_part(o, name, mtype, o0, n, width, 0, buf, e);
}

int col_h5i_read_all(h5obj o, const char *name, hid_t mtype, size_t esize, size_t *rows, size_t *width, void **buf,
                     col_err *e)
{
    *buf = NULL, *rows = 0;
    char pbuf[512];
    h5obj d;
    hsize_t dims[2];
    COL_TRY(e, open_ds(o, name, pbuf, sizeof pbuf, &d, dims, e));
    int rc = 0;
    const hsize_t count = dims[0] * dims[1];
    *buf = NULL;
    if (dims[1] == 0 && dims[0] > 0) /* rows of nothing: a caller indexing its rows would read past the buffer */
        rc = COL_FAIL(e, "%s:%s has %llu rows of 0 values", d.file, d.path, (unsigned long long)dims[0]);
    else if (!(*buf = malloc((count ? count : 1) * esize)))
        rc = COL_FAIL(e, "out of memory reading %s:%s", d.file, d.path);
    else if (count && H5Dread(d.id, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, *buf) < 0)
        rc = col_h5i_fail(e, __func__, __LINE__, "H5Dread", d, NULL);
    H5Dclose(d.id);
    if (rc) {
        free(*buf);
        *buf = NULL;
        return -1;
    }
    *rows = dims[0];
    if (width) *width = dims[1];
    return 0;
}

int col_h5i_read_rows(h5obj d, hid_t mtype, hsize_t o0, hsize_t n, hsize_t w, void *buf, col_err *e)
{
    if (n == 0) return 0;
    hsize_t start[2] = {o0, 0}, count[2] = {n, w}, dims[3] = {0, 1, 1};
    h5op op = {0};
    hid_t fs = H5I_INVALID_HID, ms = H5I_INVALID_HID;
    int rank = 0;
    RUN(&op, "H5Dget_space", fs = H5Dget_space(d.id));
    RUN(&op, "H5Sget_simple_extent_ndims", rank = H5Sget_simple_extent_ndims(fs));
    if (!op.call && rank >= 1 && rank <= 2) H5Sget_simple_extent_dims(fs, dims, NULL);
    /* the shape first: a selection of another rank than the arrays above would read past them */
    if (!op.call && (rank < 1 || rank > 2 || (rank == 2 ? dims[1] : 1) != w || dims[0] < o0 || dims[0] - o0 < n)) {
        H5Sclose(fs);
        return COL_FAIL(e, "%s:%s has rank %d and %llu x %llu values, expected rows %llu .. %llu of %llu value%s", d.file,
                        d.path ? d.path : "?", rank, (unsigned long long)dims[0], (unsigned long long)(rank == 2 ? dims[1] : 1),
                        (unsigned long long)o0, (unsigned long long)(o0 + n), (unsigned long long)w, w == 1 ? "" : "s");
    }
    RUN(&op, "H5Sselect_hyperslab", H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL));
    RUN(&op, "H5Screate_simple", ms = H5Screate_simple(rank, count, NULL));
    RUN(&op, "H5Dread", H5Dread(d.id, mtype, ms, fs, H5P_DEFAULT, buf));
    if (ms >= 0) H5Sclose(ms);
    if (fs >= 0) H5Sclose(fs);
    if (op.call) return H5OP_FAIL(&op, d, NULL);
    return 0;
}
