/* Reading runs back: frames through a reader that opens the file and reads its frame index and parameters
 * once (a movie reads every frame), the scene text (restart) and whole datasets (analyses). The
 * checkpoint is read beside the code that writes it, in h5/checkpoint.c. Failing HDF5 calls are
 * reported with HDF5's own reason (h5/schema.c). */
#include "schema.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The cell fields a frame may hold: those of COL_CELL_FIELDS with a frames column, in the table's order; every
 * run has the first NREQUIRED (position, radius, type). */
#define STORED1(m, ctype, kind, units, comment, flags, divlog, frames, ...) ((frames) ? COL_CF_##m : -1),
#define STORED2(m, m2, ctype, kind, units, comment, flags, divlog, frames, ...) ((frames) ? COL_CF_##m : -1),
static const int ALL_FIELDS[] = {COL_CELL_FIELDS(STORED1, STORED2)};
#undef STORED1
#undef STORED2
enum { NFRAME = COL_NCELLFIELDS, NREQUIRED = 3 };
_Static_assert(COL_CF_x == 0 && COL_CF_a == 1 && COL_CF_type == 2, "position, radius, type lead the field table");

struct col_h5_reader {
    hid_t file;
    char *path;
    size_t nt;              /* complete frames */
    double *times;          /* /frames/time */
    int64_t *off;           /* /frames/offset: nt + 1 entries used */
    double *steps;          /* /frames/step (NULL in a file without one): nt entries used */
    hid_t cells[NFRAME];    /* the /cells dataset of each field (COL_CF_*), H5I_INVALID_HID where the run has none */
    hsize_t rows;           /* the fewest rows of them: a frame's must lie below */
    col_frame par;          /* the run's parameters (theta1, theta2, width, beta, channel, scene) */
};

/* Read the optional scalar attribute name of the root into v (left as it is when absent). */
static int root_attr(const col_h5_reader *r, const char *name, double *v, col_err *e)
{
    const h5obj fo = {r->file, r->path, "/"};
    int ex;
    COL_TRY(e, col_h5i_attr_exists(fo, name, &ex, e));
    return ex ? col_h5i_read_attr(fo, name, H5T_NATIVE_DOUBLE, v, e) : 0;
}

/* A table's times (a dataset named .../time): finite and never decreasing, or the file is not a run's as written. */
static int times_check(const char *path, const char *name, const double *t, size_t n, col_err *e)
{
    for (size_t k = 0; k < n; k++)
        if (!isfinite(t[k]) || (k && t[k] < t[k - 1]))
            return COL_FAIL(e, "%s:%s[%zu] = %g%s%g: times must be finite and never decrease (a damaged file)", path,
                            name, k, t[k], k ? " after " : "", k ? t[k - 1] : 0.0);
    return 0;
}

static int is_time(const char *name)
{
    const size_t l = strlen(name);
    return l >= 5 && !strcmp(name + l - 5, "/time");
}

static int reader_load(col_h5_reader *r, col_err *e)
{
    COL_TRY(e, col_h5i_open_read(r->path, &r->file, e));
    const h5obj fo = {r->file, r->path, "/"};
    if (!col_h5i_exists(fo, "/frames/time") || !col_h5i_exists(fo, "/frames/offset"))
        return COL_FAIL(e, "%s: no /frames/time or /frames/offset: not a colony run", r->path);
    size_t nt = 0, no = 0;
    COL_TRY(e, col_h5i_read_all(fo, "/frames/time", H5T_NATIVE_DOUBLE, sizeof(double), &nt, NULL,
                                (void **)&r->times, e));
    COL_TRY(e, col_h5i_read_all(fo, "/frames/offset", H5T_NATIVE_INT64, sizeof(int64_t), &no, NULL,
                                (void **)&r->off, e));
    if (no < nt + 1) nt = no ? no - 1 : 0; /* a killed run: frames whose offsets were written */
    for (size_t k = 1; k <= nt; k++)
        if (r->off[k] < 0) { /* an entry a kill interrupted (the fill value): the frames before it are complete */
            nt = k - 1;
            break;
        }
    /* the index every frame is read by, checked once: times finite and never decreasing, offsets from 0 never
     * decreasing (their end within the rows is checked below, once the /cells datasets are open) */
    COL_TRY(e, times_check(r->path, "/frames/time", r->times, nt, e));
    for (size_t k = 0; k <= nt && no > 0; k++)
        if (!(k ? r->off[k] >= r->off[k - 1] : r->off[0] == 0))
            return COL_FAIL(e, "%s: /frames/offset[%zu] = %lld%s%lld: the frame index must start at 0 and never decrease "
                               "(a damaged file)", r->path, k, (long long)r->off[k], k ? " after " : "",
                            (long long)(k ? r->off[k - 1] : 0));
    r->nt = nt;
    if (col_h5i_exists(fo, "/frames/step")) { /* each frame's step: whole numbers from 0, never decreasing */
        size_t ns = 0, w = 0;
        COL_TRY(e, col_h5i_read_all(fo, "/frames/step", H5T_NATIVE_DOUBLE, sizeof(double), &ns, &w, (void **)&r->steps, e));
        if (w != 1 || ns < nt)
            return COL_FAIL(e, "%s: /frames/step has %zu rows of %zu values, expected %zu of 1 (a damaged file)", r->path,
                            ns, w, nt);
        for (size_t k = 0; k < nt; k++)
            if (!(r->steps[k] >= 0 && r->steps[k] <= 9e15 && r->steps[k] == floor(r->steps[k])) ||
                (k && r->steps[k] < r->steps[k - 1]))
                return COL_FAIL(e, "%s: /frames/step[%zu] = %g: steps must be whole numbers from 0 that never decrease "
                                   "(a damaged file)", r->path, k, r->steps[k]);
    }
    for (int q = 0; q < NFRAME; q++) {
        if (ALL_FIELDS[q] < 0) continue; /* not a frame's */
        const char *p = col_h5i_specs[D_CELL + q].path;
        if (!col_h5i_exists(fo, p)) {
            if (q < NREQUIRED) return COL_FAIL(e, "%s: no %s: not a colony run", r->path, p);
            continue;
        }
        r->cells[q] = H5Dopen2(r->file, p, H5P_DEFAULT);
        H5CHK(r->cells[q], "H5Dopen2", ((h5obj){r->file, r->path, p}));
        const hid_t sp = H5Dget_space(r->cells[q]);
        hsize_t dims[H5S_MAX_RANK] = {0};
        const int rank = sp >= 0 ? H5Sget_simple_extent_ndims(sp) : -1;
        if (rank >= 1 && rank <= H5S_MAX_RANK) H5Sget_simple_extent_dims(sp, dims, NULL);
        if (sp >= 0) H5Sclose(sp);
        const int cols = col_h5i_specs[D_CELL + q].cols;
        if (rank != (cols > 1 ? 2 : 1) || (cols > 1 && dims[1] != (hsize_t)cols))
            return COL_FAIL(e, "%s:%s has rank %d and %llu values a row, expected rank %d with %d", r->path, p, rank,
                            (unsigned long long)(rank == 2 ? dims[1] : 1), cols > 1 ? 2 : 1, cols);
        if (q == 0 || dims[0] < r->rows) r->rows = dims[0];
    }
    if (r->nt > 0 && (hsize_t)r->off[r->nt] > r->rows)
        return COL_FAIL(e, "%s: /frames/offset[%zu] = %lld: past the %llu rows of the /cells datasets (a damaged file)",
                        r->path, r->nt, (long long)r->off[r->nt], (unsigned long long)r->rows);
    col_frame *par = &r->par;
    par->theta1 = par->theta2 = par->width = 0;
    par->beta = NAN;
    COL_TRY(e, root_attr(r, "theta1", &par->theta1, e));
    COL_TRY(e, root_attr(r, "theta2", &par->theta2, e));
    COL_TRY(e, root_attr(r, "width", &par->width, e));
    COL_TRY(e, root_attr(r, "beta", &par->beta, e));
    if (!(par->theta1 > 0) || !(par->theta2 > 0))
        return COL_FAIL(e, "%s: missing theta1/theta2 attributes: not a colony run", r->path);
    int ex;
    COL_TRY(e, col_h5i_attr_exists(fo, "geometry", &ex, e));
    if (ex) {
        char *geom = NULL;
        COL_TRY(e, col_h5i_read_str_attr(fo, "geometry", &geom, e));
        par->channel = !strcmp(geom, "channel");
        free(geom);
    }
    if (par->channel && !(par->width > 0 && par->width < 1e9))
        return COL_FAIL(e, "%s: a channel of width %g: expected a width in (0, 1e9) a (a damaged file)", r->path,
                        par->width);
    COL_TRY(e, col_h5i_attr_exists(fo, "scene", &ex, e));
    if (ex) COL_TRY(e, col_h5i_read_str_attr(fo, "scene", &par->scene, e));
    return 0;
}

static int col_h5_reader_open_read(col_h5_reader **rp, const char *path, col_err *e)
{
    *rp = NULL;
    col_h5_reader *r = calloc(1, sizeof *r);
    if (!r) return (COL_FAIL(e, "out of memory"), e->status = 1, -1); /* a failure while running, not the file's */
    r->file = H5I_INVALID_HID;
    for (int q = 0; q < NFRAME; q++) r->cells[q] = H5I_INVALID_HID;
    r->path = strdup(path);
    if (!r->path) {
        free(r);
        return (COL_FAIL(e, "out of memory"), e->status = 1, -1); /* a failure while running, not the file's */
    }
    if (reader_load(r, e)) {
        col_h5_reader_close(r);
        return col_err_push(e, __func__, __LINE__);
    }
    *rp = r;
    return 0;
}

size_t col_h5_reader_nframes(const col_h5_reader *r)
{
    return r ? r->nt : 0;
}

const double *col_h5_reader_times(const col_h5_reader *r) { return r->times; }

long long col_h5_reader_offset(const col_h5_reader *r, size_t k) { return (long long)r->off[k]; }

long long col_h5_reader_step(const col_h5_reader *r, size_t k) { return r->steps ? (long long)r->steps[k] : -1; }

unsigned long long col_h5_reader_rows(const col_h5_reader *r) { return (unsigned long long)r->rows; }

/* The rows of frame fr->index of every cell dataset the run has, into b[COL_CF_*] (malloc'ed). */
static int read_cells(col_h5_reader *r, hsize_t o0, hsize_t n, void **b, col_err *e)
{
    for (int q = 0; q < NFRAME; q++) {
        if (r->cells[q] < 0) continue;
        const dspec *sp = &col_h5i_specs[D_CELL + q];
        const hid_t mt = col_h5i_mtype(sp->kind);
        b[q] = malloc((n ? n : 1) * (size_t)sp->cols * H5Tget_size(mt));
        if (!b[q]) return (COL_FAIL(e, "out of memory reading %llu cells of %s", (unsigned long long)n, r->path), e->status = 1, -1); /* a failure while running, not the file's */
        COL_TRY(e, col_h5i_read_rows((h5obj){r->cells[q], r->path, sp->path}, mt, o0, n, (hsize_t)sp->cols, b[q], e));
    }
    return 0;
}

static int col_h5_reader_frame_read(col_h5_reader *r, long k, col_frame *fr, col_err *e)
{
    memset(fr, 0, sizeof *fr);
    const size_t nt = r->nt;
    if (nt == 0) return COL_FAIL_INPUT(e, "%s: no complete frame", r->path);
    const long kk = k < 0 ? (long)nt + k : k;
    if (kk < 0 || kk >= (long)nt)
        return COL_FAIL_INPUT(e, "%s: frame %ld does not exist (the run has %zu frames: 0..%zu, or -1 for the last)",
                        r->path, k, nt, nt - 1);
    const int64_t o0 = r->off[kk], o1 = r->off[kk + 1];
    if (o0 < 0 || o1 < o0 || (hsize_t)o1 > r->rows)
        return COL_FAIL(e, "%s: /frames/offset[%ld..%ld] = %lld, %lld: not the rows of a frame (the /cells datasets have "
                           "%llu)", r->path, kk, kk + 1, (long long)o0, (long long)o1, (unsigned long long)r->rows);
    void *b[NFRAME] = {0};
    if (read_cells(r, (hsize_t)o0, (hsize_t)(o1 - o0), b, e)) {
        for (int q = 0; q < NFRAME; q++) free(b[q]);
        return col_err_push(e, __func__, __LINE__);
    }
    for (int64_t i = 0; i < o1 - o0; i++) { /* what every reader of a frame relies on */
        const double *p = (const double *)b[0] + 2 * i, a = ((const double *)b[1])[i];
        const unsigned ty = ((const uint8_t *)b[2])[i];
        if (!(isfinite(p[0]) && isfinite(p[1]) && isfinite(a) && a > 0 && a < 1e6 && ty <= 1)) {
            COL_FAIL(e, "%s: frame %ld, row %lld of /cells: position (%g, %g), radius %g, type %u: expected a finite "
                        "position, a radius in (0, 1e6) a and type 0 or 1", r->path, kk, (long long)(o0 + i), p[0], p[1], a, ty);
            for (int q = 0; q < NFRAME; q++) free(b[q]);
            return -1;
        }
    }
    *fr = r->par;
    fr->scene = NULL;
    fr->index = (size_t)kk;
    fr->nframes = nt;
    fr->t = r->times[kk];
    fr->n = (size_t)(o1 - o0);
    for (int q = 0; q < NFRAME; q++) col_frame_set(fr, q, b[q]);
    if (r->par.scene && !(fr->scene = strdup(r->par.scene))) {
        col_frame_free(fr);
        return (COL_FAIL(e, "out of memory"), e->status = 1, -1); /* a failure while running, not the file's */
    }
    return 0;
}

void col_h5_reader_close(col_h5_reader *r)
{
    if (!r) return;
    for (int q = 0; q < NFRAME; q++)
        if (r->cells[q] >= 0) H5Dclose(r->cells[q]);
    if (r->file >= 0) H5Fclose(r->file);
    free(r->times);
    free(r->off);
    free(r->steps);
    free(r->par.scene);
    free(r->path);
    free(r);
}

int col_h5_read_frame(const char *path, long k, col_frame *fr, col_err *e)
{
    memset(fr, 0, sizeof *fr);
    col_h5_reader *r;
    COL_TRY(e, col_h5_reader_open(&r, path, e));
    const int rc = col_h5_reader_frame(r, k, fr, e);
    col_h5_reader_close(r);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}



static int col_h5_read_scene_read(const char *path, char **source, char **overrides, col_err *e)
{
    *source = *overrides = NULL;
    hid_t f;
    COL_TRY(e, col_h5i_open_read(path, &f, e));
    const h5obj fo = {f, path, "/"};
    int has_source = 0, has_overrides = 0;
    int rc = col_h5i_attr_exists(fo, "scene_source", &has_source, e) ||
             col_h5i_attr_exists(fo, "scene_overrides", &has_overrides, e);
    if (rc) rc = -1;
    else if (!has_source || !has_overrides)
        rc = COL_FAIL(e, "%s: no 'scene_source'/'scene_overrides' attributes: not a colony run", path);
    else
        rc = col_h5i_read_str_attr(fo, "scene_source", source, e) ||
             col_h5i_read_str_attr(fo, "scene_overrides", overrides, e);
    H5Fclose(f);
    if (rc) {
        free(*source), free(*overrides);
        *source = *overrides = NULL;
        return col_err_push(e, __func__, __LINE__);
    }
    return 0;
}

static int col_h5_frames_read(const char *path, double **times, size_t *n, col_err *e)
{
    *times = NULL, *n = 0;
    hid_t f;
    COL_TRY(e, col_h5i_open_read(path, &f, e));
    const h5obj fo = {f, path, "/"};
    const int rc = !col_h5i_exists(fo, "/frames/time")
                       ? COL_FAIL(e, "%s: no /frames/time: not a colony run", path)
                       : col_h5i_read_all(fo, "/frames/time", H5T_NATIVE_DOUBLE, sizeof(double), n, NULL,
                                          (void **)times, e) ||
                             times_check(path, "/frames/time", *times, *n, e);
    H5Fclose(f);
    if (rc) free(*times), *times = NULL, *n = 0;
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

static int col_h5_read_table_read(const char *path, const char *const *names, const size_t *widths, int k, unsigned optional,
                      double **out, size_t *rows, col_err *e)
{
    for (int q = 0; q < k; q++) out[q] = NULL;
    *rows = 0;
    hid_t f;
    COL_TRY(e, col_h5i_open_read(path, &f, e));
    const h5obj fo = {f, path, "/"};
    int rc = 0, first = -1;
    for (int q = 0; q < k && !rc; q++) {
        if (!col_h5i_exists(fo, names[q])) {
            if (!(optional >> q & 1)) rc = COL_FAIL_INPUT(e, "%s: no dataset %s (was it asked for in [output]?)", path, names[q]);
            continue;
        }
        size_t n = 0, w = 0;
        rc = col_h5i_read_all(fo, names[q], H5T_NATIVE_DOUBLE, sizeof(double), &n, &w, (void **)&out[q], e);
        if (!rc && w != widths[q])
            rc = COL_FAIL(e, "%s:%s has %zu values a row, expected %zu", path, names[q], w, widths[q]);
        else if (!rc && first >= 0 && n != *rows)
            rc = COL_FAIL(e, "%s:%s has %zu rows, %s has %zu: companion datasets of one table must agree", path, names[q],
                          n, names[first], *rows);
        else if (!rc && first < 0)
            first = q, *rows = n;
        if (!rc && out[q] && is_time(names[q])) rc = times_check(path, names[q], out[q], n, e);
    }
    H5Fclose(f);
    if (rc) {
        for (int q = 0; q < k; q++) free(out[q]), out[q] = NULL;
        *rows = 0;
        return col_err_push(e, __func__, __LINE__);
    }
    return 0;
}

int col_offsets_check(const double *off, size_t n, size_t rows, const char *what, col_err *e)
{
    for (size_t k = 0; k < n; k++) {
        const double prev = k ? off[k - 1] : 0;
        if (!(off[k] == floor(off[k]) && off[k] >= prev && off[k] <= (double)rows && (k || off[0] == 0)))
            return COL_FAIL(e, "%s[%zu] = %g: offsets must start at 0, not decrease, and stay within the %zu rows they index",
                            what, k, off[k], rows);
    }
    return 0;
}

int col_h5_part_keep(const char *part, col_err *e)
{
    col_h5_reader *rd = NULL;
    col_err ie;
    size_t frames = 0;
    if (col_h5_reader_open(&rd, part, &ie) == 0) frames = col_h5_reader_nframes(rd);
    col_h5_reader_close(rd);
    if (!frames) return 0;
    COL_FAIL(e, "%s exists: the file of a run that was killed, with %zu complete frames (continue it with colony run "
                "--restart %s, or remove it to start afresh)", part, frames, part);
    return 1;
}

static int col_h5_read_offsets_read(const char *path, const char *name, size_t rows, double **off, size_t *n, col_err *e)
{
    const size_t w1[1] = {1};
    const char *const names[1] = {name};
    COL_TRY(e, col_h5_read_table(path, names, w1, 1, 0, off, n, e));
    const size_t l = strlen(path) + strlen(name) + 2;
    char *what = malloc(l);
    if (what) snprintf(what, l, "%s:%s", path, name);
    const int bad = col_offsets_check(*off, *n, rows, what ? what : name, e);
    free(what);
    if (bad) {
        free(*off), *off = NULL, *n = 0;
        return col_err_push(e, __func__, __LINE__);
    }
    return 0;
}

static int col_h5_read_dataset_read(const char *path, const char *name, double **data, size_t *n, size_t *width, col_err *e)
{
    *data = NULL, *n = 0, *width = 1;
    hid_t f;
    COL_TRY(e, col_h5i_open_read(path, &f, e));
    const h5obj fo = {f, path, "/"};
    const int rc = !col_h5i_exists(fo, name)
                       ? COL_FAIL_INPUT(e, "%s: no dataset %s (was it asked for in [output]?)", path, name)
                       : col_h5i_read_all(fo, name, H5T_NATIVE_DOUBLE, sizeof(double), n, width, (void **)data, e);
    H5Fclose(f);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

static int col_h5_read_status_read(const char *path, char *status, size_t n, col_err *e)
{
    if (n) *status = 0;
    hid_t f;
    COL_TRY(e, col_h5i_open_read(path, &f, e));
    const h5obj fo = {f, path, "/run/status"};
    char *buf = calloc(STATUS_LEN + 1, 1);
    h5op op = {0};
    hid_t d = H5I_INVALID_HID, ft = H5I_INVALID_HID, t = H5I_INVALID_HID;
    if (!buf) {
        H5Fclose(f);
        return (COL_FAIL(e, "%s: out of memory", __func__), e->status = 1, -1); /* a failure while running, not the file's */
    }
    RUN(&op, "H5Dopen2", d = H5Dopen2(f, "/run/status", H5P_DEFAULT));
    RUN(&op, "H5Dget_type", ft = H5Dget_type(d));
    int ok = !op.call && H5Tget_class(ft) == H5T_STRING && !H5Tis_variable_str(ft) && H5Tget_size(ft) <= STATUS_LEN;
    if (!op.call && ok) {
        RUN(&op, "H5Tcopy", t = H5Tcopy(H5T_C_S1));
        RUN(&op, "H5Tset_size", H5Tset_size(t, STATUS_LEN + 1));
        RUN(&op, "H5Tset_strpad", H5Tset_strpad(t, H5T_STR_NULLTERM));
        RUN(&op, "H5Dread", H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf));
    }
    if (t >= 0) H5Tclose(t);
    if (ft >= 0) H5Tclose(ft);
    if (d >= 0) H5Dclose(d);
    H5Fclose(f);
    int rc = 0;
    if (op.call) rc = H5OP_FAIL(&op, fo, NULL);
    else if (!ok) rc = COL_FAIL(e, "%s: /run/status is not a fixed-length string of at most %d bytes", path, STATUS_LEN);
    else snprintf(status, n, "%s", buf);
    free(buf);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

/* The readers' entry points: a file that cannot be read as a run is the user's input, exit status 2 (unless the
 * cause set another) */
int col_h5_reader_open(col_h5_reader **rp, const char *path, col_err *e)
{
    if (!col_h5_reader_open_read(rp, path, e)) return 0;
    if (e && !e->status) e->status = 2;
    return -1;
}

int col_h5_reader_frame(col_h5_reader *r, long k, col_frame *fr, col_err *e)
{
    if (!col_h5_reader_frame_read(r, k, fr, e)) return 0;
    if (e && !e->status) e->status = 2;
    return -1;
}

int col_h5_read_scene(const char *path, char **source, char **overrides, col_err *e)
{
    if (!col_h5_read_scene_read(path, source, overrides, e)) return 0;
    if (e && !e->status) e->status = 2;
    return -1;
}

int col_h5_frames(const char *path, double **times, size_t *n, col_err *e)
{
    if (!col_h5_frames_read(path, times, n, e)) return 0;
    if (e && !e->status) e->status = 2;
    return -1;
}

int col_h5_read_table(const char *path, const char *const *names, const size_t *widths, int k, unsigned optional,
                      double **out, size_t *rows, col_err *e)
{
    if (!col_h5_read_table_read(path, names, widths, k, optional, out, rows, e)) return 0;
    if (e && !e->status) e->status = 2;
    return -1;
}

int col_h5_read_offsets(const char *path, const char *name, size_t rows, double **off, size_t *n, col_err *e)
{
    if (!col_h5_read_offsets_read(path, name, rows, off, n, e)) return 0;
    if (e && !e->status) e->status = 2;
    return -1;
}

int col_h5_read_dataset(const char *path, const char *name, double **data, size_t *n, size_t *width, col_err *e)
{
    if (!col_h5_read_dataset_read(path, name, data, n, width, e)) return 0;
    if (e && !e->status) e->status = 2;
    return -1;
}

int col_h5_read_status(const char *path, char *status, size_t n, col_err *e)
{
    if (!col_h5_read_status_read(path, status, n, e)) return 0;
    if (e && !e->status) e->status = 2;
    return -1;
}

int col_h5_read_history(const char *path, double *wall_s, int64_t *parts, col_err *e)
{
    *wall_s = 0, *parts = 1; /* a file from before colony kept them: one part, its wall time unknown (0) */
    hid_t f;
    COL_TRY(e, col_h5i_open_read(path, &f, e));
    int rc = 0;
    const hid_t g = H5Gopen2(f, "/run", H5P_DEFAULT);
    if (g >= 0) {
        const h5obj o = {g, path, "/run"};
        int has = 0;
        if (!rc) rc = col_h5i_attr_exists(o, "wall_s", &has, e);
        if (!rc && has) rc = col_h5i_read_attr(o, "wall_s", H5T_NATIVE_DOUBLE, wall_s, e);
        if (!rc) rc = col_h5i_attr_exists(o, "parts", &has, e);
        if (!rc && has) rc = col_h5i_read_attr(o, "parts", H5T_NATIVE_INT64, parts, e);
        H5Gclose(g);
    } else {
        H5Eclear2(H5E_DEFAULT);
    }
    H5Fclose(f);
    if (!rc && (!(*wall_s >= 0) || !isfinite(*wall_s) || *parts < 1))
        rc = COL_FAIL_INPUT(e, "%s:/run: wall_s = %g and parts = %lld: expected a time >= 0 and a count >= 1", path, *wall_s,
                            (long long)*parts);
    if (rc && e && !e->status) e->status = 2;
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}
