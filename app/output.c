/* The commands' outputs under the one set of rules of sim/outfile.h: the checks before a command starts, and the
 * pictures, movies and XDMF sidecars written as OUT.part and renamed when complete. */
#include "app.h"
#include "h5/h5.h"
#include "sim/outfile.h"

#include <dirent.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

int colony_check_out(const char *cmd, const char *path, int force, colony_kind kind, const char *const *inputs, int n)
{
    static const char *const what[] = {"the output", "the picture", "the movie", "the XDMF file", "the XDMF companion"};
    static int (*const ours[])(const char *) = {NULL, col_out_png_is_ours, col_out_mp4_is_ours, col_out_xmf_is_ours,
                                                 colony_companion_is_ours};
    const col_out_rules r = {.force = force, .inputs = inputs, .ninputs = n, .ours = ours[kind], .what = what[kind]};
    col_err e = {0};
    if (col_out_check(path, &r, &e) == 0) return 0;
    const int unmarked = kind == COLONY_OUT_MP4 && !force && strstr(e.msg, "is not colony's");
    fprintf(stderr, "%s: %s%s\n", cmd, e.msg,
            unmarked ? " (colony's movies carry a mark since 2026-12-24: an older one of colony's needs --force once)" : "");
    return 1;
}

int colony_png_out(const char *path, const colr_image *im, const char *const *keys, const char *const *values, int n,
                   col_err *e)
{
    col_out o;
    COL_TRY(e, col_out_begin(&o, path, NULL, e));
    if (colr_png_write(o.part, im, keys, values, n, e)) {
        col_out_abort(&o);
        return col_err_push(e, __func__, __LINE__);
    }
    COL_TRY(e, col_out_commit(&o, e));
    return 0;
}

int colony_movie_open(colony_movie *m, const char *path, int w, int h, const colony_picture_opts *pic, col_err *e)
{
    memset(m, 0, sizeof *m);
    COL_TRY(e, col_out_begin(&m->out, path, NULL, e));
    if (colr_mp4_open(&m->mp4, m->out.part, w, h, pic->fps, pic->crf, pic->preset, e)) {
        col_out_abort(&m->out);
        return col_err_push(e, __func__, __LINE__);
    }
    return 0;
}

int colony_movie_add(colony_movie *m, const colr_image *im, col_err *e) { return colr_mp4_add(m->mp4, im, e); }

int colony_movie_close(colony_movie *m, col_err *e)
{
    if (!m->mp4) return 0;
    const int rc = colr_mp4_close(m->mp4, e);
    m->mp4 = NULL;
    if (rc) {
        col_out_abort(&m->out);
        return col_err_push(e, __func__, __LINE__);
    }
    COL_TRY(e, col_out_commit(&m->out, e));
    return 0;
}

void colony_movie_abort(colony_movie *m)
{
    colr_mp4_abort(m->mp4);
    m->mp4 = NULL;
    col_out_abort(&m->out);
}

char *colony_xmf_name(const char *run)
{
    /* RUN.h5 (or .hdf5, .he5) -> RUN.xmf; any other name gets .xmf appended, so that the XDMF is never the run */
    const char *dot = strrchr(run, '.'), *slash = strrchr(run, '/');
    size_t keep = strlen(run);
    if (dot && (!slash || dot > slash) && (!strcasecmp(dot, ".h5") || !strcasecmp(dot, ".hdf5") || !strcasecmp(dot, ".he5")))
        keep = (size_t)(dot - run);
    char *x = malloc(keep + 5);
    if (!x) return NULL;
    memcpy(x, run, keep);
    memcpy(x + keep, ".xmf", 5);
    return x;
}

int colony_companion_is_ours(const char *companion)
{
    /* colony's mark in it (h5/xdmf.c), or, for companions written before the mark, its XMF beside it colony's */
    if (col_h5_xdmf_companion_is_ours(companion)) return 1;
    const size_t l = strlen(companion);
    if (l < 6 || strcmp(companion + l - 5, ".hdf5")) return 0;
    char *x = strndup(companion, l - 5);
    const int ours = x && col_out_xmf_is_ours(x);
    free(x);
    return ours;
}

int colony_xdmf_check(const char *cmd, const char *xmf, int force, const char *const *inputs, int n)
{
    char *side = col_str_cat(xmf, ".hdf5");
    const int bad = !side || colony_check_out(cmd, xmf, force, COLONY_OUT_XMF, inputs, n) ||
                    colony_check_out(cmd, side, force, COLONY_OUT_COMPANION, inputs, n);
    free(side);
    return bad;
}

int colony_xdmf_beside(const char *run, int force, char **xmf, col_err *e)
{
    *xmf = colony_xmf_name(run);
    char *side = *xmf ? col_str_cat(*xmf, ".hdf5") : NULL;
    if (!side) {
        free(*xmf), *xmf = NULL;
        return COL_FAIL(e, "out of memory");
    }
    const col_out_rules xr = {.force = force, .inputs = &run, .ninputs = 1, .ours = col_out_xmf_is_ours, .what = "the XDMF file"},
                        sr = {.force = force, .inputs = &run, .ninputs = 1, .ours = colony_companion_is_ours,
                              .what = "the XDMF companion"};
    int rc = 0;
    const int xbad = col_out_check(*xmf, &xr, e) != 0, sbad = !xbad && col_out_check(side, &sr, e) != 0;
    if (xbad || sbad) { /* the callers checked before the run: a file that appeared since, left as it is */
        char m[sizeof e->msg];
        snprintf(m, sizeof m, "%s", e->msg);
        COL_FAIL(e, "no XDMF for %.1000s: %.3000s", run, m);
        rc = 1;
    } else if (col_h5_write_xdmf(run, *xmf, e)) {
        rc = col_err_push(e, __func__, __LINE__);
    }
    free(side);
    return rc;
}

int colony_check_frames_dir(const char *cmd, const char *dir, int force)
{
    struct stat st;
    if (stat(dir, &st) != 0) return 0; /* made when the run starts */
    if (!S_ISDIR(st.st_mode)) {
        fprintf(stderr, "%s: --frames %s: not a folder\n", cmd, dir);
        return 1;
    }
    DIR *d = opendir(dir);
    if (!d) {
        fprintf(stderr, "%s: --frames %s: cannot read the folder\n", cmd, dir);
        return 1;
    }
    int bad = 0;
    for (struct dirent *de; !bad && (de = readdir(d));) {
        const size_t l = strlen(de->d_name);
        if (strncmp(de->d_name, "frame_", 6) || l < 10 || strcmp(de->d_name + l - 4, ".png")) continue;
        char *p = col_str_cat(dir, "/"), *q = p ? col_str_cat(p, de->d_name) : NULL;
        bad = !q || colony_check_out(cmd, q, force, COLONY_OUT_PNG, NULL, 0);
        free(p), free(q);
    }
    closedir(d);
    return bad;
}
