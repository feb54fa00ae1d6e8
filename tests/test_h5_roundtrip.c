/* Round trip of the HDF5 output (h5/writer.c, h5/checkpoint.c): build a small state by hand, write
 * frames, series samples, divisions and a checkpoint, close, reopen with the HDF5 API and compare every
 * dataset with what was in memory (float64 exactly), plus offsets, root attributes, /run/status, the
 * division rows, units on every dataset, no timestamps, and byte-identical files from identical runs; then
 * read it back through the library (the frame reader, the checkpoint) and read damaged copies (HDF5's
 * reason in the message).
 * Prints one line per check and "N passed, M failed" at the end; exit status is non-zero on failure. */
#include "api/run.h"

#include <hdf5.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int npass, nfail;

#define STATUS_PROBE 512 /* a long status (the field holds 4096 bytes) */

static int check(int ok, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int check(int ok, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    printf("%s: ", ok ? "PASS" : "FAIL");
    vprintf(fmt, ap);
    printf("\n");
    va_end(ap);
    if (ok) npass++;
    else nfail++;
    return ok;
}

#define DIE(...)                                                                                   \
    do {                                                                                           \
        fprintf(stderr, __VA_ARGS__);                                                              \
        fprintf(stderr, "\n");                                                                     \
        exit(2);                                                                                   \
    } while (0)

static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) DIE("out of memory");
    return p;
}

static void *dup_mem(const void *p, size_t n)
{
    void *q = xmalloc(n);
    if (n) memcpy(q, p, n);
    return q;
}

/* ---------- what was in memory ---------- */

typedef struct frame_rec {
    double t;
    int64_t step;
    size_t n;
    double *x, *y, *a, *vx, *vy, *d, *da;
    uint8_t *type;
    int64_t *id, *clone;
    int32_t *gen;
    size_t nb;
    double *lo, *hi, *count, *ovl, *vel, *rad, *sxx, *sxy, *syy, *p;
    double cx, cy;
} frame_rec;

typedef struct expect {
    frame_rec fr[8];
    size_t nfr;
    /* series */
    size_t nser;
    double ser_t[16], ser_size[16], ser_area[16];
    int64_t ser_step[16], ser_N[16], ser_ntot[16];
    /* divisions */
    size_t ndiv;
    double div_t[64], div_x[64], div_y[64];
    int64_t div_id[64], div_parent[64];
    int32_t div_gen[64];
} expect;

static void rec_frame(expect *X, const col_sim *s, double width)
{
    frame_rec *f = &X->fr[X->nfr++];
    const size_t n = s->n;
    f->t = s->t;
    f->step = s->step;
    f->n = n;
#define D(fld, src) f->fld = dup_mem(s->src, n * sizeof *s->src)
    D(x, x); D(y, y); D(a, a); D(vx, vx); D(vy, vy); D(d, d); D(da, da);
    D(type, type); D(id, id); D(clone, clone); D(gen, gen);
#undef D
    col_profile p;
    memset(&p, 0, sizeof p);
    col_err e;
    if (col_profile_compute(s, width, &p, &e)) DIE("col_profile_compute: %s", e.msg);
    f->nb = p.nbins;
#define P(fld, src) f->fld = dup_mem(p.src, p.nbins * sizeof(double))
    P(lo, lo); P(hi, hi); P(count, count); P(ovl, overlap); P(vel, velocity); P(rad, radius);
    P(sxx, sxx); P(sxy, sxy); P(syy, syy); P(p, pressure);
#undef P
    f->cx = p.cx;
    f->cy = p.cy;
    col_profile_free(&p);
}

static void free_expect(expect *X)
{
    for (size_t k = 0; k < X->nfr; k++) {
        frame_rec *f = &X->fr[k];
        void *ptrs[] = {f->x, f->y, f->a, f->vx, f->vy, f->d, f->da, f->type, f->id, f->clone, f->gen,
                        f->lo, f->hi, f->count, f->ovl, f->vel, f->rad, f->sxx, f->sxy, f->syy, f->p};
        for (size_t i = 0; i < sizeof ptrs / sizeof *ptrs; i++) free(ptrs[i]);
    }
}

static void rec_series(expect *X, const col_sim *s)
{
    size_t i = X->nser++;
    X->ser_t[i] = s->t;
    X->ser_step[i] = s->step;
    X->ser_N[i] = (int64_t)col_count_active(s);
    X->ser_ntot[i] = (int64_t)s->n;
    X->ser_size[i] = s->geometry == COL_GEOM_CHANNEL ? col_length_L(s) : col_radius_R(s);
    X->ser_area[i] = col_area(s);
}

static void rec_divlog(expect *X, const col_sim *s)
{
    for (size_t k = 0; k < s->divlog.n; k++) {
        size_t i = X->ndiv++;
        X->div_t[i] = s->divlog.time[k];
        X->div_x[i] = s->divlog.x[k];
        X->div_y[i] = s->divlog.y[k];
        X->div_id[i] = s->divlog.id[k];
        X->div_parent[i] = s->divlog.parent[k];
        X->div_gen[i] = s->divlog.gen[k];
    }
}

/* ---------- reading back ---------- */

static int exists(hid_t f, const char *path)
{
    /* check each link along the path */
    char buf[256];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1;; p++) {
        if (*p == '/' || *p == 0) {
            char c = *p;
            *p = 0;
            if (H5Lexists(f, buf, H5P_DEFAULT) <= 0) return 0;
            *p = c;
            if (!c) return 1;
        }
    }
}

/* Read a whole dataset as mtype; returns rows (dims[0]) and fills cols (1 for rank 1); NULL if absent. */
static void *read_ds(hid_t f, const char *path, hid_t mtype, size_t *rows, size_t *cols, int *rank_out)
{
    *rows = *cols = 0;
    if (!exists(f, path)) return NULL;
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    if (d < 0) return NULL;
    hid_t sp = H5Dget_space(d);
    hsize_t dims[4] = {0, 0, 0, 0};
    int rank = H5Sget_simple_extent_ndims(sp);
    H5Sget_simple_extent_dims(sp, dims, NULL);
    *rank_out = rank;
    *rows = rank >= 1 ? dims[0] : 1;
    *cols = rank >= 2 ? dims[1] : 1;
    size_t sz = H5Tget_size(mtype);
    void *buf = xmalloc(*rows * *cols * sz);
    if ((*rows * *cols) != 0 && H5Dread(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0) {
        free(buf);
        buf = NULL;
    }
    H5Sclose(sp);
    H5Dclose(d);
    return buf;
}

static int attr_double(hid_t loc, const char *name, double *v)
{
    if (H5Aexists(loc, name) <= 0) return -1;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    int rc = H5Aread(a, H5T_NATIVE_DOUBLE, v) < 0 ? -1 : 0;
    H5Aclose(a);
    return rc;
}

static int attr_int64(hid_t loc, const char *name, int64_t *v)
{
    if (H5Aexists(loc, name) <= 0) return -1;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    int rc = H5Aread(a, H5T_NATIVE_INT64, v) < 0 ? -1 : 0;
    H5Aclose(a);
    return rc;
}

/* Variable-length string attribute into buf; -1 if absent or not a vlen string. */
static int attr_string(hid_t loc, const char *name, char *buf, size_t n)
{
    buf[0] = 0;
    if (H5Aexists(loc, name) <= 0) return -1;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    hid_t ft = H5Aget_type(a);
    int rc = -1;
    if (H5Tget_class(ft) == H5T_STRING && H5Tis_variable_str(ft) > 0) {
        hid_t mt = H5Tcopy(H5T_C_S1);
        H5Tset_size(mt, H5T_VARIABLE);
        H5Tset_cset(mt, H5Tget_cset(ft));
        char *p = NULL;
        if (H5Aread(a, mt, &p) >= 0 && p) {
            snprintf(buf, n, "%s", p);
            H5free_memory(p);
            rc = 0;
        }
        H5Tclose(mt);
    }
    H5Tclose(ft);
    H5Aclose(a);
    return rc;
}

/* Read first, then check (check's arguments would otherwise be evaluated in unspecified order). */
#define CHECK_ATTR(readcall, cond, ...)                                                            \
    do {                                                                                           \
        int rc_ = (readcall);                                                                      \
        check(rc_ == 0 && (cond), __VA_ARGS__);                                                    \
    } while (0)

/* ---------- comparisons ---------- */

static int eq_f64(const double *a, const double *b, size_t n, size_t stride_b, size_t off_b)
{
    for (size_t i = 0; i < n; i++) {
        double x = a[i], y = b[i * stride_b + off_b];
        if (memcmp(&x, &y, sizeof x) != 0) return 0; /* bit-exact (also NaN-safe) */
    }
    return 1;
}

static int eq_i64(const int64_t *a, const int64_t *b, size_t n)
{
    return n == 0 || memcmp(a, b, n * sizeof *a) == 0;
}

/* Compare one per-row double field of all frames with the concatenated dataset column. */
static void check_cells_f64(const char *cn, hid_t f, const char *path, const expect *X, size_t off_field,
                            size_t col, size_t ncols, size_t M)
{
    size_t rows, cols;
    int rank = 0;
    double *buf = read_ds(f, path, H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
    if (!check(buf != NULL, "[%s] %s exists and reads", cn, path)) return;
    check(rows == M && cols == ncols && rank == (ncols > 1 ? 2 : 1), "[%s] %s shape (%zu x %zu), want (%zu x %zu)",
          cn, path, rows, cols, M, ncols);
    int ok = rows == M && cols == ncols;
    size_t r = 0;
    for (size_t k = 0; k < X->nfr && ok; k++) {
        const frame_rec *fr = &X->fr[k];
        const double *src = *(double *const *)((const char *)fr + off_field);
        ok = eq_f64(src, buf + r * ncols, fr->n, ncols, col);
        r += fr->n;
    }
    check(ok, "[%s] %s%s values equal memory in every frame (bit-exact)", cn, path,
          ncols > 1 ? (col ? " column 1" : " column 0") : "");
    free(buf);
}

static void check_profile_f64(const char *cn, hid_t f, const char *path, const expect *X, size_t off_field,
                              size_t B)
{
    size_t rows, cols;
    int rank = 0;
    double *buf = read_ds(f, path, H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
    if (!check(buf != NULL, "[%s] %s exists and reads", cn, path)) return;
    check(rows == B && cols == 1 && rank == 1, "[%s] %s shape (%zu), want (%zu)", cn, path, rows, B);
    int ok = rows == B;
    size_t r = 0;
    for (size_t k = 0; k < X->nfr && ok; k++) {
        const frame_rec *fr = &X->fr[k];
        const double *src = *(double *const *)((const char *)fr + off_field);
        ok = eq_f64(src, buf + r, fr->nb, 1, 0);
        r += fr->nb;
    }
    check(ok, "[%s] %s values equal col_profile_compute in every frame (bit-exact)", cn, path);
    free(buf);
}

typedef struct visit_ctx {
    int ndatasets, missing_units, timestamps, not_chunked;
    char first_bad[256];
} visit_ctx;

static herr_t visit_cb(hid_t obj, const char *name, const H5O_info_t *info, void *vc)
{
    visit_ctx *c = vc;
    if (info->atime || info->mtime || info->ctime || info->btime) {
        if (!c->timestamps) snprintf(c->first_bad, sizeof c->first_bad, "timestamp on /%s", name);
        c->timestamps++;
    }
    if (info->type != H5O_TYPE_DATASET) return 0;
    c->ndatasets++;
    if (H5Aexists_by_name(obj, name, "units", H5P_DEFAULT) <= 0 ||
        H5Aexists_by_name(obj, name, "description", H5P_DEFAULT) <= 0) {
        if (!c->missing_units) snprintf(c->first_bad, sizeof c->first_bad, "no units/description on /%s", name);
        c->missing_units++;
    }
    if (strcmp(name, "run/status") != 0) {
        hid_t d = H5Dopen2(obj, name, H5P_DEFAULT);
        hid_t dcpl = H5Dget_create_plist(d);
        hid_t sp = H5Dget_space(d);
        hsize_t dims[2], maxd[2];
        H5Sget_simple_extent_dims(sp, dims, maxd);
        /* the offsets are the frames' commit records: uncompressed, rewritten in place (h5/writer.c) */
        const int plain = strcmp(name, "frames/offset") == 0 || strcmp(name, "profiles/offset") == 0;
        int ok = H5Pget_layout(dcpl) == H5D_CHUNKED && H5Pget_nfilters(dcpl) == (plain ? 0 : 2) &&
                 maxd[0] == H5S_UNLIMITED;
        if (ok && !plain) {
            unsigned flags, cd[8];
            size_t ncd = 8;
            H5Z_filter_t f0 = H5Pget_filter2(dcpl, 0, &flags, &ncd, cd, 0, NULL, NULL);
            ncd = 8;
            H5Z_filter_t f1 = H5Pget_filter2(dcpl, 1, &flags, &ncd, cd, 0, NULL, NULL);
            ok = f0 == H5Z_FILTER_SHUFFLE && f1 == H5Z_FILTER_DEFLATE && ncd >= 1 && cd[0] == 4;
        }
        if (!ok) {
            if (!c->not_chunked)
                snprintf(c->first_bad, sizeof c->first_bad, "/%s not chunked, extendible, with shuffle + deflate 4 "
                         "(offsets: without)", name);
            c->not_chunked++;
        }
        H5Sclose(sp);
        H5Pclose(dcpl);
        H5Dclose(d);
    }
    return 0;
}

/* ---------- one case ---------- */

typedef struct kase {
    const char *name;
    int channel;
    const char *status;
} kase;

static void fill_scene(col_scene *sc, const kase *k)
{
    memset(sc, 0, sizeof *sc);
    static char path[256];
    snprintf(path, sizeof path, "tests/%s.scene", k->name);
    sc->path = path; /* the test's scene is not freed (col_scene_free): its texts are literals too */
    sc->text = k->channel ? "[model]\ntheta1 = 0.01\ntheta2 = 1\n[geometry]\ntype = channel\nwidth = 10\n"
                          : "[model]\ntheta1 = 0.01\ntheta2 = 1\n[geometry]\ntype = free\n";
    sc->theta1 = 0.01;
    sc->theta2 = 1;
    sc->geometry = k->channel ? COL_GEOM_CHANNEL : COL_GEOM_FREE;
    sc->width = k->channel ? 10 : 0;
    sc->has_medium = 1;
    sc->beta = 0.5;
    sc->seed = k->channel ? 18446744073709551557ull : 7; /* a seed above 2^63 checks the uint64 type */
    sc->dt_auto = !k->channel;
    sc->dt = k->channel ? 1e-3 : 0;
    snprintf(sc->integrator, sizeof sc->integrator, "euler");
    sc->t_end = 1;
    sc->fields = COL_FIELD_VELOCITY | COL_FIELD_OVERLAP | COL_FIELD_GENERATION | COL_FIELD_GROWTH;
    sc->profiles = COL_PROF_OVERLAP | COL_PROF_VELOCITY | COL_PROF_STRESS | COL_PROF_RADIUS;
    sc->profile_width = k->channel ? 0 : 0.5;
}

static void must(int rc, const char *what, const col_err *e)
{
    if (rc) DIE("%s failed: %s", what, e->msg);
}

static void build_sim(col_sim *s, const col_scene *sc, int channel)
{
    col_err e;
    must(col_sim_init(s, sc->theta1, sc->theta2, sc->beta, sc->geometry, sc->width, sc->seed, &e), "col_sim_init", &e);
    if (channel) {
        const double cells[][3] = {{0.7, 0.7, 0.7}, {2.0, 0.69, 0.71}, {3.3, 0.75, 0.72},
                                   {9.6, 0.7, 0.7}, {5.0, 1.6, 0.8}};
        for (size_t i = 0; i < sizeof cells / sizeof *cells; i++)
            if (col_sim_add(s, cells[i][0], cells[i][1], cells[i][2], COL_ACTIVE, -1, &e) < 0) DIE("%s", e.msg);
        if (col_sim_add(s, 2.5, 2.6, 1.0, COL_PASSIVE, -1, &e) < 0) DIE("%s", e.msg);
        if (col_sim_add(s, 4.0, 2.9, COL_A_DAUGHTER, COL_PASSIVE, -1, &e) < 0) DIE("%s", e.msg);
    } else {
        const double cells[][3] = {{0, 0, 0.7}, {1.3, 0.1, 0.72}, {-0.6, 1.2, 0.75}, {-0.5, -1.2, 0.8}};
        for (size_t i = 0; i < sizeof cells / sizeof *cells; i++)
            if (col_sim_add(s, cells[i][0], cells[i][1], cells[i][2], COL_ACTIVE, -1, &e) < 0) DIE("%s", e.msg);
        for (int k = 0; k < 6; k++) {
            double th = 2 * M_PI * k / 6;
            if (col_sim_add(s, 3.0 * cos(th), 3.0 * sin(th), k % 2 ? 1.0 : COL_A_DAUGHTER, COL_PASSIVE, -1, &e) < 0)
                DIE("%s", e.msg);
        }
    }
    s->dt = 1e-3;
}

static void move(col_sim *s, double amount)
{
    for (size_t i = 0; i < s->n; i++) {
        s->x[i] += amount * (double)(i + 1) / 7.0;
        s->y[i] += 0.5 * amount;
    }
    col_sim_wrap(s);
    s->rates_valid = 0;
}

/* Index of the k-th active cell (col_forces may sort the cells into grid order, so indices move). */
static size_t nth_active(const col_sim *s, int k)
{
    for (size_t i = 0; i < s->n; i++)
        if (s->type[i] == COL_ACTIVE && k-- == 0) return i;
    DIE("fewer active cells than expected");
    return 0;
}

/* A frame as the run driver writes one (api/run.c write_frame): the profiles computed first, the division
 * log cleared after (the writer only writes). */
static int frame(col_h5 *h, col_sim *s, const col_scene *sc, col_err *e)
{
    static col_profile p;
    if (sc->profiles && col_profile_compute(s, col_h5_profile_width(h), &p, e)) return -1;
    if (col_h5_frame(h, s, sc->profiles ? &p : NULL, e)) return -1;
    col_divlog_clear(s);
    return 0;
}

/* Write the case's file; fills X with what was in memory. Returns the final state in *s. */
static void write_case(const kase *k, const char *path, col_scene *sc, col_sim *s, expect *X)
{
    col_err e;
    memset(X, 0, sizeof *X);
    fill_scene(sc, k);
    build_sim(s, sc, k->channel);
    const double width = sc->profile_width > 0 ? sc->profile_width : col_profile_default_width(s);
    must(col_forces(s, &e), "col_forces", &e);
    col_h5 *h = NULL;
    must(col_h5_create(&h, path, sc, s, &e), "col_h5_create", &e);

    /* frame 0 */
    rec_series(X, s);
    must(col_h5_series(h, s, &e), "col_h5_series", &e);
    rec_frame(X, s, width);
    rec_divlog(X, s);
    must(frame(h, s, sc, &e), "col_h5_frame", &e);

    /* frame 1: moved, one division */
    move(s, 0.05);
    s->t += 0.5;
    s->step += 500;
    s->a[nth_active(s, 0)] = 1.05;
    if (col_divide(s, &e) != 1) DIE("col_divide: expected 1 division: %s", e.msg);
    must(col_forces(s, &e), "col_forces", &e);
    rec_series(X, s);
    must(col_h5_series(h, s, &e), "col_h5_series", &e);
    s->t += 0.25;
    rec_series(X, s);
    must(col_h5_series(h, s, &e), "col_h5_series", &e);
    rec_frame(X, s, width);
    rec_divlog(X, s);
    must(frame(h, s, sc, &e), "col_h5_frame", &e);
    must(col_h5_checkpoint(h, s, &e), "col_h5_checkpoint", &e);

    /* frame 2: moved, two divisions */
    move(s, -0.03);
    s->t += 0.5;
    s->step += 500;
    s->a[nth_active(s, 1)] = 1.01;
    s->a[nth_active(s, 2)] = 1.2;
    if (col_divide(s, &e) != 2) DIE("col_divide: expected 2 divisions: %s", e.msg);
    must(col_forces(s, &e), "col_forces", &e);
    rec_series(X, s);
    must(col_h5_series(h, s, &e), "col_h5_series", &e);
    rec_frame(X, s, width);
    rec_divlog(X, s);
    must(frame(h, s, sc, &e), "col_h5_frame", &e);
    check(col_h5_nframes(h) == 3, "[%s] col_h5_nframes = %zu, want 3", k->name, col_h5_nframes(h));

    /* after the last frame: one more division and a series sample; close must write both */
    s->t += 0.125;
    s->step += 125;
    s->a[nth_active(s, 3)] = 1.1;
    if (col_divide(s, &e) != 1) DIE("col_divide: expected 1 division: %s", e.msg);
    rec_divlog(X, s);
    rec_series(X, s);
    must(col_h5_series(h, s, &e), "col_h5_series", &e);
    must(col_h5_close(h, k->status, &e), "col_h5_close", &e);
}

static void check_case(const kase *k, const char *path, const col_scene *sc, const col_sim *s, const expect *X)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (!check(f >= 0, "[%s] reopen %s", k->name, path)) return;
    size_t rows, cols;
    int rank;
    const size_t T = X->nfr;
    size_t M = 0, B = 0;
    for (size_t i = 0; i < T; i++) M += X->fr[i].n, B += X->fr[i].nb;

    /* frames */
    double *ft = read_ds(f, "/frames/time", H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
    check(ft && rows == T && rank == 1, "[%s] /frames/time has %zu rows, want %zu", k->name, rows, T);
    int ok = ft && rows == T;
    for (size_t i = 0; ok && i < T; i++) ok = eq_f64(&X->fr[i].t, ft + i, 1, 1, 0);
    check(ok, "[%s] /frames/time values", k->name);
    int64_t *fs = read_ds(f, "/frames/step", H5T_NATIVE_INT64, &rows, &cols, &rank);
    ok = fs && rows == T;
    for (size_t i = 0; ok && i < T; i++) ok = fs[i] == X->fr[i].step;
    check(ok, "[%s] /frames/step values", k->name);
    int64_t *fn = read_ds(f, "/frames/n", H5T_NATIVE_INT64, &rows, &cols, &rank);
    ok = fn && rows == T;
    for (size_t i = 0; ok && i < T; i++) ok = fn[i] == (int64_t)X->fr[i].n;
    check(ok, "[%s] /frames/n values", k->name);
    int64_t *fo = read_ds(f, "/frames/offset", H5T_NATIVE_INT64, &rows, &cols, &rank);
    ok = fo && rows == T + 1 && fo[0] == 0;
    for (size_t i = 0; ok && i < T; i++) ok = fo[i + 1] - fo[i] == fn[i];
    check(ok, "[%s] /frames/offset has T+1 = %zu rows, starts at 0, steps by /frames/n", k->name, T + 1);
    check(fo && rows == T + 1 && fo[T] == (int64_t)M, "[%s] /frames/offset[T] = %lld = rows of /cells (%zu)",
          k->name, fo && rows == T + 1 ? (long long)fo[T] : -1LL, M);
    free(ft), free(fs), free(fn), free(fo);

    /* cells */
#define OFF(fld) offsetof(frame_rec, fld)
    check_cells_f64(k->name, f, "/cells/position", X, OFF(x), 0, 2, M);
    check_cells_f64(k->name, f, "/cells/position", X, OFF(y), 1, 2, M);
    check_cells_f64(k->name, f, "/cells/radius", X, OFF(a), 0, 1, M);
    check_cells_f64(k->name, f, "/cells/velocity", X, OFF(vx), 0, 2, M);
    check_cells_f64(k->name, f, "/cells/velocity", X, OFF(vy), 1, 2, M);
    check_cells_f64(k->name, f, "/cells/overlap", X, OFF(d), 0, 1, M);
    check_cells_f64(k->name, f, "/cells/growth", X, OFF(da), 0, 1, M);
    {
        uint8_t *ty = read_ds(f, "/cells/type", H5T_NATIVE_UINT8, &rows, &cols, &rank);
        int64_t *id = read_ds(f, "/cells/id", H5T_NATIVE_INT64, &rows, &cols, &rank);
        size_t rid = rows;
        int64_t *cl = read_ds(f, "/cells/clone", H5T_NATIVE_INT64, &rows, &cols, &rank);
        size_t rcl = rows;
        int32_t *ge = read_ds(f, "/cells/generation", H5T_NATIVE_INT32, &rows, &cols, &rank);
        size_t rge = rows;
        int oty = ty != NULL, oid = id && rid == M, ocl = cl && rcl == M, oge = ge && rge == M;
        size_t r = 0;
        for (size_t i = 0; i < T; i++) {
            const frame_rec *fr = &X->fr[i];
            if (oty) oty = memcmp(ty + r, fr->type, fr->n) == 0;
            if (oid) oid = eq_i64(id + r, fr->id, fr->n);
            if (ocl) ocl = eq_i64(cl + r, fr->clone, fr->n);
            if (oge) oge = memcmp(ge + r, fr->gen, fr->n * sizeof(int32_t)) == 0;
            r += fr->n;
        }
        check(oty, "[%s] /cells/type values", k->name);
        check(oid, "[%s] /cells/id values", k->name);
        check(ocl, "[%s] /cells/clone values", k->name);
        check(oge, "[%s] /cells/generation values", k->name);
        free(ty), free(id), free(cl), free(ge);
    }

    /* profiles */
    int64_t *po = read_ds(f, "/profiles/offset", H5T_NATIVE_INT64, &rows, &cols, &rank);
    ok = po && rows == T + 1 && po[0] == 0 && po[T] == (int64_t)B;
    for (size_t i = 0; ok && i < T; i++) ok = po[i + 1] - po[i] == (int64_t)X->fr[i].nb;
    check(ok, "[%s] /profiles/offset: T+1 rows, bins per frame, last = %zu", k->name, B);
    free(po);
    check(B > 0, "[%s] profiles have bins (%zu)", k->name, B);
    check_profile_f64(k->name, f, "/profiles/lo", X, OFF(lo), B);
    check_profile_f64(k->name, f, "/profiles/hi", X, OFF(hi), B);
    check_profile_f64(k->name, f, "/profiles/count", X, OFF(count), B);
    check_profile_f64(k->name, f, "/profiles/overlap", X, OFF(ovl), B);
    check_profile_f64(k->name, f, "/profiles/velocity", X, OFF(vel), B);
    check_profile_f64(k->name, f, "/profiles/radius", X, OFF(rad), B);
    check_profile_f64(k->name, f, "/profiles/sigma_xx", X, OFF(sxx), B);
    check_profile_f64(k->name, f, "/profiles/sigma_xy", X, OFF(sxy), B);
    check_profile_f64(k->name, f, "/profiles/sigma_yy", X, OFF(syy), B);
    check_profile_f64(k->name, f, "/profiles/pressure", X, OFF(p), B);
#undef OFF
    double *pc = read_ds(f, "/profiles/centre", H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
    if (k->channel) {
        check(pc == NULL, "[%s] no /profiles/centre in the channel", k->name);
    } else {
        ok = pc && rows == T && cols == 2;
        for (size_t i = 0; ok && i < T; i++)
            ok = eq_f64(&X->fr[i].cx, pc + 2 * i, 1, 1, 0) && eq_f64(&X->fr[i].cy, pc + 2 * i + 1, 1, 1, 0);
        check(ok, "[%s] /profiles/centre (T x 2) = each frame's (cx, cy)", k->name);
    }
    free(pc);
    {
        hid_t g = H5Gopen2(f, "/profiles", H5P_DEFAULT);
        double bw = 0;
        char kind[64], centre[256];
        const double want_bw = sc->profile_width > 0 ? sc->profile_width : 1.0;
        CHECK_ATTR(attr_double(g, "bin_width", &bw), bw == want_bw, "[%s] /profiles bin_width = %g (want %g)",
              k->name, bw, want_bw);
        CHECK_ATTR(attr_string(g, "kind", kind, sizeof kind), strcmp(kind, k->channel ? "slabs" : "annuli") == 0,
              "[%s] /profiles kind = '%s'", k->name, kind);
        CHECK_ATTR(attr_string(g, "centre", centre, sizeof centre), centre[0], "[%s] /profiles centre = '%s'",
              k->name, centre);
        H5Gclose(g);
    }

    /* series */
    const size_t S = X->nser;
    double *st = read_ds(f, "/series/time", H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
    check(st && rows == S, "[%s] /series/time has %zu rows, want %zu (incl. one after the last frame)", k->name,
          rows, S);
    ok = st && rows == S && eq_f64(X->ser_t, st, S, 1, 0);
    check(ok, "[%s] /series/time values", k->name);
    const char *szname = k->channel ? "/series/L" : "/series/R";
    double *ss = read_ds(f, szname, H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
    check(ss && rows == S && eq_f64(X->ser_size, ss, S, 1, 0), "[%s] %s values", k->name, szname);
    check(!exists(f, k->channel ? "/series/R" : "/series/L"), "[%s] only %s among R/L", k->name, szname);
    double *sa = read_ds(f, "/series/area", H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
    check(sa && rows == S && eq_f64(X->ser_area, sa, S, 1, 0), "[%s] /series/area values", k->name);
    int64_t *sN = read_ds(f, "/series/N", H5T_NATIVE_INT64, &rows, &cols, &rank);
    check(sN && rows == S && eq_i64(X->ser_N, sN, S), "[%s] /series/N values", k->name);
    int64_t *sT = read_ds(f, "/series/n_total", H5T_NATIVE_INT64, &rows, &cols, &rank);
    check(sT && rows == S && eq_i64(X->ser_ntot, sT, S), "[%s] /series/n_total values", k->name);
    int64_t *sS = read_ds(f, "/series/step", H5T_NATIVE_INT64, &rows, &cols, &rank);
    check(sS && rows == S && eq_i64(X->ser_step, sS, S), "[%s] /series/step values", k->name);
    free(st), free(ss), free(sa), free(sN), free(sT), free(sS);

    /* divisions */
    const size_t V = X->ndiv;
    check(V == 8, "[%s] 4 divisions gave %zu daughter rows in memory (want 8)", k->name, V);
    double *vt = read_ds(f, "/divisions/time", H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
    check(vt && rows == V && eq_f64(X->div_t, vt, V, 1, 0), "[%s] /divisions/time: %zu rows (want %zu), values",
          k->name, rows, V);
    double *vp = read_ds(f, "/divisions/position", H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
    check(vp && rows == V && cols == 2 && eq_f64(X->div_x, vp, V, 2, 0) && eq_f64(X->div_y, vp, V, 2, 1),
          "[%s] /divisions/position (V x 2) values", k->name);
    int64_t *vi = read_ds(f, "/divisions/id", H5T_NATIVE_INT64, &rows, &cols, &rank);
    check(vi && rows == V && eq_i64(X->div_id, vi, V), "[%s] /divisions/id values", k->name);
    int64_t *vpa = read_ds(f, "/divisions/parent", H5T_NATIVE_INT64, &rows, &cols, &rank);
    check(vpa && rows == V && eq_i64(X->div_parent, vpa, V), "[%s] /divisions/parent values", k->name);
    int32_t *vg = read_ds(f, "/divisions/generation", H5T_NATIVE_INT32, &rows, &cols, &rank);
    check(vg && rows == V && memcmp(vg, X->div_gen, V * sizeof *vg) == 0, "[%s] /divisions/generation values",
          k->name);
    ok = vi && vpa && vg && rows == V;
    for (size_t i = 0; ok && i + 1 < V; i += 2) ok = vpa[i] == vpa[i + 1] && vi[i] != vi[i + 1] && vg[i] == 1;
    check(ok, "[%s] division rows come in daughter pairs with one parent, generation 1", k->name);
    free(vt), free(vp), free(vi), free(vpa), free(vg);

    /* checkpoint: the final state (written by close) */
    {
        const size_t n = s->n;
        double *kp = read_ds(f, "/checkpoint/position", H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
        check(kp && rows == n && cols == 2 && eq_f64(s->x, kp, n, 2, 0) && eq_f64(s->y, kp, n, 2, 1),
              "[%s] /checkpoint/position = final state (%zu cells)", k->name, n);
        double *kr = read_ds(f, "/checkpoint/radius", H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
        check(kr && rows == n && eq_f64(s->a, kr, n, 1, 0), "[%s] /checkpoint/radius", k->name);
        double *kb = read_ds(f, "/checkpoint/birth", H5T_NATIVE_DOUBLE, &rows, &cols, &rank);
        check(kb && rows == n && eq_f64(s->birth, kb, n, 1, 0), "[%s] /checkpoint/birth", k->name);
        uint8_t *kt = read_ds(f, "/checkpoint/type", H5T_NATIVE_UINT8, &rows, &cols, &rank);
        check(kt && rows == n && memcmp(kt, s->type, n) == 0, "[%s] /checkpoint/type", k->name);
        int64_t *ki = read_ds(f, "/checkpoint/id", H5T_NATIVE_INT64, &rows, &cols, &rank);
        check(ki && rows == n && eq_i64(s->id, ki, n), "[%s] /checkpoint/id", k->name);
        int64_t *kc = read_ds(f, "/checkpoint/clone", H5T_NATIVE_INT64, &rows, &cols, &rank);
        check(kc && rows == n && eq_i64(s->clone, kc, n), "[%s] /checkpoint/clone", k->name);
        int64_t *kpa = read_ds(f, "/checkpoint/parent", H5T_NATIVE_INT64, &rows, &cols, &rank);
        check(kpa && rows == n && eq_i64(s->parent, kpa, n), "[%s] /checkpoint/parent", k->name);
        int32_t *kg = read_ds(f, "/checkpoint/generation", H5T_NATIVE_INT32, &rows, &cols, &rank);
        check(kg && rows == n && memcmp(kg, s->gen, n * sizeof *kg) == 0, "[%s] /checkpoint/generation", k->name);
        free(kp), free(kr), free(kb), free(kt), free(ki), free(kc), free(kpa), free(kg);
        hid_t g = H5Gopen2(f, "/checkpoint", H5P_DEFAULT);
        double t = -1, dt = -1;
        int64_t step = -1, next_id = -1, nn = -1;
        CHECK_ATTR(attr_double(g, "t", &t), t == s->t, "[%s] /checkpoint t = %g (want %g)", k->name, t, s->t);
        CHECK_ATTR(attr_double(g, "dt", &dt), dt == s->dt, "[%s] /checkpoint dt = %g", k->name, dt);
        CHECK_ATTR(attr_int64(g, "step", &step), step == s->step, "[%s] /checkpoint step = %lld", k->name,
              (long long)step);
        CHECK_ATTR(attr_int64(g, "next_id", &next_id), next_id == s->next_id, "[%s] /checkpoint next_id = %lld",
              k->name, (long long)next_id);
        CHECK_ATTR(attr_int64(g, "n", &nn), nn == (int64_t)s->n, "[%s] /checkpoint n = %lld", k->name,
              (long long)nn);
        H5Gclose(g);
    }

    /* root attributes */
    {
        hid_t r = H5Gopen2(f, "/", H5P_DEFAULT);
        double v;
        char str[1024];
        CHECK_ATTR(attr_double(r, "theta1", &v), v == sc->theta1, "[%s] root theta1", k->name);
        CHECK_ATTR(attr_double(r, "theta2", &v), v == sc->theta2, "[%s] root theta2", k->name);
        CHECK_ATTR(attr_double(r, "beta", &v), v == sc->beta, "[%s] root beta (scene has a medium)", k->name);
        CHECK_ATTR(attr_double(r, "chi", &v), v == 0.5 / sqrt(sc->theta1), "[%s] root chi = %g", k->name, v);
        CHECK_ATTR(attr_double(r, "u0", &v), v == 1 / sqrt(sc->theta1), "[%s] root u0 = %g", k->name, v);
        CHECK_ATTR(attr_double(r, "d_c", &v), v == 1 / sc->theta2, "[%s] root d_c = %g", k->name, v);
        CHECK_ATTR(attr_string(r, "geometry", str, sizeof str), strcmp(str, k->channel ? "channel" : "free") == 0,
              "[%s] root geometry = '%s'", k->name, str);
        if (k->channel)
            CHECK_ATTR(attr_double(r, "width", &v), v == sc->width, "[%s] root width = %g", k->name, v);
        else
            check(H5Aexists(r, "width") == 0, "[%s] no root width in the free geometry", k->name);
        {
            uint64_t seed = 0;
            hid_t a = H5Aopen(r, "seed", H5P_DEFAULT);
            hid_t t = H5Aget_type(a);
            int is_u64 = H5Tget_class(t) == H5T_INTEGER && H5Tget_sign(t) == H5T_SGN_NONE && H5Tget_size(t) == 8;
            H5Aread(a, H5T_NATIVE_UINT64, &seed);
            H5Tclose(t);
            H5Aclose(a);
            check(is_u64 && seed == sc->seed, "[%s] root seed = %llu (uint64)", k->name, (unsigned long long)seed);
        }
        CHECK_ATTR(attr_double(r, "dt", &v), (sc->dt_auto ? isnan(v) : v == sc->dt), "[%s] root dt = %g",
              k->name, v);
        CHECK_ATTR(attr_string(r, "dt_mode", str, sizeof str), strcmp(str, sc->dt_auto ? "auto" : "fixed") == 0,
              "[%s] root dt_mode = '%s'", k->name, str);
        CHECK_ATTR(attr_string(r, "integrator", str, sizeof str), strcmp(str, "euler") == 0,
              "[%s] root integrator = '%s'", k->name, str);
        CHECK_ATTR(attr_string(r, "scene", str, sizeof str), strcmp(str, sc->text) == 0, "[%s] root scene text",
              k->name);
        CHECK_ATTR(attr_string(r, "scene_path", str, sizeof str), strcmp(str, sc->path) == 0,
              "[%s] root scene_path = '%s'", k->name, str);
        CHECK_ATTR(attr_string(r, "version", str, sizeof str), strcmp(str, COL_VERSION) == 0,
              "[%s] root version = '%s'", k->name, str);
        CHECK_ATTR(attr_string(r, "fields", str, sizeof str), strcmp(str, "velocity,overlap,generation,growth") == 0,
              "[%s] root fields = '%s'", k->name, str);
        CHECK_ATTR(attr_string(r, "profiles", str, sizeof str), strcmp(str, "overlap,velocity,stress,radius") == 0,
              "[%s] root profiles = '%s'", k->name, str);
        H5Gclose(r);
    }

    /* status */
    {
        hid_t d = H5Dopen2(f, "/run/status", H5P_DEFAULT);
        hid_t t = H5Dget_type(d);
        size_t sz = H5Tget_size(t);
        static char buf[8192];
        memset(buf, 0, sizeof buf);
        int ok2 = d >= 0 && H5Tget_class(t) == H5T_STRING && H5Tis_variable_str(t) == 0 && sz == 4096;
        if (ok2) ok2 = H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0;
        H5Tclose(t);
        H5Dclose(d);
        char want[4096];
        snprintf(want, sizeof want, "%s", k->status); /* truncated to 4095 bytes */
        check(ok2 && strcmp(buf, want) == 0, "[%s] /run/status = '%.40s%s' (%zu bytes, want %zu)", k->name, buf,
              strlen(buf) > 40 ? "..." : "", strlen(buf), strlen(want));
    }

    /* every object: units + description on datasets, no timestamps, chunked and compressed */
    {
        visit_ctx vc = {0};
        H5Ovisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, visit_cb, &vc);
        check(vc.ndatasets > 40, "[%s] %d datasets in the file", k->name, vc.ndatasets);
        check(vc.missing_units == 0, "[%s] every dataset has units and description%s%s", k->name,
              vc.missing_units ? ": " : "", vc.missing_units ? vc.first_bad : "");
        check(vc.timestamps == 0, "[%s] no object timestamps%s%s", k->name, vc.timestamps ? ": " : "",
              vc.timestamps ? vc.first_bad : "");
        check(vc.not_chunked == 0,
          "[%s] every array dataset is chunked and extendible, shuffle + deflate 4 (offsets uncompressed)%s%s",
              k->name, vc.not_chunked ? ": " : "", vc.not_chunked ? vc.first_bad : "");
    }
    H5Fclose(f);
}

/* A frame that fails half-way (profiles need current rates) leaves the file consistent: the next frame
 * overwrites the partial rows, and close after a failure still records the status and a readable file. */
static void test_failed_frame(const char *dir)
{
    char path[512];
    snprintf(path, sizeof path, "%s/failed.h5", dir);
    const kase k = {"failed", 0, "error: something broke"};
    col_scene sc;
    col_sim s;
    col_err e = {0};
    fill_scene(&sc, &k);
    build_sim(&s, &sc, 0);
    must(col_forces(&s, &e), "col_forces", &e);
    col_h5 *h = NULL;
    must(col_h5_create(&h, path, &sc, &s, &e), "col_h5_create", &e);
    {
        char part[600];
        snprintf(part, sizeof part, "%s.part", path);
        check(access(path, F_OK) != 0 && access(part, F_OK) == 0,
              "[failed] the file is written as OUT.part while open (renamed to OUT by col_h5_close)");
    }
    must(frame(h, &s, &sc, &e), "col_h5_frame", &e);
    s.a[nth_active(&s, 0)] = 1.05;
    if (col_divide(&s, &e) != 1) DIE("col_divide: %s", e.msg);
    /* rates not current: the frame's profiles fail, and nothing of it is written */
    int rc = frame(h, &s, &sc, &e);
    check(rc != 0 && strstr(e.msg, "col_forces") != NULL, "[failed] a frame without current rates fails: %s",
          e.msg);
    check(col_h5_nframes(h) == 1, "[failed] the failed frame is not counted (%zu frames)", col_h5_nframes(h));
    const size_t n1 = s.n;
    must(col_forces(&s, &e), "col_forces", &e);
    must(frame(h, &s, &sc, &e), "col_h5_frame after a failure", &e);
    s.a[nth_active(&s, 1)] = 1.05;
    if (col_divide(&s, &e) != 1) DIE("col_divide: %s", e.msg);
    s.x[0] += 0.1;
    move(&s, 0.01); /* invalidates the rates again */
    rc = frame(h, &s, &sc, &e);
    check(rc != 0, "[failed] the second failing frame fails too");
    const int crc = col_h5_close(h, k.status, &e);
    check(crc == 0, "[failed] close after a failed frame succeeds%s%s", crc ? ": " : "", crc ? e.msg : "");
    {
        char part[600];
        snprintf(part, sizeof part, "%s.part", path);
        check(access(path, F_OK) == 0 && access(part, F_OK) != 0, "[failed] closed, the file is under its name");
    }

    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (!check(f >= 0, "[failed] the file opens")) return;
    size_t rows, cols, rows_r;
    int rank;
    int64_t *off = read_ds(f, "/frames/offset", H5T_NATIVE_INT64, &rows, &cols, &rank);
    int64_t *fn = read_ds(f, "/frames/n", H5T_NATIVE_INT64, &rows_r, &cols, &rank);
    check(off && fn && rows == 3 && rows_r == 2 && off[1] == fn[0] && off[2] - off[1] == fn[1] &&
              fn[1] == (int64_t)n1,
          "[failed] 2 complete frames, offsets consistent, frame 1 holds the %zu cells of the retried frame", n1);
    double *rad = read_ds(f, "/cells/radius", H5T_NATIVE_DOUBLE, &rows_r, &cols, &rank);
    check(rad && off && rows == 3 && (int64_t)rows_r >= off[2], "[failed] /cells/radius has >= offset[-1] rows (%zu)",
          rows_r);
    int64_t *vid = read_ds(f, "/divisions/id", H5T_NATIVE_INT64, &rows, &cols, &rank);
    check(vid && rows == 4 && vid[0] != vid[2], "[failed] 2 divisions give 4 distinct daughter rows (%zu), none twice",
          rows);
    int64_t ckn = -1;
    hid_t g = H5Gopen2(f, "/checkpoint", H5P_DEFAULT);
    CHECK_ATTR(attr_int64(g, "n", &ckn), ckn == (int64_t)s.n, "[failed] close wrote the checkpoint (n = %lld)",
               (long long)ckn);
    H5Gclose(g);
    char buf[STATUS_PROBE] = {0};
    hid_t d = H5Dopen2(f, "/run/status", H5P_DEFAULT);
    hid_t t = H5Dget_type(d);
    H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    H5Tclose(t);
    H5Dclose(d);
    check(strcmp(buf, k.status) == 0, "[failed] /run/status = '%s'", buf);
    free(off), free(fn), free(rad), free(vid);
    H5Fclose(f);
    col_sim_free(&s);
    unlink(path);
}

/* Reading back through the library: the open-once reader against what was written and against
 * col_h5_read_frame, the checkpoint into a fresh state against the final state (every field of
 * COL_CELL_FIELDS it stores, the rest at their init values), and a damaged copy whose read fails with
 * HDF5's own reason in the message. */
static void test_readback(const kase *k, const char *path, const col_scene *sc, const col_sim *s, const expect *X)
{
    col_err e = {0};
    col_h5_reader *r = NULL;
    if (!check(col_h5_reader_open(&r, path, &e) == 0, "[%s] col_h5_reader_open%s%s", k->name, e.msg[0] ? ": " : "",
               e.msg))
        return;
    check(col_h5_reader_nframes(r) == X->nfr, "[%s] reader: %zu frames, want %zu", k->name,
          col_h5_reader_nframes(r), X->nfr);
    int ok = 1, same = 1;
    for (size_t q = 0; q < X->nfr && ok; q++) {
        const frame_rec *w = &X->fr[q];
        col_frame fr, fo;
        ok = col_h5_reader_frame(r, (long)q, &fr, &e) == 0;
        if (!ok) break;
        ok = fr.index == q && fr.nframes == X->nfr && fr.t == w->t && fr.n == w->n && fr.theta1 == sc->theta1 &&
             fr.channel == k->channel && eq_f64(w->x, fr.position, w->n, 2, 0) && eq_f64(w->y, fr.position, w->n, 2, 1) &&
             eq_f64(w->a, fr.radius, w->n, 1, 0) && !memcmp(w->type, fr.type, w->n) && eq_i64(w->id, fr.id, w->n) &&
             eq_i64(w->clone, fr.clone, w->n) && fr.velocity && eq_f64(w->vx, fr.velocity, w->n, 2, 0) &&
             fr.overlap && eq_f64(w->d, fr.overlap, w->n, 1, 0) && fr.generation &&
             !memcmp(w->gen, fr.generation, w->n * sizeof(int32_t)) && fr.scene && !strcmp(fr.scene, sc->text);
        if (col_h5_read_frame(path, (long)q, &fo, &e) == 0) {
            same = same && fo.n == fr.n && fo.t == fr.t && !memcmp(fo.position, fr.position, 2 * fr.n * sizeof(double)) &&
                   !memcmp(fo.radius, fr.radius, fr.n * sizeof(double)) && !strcmp(fo.scene, fr.scene);
            col_frame_free(&fo);
        } else {
            same = 0;
        }
        col_frame_free(&fr);
    }
    check(ok, "[%s] reader: every frame as written (cells, fields, parameters, scene)%s%s", k->name,
          ok ? "" : ": ", ok ? "" : e.msg);
    check(same, "[%s] col_h5_read_frame gives the reader's frames", k->name);
    col_frame fr;
    ok = col_h5_reader_frame(r, -1, &fr, &e) == 0 && fr.index == X->nfr - 1;
    if (ok) col_frame_free(&fr);
    check(ok, "[%s] reader: frame -1 is the last", k->name);
    ok = col_h5_reader_frame(r, (long)X->nfr, &fr, &e) != 0 && strstr(e.msg, "does not exist");
    check(ok, "[%s] reader: a frame past the end fails: %s", k->name, e.msg);
    col_h5_reader_close(r);

    /* the checkpoint: close wrote the final state */
    col_sim c;
    must(col_sim_init(&c, sc->theta1, sc->theta2, sc->beta, sc->geometry, sc->width, sc->seed, &e), "col_sim_init",
         &e);
    if (s->integrator) must(col_sim_set_integrator(&c, s->integrator, &e), "col_sim_set_integrator", &e);
    col_restart_point at;
    ok = col_h5_read_restart(path, COL_RESTART_LATEST, &c, &at, &e) == 0 && at.frame == -1;
    if (check(ok, "[%s] col_h5_read_restart: the latest point is the checkpoint close wrote%s%s", k->name,
              ok ? "" : ": ", ok ? "" : e.msg)) {
        const size_t n = s->n;
        int cells = c.n == n;
#define CMP1(m, ctype, kind, units, comment, flags, divlog, frames, init, ...)                       \
    for (size_t i = 0; cells && i < n; i++)                                                        \
        cells = ((flags) & COL_F_CKPT) ? !memcmp(&c.m[i], &s->m[i], sizeof *c.m) : c.m[i] == (ctype)(init);
#define CMP2(m, m2, ...) CMP1(m, __VA_ARGS__) CMP1(m2, __VA_ARGS__)
        COL_CELL_FIELDS(CMP1, CMP2)
#undef CMP1
#undef CMP2
        check(cells, "[%s] checkpoint read back: every stored cell field bit for bit, the rates zero", k->name);
        check(c.t == s->t && c.step == s->step && c.next_id == s->next_id && c.dt == s->dt &&
                  (!col_rkc_state_of(s) || col_rkc_state_of(&c)->margin == col_rkc_state_of(s)->margin) && c.nl.skin == s->nl.skin && c.nl.builds == s->nl.builds,
              "[%s] checkpoint read back: t, step, next_id, dt, margin, list skin and builds", k->name);
    }
    col_sim_free(&c);

    /* damage: a truncated copy, and a copy with a chunk of /cells/position overwritten */
    char bad[600];
    snprintf(bad, sizeof bad, "%s.bad.h5", path);
    FILE *in = fopen(path, "rb"), *out = fopen(bad, "wb");
    if (!in || !out) DIE("cannot copy %s", path);
    for (int ch, i = 0; (ch = fgetc(in)) != EOF && i < 4000; i++) fputc(ch, out);
    fclose(in), fclose(out);
    ok = col_h5_read_frame(bad, 0, &fr, &e) != 0 && strstr(e.msg, "HDF5: H5Fopen failed on ") &&
         strstr(e.msg, bad) && strstr(e.msg, "truncated");
    check(ok, "[%s] a truncated file: the message names the call, the file and HDF5's reason: %s", k->name, e.msg);
    ok = col_h5_read_restart(bad, COL_RESTART_LATEST, &c, &at, &e) != 0 && strstr(e.msg, "truncated");
    check(ok, "[%s] a truncated file: the checkpoint reader gives HDF5's reason: %s", k->name, e.msg);

    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT), d = H5Dopen2(f, "/cells/position", H5P_DEFAULT);
    haddr_t addr = 0;
    hsize_t size = 0, off[2];
    unsigned mask;
    hid_t fs = H5Dget_space(d);
    if (H5Dget_chunk_info(d, fs, 0, off, &mask, &addr, &size) < 0 || size < 32)
        DIE("H5Dget_chunk_info: %llu bytes", (unsigned long long)size);
    H5Sclose(fs), H5Dclose(d), H5Fclose(f);
    in = fopen(path, "rb"), out = fopen(bad, "wb");
    if (!in || !out) DIE("cannot copy %s", path);
    for (int ch; (ch = fgetc(in)) != EOF;) fputc(ch, out);
    fclose(in);
    fseek(out, (long)addr + 4, SEEK_SET);
    for (int i = 0; i < 24; i++) fputc(0xff, out);
    fclose(out);
    ok = col_h5_read_frame(bad, 0, &fr, &e) != 0 && strstr(e.msg, "HDF5: H5Dread failed on ") &&
         strstr(e.msg, ":/cells/position") && strstr(e.msg, "inflate");
    check(ok, "[%s] a damaged chunk: the message names the call, the dataset and HDF5's reason: %s", k->name,
          e.msg);
    unlink(bad);
}

static int same_bytes(const char *p, const char *q)
{
    FILE *a = fopen(p, "rb"), *b = fopen(q, "rb");
    int same = a && b;
    while (same) {
        int ca = fgetc(a), cb = fgetc(b);
        if (ca != cb) same = 0;
        if (ca == EOF) break;
    }
    if (a) fclose(a);
    if (b) fclose(b);
    return same;
}

int main(void)
{
    char dir[] = "/tmp/test_h5_roundtrip.XXXXXX";
    if (!mkdtemp(dir)) DIE("mkdtemp failed");
    /* the reproducible-builds convention: /run's provenance fixed (no wall time, host or clock), so that identical
     * runs give identical bytes (h5/writer.c, write_provenance; tests/test_join.sh checks the provenance itself) */
    setenv("SOURCE_DATE_EPOCH", "0", 1);
    char longstatus[400];
    memset(longstatus, 0, sizeof longstatus);
    snprintf(longstatus, sizeof longstatus, "error: ");
    for (size_t i = strlen(longstatus); i < 300; i++) longstatus[i] = (char)('a' + i % 26);
    const kase cases[] = {{"channel", 1, "t_end"}, {"free", 0, longstatus}};

    for (size_t c = 0; c < sizeof cases / sizeof *cases; c++) {
        const kase *k = &cases[c];
        char p1[512], p2[512];
        snprintf(p1, sizeof p1, "%s/%s_1.h5", dir, k->name);
        snprintf(p2, sizeof p2, "%s/%s_2.h5", dir, k->name);
        col_scene sc;
        col_sim s;
        expect *X = calloc(1, sizeof *X);
        if (!X) DIE("out of memory");
        write_case(k, p1, &sc, &s, X);
        check_case(k, p1, &sc, &s, X);
        test_readback(k, p1, &sc, &s, X);
        free_expect(X);
        col_sim_free(&s);
        /* the same run again: identical file, byte for byte */
        write_case(k, p2, &sc, &s, X);
        check(same_bytes(p1, p2), "[%s] two identical runs give byte-identical files", k->name);
        free_expect(X);
        col_sim_free(&s);
        free(X);
        unlink(p1);
        unlink(p2);
    }

    test_failed_frame(dir);

    /* failures: a path that cannot be created names the file; close(NULL) is harmless */
    {
        col_scene sc;
        col_sim s;
        col_err e = {0};
        fill_scene(&sc, &cases[0]);
        build_sim(&s, &sc, 1);
        col_h5 *h = (col_h5 *)&s; /* must be reset to NULL */
        int rc = col_h5_create(&h, "/nonexistent-dir/x/out.h5", &sc, &s, &e);
        check(rc != 0 && h == NULL && strstr(e.msg, "/nonexistent-dir/x/out.h5") && strstr(e.msg, "H5Fcreate"),
              "create in a missing directory fails naming the call and the file: %s", e.msg);
        check(col_h5_close(NULL, "t_end", &e) == 0, "col_h5_close(NULL) returns 0");
        col_sim_free(&s);
    }
    rmdir(dir);

    printf("%d passed, %d failed\n", npass, nfail);
    return nfail ? 1 : 0;
}
