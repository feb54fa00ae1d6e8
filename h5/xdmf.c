/* XDMF for ParaView, VisIt and meshio: RUN.xmf, a temporal collection of point sets (one a frame), and its
 * companion RUN.xmf.hdf5, which holds for every frame HDF5 virtual datasets that are views of the frame's rows
 * of RUN.h5's /cells (rows per /frames/offset): nothing is copied, and readers that follow plain dataset
 * paths (meshio reads no XDMF HyperSlab) see each frame as whole datasets. Each frame's grid has its
 * positions as Geometry (XY) and as an attribute too (meshio's time-series reader takes the geometry of the
 * first grid only), a Polyvertex topology, and radius, type, id, clone and the stored fields as point
 * attributes. */
#include "schema.h"
#include "sim/outfile.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The /cells datasets XDMF describes, with their XDMF number type and precision. */
typedef struct xfield {
    const char *name;
    int width;             /* 1, or 2 for x, y */
    const char *xtype, *prec;
    hid_t mtype;           /* HDF5 type of the virtual dataset (the source's) */
    unsigned frames;       /* the field table's frames column: 0 for a field frames never hold */
} xfield;

/* XDMF's number type and precision, and HDF5's memory type, of each kind of the field table */
#define XT_F64 "Float", "8", H5T_NATIVE_DOUBLE
#define XT_I64 "Int", "8", H5T_NATIVE_INT64
#define XT_I32 "Int", "4", H5T_NATIVE_INT32
#define XT_U8 "UChar", "1", H5T_NATIVE_UINT8
#define XT_U16 "UShort", "2", H5T_NATIVE_UINT16
#define XF1(m, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) {#ds, 1, XT_##kind, frames},
#define XF2(m, m2, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) {#ds, 2, XT_##kind, frames},

static int virtual_rows(hid_t g, const char *name, hid_t type, const char *src_file, const char *src_dset,
                        hsize_t src_rows, hsize_t off, hsize_t n, int width, h5op *op)
{
    hid_t vs = H5I_INVALID_HID, ss = H5I_INVALID_HID, dcpl = H5I_INVALID_HID, d = H5I_INVALID_HID;
    const hsize_t vdims[2] = {n, (hsize_t)width}, sdims[2] = {src_rows, (hsize_t)width};
    const hsize_t start[2] = {off, 0}, count[2] = {n, (hsize_t)width};
    const int rank = width > 1 ? 2 : 1;
    RUN(op, "H5Screate_simple", vs = H5Screate_simple(rank, vdims, NULL));
    RUN(op, "H5Screate_simple", ss = H5Screate_simple(rank, sdims, NULL));
    RUN(op, "H5Sselect_hyperslab", H5Sselect_hyperslab(ss, H5S_SELECT_SET, start, NULL, count, NULL));
    RUN(op, "H5Pcreate", dcpl = H5Pcreate(H5P_DATASET_CREATE));
    RUN(op, "H5Pset_obj_track_times", H5Pset_obj_track_times(dcpl, 0));
    RUN(op, "H5Pset_virtual", H5Pset_virtual(dcpl, vs, src_file, src_dset, ss));
    RUN(op, "H5Dcreate2", d = H5Dcreate2(g, name, type, vs, H5P_DEFAULT, dcpl, H5P_DEFAULT));
    if (d >= 0) H5Dclose(d);
    if (dcpl >= 0) H5Pclose(dcpl);
    if (ss >= 0) H5Sclose(ss);
    if (vs >= 0) H5Sclose(vs);
    return op->call ? -1 : 0;
}

/* The run file's name as the companion's virtual datasets name it (allocated): relative to the companion's
 * folder when both are in one folder (the pair can then be moved together), else absolute. */
static char *source_name(const char *run, const char *companion)
{
    const char *rs = strrchr(run, '/'), *cs = strrchr(companion, '/');
    const size_t rl = rs ? (size_t)(rs - run) : 0, cl = cs ? (size_t)(cs - companion) : 0;
    if (rl == cl && !strncmp(run, companion, rl)) return strdup(rs ? rs + 1 : run);
    char *abs = realpath(run, NULL);
    return abs ? abs : strdup(run);
}

static const char *base_name(const char *p)
{
    const char *s = strrchr(p, '/');
    return s ? s + 1 : p;
}

int col_h5_write_xdmf(const char *run, const char *xmf, col_err *e)
{
    /* the frame index as every reader reads it, checked once (h5/reader.c): complete frames, finite times, offsets
     * from 0 never decreasing and within the rows */
    col_h5_reader *rd = NULL;
    COL_TRY(e, col_h5_reader_open(&rd, run, e));
    const size_t nt = col_h5_reader_nframes(rd);
    double *times = malloc((nt ? nt : 1) * sizeof *times), *off = malloc((nt + 1) * sizeof *off);
    if (!times || !off) {
        free(times), free(off);
        col_h5_reader_close(rd);
        return COL_FAIL(e, "out of memory");
    }
    for (size_t k = 0; k < nt; k++) times[k] = col_h5_reader_times(rd)[k];
    for (size_t k = 0; k <= nt; k++) off[k] = (double)col_h5_reader_offset(rd, k);
    col_h5_reader_close(rd);
    int rc = 0;
    hid_t f = H5I_INVALID_HID, side = H5I_INVALID_HID;
    FILE *x = NULL;
    /* both files written as .part and renamed when complete (sim/outfile.h); the companion's name ends in
     * .hdf5, not .h5: globs of runs (*.h5) must not take it */
    col_out oc = {0}, ox = {0};
    char *companion = col_str_cat(xmf, ".hdf5");
    char *src = companion ? source_name(run, companion) : NULL;
    if (!src || col_out_begin(&oc, companion, col_h5_part_keep, e) || col_out_begin(&ox, xmf, NULL, e)) {
        const int oom = !src;
        free(companion), free(src), free(times), free(off);
        col_out_abort(&oc);
        return oom ? COL_FAIL(e, "out of memory") : col_err_push(e, __func__, __LINE__);
    }
    const char *part = oc.part, *xpart = ox.part;
    /* every field frames may hold (COL_CELL_FIELDS), position and radius first */
    const xfield fields[] = {COL_CELL_FIELDS(XF1, XF2)};
    enum { NF = sizeof fields / sizeof *fields };
    int present[NF] = {0};
    hsize_t rows = 0, maxn = 0;
    if (col_h5i_open_read(run, &f, e)) {
        rc = col_err_push(e, __func__, __LINE__);
        goto done;
    }
    for (int q = 0; q < NF; q++) {
        char p[64];
        snprintf(p, sizeof p, "/cells/%s", fields[q].name);
        present[q] = fields[q].frames && col_h5i_exists((h5obj){f, run, "/"}, "/cells") &&
                     col_h5i_exists((h5obj){f, run, "/"}, p);
        if (present[q] && q == 0) {
            hid_t d = H5Dopen2(f, p, H5P_DEFAULT), s = d >= 0 ? H5Dget_space(d) : H5I_INVALID_HID;
            hsize_t dims[2] = {0, 0};
            if (s < 0 || col_h5i_space_dims(s, dims, 2) < 0) rc = col_h5i_fail(e, __func__, __LINE__, "H5Dget_space", (h5obj){f, run, p}, NULL);
            if (s >= 0) H5Sclose(s);
            if (d >= 0) H5Dclose(d);
            rows = dims[0];
        }
    }
    if (rc) goto done;
    if (!present[0] || !present[1]) {
        rc = COL_FAIL(e, "%s: no /cells/position or /cells/radius: not a colony run", run);
        goto done;
    }
    for (size_t k = 0; k < nt; k++) /* within rows: checked by the reader */
        if ((hsize_t)(off[k + 1] - off[k]) > maxn) maxn = (hsize_t)(off[k + 1] - off[k]);
    /* the companion: a connectivity 0..maxn-1 (a point a vertex), then a group of views a frame */
    h5op op = {0};
    hid_t fcpl = H5I_INVALID_HID, sp = H5I_INVALID_HID, d = H5I_INVALID_HID;
    RUN(&op, "H5Pcreate", fcpl = H5Pcreate(H5P_FILE_CREATE));
    RUN(&op, "H5Pset_obj_track_times", H5Pset_obj_track_times(fcpl, 0));
    RUN(&op, "H5Fcreate", side = H5Fcreate(part, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT));
    if (fcpl >= 0) H5Pclose(fcpl);
    /* colony's mark (col_h5_xdmf_companion_is_ours): a companion colony wrote may be written again */
    if (!op.call && col_h5i_attr_str((h5obj){side, part, "/"}, "colony", "XDMF companion: views of a colony run's frames", e))
        op.call = "H5Acreate2";
    int64_t *conn = malloc((maxn ? maxn : 1) * sizeof *conn);
    if (!conn) {
        rc = COL_FAIL(e, "out of memory for %llu vertices", (unsigned long long)maxn);
        goto done;
    }
    for (hsize_t i = 0; i < maxn; i++) conn[i] = (int64_t)i;
    const hsize_t cdims[1] = {maxn ? maxn : 1};
    RUN(&op, "H5Screate_simple", sp = H5Screate_simple(1, cdims, NULL));
    RUN(&op, "H5Dcreate2", d = H5Dcreate2(side, "/connectivity", H5T_STD_I64LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    RUN(&op, "H5Dwrite", H5Dwrite(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, conn));
    free(conn);
    if (d >= 0) H5Dclose(d);
    if (sp >= 0) H5Sclose(sp);
    for (size_t k = 0; k < nt && !op.call; k++) {
        char g[32], dset[64];
        snprintf(g, sizeof g, "/f%06zu", k);
        hid_t gid = H5I_INVALID_HID;
        RUN(&op, "H5Gcreate2", gid = H5Gcreate2(side, g, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
        const hsize_t o = (hsize_t)off[k], n = (hsize_t)(off[k + 1] - off[k]);
        if (!op.call) virtual_rows(gid, "connectivity", H5T_NATIVE_INT64, ".", "/connectivity", maxn, 0, n, 1, &op);
        for (int q = 0; q < NF && !op.call; q++) {
            if (!present[q]) continue;
            snprintf(dset, sizeof dset, "/cells/%s", fields[q].name);
            virtual_rows(gid, fields[q].name, fields[q].mtype, src, dset, rows, o, n, fields[q].width, &op);
        }
        if (gid >= 0) H5Gclose(gid);
    }
    if (op.call) {
        rc = H5OP_FAIL(&op, ((h5obj){side, part, NULL}), NULL);
        goto done;
    }
    /* the XML */
    if (!(x = fopen(xpart, "w"))) {
        rc = COL_FAIL(e, "cannot write %s: %s", xpart, strerror(errno));
        goto done;
    }
    const char *cb = base_name(companion);
    fprintf(x, "<?xml version=\"1.0\" ?>\n<!-- colony: the frames of %s (rows per /frames/offset) as points; lengths in a,\n"
               "     times in t*. The datasets of %s are views of %s: nothing is copied. -->\n",
            base_name(run), cb, base_name(run));
    fprintf(x, "<Xdmf Version=\"3.0\">\n  <Domain>\n    <Grid Name=\"frames\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
    for (size_t k = 0; k < nt; k++) {
        const long long n = (long long)(off[k + 1] - off[k]);
        fprintf(x, "      <Grid Name=\"frame %zu\" GridType=\"Uniform\">\n        <Time Value=\"%.17g\"/>\n", k, times[k]);
        fprintf(x, "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"%lld\" NodesPerElement=\"1\">\n"
                   "          <DataItem Dimensions=\"%lld\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">%s:/f%06zu/connectivity</DataItem>\n"
                   "        </Topology>\n", n, n, cb, k);
        fprintf(x, "        <Geometry GeometryType=\"XY\">\n"
                   "          <DataItem Dimensions=\"%lld 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">%s:/f%06zu/position</DataItem>\n"
                   "        </Geometry>\n", n, cb, k);
        for (int q = 0; q < NF; q++) {
            if (!present[q]) continue;
            const int vec = fields[q].width > 1;
            fprintf(x, "        <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n"
                       "          <DataItem Dimensions=\"%lld%s\" NumberType=\"%s\" Precision=\"%s\" Format=\"HDF\">%s:/f%06zu/%s</DataItem>\n"
                       "        </Attribute>\n",
                    fields[q].name, vec ? "Vector" : "Scalar", n, vec ? " 2" : "", fields[q].xtype, fields[q].prec, cb, k,
                    fields[q].name);
        }
        fprintf(x, "      </Grid>\n");
    }
    fprintf(x, "    </Grid>\n  </Domain>\n</Xdmf>\n");
    if (ferror(x) | (fclose(x) != 0)) {
        x = NULL;
        rc = COL_FAIL(e, "cannot write %s", xpart);
        goto done;
    }
    x = NULL;
done:
    if (x) fclose(x);
    if (side >= 0 && H5Fclose(side) < 0 && !rc) rc = col_h5i_fail(e, __func__, __LINE__, "H5Fclose", (h5obj){H5I_INVALID_HID, part, NULL}, NULL);
    if (f >= 0) H5Fclose(f);
    if (rc) col_out_abort(&oc), col_out_abort(&ox);
    else if (col_out_commit(&oc, e)) rc = -1, col_out_abort(&ox);
    else rc = col_out_commit(&ox, e);
    free(companion), free(src), free(times), free(off);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

int col_h5_xdmf_companion_is_ours(const char *path)
{
    col_err e = {0};
    if (col_init(&e)) return 0;
    const hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) {
        H5Eclear2(H5E_DEFAULT);
        return 0;
    }
    const htri_t has = H5Aexists(f, "colony");
    if (has < 0) H5Eclear2(H5E_DEFAULT);
    H5Fclose(f);
    return has > 0;
}
