/* The checkpoint: /checkpoint holds the latest whole state, written here and read back here for a restart
 * (colony run --restart) that continues bit for bit where the run stopped.
 *   datasets    every cell field with COL_F_CKPT (COL_CELL_FIELDS, include/colony_fields.h), and the
 *               Verlet list's reference state (nlist_position, nlist_radius): a restarted run then builds
 *               its lists, sorts its cells and so sums its forces exactly where the uninterrupted run does
 *   attributes  the scalars of CKPT_SCALARS (sim/h5_internal.h): time, step, ids, the dt state, the
 *               stiffness estimate, the list's counters; every integrator's own (col_integrator.checkpoint:
 *               the RKC margin), and n
 * Parameters and seed are the root attributes, and the restart takes them from the run's scene. */
#include "h5_internal.h"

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

int col_h5i_checkpoint_write(col_h5 *h, const col_sim *s, col_err *e)
{
    const size_t n = s->n;
    const int nl_ok = s->nl.valid && s->nl.n == n;
    for (int late = 0; late <= 1; late++) {
        for (int f = 0; f < COL_NCELLFIELDS; f++)
            if (in_pass(f, late)) COL_TRY(e, col_h5i_put_field(h, D_CKPT + f, s, f, 0, n, e));
        if (late) break;
        /* the neighbour list's reference state: list builds (and so cell order and summation order) of a
         * restarted run then happen exactly where the uninterrupted run's do */
        COL_TRY(e, col_h5i_gather_xy(h, nl_ok ? s->nl.x0 : s->x, nl_ok ? s->nl.y0 : s->y, n, e));
        COL_TRY(e, col_h5i_put_rows(h, D_K_NLPOS, 0, n, h->xy, e));
        COL_TRY(e, col_h5i_put_rows(h, D_K_NLRAD, 0, n, nl_ok ? s->nl.a0 : s->a, e));
    }
    const ckpt_derived k = {nl_ok, (int64_t)n};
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

int col_h5i_checkpoint_current(const col_h5 *h, const col_sim *s)
{
    return h->ck.sim == s && h->ck.t == s->t && h->ck.step == s->step && h->ck.next_id == s->next_id &&
           h->ck.n == s->n;
}

/* ---------- reading ---------- */

typedef double stored_F64;
typedef int64_t stored_I64;
#define MTYPE_F64 H5T_NATIVE_DOUBLE
#define MTYPE_I64 H5T_NATIVE_INT64

/* The checkpoint's n cells and, when the file has it, the list's reference state into s (pos: 2n, ra: n
 * scratch). */
static int read_cells(h5obj fo, col_sim *s, size_t n, int64_t nlist_valid, double *pos, double *ra, col_err *e)
{
    for (int f = 0; f < COL_NCELLFIELDS; f++) {
        const dspec *sp = &col_h5i_specs[D_CKPT + f];
        const int cols = col_h5i_fields[f].cols;
        if (!stored(f) || ((col_h5i_fields[f].flags & COL_F_LATE) && !col_h5i_exists(fo, sp->path))) {
            col_sim_init_cells(s, f, 0, n); /* rates (recomputed), or what an older file lacks */
            continue;
        }
        void *buf = cols == 2 ? (void *)pos : col_h5i_column(s, f, 0);
        COL_TRY(e, col_h5i_read_ds(fo, sp->path, col_h5i_mtype(sp->kind), n, (size_t)cols, buf, e));
        if (cols == 2) {
            double *c0 = col_h5i_column(s, f, 0), *c1 = col_h5i_column(s, f, 1);
            for (size_t i = 0; i < n; i++) c0[i] = pos[2 * i], c1[i] = pos[2 * i + 1];
        }
    }
    s->n = n;
    s->rates_valid = 0;
    if (!nlist_valid) return 0; /* the first step builds a fresh list (since_sort, builds as stored) */
    COL_TRY(e, col_h5i_read_ds(fo, col_h5i_specs[D_K_NLPOS].path, H5T_NATIVE_DOUBLE, n, 2, pos, e));
    COL_TRY(e, col_h5i_read_ds(fo, col_h5i_specs[D_K_NLRAD].path, H5T_NATIVE_DOUBLE, n, 1, ra, e));
    COL_TRY(e, col_nlist_restore(s, pos, ra, s->nl.since_sort, s->nl.builds, e));
    return 0;
}

/* The checkpoint's scalars, then its cells, into s; g is the open /checkpoint group of the file fo. */
static int read_state(h5obj fo, h5obj g, col_sim *s, col_err *e)
{
    ckpt_derived k = {0, -1};
    /* every scalar; a late one only where the file has it */
#define GET(name, kind, value, unset, late, desc)                                                  \
    int has_##name = !(late);                                                                      \
    if (late) COL_TRY(e, col_h5i_attr_exists(g, #name, &has_##name, e));                           \
    if (has_##name) {                                                                              \
        stored_##kind v_;                                                                          \
        COL_TRY(e, col_h5i_read_attr(g, #name, MTYPE_##kind, &v_, e));                             \
        value = (__typeof__(value))v_;                                                             \
    }
    CKPT_SCALARS(GET)
    CKPT_SCALARS_TAIL(GET)
#undef GET
    /* the running method's own scalars; a file without one (older, or written before it existed) keeps its
     * value at creation */
    for (size_t q = 0; q < (s->integrator ? s->integrator->ncheckpoint : 0); q++) {
        const col_state_field *f = &s->integrator->checkpoint[q];
        void *slot = col_integrator_field_slot(s, f);
        int has = 0;
        if (slot) COL_TRY(e, col_h5i_attr_exists(g, f->name, &has, e));
        if (has)
            COL_TRY(e, col_h5i_read_attr(g, f->name, f->type == COL_STATE_F64 ? MTYPE_F64 : MTYPE_I64, slot, e));
    }
    if (k.n <= 0)
        return COL_FAIL(e, "%s: the checkpoint is empty (the run was killed before it ended; restart needs a "
                           "run that stopped on its own, by an error, or by SIGINT/SIGTERM)", fo.file);
    const size_t n = (size_t)k.n;
    COL_TRY(e, col_sim_reserve(s, n, e));
    double *pos = malloc(2 * n * sizeof *pos), *ra = malloc(n * sizeof *ra);
    const int rc = pos && ra ? read_cells(fo, s, n, k.nlist_valid, pos, ra, e)
                             : COL_FAIL(e, "out of memory reading %s", fo.file);
    free(pos);
    free(ra);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

int col_h5_read_checkpoint(const char *path, col_sim *s, col_err *e)
{
    hid_t f;
    COL_TRY(e, col_h5i_open_read(path, &f, e));
    const h5obj fo = {f, path, "/"};
    h5obj g = {H5I_INVALID_HID, path, "/checkpoint"};
    int rc = -1;
    if (!col_h5i_exists(fo, "/checkpoint"))
        COL_FAIL(e, "%s: no /checkpoint group: not a colony run", path);
    else if ((g.id = H5Gopen2(f, "/checkpoint", H5P_DEFAULT)) < 0)
        col_h5i_fail(e, __func__, __LINE__, "H5Gopen2", g, NULL);
    else
        rc = read_state(fo, g, s, e);
    if (g.id >= 0) H5Gclose(g.id);
    H5Fclose(f);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}
