/* The rules of every file colony writes (sim/outfile.h says them). */
#include "outfile.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

char *col_str_cat(const char *a, const char *b)
{
    const size_t la = strlen(a), lb = strlen(b);
    char *s = malloc(la + lb + 1);
    if (!s) return NULL;
    memcpy(s, a, la);
    memcpy(s + la, b, lb + 1);
    return s;
}

/* 1 when p and q name one file: the same device and inode when p exists, else the same name */
static int same_file(const char *p, const char *q)
{
    struct stat sp, sq;
    if (stat(p, &sp) == 0 && stat(q, &sq) == 0) return sp.st_dev == sq.st_dev && sp.st_ino == sq.st_ino;
    return !strcmp(p, q);
}

int col_out_check(const char *path, const col_out_rules *r, col_err *e)
{
    const char *what = r && r->what ? r->what : "the output";
    if (!path || !path[0]) {
        COL_FAIL(e, "%s: an empty file name", what);
        e->status = 2;
        return -1;
    }
    for (int i = 0; r && i < r->ninputs; i++)
        if (r->inputs[i] && same_file(path, r->inputs[i])) {
            COL_FAIL(e, "%s %s is an input (%s): it would be replaced by what is read from it; choose another name",
                     what, path, r->inputs[i]);
            e->status = 2;
            return -1;
        }
    struct stat st;
    if (stat(path, &st) != 0) return 0; /* nothing there */
    if (S_ISDIR(st.st_mode)) {
        COL_FAIL(e, "%s %s is a folder", what, path);
        e->status = 2;
        return -1;
    }
    if (r && r->force) return 0;
    if (r && r->ours && r->ours(path)) return 0; /* colony's own, of this kind: written again */
    COL_FAIL(e, "%s %s exists%s: give --force to replace it, or another name", what, path,
             r && r->ours ? " and is not colony's" : "");
    e->status = 2;
    return -1;
}

int col_out_begin(col_out *o, const char *path, col_err *e)
{
    o->path = strdup(path);
    o->part = col_str_cat(path, ".part");
    if (!o->path || !o->part) {
        free(o->path), free(o->part);
        o->path = o->part = NULL;
        return COL_FAIL(e, "out of memory naming %s", path);
    }
    return 0;
}

static void out_free(col_out *o)
{
    free(o->path), free(o->part);
    o->path = o->part = NULL;
}

int col_out_commit(col_out *o, col_err *e)
{
    int rc = 0;
    if (rename(o->part, o->path) != 0) {
        rc = COL_FAIL(e, "cannot rename %s to %s: %s", o->part, o->path, strerror(errno));
        remove(o->part);
    }
    out_free(o);
    return rc;
}

void col_out_keep(col_out *o) { out_free(o); }

void col_out_abort(col_out *o)
{
    if (o->part) remove(o->part);
    out_free(o);
}

/* 1 when the first n bytes of path hold the bytes needle[0..m) */
static int head_has(const char *path, size_t n, const char *needle, size_t m)
{
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    char *b = malloc(n);
    const size_t got = b ? fread(b, 1, n, f) : 0;
    fclose(f);
    int found = 0;
    for (size_t i = 0; !found && got >= m && i + m <= got; i++) found = !memcmp(b + i, needle, m);
    free(b);
    return found;
}

/* colony's PNGs carry the text "Software" = "colony VERSION" before the image data */
int col_out_png_is_ours(const char *path)
{
    static const char sig[] = "\x89PNG", tag[] = "tEXtSoftware\0colony ";
    return head_has(path, 4, sig, 4) && head_has(path, 1 << 16, tag, sizeof tag - 1);
}

/* colony's MP4s carry the comment tag "colony" in the index, which +faststart puts at the front */
int col_out_mp4_is_ours(const char *path)
{
    static const char tag[] = "colony: frames of";
    return head_has(path, 1 << 20, tag, sizeof tag - 1);
}

int col_out_xmf_is_ours(const char *path)
{
    static const char tag[] = "<!-- colony:";
    return head_has(path, 256, tag, sizeof tag - 1);
}
