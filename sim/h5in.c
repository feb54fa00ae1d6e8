/* Reading a run back: the scene text and the checkpoint, to restart from (colony run --restart). */
#include "colony_run.h"

#include <hdf5.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define H5TRY(e, expr, what)                                                                       \
    do {                                                                                           \
        if ((expr) < 0) {                                                                          \
            COL_FAIL(e, "%s: cannot read %s", path, what);                                         \
            goto fail;                                                                             \
        }                                                                                          \
    } while (0)

/* Read a variable- or fixed-length string attribute of the root group into a malloc'ed string. */
static char *read_str_attr(hid_t file, const char *name)
{
    char *out = NULL;
    hid_t a = H5Aopen(file, name, H5P_DEFAULT);
    if (a < 0) return NULL;
    hid_t t = H5Aget_type(a);
    if (t >= 0 && H5Tis_variable_str(t) > 0) {
        hid_t mt = H5Tcopy(H5T_C_S1);
        H5Tset_size(mt, H5T_VARIABLE);
        H5Tset_cset(mt, H5Tget_cset(t)); /* no ASCII <-> UTF-8 conversion exists */
        char *v = NULL;
        if (H5Aread(a, mt, &v) >= 0 && v) {
            out = strdup(v);
            H5free_memory(v);
        }
        H5Tclose(mt);
    } else if (t >= 0) {
        size_t n = H5Tget_size(t);
        out = calloc(n + 1, 1);
        if (out && H5Aread(a, t, out) < 0) free(out), out = NULL;
    }
    if (t >= 0) H5Tclose(t);
    H5Aclose(a);
    return out;
}

static int read_attr(hid_t loc, const char *name, hid_t mtype, void *buf)
{
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    if (a < 0) return -1;
    herr_t r = H5Aread(a, mtype, buf);
    H5Aclose(a);
    return r < 0 ? -1 : 0;
}

/* Read the whole dataset NAME of n rows (of `width` values) into buf. */
static int read_ds(hid_t g, const char *name, hid_t mtype, size_t n, size_t width, void *buf)
{
    hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
    if (d < 0) return -1;
    hid_t sp = H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    int rank = sp >= 0 ? H5Sget_simple_extent_dims(sp, dims, NULL) : -1;
    int ok = rank >= 1 && dims[0] == n && (rank == 1 ? width == 1 : dims[1] == width);
    herr_t r = ok && n ? H5Dread(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) : 0;
    if (sp >= 0) H5Sclose(sp);
    H5Dclose(d);
    return ok && r >= 0 ? 0 : -1;
}

int col_h5_read_scene(const char *path, char **source, char **overrides, col_err *e)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return COL_FAIL(e, "%s: cannot open as an HDF5 file", path);
    *source = read_str_attr(f, "scene_source");
    *overrides = read_str_attr(f, "scene_overrides");
    H5Fclose(f);
    if (!*source || !*overrides) {
        free(*source), free(*overrides);
        *source = *overrides = NULL;
        return COL_FAIL(e, "%s: no 'scene_source'/'scene_overrides' attributes: not a colony run", path);
    }
    return 0;
}

int col_h5_read_checkpoint(const char *path, col_sim *s, col_err *e)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT), g = H5I_INVALID_HID;
    double *pos = NULL;
    if (f < 0) return COL_FAIL(e, "%s: cannot open as an HDF5 file", path);
    g = H5Gopen2(f, "/checkpoint", H5P_DEFAULT);
    if (g < 0) {
        COL_FAIL(e, "%s: no /checkpoint group: not a colony run", path);
        goto fail;
    }
    int64_t n = -1, step = 0, next_id = 0, last_step = -1, last_n = 0;
    double t = 0, dt = 0, dt_bound = 0, lambda = 0;
    H5TRY(e, read_attr(g, "n", H5T_NATIVE_INT64, &n), "/checkpoint attribute n");
    if (n <= 0) {
        COL_FAIL(e, "%s: the checkpoint is empty (the run was killed before it ended; restart needs a run that "
                    "stopped on its own, by an error, or by SIGINT/SIGTERM)", path);
        goto fail;
    }
    H5TRY(e, read_attr(g, "t", H5T_NATIVE_DOUBLE, &t), "/checkpoint attribute t");
    H5TRY(e, read_attr(g, "step", H5T_NATIVE_INT64, &step), "/checkpoint attribute step");
    H5TRY(e, read_attr(g, "next_id", H5T_NATIVE_INT64, &next_id), "/checkpoint attribute next_id");
    H5TRY(e, read_attr(g, "dt", H5T_NATIVE_DOUBLE, &dt), "/checkpoint attribute dt");
    H5TRY(e, read_attr(g, "dt_bound", H5T_NATIVE_DOUBLE, &dt_bound), "/checkpoint attribute dt_bound");
    H5TRY(e, read_attr(g, "dt_lambda", H5T_NATIVE_DOUBLE, &lambda), "/checkpoint attribute dt_lambda");
    H5TRY(e, read_attr(g, "dt_last_step", H5T_NATIVE_INT64, &last_step), "/checkpoint attribute dt_last_step");
    H5TRY(e, read_attr(g, "dt_last_n", H5T_NATIVE_INT64, &last_n), "/checkpoint attribute dt_last_n");
    if (col_sim_reserve(s, (size_t)n, e)) goto fail;
    pos = malloc(2 * (size_t)n * sizeof *pos);
    if (!pos) {
        COL_FAIL(e, "out of memory reading %s", path);
        goto fail;
    }
    H5TRY(e, read_ds(g, "position", H5T_NATIVE_DOUBLE, (size_t)n, 2, pos), "/checkpoint/position");
    H5TRY(e, read_ds(g, "radius", H5T_NATIVE_DOUBLE, (size_t)n, 1, s->a), "/checkpoint/radius");
    H5TRY(e, read_ds(g, "type", H5T_NATIVE_UINT8, (size_t)n, 1, s->type), "/checkpoint/type");
    H5TRY(e, read_ds(g, "id", H5T_NATIVE_INT64, (size_t)n, 1, s->id), "/checkpoint/id");
    H5TRY(e, read_ds(g, "clone", H5T_NATIVE_INT64, (size_t)n, 1, s->clone), "/checkpoint/clone");
    H5TRY(e, read_ds(g, "parent", H5T_NATIVE_INT64, (size_t)n, 1, s->parent), "/checkpoint/parent");
    H5TRY(e, read_ds(g, "generation", H5T_NATIVE_INT32, (size_t)n, 1, s->gen), "/checkpoint/generation");
    H5TRY(e, read_ds(g, "birth", H5T_NATIVE_DOUBLE, (size_t)n, 1, s->birth), "/checkpoint/birth");
    s->n = (size_t)n;
    for (size_t i = 0; i < s->n; i++) {
        s->x[i] = pos[2 * i], s->y[i] = pos[2 * i + 1];
        s->vx[i] = s->vy[i] = s->da[i] = s->d[i] = s->pvx[i] = s->pvy[i] = 0;
        s->flips[i] = 0;
    }
    s->t = t, s->step = step, s->next_id = next_id, s->dt = dt, s->dt_bound = dt_bound;
    s->dtctl.lambda = lambda, s->dtctl.last_step = last_step, s->dtctl.last_n = (size_t)last_n;
    s->rates_valid = 0;
    if (H5Lexists(g, "health_reversals", H5P_DEFAULT) > 0) { /* older files: the rattling test starts afresh */
        H5TRY(e, read_ds(g, "health_reversals", H5T_NATIVE_UINT16, (size_t)n, 1, s->flips), "/checkpoint/health_reversals");
        H5TRY(e, read_ds(g, "health_velocity", H5T_NATIVE_DOUBLE, (size_t)n, 2, pos), "/checkpoint/health_velocity");
        for (size_t i = 0; i < s->n; i++) s->pvx[i] = pos[2 * i], s->pvy[i] = pos[2 * i + 1];
    }
    /* the running integrator's own scalars; a file without one (older, or another method's) keeps the default */
    for (size_t k = 0; k < (s->integrator ? s->integrator->ncheckpoint : 0); k++) {
        const col_state_field *f = &s->integrator->checkpoint[k];
        void *slot = col_integrator_field_slot(s, f);
        if (slot && H5Aexists(g, f->name) > 0)
            H5TRY(e, read_attr(g, f->name, f->type == COL_STATE_F64 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64, slot),
                  f->name);
    }
    int64_t nl_valid = 0, nl_since = 0, nl_builds = 0, nl_streak = 0;
    double nl_skin = COL_SKIN;
    /* files from before the Verlet list have none of these: the restart then builds a fresh list */
    if (H5Aexists(g, "nlist_valid") > 0) {
        H5TRY(e, read_attr(g, "nlist_valid", H5T_NATIVE_INT64, &nl_valid), "/checkpoint attribute nlist_valid");
        H5TRY(e, read_attr(g, "nlist_since_sort", H5T_NATIVE_INT64, &nl_since), "/checkpoint attribute nlist_since_sort");
        H5TRY(e, read_attr(g, "nlist_builds", H5T_NATIVE_INT64, &nl_builds), "/checkpoint attribute nlist_builds");
        H5TRY(e, read_attr(g, "nlist_skin", H5T_NATIVE_DOUBLE, &nl_skin), "/checkpoint attribute nlist_skin");
        H5TRY(e, read_attr(g, "nlist_streak", H5T_NATIVE_INT64, &nl_streak), "/checkpoint attribute nlist_streak");
    }
    s->nl.skin = nl_skin;
    s->nl.streak = (int)nl_streak;
    if (nl_valid) {
        double *ra = malloc((size_t)n * sizeof *ra);
        if (!ra) {
            COL_FAIL(e, "out of memory reading %s", path);
            goto fail;
        }
        if (read_ds(g, "nlist_position", H5T_NATIVE_DOUBLE, (size_t)n, 2, pos) < 0 ||
            read_ds(g, "nlist_radius", H5T_NATIVE_DOUBLE, (size_t)n, 1, ra) < 0) {
            free(ra);
            COL_FAIL(e, "%s: cannot read /checkpoint/nlist_position or nlist_radius", path);
            goto fail;
        }
        const int rc = col_nlist_restore(s, pos, ra, (int)nl_since, nl_builds, e);
        free(ra);
        if (rc) goto fail;
    } else {
        s->nl.since_sort = (int)nl_since, s->nl.builds = nl_builds;
    }
    free(pos);
    H5Gclose(g);
    H5Fclose(f);
    return 0;
fail:
    free(pos);
    if (g >= 0) H5Gclose(g);
    H5Fclose(f);
    return -1;
}

/* Read rows [o0, o0 + n) of a 1-D or n x w dataset, or leave buf NULL when the dataset does not exist. */
static int read_rows(hid_t f, const char *name, hid_t mtype, size_t esize, hsize_t o0, hsize_t n, int w, void **buf)
{
    *buf = NULL;
    if (H5Lexists(f, name, H5P_DEFAULT) <= 0) return 0;
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    if (d < 0) return -1;
    hid_t fs = H5Dget_space(d);
    hsize_t start[2] = {o0, 0}, count[2] = {n, (hsize_t)w};
    int rank = H5Sget_simple_extent_ndims(fs);
    hid_t ms = H5Screate_simple(rank, count, NULL);
    void *b = malloc((n ? n : 1) * (size_t)w * esize);
    int rc = b && H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, NULL, count, NULL) >= 0 &&
                     (n == 0 || H5Dread(d, mtype, ms, fs, H5P_DEFAULT, b) >= 0)
                 ? 0
                 : -1;
    H5Sclose(ms), H5Sclose(fs), H5Dclose(d);
    if (rc) free(b);
    else *buf = b;
    return rc;
}

static int read_vec(hid_t f, const char *name, hid_t mtype, size_t esize, size_t *n, void **buf)
{
    *buf = NULL, *n = 0;
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    if (d < 0) return -1;
    hid_t fs = H5Dget_space(d);
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(fs, dims, NULL);
    H5Sclose(fs);
    *buf = malloc((dims[0] ? dims[0] : 1) * esize);
    int rc = *buf && (dims[0] == 0 || H5Dread(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, *buf) >= 0) ? 0 : -1;
    H5Dclose(d);
    *n = dims[0];
    return rc;
}

int col_h5_frames(const char *path, double **times, size_t *n, col_err *e)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return COL_FAIL(e, "%s: cannot open as an HDF5 file", path);
    int rc = read_vec(f, "/frames/time", H5T_NATIVE_DOUBLE, sizeof(double), n, (void **)times);
    H5Fclose(f);
    if (rc) return COL_FAIL(e, "%s: cannot read /frames/time: not a colony run", path);
    return 0;
}

int col_h5_read_frame(const char *path, long k, col_frame *fr, col_err *e)
{
    memset(fr, 0, sizeof *fr);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return COL_FAIL(e, "%s: cannot open as an HDF5 file", path);
    size_t nt = 0, no = 0;
    double *times = NULL;
    int64_t *off = NULL;
    int rc = -1;
    if (read_vec(f, "/frames/time", H5T_NATIVE_DOUBLE, sizeof(double), &nt, (void **)&times) ||
        read_vec(f, "/frames/offset", H5T_NATIVE_INT64, sizeof(int64_t), &no, (void **)&off)) {
        COL_FAIL(e, "%s: cannot read /frames: not a colony run", path);
        goto done;
    }
    if (no < nt + 1) nt = no ? no - 1 : 0; /* a killed run: frames whose offsets were written */
    if (nt == 0) {
        COL_FAIL(e, "%s: no complete frame", path);
        goto done;
    }
    const long kk = k < 0 ? (long)nt + k : k;
    if (kk < 0 || kk >= (long)nt) {
        COL_FAIL(e, "%s: frame %ld does not exist (the run has %zu frames: 0..%zu, or -1 for the last)", path, k, nt, nt - 1);
        goto done;
    }
    fr->index = (size_t)kk;
    fr->nframes = nt;
    fr->t = times[kk];
    const hsize_t o0 = (hsize_t)off[kk], n = (hsize_t)(off[kk + 1] - off[kk]);
    fr->n = (size_t)n;
    if (read_rows(f, "/cells/position", H5T_NATIVE_DOUBLE, sizeof(double), o0, n, 2, (void **)&fr->pos) || !fr->pos ||
        read_rows(f, "/cells/radius", H5T_NATIVE_DOUBLE, sizeof(double), o0, n, 1, (void **)&fr->radius) || !fr->radius ||
        read_rows(f, "/cells/type", H5T_NATIVE_UINT8, 1, o0, n, 1, (void **)&fr->type) || !fr->type ||
        read_rows(f, "/cells/id", H5T_NATIVE_INT64, 8, o0, n, 1, (void **)&fr->id) ||
        read_rows(f, "/cells/clone", H5T_NATIVE_INT64, 8, o0, n, 1, (void **)&fr->clone) ||
        read_rows(f, "/cells/velocity", H5T_NATIVE_DOUBLE, sizeof(double), o0, n, 2, (void **)&fr->velocity) ||
        read_rows(f, "/cells/overlap", H5T_NATIVE_DOUBLE, sizeof(double), o0, n, 1, (void **)&fr->overlap) ||
        read_rows(f, "/cells/generation", H5T_NATIVE_INT32, 4, o0, n, 1, (void **)&fr->generation)) {
        COL_FAIL(e, "%s: cannot read the cells of frame %ld", path, kk);
        goto done;
    }
    read_attr(f, "theta1", H5T_NATIVE_DOUBLE, &fr->theta1);
    read_attr(f, "theta2", H5T_NATIVE_DOUBLE, &fr->theta2);
    fr->width = 0;
    read_attr(f, "width", H5T_NATIVE_DOUBLE, &fr->width);
    fr->beta = NAN;
    read_attr(f, "beta", H5T_NATIVE_DOUBLE, &fr->beta);
    char *geom = read_str_attr(f, "geometry");
    fr->channel = geom && !strcmp(geom, "channel");
    free(geom);
    fr->scene = read_str_attr(f, "scene");
    if (!(fr->theta1 > 0) || !(fr->theta2 > 0)) {
        COL_FAIL(e, "%s: missing theta1/theta2 attributes: not a colony run", path);
        goto done;
    }
    rc = 0;
done:
    free(times);
    free(off);
    H5Fclose(f);
    if (rc) col_frame_free(fr);
    return rc;
}

void col_frame_free(col_frame *fr)
{
    free(fr->pos), free(fr->radius), free(fr->type), free(fr->id), free(fr->clone), free(fr->velocity);
    free(fr->overlap), free(fr->generation), free(fr->scene);
    memset(fr, 0, sizeof *fr);
}

int col_h5_read_dataset(const char *path, const char *name, double **data, size_t *n, size_t *width, col_err *e)
{
    *data = NULL, *n = 0, *width = 1;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) return COL_FAIL(e, "%s: cannot open as an HDF5 file", path);
    int rc = -1;
    if (H5Lexists(f, name, H5P_DEFAULT) <= 0) {
        COL_FAIL(e, "%s: no dataset %s (was it asked for in [output]?)", path, name);
        H5Fclose(f);
        return -1;
    }
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    hid_t sp = d >= 0 ? H5Dget_space(d) : -1;
    hsize_t dims[2] = {0, 1};
    const int rank = sp >= 0 ? H5Sget_simple_extent_dims(sp, dims, NULL) : -1;
    if (rank == 1 || rank == 2) {
        *n = dims[0], *width = rank == 2 ? dims[1] : 1;
        *data = malloc((*n * *width + 1) * sizeof **data); /* converted to double by HDF5 */
        if (*data && (*n == 0 || H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, *data) >= 0)) rc = 0;
    }
    if (sp >= 0) H5Sclose(sp);
    if (d >= 0) H5Dclose(d);
    H5Fclose(f);
    if (rc) {
        free(*data);
        *data = NULL;
        return COL_FAIL(e, "%s: cannot read %s", path, name);
    }
    return 0;
}
