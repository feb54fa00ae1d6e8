/* HDF5 output: one file per run, readable with h5py and h5dump, that stays readable if the run is killed.
 * This file writes the file, its frames, series, divisions and status; the checkpoint is written and read
 * in h5/checkpoint.c, and the dataset specs and helpers are in h5/schema.c.
 *
 * Layout (every dataset carries "units" and "description" attributes; the root carries the parameters,
 * the scene text and the version):
 *   /frames/{time,step,n}       one row per stored frame (T rows)
 *   /frames/offset              T+1 rows: frame k is rows offset[k] .. offset[k+1]-1 of every /cells dataset
 *   /cells/{position,radius,type,id,clone[,velocity,overlap,generation,growth]}   ragged per-cell rows
 *                               (the cell fields of COL_CELL_FIELDS whose frames column asks for them)
 *   /profiles/{offset,lo,hi,count[,overlap,velocity,radius,sigma_*,pressure][,centre]}  ragged per-bin rows
 *   /series/{time,step,N,n_total,R|L,area}                    time series
 *   /divisions/{time,id,parent,position,generation}           one row per daughter
 *   /restart/{parent,...,scalars}  every frame's restart point, rows as /cells (h5/checkpoint.c)
 *   /checkpoint/{position,radius,...}  the latest checkpoint (h5/checkpoint.c)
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
 *   choice for SWMR writers. The price is the abandoned old tails, kept small by small chunks (CHUNK_* in
 *   h5/schema.h);
 * - after each flush the end of the file moves past a small gap, so that HDF5 cannot reclaim the last
 *   flushed block by shrinking the file either, and the file never shrinks (col_h5i_sync);
 * - the file is written as OUT.part and renamed to OUT when the run ends (whatever ends it but a kill or
 *   a failure to write): an earlier OUT stays as it was until then, and a killed run leaves OUT.part, a
 *   readable file with every complete frame, from which colony run --restart continues;
 * - each flush writes the superblock, which records the end of the allocated space, before the metadata
 *   that points into that space (the file driver of h5/vfd.c), so no kill leaves metadata pointing
 *   past the recorded end;
 * Reproducibility: object modification times are switched off, and the only host- or time-dependent values are
 * /run's provenance attributes (write_provenance: wall time, host, machine, start), which tests/h5compare.py leaves
 * out; with SOURCE_DATE_EPOCH set they are fixed too, so the same scene and seed give identical bytes. */
#include "schema.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <time.h>
#include <sys/utsname.h>
#include <fcntl.h>
#include <sys/file.h>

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
    if (op.call) return H5OP_FAIL(&op, col_h5i_obj(h, h->status, "/run/status"), NULL);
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
    const h5obj o = col_h5i_obj(h, h->status, "/run/status");
    if (op.call) return H5OP_FAIL(&op, o, NULL);
    COL_TRY(e, col_h5i_attr_str(o, "units", "text", e));
    COL_TRY(e, col_h5i_attr_str(o, "description",
                                "why the run ended: \"running\" while it runs (a killed run keeps it), then the "
                                "stop condition (t_end, stop_R_chi, ...) or \"error: \" and the message",
                                e));
    COL_TRY(e, write_status(h, "running", e));
    return 0;
}

/* ---------- provenance: where and how long (attributes of /run, rewritten at every frame and at close) ---------- */

static double mono_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* "model name" of /proc/cpuinfo (x86), or "" */
static void cpu_model(char *out, size_t n)
{
    out[0] = 0;
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[512];
    while (f && fgets(line, sizeof line, f)) {
        const char *c = strchr(line, ':');
        if (strncmp(line, "model name", 10) || !c) continue;
        for (c++; *c == ' ' || *c == '\t'; c++) {}
        snprintf(out, n, "%s", c);
        out[strcspn(out, "\n")] = 0;
        break;
    }
    if (f) fclose(f);
}

/* /run's attributes: wall_s (the run's wall time so far, over every part a restart continued), parts, and this
 * part's host, machine (OS, architecture, CPU, cores) and start: a run killed keeps them as of its last frame.
 * They describe the run, not its physics: tests/h5compare.py leaves them out of its comparison. */
static int write_provenance(col_h5 *h, col_err *e)
{
    if (h->run < 0) return 0;
    const h5obj o = col_h5i_obj(h, h->run, "/run");
    /* SOURCE_DATE_EPOCH set (reproducible-builds.org): files byte for byte the same from run to run, the start
     * that time, no wall time, host or machine */
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    const int fixed = sde && *sde;
    COL_TRY(e, col_h5i_attr_f64(o, "wall_s", fixed ? 0 : h->wall_prior + (mono_now() - h->t_open), e));
    COL_TRY(e, col_h5i_attr_i64(o, "parts", h->parts_prior + 1, e));
    const col_sim *s = h->sim;
    if (s && s->sleep_tol > 0) { /* what sleep did in this part (the summary's line, kept where a sweep's run has it) */
        COL_TRY(e, col_h5i_attr_f64(o, "sleep_asleep_fraction", col_sleep_asleep_fraction(s), e));
        COL_TRY(e, col_h5i_attr_i64(o, "sleep_wakes", s->sleep_wakes, e));
    }
    if (h->prov_done) return 0; /* the rest is written once, with the first frame */
    h->prov_done = 1;
    struct utsname u;
    char host[256] = "", machine[1024] = "", cpu[256];
    const int un = !fixed && uname(&u) == 0;
    if (un) snprintf(host, sizeof host, "%s", u.nodename);
    cpu_model(cpu, sizeof cpu);
    if (!fixed)
        snprintf(machine, sizeof machine, "%s %s %s; %s%s%ld cores", un ? u.sysname : "", un ? u.release : "",
                 un ? u.machine : "", cpu, cpu[0] ? "; " : "", sysconf(_SC_NPROCESSORS_ONLN));
    COL_TRY(e, col_h5i_attr_str(o, "host", host, e));
    COL_TRY(e, col_h5i_attr_str(o, "machine", machine, e));
    COL_TRY(e, col_h5i_attr_str(o, "started", h->started, e));
    COL_TRY(e, col_h5i_attr_str(o, "colony_version", COL_VERSION, e));
    return 0;
}

void col_h5_set_history(col_h5 *h, double wall_s, int64_t parts)
{
    if (h) h->wall_prior = wall_s > 0 ? wall_s : 0, h->parts_prior = parts > 0 ? parts : 0;
}

/* ---------- writers ---------- */

/* Make everything written so far durable, then move the end of the file past a small gap: the block that
 * ends the file now is referenced by the flushed metadata, and were it freed before the next flush (its
 * chunk rewritten), HDF5 would shrink the file over it and put the new data in its place. The file only
 * ever grows (a shrinking file meets the superblock that still records the larger size, "truncated
 * file", if killed in between). */
int col_h5i_sync(col_h5 *h, col_err *e)
{
    const h5obj f = col_h5i_obj(h, h->file, NULL);
    H5CHK(H5Fflush(h->file, H5F_SCOPE_GLOBAL), "H5Fflush", f);
    H5CHK(H5Fincrement_filesize(h->file, 8), "H5Fincrement_filesize", f);
    return 0;
}

int col_h5i_flush_series(col_h5 *h, col_err *e)
{
    if (h->sb_n == 0) return 0;
    const hsize_t cur = h->nseries, n = h->sb_n;
    COL_TRY(e, col_h5i_put_rows(h, D_S_TIME, cur, n, h->sb_time, e));
    COL_TRY(e, col_h5i_put_rows(h, D_S_STEP, cur, n, h->sb_step, e));
    COL_TRY(e, col_h5i_put_rows(h, D_S_N, cur, n, h->sb_N, e));
    COL_TRY(e, col_h5i_put_rows(h, D_S_NTOT, cur, n, h->sb_ntot, e));
    COL_TRY(e, col_h5i_put_rows(h, h->channel ? D_S_L : D_S_R, cur, n, h->sb_size, e));
    COL_TRY(e, col_h5i_put_rows(h, D_S_AREA, cur, n, h->sb_area, e));
    h->nseries += n;
    h->sb_n = 0;
    return 0;
}

/* Append the division log's rows that this file has not logged yet (does not clear the log, which is the
 * caller's): the daughters' ids grow with every division, so those of ids from h->logged_id on. A frame that
 * failed after its divisions went in, written again, or the close after a frame, adds none twice. */
static int write_divlog(col_h5 *h, const col_sim *s, col_err *e)
{
    size_t k = 0;
    while (k < s->divlog.n && s->divlog.id[k] < h->logged_id) k++;
    const size_t n = s->divlog.n - k;
    if (n == 0) return 0;
    const hsize_t cur = h->ndiv;
    COL_TRY(e, col_h5i_gather_xy(h, s->divlog.x + k, s->divlog.y + k, n, e));
    COL_TRY(e, col_h5i_put_rows(h, D_V_TIME, cur, n, s->divlog.time + k, e));
    COL_TRY(e, col_h5i_put_rows(h, D_V_ID, cur, n, s->divlog.id + k, e));
    COL_TRY(e, col_h5i_put_rows(h, D_V_PARENT, cur, n, s->divlog.parent + k, e));
    COL_TRY(e, col_h5i_put_rows(h, D_V_POS, cur, n, h->xy, e));
    COL_TRY(e, col_h5i_put_rows(h, D_V_GEN, cur, n, s->divlog.gen + k, e));
    h->ndiv += n;
    h->logged_id = s->divlog.id[s->divlog.n - 1] + 1;
    return 0;
}

/* Close every handle and free everything, without writing. */
static void destroy(col_h5 *h)
{
    for (int k = 0; k < D_COUNT; k++) col_h5i_close_id(&h->ds[k]);
    col_h5i_close_id(&h->ckpt);
    col_h5i_close_id(&h->status);
    col_h5i_close_id(&h->run);
    if (h->file >= 0) H5Fclose(h->file);
    h->file = H5I_INVALID_HID;
    free(h->sb_time);
    free(h->sb_size);
    free(h->sb_area);
    free(h->sb_step);
    free(h->sb_N);
    free(h->sb_ntot);
    free(h->xy);
    col_out_keep(&h->out);
    free(h);
}

/* profile field f (COL_PF_*) is stored: always with profiles, or when its [output] profiles bit is set */
static int profile_stored(const col_h5 *h, int f)
{
#define BIT_(m, ds, units, desc, bit) bit,
    static const unsigned bits[] = {COL_PROFILE_FIELDS(BIT_)};
#undef BIT_
    return h->profiles && (!bits[f] || (h->profiles & bits[f]));
}

static int create_all(col_h5 *h, const col_scene *sc, col_err *e)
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
    if (!op.call && col_h5i_use_ordered_driver(fapl, e)) { /* the superblock before the metadata it covers */
        H5Pclose(fcpl), H5Pclose(fapl);
        return col_err_push(e, __func__, __LINE__);
    }
    /* OUT.part is new (exclusive creation): another run writing it now, or the file a killed run left with frames
     * to continue, is never overwritten; a killed run's file without a complete frame (killed in its first moments:
     * nothing to continue from) is replaced, and the run says so */
    if (!op.call && access(h->out.part, F_OK) == 0) {
        const int live = col_out_part_in_use(h->out.part);
        if (live || col_h5_part_keep(h->out.part, e)) {
            H5Pclose(fcpl), H5Pclose(fapl);
            if (live)
                COL_FAIL(e, "%s is being written by a running colony now (it holds the file's lock): wait for it or stop "
                            "it, or write to another -o", h->out.part);
            e->status = 2; /* the user's to decide, as a bad option */
            return -1;
        }
        if (remove(h->out.part) != 0) {
            H5Pclose(fcpl), H5Pclose(fapl);
            return COL_FAIL(e, "%s: a killed run's file without a complete frame, cannot be replaced: %s", h->out.part,
                            strerror(errno));
        }
        h->replaced_part = 1;
    }
    RUN(&op, "H5Fcreate", h->file = H5Fcreate(h->out.part, H5F_ACC_EXCL, fcpl, fapl));
    if (h->file >= 0) h->created = 1;
    if (fcpl >= 0) H5Pclose(fcpl);
    if (fapl >= 0) H5Pclose(fapl);
    if (op.call) return H5OP_FAIL(&op, col_h5i_obj(h, H5I_INVALID_HID, NULL), NULL);

    /* root attributes */
    const h5obj R = col_h5i_obj(h, h->file, "/");
    COL_TRY(e, col_h5i_attr_f64(R, "theta1", sc->theta1, e));
    COL_TRY(e, col_h5i_attr_f64(R, "theta2", sc->theta2, e));
    if (sc->has_medium) COL_TRY(e, col_h5i_attr_f64(R, "beta", sc->beta, e));
    COL_TRY(e, col_h5i_attr_f64(R, "chi", 0.5 / sqrt(sc->theta1), e));
    COL_TRY(e, col_h5i_attr_f64(R, "u0", 1.0 / sqrt(sc->theta1), e));
    COL_TRY(e, col_h5i_attr_f64(R, "d_c", 1.0 / sc->theta2, e));
    COL_TRY(e, col_h5i_attr_str(R, "geometry", h->channel ? "channel" : "free", e));
    if (h->channel) COL_TRY(e, col_h5i_attr_f64(R, "width", sc->width, e));
    COL_TRY(e, col_h5i_attr_u64(R, "seed", sc->seed, e));
    COL_TRY(e, col_h5i_attr_f64(R, "dt", sc->dt_auto ? NAN : sc->dt, e));
    COL_TRY(e, col_h5i_attr_str(R, "dt_mode", sc->dt_auto ? "auto" : "fixed", e));
    char why[512];
    const col_integrator *in = col_scene_integrator(sc, why, sizeof why);
    COL_TRY(e, col_h5i_attr_str(R, "integrator", in ? in->name : sc->integrator, e)); /* the method used */
    COL_TRY(e, col_h5i_attr_str(R, "integrator_requested", sc->integrator, e));   /* the scene's: a name or auto */
    COL_TRY(e, col_h5i_attr_str(R, "integrator_reason", why, e));
    COL_TRY(e, col_h5i_attr_str(R, "scene", sc->text, e));
    COL_TRY(e, col_h5i_attr_str(R, "scene_source", sc->source ? sc->source : sc->text, e));
    COL_TRY(e, col_h5i_attr_str(R, "scene_overrides", sc->overrides ? sc->overrides : "", e));
    COL_TRY(e, col_h5i_attr_str(R, "scene_path", sc->path, e));
    COL_TRY(e, col_h5i_attr_str(R, "version", COL_VERSION, e));
    char list[256];
    /* the cell fields that [output] fields can ask for (the others' bits are never set) */
#define FNAME1(m, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) #ds,
#define FNAME2(m, m2, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) #ds,
#define FBIT1(m, ctype, kind, units, comment, flags, divlog, frames, ...) frames,
#define FBIT2(m, m2, ctype, kind, units, comment, flags, divlog, frames, ...) frames,
    static const char *const fnames[] = {COL_CELL_FIELDS(FNAME1, FNAME2)};
    static const unsigned fbits[] = {COL_CELL_FIELDS(FBIT1, FBIT2)};
    flag_list(list, sizeof list, sc->fields, fnames, fbits, COL_NCELLFIELDS);
    COL_TRY(e, col_h5i_attr_str(R, "fields", list, e));
    static const char *const pnames[] = {"overlap", "velocity", "stress", "radius"};
    static const unsigned pbits[] = {COL_PROF_OVERLAP, COL_PROF_VELOCITY, COL_PROF_STRESS, COL_PROF_RADIUS};
    flag_list(list, sizeof list, sc->profiles, pnames, pbits, 4);
    COL_TRY(e, col_h5i_attr_str(R, "profiles", list, e));

    /* groups */
    hid_t gcpl = H5I_INVALID_HID;
    RUN(&op, "H5Pcreate", gcpl = H5Pcreate(H5P_GROUP_CREATE));
    RUN(&op, "H5Pset_obj_track_times", H5Pset_obj_track_times(gcpl, 0));
    if (op.call) {
        if (gcpl >= 0) H5Pclose(gcpl);
        return H5OP_FAIL(&op, col_h5i_obj(h, H5I_INVALID_HID, "group creation properties"), NULL);
    }
    int grc = 0;
    static const char *const groups[] = {"/frames", "/cells", "/series", "/divisions", "/run"};
    for (size_t i = 0; i < sizeof groups / sizeof *groups && !grc; i++)
        grc = col_h5i_make_group(h, groups[i], gcpl, strcmp(groups[i], "/run") ? NULL : &h->run, e);
    if (!grc && h->restart_frames) grc = col_h5i_make_group(h, "/restart", gcpl, NULL, e);
    if (!grc && h->profiles) grc = col_h5i_make_group(h, "/profiles", gcpl, NULL, e);
    if (!grc) grc = col_h5i_make_group(h, "/checkpoint", gcpl, &h->ckpt, e);
    H5Pclose(gcpl);
    if (grc) return col_err_push(e, __func__, __LINE__);

    /* frames and cells */
    for (int k = D_FR_TIME; k <= D_FR_OFFSET; k++) COL_TRY(e, col_h5i_make_ds(h, k, e));
    for (int f = 0; f < COL_NCELLFIELDS; f++)
        if (col_h5i_in_frames(f, h->fields)) COL_TRY(e, col_h5i_make_ds(h, D_CELL + f, e));
    const int64_t zero = 0;
    COL_TRY(e, col_h5i_put_rows(h, D_FR_OFFSET, 0, 1, &zero, e));
    if (h->restart_frames) COL_TRY(e, col_h5i_restart_create(h, e));

    /* profiles */
    if (h->profiles) {
        const h5obj g = col_h5i_obj(h, H5Gopen2(h->file, "/profiles", H5P_DEFAULT), "/profiles");
        H5CHK(g.id, "H5Gopen2", g);
        int arc = col_h5i_attr_f64(g, "bin_width", h->prof_width, e);
        if (!arc)
            arc = col_h5i_attr_str(g, "centre",
                                   h->channel ? "none: slabs in y measured from the wall at y = 0"
                                              : "annuli about the centroid of the active cells; each frame's "
                                                "(cx, cy) is in /profiles/centre (T x 2)",
                                   e);
        if (!arc) arc = col_h5i_attr_str(g, "kind", h->channel ? "slabs" : "annuli", e);
        if (!arc)
            arc = col_h5i_attr_str(g, "description",
                                   "profiles of the active cells at every frame; ragged per-bin rows indexed by "
                                   "/profiles/offset (T+1 entries, aligned with /frames)",
                                   e);
        H5Gclose(g.id);
        if (arc) return col_err_push(e, __func__, __LINE__);
        COL_TRY(e, col_h5i_make_ds(h, D_P_OFFSET, e));
        for (int f = 0; f < COL_NPROFILEFIELDS; f++)
            if (profile_stored(h, f)) COL_TRY(e, col_h5i_make_ds(h, D_P_lo + f, e));
        if (!h->channel) COL_TRY(e, col_h5i_make_ds(h, D_P_CENTRE, e));
        COL_TRY(e, col_h5i_put_rows(h, D_P_OFFSET, 0, 1, &zero, e));
    }

    /* series, divisions, checkpoint, status */
    COL_TRY(e, col_h5i_make_ds(h, D_S_TIME, e));
    COL_TRY(e, col_h5i_make_ds(h, D_S_STEP, e));
    COL_TRY(e, col_h5i_make_ds(h, D_S_N, e));
    COL_TRY(e, col_h5i_make_ds(h, D_S_NTOT, e));
    COL_TRY(e, col_h5i_make_ds(h, h->channel ? D_S_L : D_S_R, e));
    COL_TRY(e, col_h5i_make_ds(h, D_S_AREA, e));
    for (int k = D_V_TIME; k <= D_V_GEN; k++) COL_TRY(e, col_h5i_make_ds(h, k, e));
    COL_TRY(e, col_h5i_checkpoint_create(h, e));
    COL_TRY(e, make_status(h, e));

    COL_TRY(e, col_h5i_sync(h, e));
    return 0;
}

/* ---------- public ---------- */

int col_h5_create(col_h5 **hp, const char *path, const col_scene *sc, const col_sim *s, col_err *e)
{
    *hp = NULL;
    COL_TRY(e, col_init(e)); /* HDF5 prints no error stack: errors are reported through e */
    col_h5 *h = calloc(1, sizeof *h);
    if (!h) return COL_FAIL(e, "out of memory");
    h->file = h->ckpt = h->status = h->run = H5I_INVALID_HID;
    h->t_open = mono_now();
    const char *sde = getenv("SOURCE_DATE_EPOCH");
    const time_t now = sde && *sde ? (time_t)strtoll(sde, NULL, 10) : time(NULL);
    struct tm tmv;
    if (gmtime_r(&now, &tmv)) strftime(h->started, sizeof h->started, "%Y-%m-%dT%H:%M:%SZ", &tmv);
    for (int k = 0; k < D_COUNT; k++) h->ds[k] = H5I_INVALID_HID;
    if (col_out_name(&h->out, path, e)) {
        free(h);
        return col_err_push(e, __func__, __LINE__);
    }
    h->channel = sc->geometry == COL_GEOM_CHANNEL;
    h->fields = sc->fields;
    h->profiles = sc->profiles;
    h->restart_frames = sc->restart_frames;
    h->prof_width = sc->profile_width > 0 ? sc->profile_width : col_profile_default_width(s);
    h->sim = s;
    if (create_all(h, sc, e)) {
        if (h->created) col_out_abort(&h->out); /* our skeleton without a frame: nothing to keep */
        destroy(h);
        return col_err_push(e, __func__, __LINE__);
    }
    *hp = h;
    return 0;
}

int col_h5_frame(col_h5 *h, const col_sim *s, const col_profile *p, col_err *e)
{
    if (!h || h->file < 0) return COL_FAIL(e, "HDF5 output is not open");
    if (h->profiles && !p) return COL_FAIL(e, "the run stores profiles: a frame needs them (col_profile_compute)");
    h->sim = s;
    COL_TRY(e, col_h5i_flush_series(h, e));

    /* per-cell rows */
    const size_t n = s->n;
    const hsize_t cur = h->ncellrows;
    for (int f = 0; f < COL_NCELLFIELDS; f++)
        if (col_h5i_in_frames(f, h->fields)) COL_TRY(e, col_h5i_put_field(h, D_CELL + f, s, f, cur, n, e));
    if (h->restart_frames) COL_TRY(e, col_h5i_restart_write(h, s, cur, h->nframes, e)); /* a restart point */

    /* profiles */
    hsize_t nb = 0;
    if (h->profiles) {
        nb = p->nbins;
        const hsize_t bc = h->nbinrows;
        for (int f = 0; f < COL_NPROFILEFIELDS; f++)
            if (profile_stored(h, f))
                COL_TRY(e, col_h5i_put_rows(h, D_P_lo + f, bc, nb, *col_profile_field((col_profile *)p, f), e));
        if (!h->channel) {
            const double c[2] = {p->cx, p->cy};
            COL_TRY(e, col_h5i_put_rows(h, D_P_CENTRE, h->nframes, 1, c, e));
        }
    }

    /* divisions since the last frame */
    COL_TRY(e, write_divlog(h, s, e));

    const hsize_t f = h->nframes;
    const int64_t step = s->step, nn = (int64_t)n;
    COL_TRY(e, col_h5i_put_rows(h, D_FR_TIME, f, 1, &s->t, e));
    COL_TRY(e, col_h5i_put_rows(h, D_FR_STEP, f, 1, &step, e));
    COL_TRY(e, col_h5i_put_rows(h, D_FR_N, f, 1, &nn, e));
    COL_TRY(e, write_provenance(h, e));

    /* Commit in two flushes. A flush writes its metadata in address order, not in the order of the calls,
     * so a kill inside one can leave some datasets extended and others not. The first makes the frame's
     * data durable; the second appends the offsets that make it complete. Those are uncompressed, their
     * last chunk rewritten in place: that flush changes little more than their extents. */
    COL_TRY(e, col_h5i_sync(h, e));
    const int64_t off = (int64_t)(cur + n), poff = (int64_t)(h->nbinrows + nb);
    if (h->profiles) COL_TRY(e, col_h5i_put_rows(h, D_P_OFFSET, f + 1, 1, &poff, e));
    COL_TRY(e, col_h5i_put_rows(h, D_FR_OFFSET, f + 1, 1, &off, e));
    COL_TRY(e, col_h5i_sync(h, e));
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
            COL_TRY(e, col_h5i_flush_series(h, e));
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

/* The checkpoint with the series flushed before it and the file synced after it. */
int col_h5_checkpoint(col_h5 *h, const col_sim *s, col_err *e)
{
    if (!h || h->file < 0) return COL_FAIL(e, "HDF5 output is not open");
    h->sim = s;
    COL_TRY(e, col_h5i_flush_series(h, e));
    COL_TRY(e, col_h5i_checkpoint_write(h, s, e));
    COL_TRY(e, col_h5i_sync(h, e));
    return 0;
}

double col_h5_profile_width(const col_h5 *h) { return h->prof_width; }

int col_h5_replaced_part(const col_h5 *h) { return h->replaced_part; }

void col_h5_abandon(col_h5 *h)
{
    if (!h) return;
    col_out_abort(&h->out);
    destroy(h);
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
        CLOSE_STEP(col_h5i_flush_series(h, &tmp));
        if (h->sim) {
            CLOSE_STEP(write_divlog(h, h->sim, &tmp)); /* its divisions since the last frame */
            if (!col_h5i_checkpoint_current(h, h->sim)) CLOSE_STEP(col_h5i_checkpoint_write(h, h->sim, &tmp));
        }
        CLOSE_STEP(write_provenance(h, &tmp));
        if (h->status >= 0) CLOSE_STEP(write_status(h, status, &tmp));
    }
#undef CLOSE_STEP
    const int lost = h->file >= 0 && col_h5i_ordered_failed(h->file);
    if (lost && rc == 0) {
        rc = -1;
        if (e) COL_FAIL(e, "%s: a write failed earlier (a full disk?): the file keeps its last complete flush", h->out.part);
    }
    for (int k = 0; k < D_COUNT; k++) col_h5i_close_id(&h->ds[k]);
    col_h5i_close_id(&h->ckpt);
    col_h5i_close_id(&h->status);
    col_h5i_close_id(&h->run);
    if (h->file >= 0 && H5Fclose(h->file) < 0 && rc == 0) {
        rc = -1;
        col_h5i_fail(e, __func__, __LINE__, "H5Fclose", col_h5i_obj(h, H5I_INVALID_HID, NULL), NULL);
    }
    h->file = H5I_INVALID_HID;
    /* complete: into place (an earlier file of that name was left alone until now); else OUT.part keeps
     * every complete frame */
    if (rc == 0 && rename(h->out.part, h->out.path) != 0) {
        rc = -1;
        if (e) COL_FAIL(e, "cannot rename %s to %s: %s (the run is in %s)", h->out.part, h->out.path, strerror(errno), h->out.part);
    } else if (rc != 0 && e) {
        col_err_push(e, __func__, __LINE__);
        const size_t l = strlen(e->msg);
        if (l < sizeof e->msg)
            snprintf(e->msg + l, sizeof e->msg - l, " (the run so far is in %.1040s; %.1024s was left as it was)",
                     h->out.part, h->out.path);
    }
    destroy(h);
    return rc;
}

size_t col_h5_nframes(const col_h5 *h)
{
    return h ? (size_t)h->nframes : 0;
}
