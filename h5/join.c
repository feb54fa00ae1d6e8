/* colony join: one file from a run and its continuations (colony run --restart writes each into a file of
 * its own, never into the run it reads). Each part supersedes the one before from its restart point on:
 *   frames    a part's frames up to and including its successor's first step S (the successor's first
 *             frame, the restored state, is dropped when the part has a frame at S: that one was written
 *             with the rates of the uninterrupted run), then the successor's; /cells, /restart and
 *             /profiles rows follow their frames, and the offsets are recomputed
 *   series    a part's samples at steps <= S, then the successor's after S
 *   divisions a part's rows born before the successor's start time (divisions of the steps it took again)
 *   the rest  /checkpoint, /run/status and the root attributes are the last part's
 * so a killed run, restarted from its last frame and joined, is the uninterrupted run's file, dataset for
 * dataset (tests/test_join.sh). Datasets are copied with their own types, chunking, filters and attributes,
 * in blocks of rows; the output is written as OUT.part and renamed when complete. */
#include "schema.h"
#include "sim/outfile.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BLOCK_BYTES ((size_t)8 << 20) /* rows are copied in blocks of about this size */

/* One part of the chain, and which of its rows the joined file keeps. */
typedef struct part {
    const char *path;
    hid_t f;
    size_t nt;                 /* complete frames */
    int64_t *off, *poff, *step; /* frame offsets into /cells and /profiles (T+1), frame steps (T) */
    double *time;
    size_t keep, skip;         /* frames [skip, keep) are kept */
    int64_t last_series_step;  /* series rows with step <= this (INT64_MAX: all); first_series_step: > this */
    int64_t first_series_step;
    double div_before;         /* division rows with time < this (INFINITY: all) */
} part;

static int read_i64(const part *p, const char *name, int64_t **v, size_t *n, col_err *e)
{
    const h5obj fo = {p->f, p->path, "/"};
    if (!col_h5i_exists(fo, name)) return COL_FAIL(e, "%s: no %s: not a colony run", p->path, name);
    return col_h5i_read_all(fo, name, H5T_NATIVE_INT64, sizeof(int64_t), n, NULL, (void **)v, e);
}

static int load_part(part *p, col_err *e)
{
    const h5obj fo = {p->f, p->path, "/"};
    size_t nt = 0, no = 0, ns = 0, np = 0;
    COL_TRY(e, col_h5i_read_all(fo, "/frames/time", H5T_NATIVE_DOUBLE, sizeof(double), &nt, NULL, (void **)&p->time, e));
    COL_TRY(e, read_i64(p, "/frames/offset", &p->off, &no, e));
    COL_TRY(e, read_i64(p, "/frames/step", &p->step, &ns, e));
    if (no < nt + 1) nt = no ? no - 1 : 0; /* a killed run: the frames whose offsets were written */
    if (ns < nt) nt = ns;
    size_t k = 0;
    while (k < nt && p->off[0] == 0 && p->off[k + 1] >= p->off[k]) k++;
    p->nt = k;
    if (col_h5i_exists(fo, "/profiles/offset")) {
        COL_TRY(e, read_i64(p, "/profiles/offset", &p->poff, &np, e));
        if (np < p->nt + 1) return COL_FAIL(e, "%s:/profiles/offset has %zu entries, expected %zu (one per frame and one)",
                                            p->path, np, p->nt + 1);
        for (size_t q = 0; q < p->nt; q++)
            if (p->poff[0] != 0 || p->poff[q + 1] < p->poff[q])
                return COL_FAIL(e, "%s:/profiles/offset[%zu..%zu] = %lld, %lld: not the bins of a frame", p->path, q, q + 1,
                                (long long)p->poff[q], (long long)p->poff[q + 1]);
    }
    if (p->nt == 0) return COL_FAIL(e, "%s: no complete frame", p->path);
    p->keep = p->nt;
    p->last_series_step = INT64_MAX;
    p->first_series_step = INT64_MIN;
    p->div_before = INFINITY;
    return 0;
}

/* The same run? The parameters and seed every part of a chain shares. */
static int same_run(const part *a, const part *b, col_err *e)
{
    static const char *const names[] = {"theta1", "theta2", "seed", "chi"};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        double x = 0, y = 0;
        COL_TRY(e, col_h5i_read_attr((h5obj){a->f, a->path, "/"}, names[i], H5T_NATIVE_DOUBLE, &x, e));
        COL_TRY(e, col_h5i_read_attr((h5obj){b->f, b->path, "/"}, names[i], H5T_NATIVE_DOUBLE, &y, e));
        if (x != y)
            return COL_FAIL(e, "%s is not a continuation of %s: its %s is %.17g, not %.17g", b->path, a->path, names[i],
                            y, x);
    }
    return 0;
}

/* Where part b (the successor of a) takes over: a keeps its frames up to b's first step S. */
static int link_parts(part *a, part *b, col_err *e)
{
    COL_TRY(e, same_run(a, b, e));
    const int64_t S = b->step[0];
    int64_t ck = -1;
    const h5obj g = {H5Gopen2(a->f, "/checkpoint", H5P_DEFAULT), a->path, "/checkpoint"};
    if (g.id >= 0) {
        const int rc = col_h5i_read_attr(g, "step", H5T_NATIVE_INT64, &ck, e);
        H5Gclose(g.id);
        COL_TRY(e, rc);
    } else {
        H5Eclear2(H5E_DEFAULT);
    }
    size_t k = 0;
    while (k < a->nt && a->step[k] <= S) k++;
    if (k == 0 || (a->step[k - 1] != S && ck != S))
        return COL_FAIL(e, "%s is not a continuation of %s: it starts at step %lld, which is neither a frame of %s "
                           "(steps %lld .. %lld) nor its checkpoint (step %lld); give the parts in the order they "
                           "were run", b->path, a->path, (long long)S, a->path, (long long)a->step[0],
                        (long long)a->step[a->nt - 1], (long long)ck);
    if (a->keep > k) a->keep = k;
    if (a->step[k - 1] == S) b->skip = 1; /* the same state: a's frame carries the uninterrupted run's rates */
    a->last_series_step = S;
    b->first_series_step = S;
    a->div_before = b->time[0];
    return 0;
}

/* ---------- copying ---------- */

/* How a dataset's rows are kept. */
enum { ROWS_FRAMES, ROWS_CELLS, ROWS_BINS, ROWS_SERIES, ROWS_DIVISIONS, ROWS_CELL_OFFSET, ROWS_BIN_OFFSET };

static int row_kind(const char *group, const char *name)
{
    if (!strcmp(group, "/frames")) return !strcmp(name, "offset") ? ROWS_CELL_OFFSET : ROWS_FRAMES;
    if (!strcmp(group, "/cells")) return ROWS_CELLS;
    if (!strcmp(group, "/restart")) return !strcmp(name, "scalars") ? ROWS_FRAMES : ROWS_CELLS;
    if (!strcmp(group, "/profiles"))
        return !strcmp(name, "offset") ? ROWS_BIN_OFFSET : !strcmp(name, "centre") ? ROWS_FRAMES : ROWS_BINS;
    if (!strcmp(group, "/series")) return ROWS_SERIES;
    return ROWS_DIVISIONS;
}

/* Rows [*r0, *r1) of part p's dataset of this kind. */
static int row_range(const part *p, int kind, hsize_t *r0, hsize_t *r1, col_err *e)
{
    switch (kind) {
    case ROWS_FRAMES: *r0 = p->skip, *r1 = p->keep; return 0;
    case ROWS_CELLS: *r0 = (hsize_t)p->off[p->skip], *r1 = (hsize_t)p->off[p->keep]; return 0;
    case ROWS_BINS: *r0 = (hsize_t)p->poff[p->skip], *r1 = (hsize_t)p->poff[p->keep]; return 0;
    default: break;
    }
    /* series and divisions: by their step or time column, which the writer keeps in order */
    const int series = kind == ROWS_SERIES;
    const h5obj fo = {p->f, p->path, "/"};
    const char *col = series ? "/series/step" : "/divisions/time";
    void *v = NULL;
    size_t n = 0;
    COL_TRY(e, col_h5i_read_all(fo, col, series ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE, 8, &n, NULL, &v, e));
    /* A killed part can end in rows that were extended but never written (zeros: its last flush was cut
     * short); the writer keeps the column in order, so the rows end where the order breaks. */
    size_t a = 0, b = n;
    if (series) {
        const int64_t *s = v;
        while (a < n && s[a] <= p->first_series_step && (a == 0 || s[a] > s[a - 1])) a++;
        b = a;
        while (b < n && s[b] <= p->last_series_step && (b == 0 || s[b] > s[b - 1])) b++;
    } else {
        const double *t = v;
        b = 0;
        while (b < n && t[b] < p->div_before && (b == 0 || t[b] >= t[b - 1])) b++;
    }
    free(v);
    *r0 = a, *r1 = b;
    return 0;
}

/* Copy every attribute of src to dst. */
static herr_t copy_attr(hid_t src, const char *name, const H5A_info_t *info, void *dst_)
{
    (void)info;
    const hid_t dst = *(const hid_t *)dst_;
    hid_t a = H5Aopen(src, name, H5P_DEFAULT), t = H5Aget_type(a), sp = H5Aget_space(a), b = H5I_INVALID_HID;
    herr_t rc = -1;
    const hssize_t n = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
    const size_t sz = t >= 0 ? H5Tget_size(t) : 0;
    void *buf = n >= 0 && sz ? calloc((size_t)(n ? n : 1), sz) : NULL;
    if (buf && H5Aread(a, t, buf) >= 0 && (b = H5Acreate2(dst, name, t, sp, H5P_DEFAULT, H5P_DEFAULT)) >= 0 &&
        H5Awrite(b, t, buf) >= 0)
        rc = 0;
    if (buf && t >= 0 && H5Tis_variable_str(t) > 0) H5Dvlen_reclaim(t, sp, H5P_DEFAULT, buf);
    free(buf);
    if (b >= 0) H5Aclose(b);
    if (sp >= 0) H5Sclose(sp);
    if (t >= 0) H5Tclose(t);
    if (a >= 0) H5Aclose(a);
    return rc;
}

static int copy_attrs(hid_t src, hid_t dst, h5obj named, col_err *e)
{
    hsize_t idx = 0;
    if (H5Aiterate2(src, H5_INDEX_NAME, H5_ITER_INC, &idx, copy_attr, &dst) < 0)
        return col_h5i_fail(e, __func__, __LINE__, "H5Aiterate2", named, NULL);
    return 0;
}

/* Append rows [r0, r1) of src (rank 1 or 2) to dst at row *at, in blocks. */
static int append_rows(hid_t src, hid_t dst, hid_t type, hsize_t w, hsize_t r0, hsize_t r1, hsize_t *at, h5obj o,
                       col_err *e)
{
    const size_t rowb = H5Tget_size(type) * (size_t)w;
    hsize_t block = (hsize_t)(BLOCK_BYTES / (rowb ? rowb : 1));
    if (block == 0) block = 1;
    if (block > r1 - r0) block = r1 - r0 ? r1 - r0 : 1; /* a small table gets a small buffer, not 8 MB */
    void *buf = malloc((size_t)block * rowb + rowb);
    if (!buf) return COL_FAIL(e, "out of memory copying %s", o.path);
    int rc = 0;
    for (hsize_t r = r0; r < r1 && !rc; r += block) {
        const hsize_t n = r1 - r < block ? r1 - r : block;
        hsize_t start[2] = {r, 0}, count[2] = {n, w}, dims[2] = {*at + n, w}, dstart[2] = {*at, 0};
        const int rank = w > 1 ? 2 : 1;
        h5op op = {0};
        hid_t fs = H5I_INVALID_HID, ms = H5I_INVALID_HID, ds = H5I_INVALID_HID;
        RUN(&op, "H5Dget_space", fs = H5Dget_space(src));
        RUN(&op, "H5Sselect_hyperslab", H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL));
        RUN(&op, "H5Screate_simple", ms = H5Screate_simple(rank, count, NULL));
        RUN(&op, "H5Dread", H5Dread(src, type, ms, fs, H5P_DEFAULT, buf));
        RUN(&op, "H5Dset_extent", H5Dset_extent(dst, dims));
        RUN(&op, "H5Dget_space", ds = H5Dget_space(dst));
        RUN(&op, "H5Sselect_hyperslab", H5Sselect_hyperslab(ds, H5S_SELECT_SET, dstart, NULL, count, NULL));
        RUN(&op, "H5Dwrite", H5Dwrite(dst, type, ms, ds, H5P_DEFAULT, buf));
        if (ds >= 0) H5Sclose(ds);
        if (ms >= 0) H5Sclose(ms);
        if (fs >= 0) H5Sclose(fs);
        if (op.call) rc = H5OP_FAIL(&op, o, NULL);
        *at += n;
    }
    free(buf);
    return rc;
}

/* The joined offsets: each part's kept frames, shifted to follow the rows before them. */
static int write_offsets(hid_t dst, const part *parts, int np, int bins, h5obj o, col_err *e)
{
    size_t total = 1;
    for (int q = 0; q < np; q++) total += parts[q].keep - parts[q].skip;
    int64_t *v = malloc(total * sizeof *v);
    if (!v) return COL_FAIL(e, "out of memory");
    size_t k = 0;
    v[k++] = 0;
    for (int q = 0; q < np; q++) {
        const int64_t *off = bins ? parts[q].poff : parts[q].off;
        const int64_t base = v[k - 1] - off[parts[q].skip];
        for (size_t j = parts[q].skip + 1; j <= parts[q].keep; j++) v[k++] = base + off[j];
    }
    hsize_t dims[1] = {total};
    int rc = 0;
    if (H5Dset_extent(dst, dims) < 0 || H5Dwrite(dst, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0)
        rc = col_h5i_fail(e, __func__, __LINE__, "H5Dwrite", o, NULL);
    free(v);
    return rc;
}

/* The dataset group/name of the last part, joined from every part into out. */
static int join_dataset(hid_t out, const part *parts, int np, const char *group, const char *name, col_err *e)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", group, name);
    const part *last = &parts[np - 1];
    const h5obj lo = {H5Dopen2(last->f, path, H5P_DEFAULT), last->path, path};
    if (lo.id < 0) return col_h5i_fail(e, __func__, __LINE__, "H5Dopen2", lo, NULL);
    hid_t type = H5Dget_type(lo.id), dcpl = H5Dget_create_plist(lo.id), sp = H5Dget_space(lo.id), d = H5I_INVALID_HID;
    hsize_t dims[2] = {0, 1}, maxd[2] = {H5S_UNLIMITED, 1};
    const int rank = col_h5i_space_dims(sp, dims, 2);
    int rc = 0;
    if (type < 0 || dcpl < 0 || rank < 1 || rank > 2) {
        rc = COL_FAIL_INPUT(e, "%s:%s: not a dataset of rows (rank %d)", last->path, path, rank);
    } else {
        const hsize_t w = rank == 2 ? dims[1] : 1;
        hsize_t zero[2] = {0, w};
        maxd[1] = w;
        hid_t s0 = H5Screate_simple(rank, zero, maxd);
        d = H5Dcreate2(out, path, type, s0, H5P_DEFAULT, dcpl, H5P_DEFAULT);
        H5Sclose(s0);
        const h5obj o = {d, "the joined file", path};
        if (d < 0) rc = col_h5i_fail(e, __func__, __LINE__, "H5Dcreate2", o, NULL);
        if (!rc) rc = copy_attrs(lo.id, d, o, e);
        const int kind = row_kind(group, name);
        for (int q = 0; q < np && !rc && (kind == ROWS_BINS || kind == ROWS_BIN_OFFSET); q++)
            if (!parts[q].poff) rc = COL_FAIL_INPUT(e, "%s has /profiles datasets but no /profiles/offset", parts[q].path);
        if (!rc && (kind == ROWS_CELL_OFFSET || kind == ROWS_BIN_OFFSET)) {
            rc = write_offsets(d, parts, np, kind == ROWS_BIN_OFFSET, o, e);
        } else {
            hsize_t at = 0;
            for (int q = 0; q < np && !rc; q++) {
                const h5obj so = {H5Dopen2(parts[q].f, path, H5P_DEFAULT), parts[q].path, path};
                if (so.id < 0) {
                    H5Eclear2(H5E_DEFAULT);
                    rc = COL_FAIL_INPUT(e, "%s has no %s, which %s has: the parts store different data ([output] "
                                     "changed between them?)", parts[q].path, path, last->path);
                    break;
                }
                hsize_t r0 = 0, r1 = 0, sd[3] = {0, 1, 1};
                const hid_t ss = H5Dget_space(so.id), st = H5Dget_type(so.id);
                const int srank = ss >= 0 ? H5Sget_simple_extent_ndims(ss) : -1;
                if (srank >= 1 && srank <= 2) H5Sget_simple_extent_dims(ss, sd, NULL);
                if (srank != rank || (rank == 2 && sd[1] != w) || st < 0 || H5Tget_class(st) != H5Tget_class(type))
                    rc = COL_FAIL_INPUT(e, "%s:%s has rank %d, %llu values a row, or another type, where %s has rank %d and %llu",
                                  parts[q].path, path, srank, (unsigned long long)(srank == 2 ? sd[1] : 1), last->path, rank,
                                  (unsigned long long)w);
                if (ss >= 0) H5Sclose(ss);
                if (st >= 0) H5Tclose(st);
                if (!rc) rc = row_range(&parts[q], kind, &r0, &r1, e);
                if (!rc && r1 > r0) rc = append_rows(so.id, d, type, w, r0, r1, &at, so, e);
                H5Dclose(so.id);
            }
        }
    }
    if (d >= 0) H5Dclose(d);
    if (sp >= 0) H5Sclose(sp);
    if (dcpl >= 0) H5Pclose(dcpl);
    if (type >= 0) H5Tclose(type);
    H5Dclose(lo.id);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

typedef struct names {
    char **v;
    size_t n, cap;
} names;

static herr_t collect(hid_t g, const char *name, const H5L_info_t *info, void *ctx)
{
    (void)g, (void)info;
    names *ns = ctx;
    if (ns->n == ns->cap) {
        const size_t c = ns->cap ? 2 * ns->cap : 32;
        char **v = realloc(ns->v, c * sizeof *v);
        if (!v) return -1;
        ns->v = v, ns->cap = c;
    }
    return (ns->v[ns->n++] = strdup(name)) ? 0 : -1;
}

static void names_free(names *ns)
{
    for (size_t i = 0; i < ns->n; i++) free(ns->v[i]);
    free(ns->v);
}

/* Every group of the last part: the row groups joined dataset by dataset, the others copied whole. */
static int join_groups(hid_t out, const part *parts, int np, col_err *e)
{
    const part *last = &parts[np - 1];
    static const char *const row_groups[] = {"/frames", "/cells", "/restart", "/profiles", "/series", "/divisions"};
    names top = {0};
    if (H5Literate(last->f, H5_INDEX_NAME, H5_ITER_INC, NULL, collect, &top) < 0)
        return col_h5i_fail(e, __func__, __LINE__, "H5Literate", (h5obj){last->f, last->path, "/"}, NULL);
    int rc = 0;
    for (size_t i = 0; i < top.n && !rc; i++) {
        char group[256];
        snprintf(group, sizeof group, "/%s", top.v[i]);
        int rows = 0;
        for (size_t j = 0; j < sizeof row_groups / sizeof *row_groups; j++) rows |= !strcmp(group, row_groups[j]);
        if (!rows) { /* /checkpoint, /run: the last part's */
            if (H5Ocopy(last->f, group, out, group, H5P_DEFAULT, H5P_DEFAULT) < 0)
                rc = col_h5i_fail(e, __func__, __LINE__, "H5Ocopy", (h5obj){last->f, last->path, group}, NULL);
            continue;
        }
        const hid_t sg = H5Gopen2(last->f, group, H5P_DEFAULT);
        hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
        H5Pset_obj_track_times(gcpl, 0);
        const hid_t dg = sg >= 0 ? H5Gcreate2(out, group, H5P_DEFAULT, gcpl, H5P_DEFAULT) : H5I_INVALID_HID;
        H5Pclose(gcpl);
        names ds = {0};
        if (sg < 0 || dg < 0) rc = col_h5i_fail(e, __func__, __LINE__, "H5Gcreate2", (h5obj){out, "the joined file", group}, NULL);
        if (!rc) rc = copy_attrs(sg, dg, (h5obj){dg, "the joined file", group}, e);
        if (!rc && H5Literate(sg, H5_INDEX_NAME, H5_ITER_INC, NULL, collect, &ds) < 0)
            rc = col_h5i_fail(e, __func__, __LINE__, "H5Literate", (h5obj){sg, last->path, group}, NULL);
        for (size_t j = 0; j < ds.n && !rc; j++) rc = join_dataset(out, parts, np, group, ds.v[j], e);
        names_free(&ds);
        if (dg >= 0) H5Gclose(dg);
        if (sg >= 0) H5Gclose(sg);
    }
    names_free(&top);
    return rc;
}

int col_h5_join(const char *const *paths, int np, const char *out, col_h5_join_info *info, col_err *e)
{
    COL_TRY(e, col_init(e));
    if (np < 1) return COL_FAIL(e, "nothing to join");
    part *parts = calloc((size_t)np, sizeof *parts);
    if (!parts) return COL_FAIL(e, "out of memory");
    col_out co; /* written as OUT.part, renamed when complete (sim/outfile.h) */
    if (col_out_begin(&co, out, col_h5_part_keep, e)) {
        free(parts);
        return col_err_push(e, __func__, __LINE__);
    }
    const char *tmp = co.part;
    hid_t o = H5I_INVALID_HID;
    int rc = 0;
    for (int q = 0; q < np && !rc; q++) {
        parts[q].path = paths[q];
        parts[q].f = H5I_INVALID_HID;
        rc = col_h5i_open_read(paths[q], &parts[q].f, e) || load_part(&parts[q], e);
    }
    for (int q = 0; q + 1 < np && !rc; q++) rc = link_parts(&parts[q], &parts[q + 1], e);
    if (rc && !e->status) e->status = 2; /* parts that cannot be read, or are not one run's: the user's input */
    if (!rc) {
        hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
        H5Pset_obj_track_times(fcpl, 0);
        o = H5Fcreate(tmp, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
        H5Pclose(fcpl);
        if (o < 0) rc = col_h5i_fail(e, __func__, __LINE__, "H5Fcreate", (h5obj){H5I_INVALID_HID, tmp, NULL}, NULL);
    }
    if (!rc) rc = copy_attrs(parts[np - 1].f, o, (h5obj){o, tmp, "/"}, e);
    if (!rc) rc = join_groups(o, parts, np, e);
    if (info && !rc) {
        memset(info, 0, sizeof *info);
        for (int q = 0; q < np; q++) info->frames += parts[q].keep - parts[q].skip;
        info->t_end = parts[np - 1].time[parts[np - 1].nt - 1];
    }
    if (o >= 0 && H5Fclose(o) < 0 && !rc) rc = col_h5i_fail(e, __func__, __LINE__, "H5Fclose", (h5obj){H5I_INVALID_HID, tmp, NULL}, NULL);
    if (rc) col_out_abort(&co); /* an earlier file of that name stays as it was */
    else rc = col_out_commit(&co, e);
    for (int q = 0; q < np; q++) {
        if (parts[q].f >= 0) H5Fclose(parts[q].f);
        free(parts[q].off), free(parts[q].poff), free(parts[q].step), free(parts[q].time);
    }
    free(parts);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}
