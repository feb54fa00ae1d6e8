/* Restart points: /checkpoint holds the latest whole state (written when the run ends and every
 * checkpoint_wall seconds), and /restart makes every frame one too (written with the frame, complete with
 * it: a run killed anywhere restarts from its last complete frame). Both are written here and read back
 * here for a restart (colony run --restart) that continues bit for bit where the run stopped.
 *   datasets    every cell field with COL_F_CKPT (COL_CELL_FIELDS, sim/fields.h), and the
 *               Verlet list's reference state (nlist_position, nlist_radius): a restarted run then builds
 *               its lists, sorts its cells and so sums its forces exactly where the uninterrupted run does
 *   attributes  the scalars of CKPT_SCALARS (h5/schema.h): time, step, ids, the dt state, the
 *               stiffness estimate, the list's counters; every integrator's own (col_integrator.checkpoint:
 *               the RKC margin), and n
 *   /restart    per frame, rows per /frames/offset: the checkpoint's cell fields that /cells lacks
 *               (col_h5i_in_restart) and a row of /restart/scalars (the same scalars, as doubles, named by
 *               its attribute columns). The list's reference state is the frame's own cells: col_run
 *               rebuilds the list for every frame (nlist_valid 0: the grid path, no list)
 * Parameters and seed are the root attributes, and the restart takes them from the run's scene. */
#include "schema.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* the writer's derived scalars (k.* in CKPT_SCALARS) */
typedef struct ckpt_derived {
    int64_t nlist_valid, n;
} ckpt_derived;

#define PUT_F64(o, name, v) col_h5i_attr_f64(o, name, (double)(v), e)
#define PUT_I64(o, name, v) col_h5i_attr_i64(o, name, (int64_t)(v), e)

static int stored(int f)
{
    return (col_h5i_fields[f].flags & COL_F_CKPT) != 0;
}

/* The datasets go into the file in the order the format grew: the cell fields of its first version
 * (late = 0), the list's reference state, then the cell fields added later (late = 1, COL_F_LATE). */
static int in_pass(int f, int late)
{
    return stored(f) && !(col_h5i_fields[f].flags & COL_F_LATE) == !late;
}

int col_h5i_checkpoint_create(col_h5 *h, col_err *e)
{
    for (int late = 0; late <= 1; late++) {
        for (int f = 0; f < COL_NCELLFIELDS; f++)
            if (in_pass(f, late)) COL_TRY(e, col_h5i_make_ds(h, D_CKPT + f, e));
        if (late) break;
        COL_TRY(e, col_h5i_make_ds(h, D_K_NLPOS, e));
        COL_TRY(e, col_h5i_make_ds(h, D_K_NLRAD, e));
    }
    const h5obj o = col_h5i_obj(h, h->ckpt, "/checkpoint");
    COL_TRY(e, col_h5i_attr_str(o, "description",
                                "the latest checkpoint: the whole per-cell state (datasets) and the scalars t, "
                                "step, next_id, dt, dt_bound, dt_lambda, dt_last_step, dt_last_n, n "
                                "(attributes); parameters and seed are the root attributes. step = -1 and n = "
                                "0: none written yet (a run killed before it ended; restart from the scene)",
                                e));
    /* no checkpoint yet (the initial state is the scene's): step = -1 until col_h5_checkpoint or close */
#define UNSET(name, kind, value, unset, late, desc)                                                \
    if (!(late)) COL_TRY(e, PUT_##kind(o, #name, unset));
    CKPT_SCALARS(UNSET)
    CKPT_SCALARS_TAIL(UNSET)
#undef UNSET
    return 0;
}

/* Is the neighbour list's reference state s's, to be stored? */
static int nlist_ok(const col_sim *s)
{
    return s->nl.valid && s->nl.n == s->n;
}

/* The neighbour list's reference state: list builds (and so cell order and summation order) of a
 * restarted run then happen exactly where the uninterrupted run's do. */
static int put_nlist(col_h5 *h, const col_sim *s, col_err *e)
{
    const size_t n = s->n;
    const int ok = nlist_ok(s);
    COL_TRY(e, col_h5i_gather_xy(h, ok ? s->nl.x0 : s->x, ok ? s->nl.y0 : s->y, n, e));
    COL_TRY(e, col_h5i_put_rows(h, D_K_NLPOS, 0, n, h->xy, e));
    COL_TRY(e, col_h5i_put_rows(h, D_K_NLRAD, 0, n, ok ? s->nl.a0 : s->a, e));
    return 0;
}

int col_h5i_checkpoint_write(col_h5 *h, const col_sim *s, col_err *e)
{
    const size_t n = s->n;
    for (int late = 0; late <= 1; late++) {
        for (int f = 0; f < COL_NCELLFIELDS; f++)
            if (in_pass(f, late)) COL_TRY(e, col_h5i_put_field(h, D_CKPT + f, s, f, 0, n, e));
        if (!late) COL_TRY(e, put_nlist(h, s, e));
    }
    const ckpt_derived k = {nlist_ok(s), (int64_t)n};
    const h5obj o = col_h5i_obj(h, h->ckpt, "/checkpoint");
#define PUT(name, kind, value, ...) COL_TRY(e, PUT_##kind(o, #name, value));
    CKPT_SCALARS(PUT)
    const col_state_field *f;
    double vf = 0;
    int64_t vi = 0;
    for (size_t q = 0; (f = col_integrator_field(s, q, &vf, &vi)); q++) /* a method's own: its value or fallback */
        COL_TRY(e, f->type == COL_STATE_F64 ? PUT_F64(o, f->name, vf) : PUT_I64(o, f->name, vi));
    CKPT_SCALARS_TAIL(PUT)
#undef PUT
    h->ck.sim = s, h->ck.t = s->t, h->ck.step = s->step, h->ck.next_id = s->next_id, h->ck.n = n;
    return 0;
}

/* ---------- every frame a restart point ---------- */

#define MAX_SCALARS 64

/* The checkpoint's scalars of s in their order (CKPT_SCALARS, every integrator's own, the tail): names and
 * values as doubles (the integer ones exact: all below 2^53). Returns how many (only max are stored). */
static size_t scalar_row(const col_sim *s, const char **names, double *v, size_t max)
{
    const ckpt_derived k = {nlist_ok(s), (int64_t)s->n};
    size_t c = 0;
#define ROW(name, kind, value, ...)                                                                \
    if (c < max) names[c] = #name, v[c] = (double)(value);                                         \
    c++;
    CKPT_SCALARS(ROW)
    const col_state_field *f;
    double vf = 0;
    int64_t vi = 0;
    for (size_t q = 0; (f = col_integrator_field(s, q, &vf, &vi)); q++, c++)
        if (c < max) names[c] = f->name, v[c] = f->type == COL_STATE_F64 ? vf : (double)vi;
    CKPT_SCALARS_TAIL(ROW)
#undef ROW
    return c;
}

int col_h5i_restart_create(col_h5 *h, col_err *e)
{
    const char *names[MAX_SCALARS];
    double v[MAX_SCALARS];
    const size_t nc = scalar_row(h->sim, names, v, MAX_SCALARS);
    if (nc > MAX_SCALARS) return COL_FAIL(e, "%zu checkpoint scalars: raise MAX_SCALARS (%d)", nc, MAX_SCALARS);
    h->rst_cols = (int)nc;
    for (int f = 0; f < COL_NCELLFIELDS; f++)
        if (col_h5i_in_restart(f)) COL_TRY(e, col_h5i_make_ds(h, D_RST + f, e));
    COL_TRY(e, col_h5i_make_ds(h, D_R_SCALARS, e));
    char cols[MAX_SCALARS * 32] = "";
    for (size_t c = 0; c < nc; c++) {
        const size_t l = strlen(cols);
        snprintf(cols + l, sizeof cols - l, "%s%s", c ? "," : "", names[c]);
    }
    const h5obj o = col_h5i_obj(h, h->ds[D_R_SCALARS], col_h5i_specs[D_R_SCALARS].path);
    COL_TRY(e, col_h5i_attr_str(o, "columns", cols, e));
    return 0;
}

int col_h5i_restart_write(col_h5 *h, const col_sim *s, hsize_t cur, hsize_t f, col_err *e)
{
    for (int q = 0; q < COL_NCELLFIELDS; q++)
        if (col_h5i_in_restart(q)) COL_TRY(e, col_h5i_put_field(h, D_RST + q, s, q, cur, s->n, e));
    const char *names[MAX_SCALARS];
    double v[MAX_SCALARS];
    if (scalar_row(s, names, v, MAX_SCALARS) != (size_t)h->rst_cols)
        return COL_FAIL(e, "the checkpoint's scalars changed in number since the file was made");
    /* a list built elsewhere than at these cells (a continuation's first frame, restored from a checkpoint
     * taken between frames) would need its reference state stored too: such a frame is no restart point */
    if (nlist_ok(s) && (memcmp(s->nl.x0, s->x, s->n * sizeof *s->x) || memcmp(s->nl.y0, s->y, s->n * sizeof *s->y) ||
                        memcmp(s->nl.a0, s->a, s->n * sizeof *s->a)))
        for (int c = 0; c < h->rst_cols; c++)
            if (!strcmp(names[c], "nlist_valid")) v[c] = -1;
    COL_TRY(e, col_h5i_put_rows(h, D_R_SCALARS, f, 1, v, e));
    return 0;
}

int col_h5i_checkpoint_current(const col_h5 *h, const col_sim *s)
{
    return h->ck.sim == s && h->ck.t == s->t && h->ck.step == s->step && h->ck.next_id == s->next_id &&
           h->ck.n == s->n;
}

/* ---------- reading ---------- */

typedef double stored_F64;
typedef int64_t stored_I64;
#define IS_I64_F64 0
#define IS_I64_I64 1

/* Where a restart's state comes from: /checkpoint (attributes, whole datasets) or frame k's rows. */
typedef struct source {
    h5obj fo;             /* the file */
    h5obj g;              /* /checkpoint (frame < 0) */
    long frame;           /* -1: the checkpoint; else the frame */
    hsize_t o0;           /* the frame's first row in /cells and /restart */
    char *colbuf;         /* the frame's /restart/scalars columns, split in place at the commas */
    const char *col[MAX_SCALARS];
    size_t ncol;
    double row[MAX_SCALARS]; /* the frame's row of /restart/scalars */
} source;

/* The scalar name into out (an int64_t if i64, else a double); *has = 0 when the source lacks it, which is
 * an error unless optional (a late scalar, or an integrator's). */
static int get_scalar(const source *src, const char *name, int optional, int i64, void *out, int *has, col_err *e)
{
    *has = 0;
    if (src->frame < 0) {
        *has = !optional;
        if (optional) COL_TRY(e, col_h5i_attr_exists(src->g, name, has, e));
        if (*has) COL_TRY(e, col_h5i_read_attr(src->g, name, i64 ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE, out, e));
        return 0;
    }
    size_t c = 0;
    while (c < src->ncol && strcmp(src->col[c], name)) c++;
    if (c == src->ncol) {
        if (optional) return 0;
        return COL_FAIL(e, "%s:/restart/scalars: no column '%s' in its attribute columns", src->fo.file, name);
    }
    const double v = src->row[c];
    if (i64) {
        if (!(v == floor(v) && fabs(v) <= 9007199254740992.0))
            return COL_FAIL(e, "%s:/restart/scalars: '%s' of frame %ld is %g, expected an integer below 2^53",
                            src->fo.file, name, src->frame, v);
        *(int64_t *)out = (int64_t)v;
    } else {
        *(double *)out = v;
    }
    *has = 1;
    return 0;
}

/* n rows of cell field f (or of the dataset at spec k when f < 0) from the source: the checkpoint's whole
 * dataset, or the frame's rows of /cells (fields every frame has) or /restart. */
static int read_rows(const source *src, int k, int f, hid_t mtype, size_t n, size_t cols, void *buf, col_err *e)
{
    if (src->frame < 0) return col_h5i_read_ds(src->fo, col_h5i_specs[k].path, mtype, n, cols, buf, e);
    const int kk = f < 0 ? k : col_h5i_in_restart(f) ? D_RST + f : D_CELL + f;
    return col_h5i_read_slice(src->fo, col_h5i_specs[kk].path, mtype, src->o0, n, cols, buf, e);
}

static int cmp_i64(const void *a, const void *b)
{
    const int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

/* What a continued run relies on: a time, a step and a dt that can go on, cells with finite positions and
 * positive radii, unique ids below next_id, at least one active cell. */
static int check_state(const source *src, const col_sim *s, col_err *e)
{
    char where[64];
    if (src->frame >= 0) snprintf(where, sizeof where, "frame %ld's restart point", src->frame);
    else snprintf(where, sizeof where, "the checkpoint");
    if (!(isfinite(s->t) && s->t >= 0 && s->step >= 0 && isfinite(s->dt) && (s->dt > 0 || (s->step == 0 && s->dt == 0)) && s->next_id >= 0))
        return COL_FAIL(e, "%s: %s has t = %g, step %lld, dt = %g, next_id %lld: expected t >= 0, step >= 0, dt > 0 (or 0 at step 0: the initial state, whose dt the first step sets)",
                        src->fo.file, where, s->t, (long long)s->step, s->dt, (long long)s->next_id);
    if (s->nl.valid && !(isfinite(s->nl.skin) && s->nl.skin > 0))
        return COL_FAIL(e, "%s: %s has a neighbour list with skin %g", src->fo.file, where, s->nl.skin);
    size_t active = 0;
    int64_t *ids = malloc(s->n * sizeof *ids);
    if (!ids) return COL_FAIL(e, "out of memory checking %s", src->fo.file);
    for (size_t i = 0; i < s->n; i++) {
        if (!(isfinite(s->x[i]) && isfinite(s->y[i]) && isfinite(s->a[i]) && s->a[i] > 0 && s->type[i] <= 1 &&
              s->id[i] >= 0 && s->id[i] < s->next_id)) {
            free(ids);
            return COL_FAIL(e, "%s: %s, cell %zu: position (%g, %g), radius %g, type %u, id %lld: expected a finite position, "
                               "a positive radius, type 0 or 1 and an id in 0 .. next_id - 1 = %lld", src->fo.file, where,
                            i, s->x[i], s->y[i], s->a[i], s->type[i], (long long)s->id[i], (long long)s->next_id - 1);
        }
        active += s->type[i] == COL_ACTIVE;
        ids[i] = s->id[i];
    }
    qsort(ids, s->n, sizeof *ids, cmp_i64);
    size_t dup = 0;
    while (dup + 1 < s->n && ids[dup] != ids[dup + 1]) dup++;
    const int64_t d = dup + 1 < s->n ? ids[dup] : -1;
    free(ids);
    if (d >= 0) return COL_FAIL(e, "%s: %s has cell id %lld twice", src->fo.file, where, (long long)d);
    if (!active) return COL_FAIL(e, "%s: %s has no active cell", src->fo.file, where);
    return 0;
}

/* The source's n cells and, when it has it, the list's reference state into s (pos: 2n, ra: n scratch). */
static int read_cells(const source *src, col_sim *s, size_t n, int64_t nlist_valid, double *pos, double *ra,
                      col_err *e)
{
    for (int f = 0; f < COL_NCELLFIELDS; f++) {
        const dspec *sp = &col_h5i_specs[D_CKPT + f];
        const int cols = col_h5i_fields[f].cols;
        const char *where = src->frame < 0 ? sp->path : col_h5i_specs[D_RST + f].path;
        if (!stored(f) || ((col_h5i_fields[f].flags & COL_F_LATE) && col_h5i_in_restart(f) &&
                           !col_h5i_exists(src->fo, where))) {
            col_sim_init_cells(s, f, 0, n); /* rates (recomputed), or what an older file lacks */
            continue;
        }
        void *buf = cols == 2 ? (void *)pos : col_h5i_column(s, f, 0);
        COL_TRY(e, read_rows(src, D_CKPT + f, f, col_h5i_mtype(sp->kind), n, (size_t)cols, buf, e));
        if (cols == 2) {
            double *c0 = col_h5i_column(s, f, 0), *c1 = col_h5i_column(s, f, 1);
            for (size_t i = 0; i < n; i++) c0[i] = pos[2 * i], c1[i] = pos[2 * i + 1];
        }
    }
    s->n = n;
    s->rates_valid = 0;
    COL_TRY(e, check_state(src, s, e)); /* before a list is built over the cells */
    if (!nlist_valid) return 0; /* the first step builds a fresh list (since_sort, builds as stored) */
    if (src->frame >= 0) { /* a frame's list was built at the frame's cells */
        for (size_t i = 0; i < n; i++) pos[2 * i] = s->x[i], pos[2 * i + 1] = s->y[i], ra[i] = s->a[i];
    } else {
        COL_TRY(e, read_rows(src, D_K_NLPOS, -1, H5T_NATIVE_DOUBLE, n, 2, pos, e));
        COL_TRY(e, read_rows(src, D_K_NLRAD, -1, H5T_NATIVE_DOUBLE, n, 1, ra, e));
        for (size_t i = 0; i < n; i++)
            if (!(isfinite(pos[2 * i]) && isfinite(pos[2 * i + 1]) && isfinite(ra[i]) && ra[i] > 0))
                return COL_FAIL(e, "%s: /checkpoint/nlist_position or nlist_radius of cell %zu: (%g, %g), %g: expected "
                                   "finite centres and positive radii", src->fo.file, i, pos[2 * i], pos[2 * i + 1], ra[i]);
    }
    COL_TRY(e, col_nlist_restore(s, pos, ra, s->nl.since_sort, s->nl.builds, e));
    return 0;
}

/* The source's scalars, then its cells, into s. */
static int read_state(const source *src, col_sim *s, col_err *e)
{
    ckpt_derived k = {0, -1};
    /* every scalar; a late one only where the file has it */
#define GET(name, kind, value, unset, late, desc)                                                  \
    {                                                                                              \
        stored_##kind v_;                                                                          \
        int has_;                                                                                  \
        COL_TRY(e, get_scalar(src, #name, late, IS_I64_##kind, &v_, &has_, e));                    \
        if (has_) value = (__typeof__(value))v_;                                                   \
    }
    CKPT_SCALARS(GET)
    CKPT_SCALARS_TAIL(GET)
#undef GET
    /* the running method's own scalars; a file without one (older, or written before it existed) keeps its
     * value at creation */
    for (size_t q = 0; q < (s->integrator ? s->integrator->ncheckpoint : 0); q++) {
        const col_state_field *f = &s->integrator->checkpoint[q];
        void *slot = col_integrator_field_slot(s, f);
        int has;
        if (slot) COL_TRY(e, get_scalar(src, f->name, 1, f->type != COL_STATE_F64, slot, &has, e));
    }
    if (k.n <= 0) {
        if (src->frame >= 0)
            return COL_FAIL(e, "%s: frame %ld's restart point says n = %lld cells", src->fo.file, src->frame,
                            (long long)k.n);
        return COL_FAIL(e, "%s: the checkpoint is empty and the file has no frame with a restart point (a run "
                           "killed before its first frame, or written by colony before 0.9)", src->fo.file);
    }
    const size_t n = (size_t)k.n;
    if (k.n > (int64_t)COL_MAX_PARTICLES) return COL_FAIL(e, "%s: n = %lld cells: more than colony holds", src->fo.file, (long long)k.n);
    COL_TRY(e, col_sim_reserve(s, n, e));
    double *pos = malloc(2 * n * sizeof *pos), *ra = malloc(n * sizeof *ra);
    const int rc = pos && ra ? read_cells(src, s, n, k.nlist_valid, pos, ra, e)
                             : COL_FAIL(e, "out of memory reading %s", src->fo.file);
    free(pos);
    free(ra);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

/* The frames of the file and which are restart points: fr->nt complete frames (their /frames/offset entry
 * written), fr->ok[k] for those with a restart point (their /restart/scalars row, whose nlist_valid is not
 * -1), and src's columns. No frame is one in a file without /restart (written before frames were restart
 * points). */
typedef struct frames_info {
    size_t nt, w;
    int64_t *off, *step; /* nt + 1 offsets, nt steps */
    double *rows;        /* nt rows of /restart/scalars, w values each */
    unsigned char *ok;
} frames_info;

static void frames_free(frames_info *fr)
{
    free(fr->off), free(fr->step), free(fr->rows), free(fr->ok);
    memset(fr, 0, sizeof *fr);
}

static int load_columns(source *src, col_err *e)
{
    const char *name = col_h5i_specs[D_R_SCALARS].path;
    const h5obj d = {H5Dopen2(src->fo.id, name, H5P_DEFAULT), src->fo.file, name};
    if (d.id < 0) return col_h5i_fail(e, __func__, __LINE__, "H5Dopen2", d, NULL);
    const int rc = col_h5i_read_str_attr(d, "columns", &src->colbuf, e);
    H5Dclose(d.id);
    COL_TRY(e, rc);
    src->ncol = 0;
    for (char *p = src->colbuf, *tok; (tok = strsep(&p, ","));) {
        if (src->ncol == MAX_SCALARS) return COL_FAIL(e, "%s:%s: more than %d columns", src->fo.file, name, MAX_SCALARS);
        src->col[src->ncol++] = tok;
    }
    return 0;
}

static int restart_frames(source *src, frames_info *fr, col_err *e)
{
    memset(fr, 0, sizeof *fr);
    const h5obj fo = src->fo;
    if (!col_h5i_exists(fo, "/restart/scalars")) return 0;
    COL_TRY(e, load_columns(src, e));
    size_t nr = 0, no = 0, nst = 0;
    COL_TRY(e, col_h5i_read_all(fo, "/frames/offset", H5T_NATIVE_INT64, sizeof(int64_t), &no, NULL, (void **)&fr->off, e));
    COL_TRY(e, col_h5i_read_all(fo, "/frames/step", H5T_NATIVE_INT64, sizeof(int64_t), &nst, NULL, (void **)&fr->step, e));
    COL_TRY(e, col_h5i_read_all(fo, "/restart/scalars", H5T_NATIVE_DOUBLE, sizeof(double), &nr, &fr->w,
                                (void **)&fr->rows, e));
    if (fr->w != src->ncol)
        return COL_FAIL(e, "%s:/restart/scalars has %zu values a row, its attribute columns names %zu", fo.file, fr->w,
                        src->ncol);
    size_t c = 0;
    while (c < src->ncol && strcmp(src->col[c], "nlist_valid")) c++;
    if (c == src->ncol) return COL_FAIL(e, "%s:/restart/scalars: no column 'nlist_valid'", fo.file);
    size_t n = no ? no - 1 : 0;
    if (nr < n) n = nr;
    if (nst < n) n = nst;
    size_t k = 0; /* the leading frames whose offsets are rows (a kill leaves -1 in an interrupted entry) */
    while (k < n && fr->off[0] == 0 && fr->off[k + 1] >= fr->off[k]) k++;
    fr->nt = k;
    if (!(fr->ok = calloc(k + 1, 1))) return COL_FAIL(e, "out of memory");
    for (size_t q = 0; q < k; q++) fr->ok[q] = fr->rows[q * fr->w + c] >= 0;
    return 0;
}

/* The checkpoint's step, -1 when the file has none written (or no /checkpoint at all). */
static int checkpoint_step(source *src, int64_t *step, col_err *e)
{
    *step = -1;
    if (!col_h5i_exists(src->fo, "/checkpoint")) return 0;
    src->g.id = H5Gopen2(src->fo.id, "/checkpoint", H5P_DEFAULT);
    if (src->g.id < 0) return col_h5i_fail(e, __func__, __LINE__, "H5Gopen2", src->g, NULL);
    int64_t n = 0;
    COL_TRY(e, col_h5i_read_attr(src->g, "step", H5T_NATIVE_INT64, step, e));
    COL_TRY(e, col_h5i_read_attr(src->g, "n", H5T_NATIVE_INT64, &n, e));
    if (n <= 0) *step = -1;
    return 0;
}

/* Choose the restart point (frame as in col_h5_read_restart) and read it into s. */
static int read_restart(source *src, long frame, col_sim *s, col_restart_point *at, col_err *e)
{
    frames_info fr;
    int64_t ck = -1;
    int rc = restart_frames(src, &fr, e) || checkpoint_step(src, &ck, e);
    long k = -1; /* the frame, or -1: the checkpoint */
    if (rc) {
        rc = -1;
    } else if (frame == COL_RESTART_LATEST) {
        long last = (long)fr.nt - 1;
        while (last >= 0 && !fr.ok[last]) last--;
        if (last >= 0 && fr.step[last] > ck) k = last; /* a later frame than the checkpoint */
        else if (ck < 0)
            rc = COL_FAIL(e, "%s: no restart point: the checkpoint is empty and no frame has one (a run killed "
                             "before its first frame was complete, or written before frames were restart "
                             "points)", src->fo.file);
    } else {
        k = frame < 0 ? (long)fr.nt + frame : frame;
        if (k < 0 || k >= (long)fr.nt || !fr.ok[k]) {
            rc = COL_FAIL(e, "%s: frame %ld is not a restart point: the file has %zu complete frames%s (frames 0..%ld, "
                             "or -1 for the last)%s", src->fo.file, frame, fr.nt, fr.w ? "" : " and no /restart",
                          (long)fr.nt - 1,
                          k >= 0 && k < (long)fr.nt ? "; that one is the first frame of a continuation from a "
                                                      "checkpoint, whose neighbour list was not built at its cells" : "");
            e->status = 2; /* a bad option, not a failed run */
        }
    }
    if (!rc && k >= 0) {
        src->frame = k;
        src->o0 = (hsize_t)fr.off[k];
        memcpy(src->row, fr.rows + (size_t)k * fr.w, fr.w * sizeof *src->row);
    }
    if (!rc) rc = read_state(src, s, e);
    frames_free(&fr);
    if (rc) return col_err_push(e, __func__, __LINE__);
    *at = (col_restart_point){.frame = k, .t = s->t, .step = s->step, .n = s->n};
    return 0;
}

static int col_h5_read_restart_read(const char *path, long frame, col_sim *s, col_restart_point *at, col_err *e)
{
    hid_t f;
    COL_TRY(e, col_h5i_open_read(path, &f, e));
    source src = {.fo = {f, path, "/"}, .g = {H5I_INVALID_HID, path, "/checkpoint"}, .frame = -1};
    const int rc = read_restart(&src, frame, s, at, e);
    free(src.colbuf);
    if (src.g.id >= 0) H5Gclose(src.g.id);
    H5Fclose(f);
    return rc;
}

/* The readers' entry points: a file that cannot be read as a run is the user's input, exit status 2 (unless the
 * cause set another) */
int col_h5_read_restart(const char *path, long frame, col_sim *s, col_restart_point *at, col_err *e)
{
    if (!col_h5_read_restart_read(path, frame, s, at, e)) return 0;
    if (e && !e->status) e->status = 2;
    return -1;
}
