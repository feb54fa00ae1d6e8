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
    char *part = col_str_cat(path, ".part"); /* written first: it must not be an input either */
    if (!part) return COL_FAIL(e, "out of memory");
    for (int i = 0; r && i < r->ninputs; i++) {
        const char *in = r->inputs[i];
        if (in && same_file(path, in)) {
            COL_FAIL(e, "%s %s is an input (%s): it would be replaced by what is read from it; choose another name",
                     what, path, in);
        } else if (in && same_file(part, in)) {
            COL_FAIL(e, "%s %s would be written as %s, which is an input: choose another name", what, path, part);
        }
        if (in && (same_file(path, in) || same_file(part, in))) {
            free(part);
            e->status = 2;
            return -1;
        }
    }
    free(part);
    struct stat st;
    if (stat(path, &st) != 0) return 0; /* nothing there */
    if (!S_ISREG(st.st_mode)) { /* a folder, a device, a pipe: the .part renamed over it would replace it */
        COL_FAIL(e, "%s %s is %s, not a file colony can replace", what, path, S_ISDIR(st.st_mode) ? "a folder" : "not a regular file");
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

/* colony's MP4s carry the comment tag "colony: frames of" in the index (the moov box, which +faststart puts
 * after ftyp): the top-level boxes are walked to it, and it alone is searched, whatever the movie's length */
int col_out_mp4_is_ours(const char *path)
{
    static const char tag[] = "colony: frames of";
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    int found = 0;
    for (int box = 0; box < 64 && !found; box++) {
        unsigned char h[16];
        if (fread(h, 1, 8, f) != 8) break;
        unsigned long long size = (unsigned long long)h[0] << 24 | h[1] << 16 | h[2] << 8 | h[3], head = 8;
        if (size == 1) { /* a 64-bit size follows */
            if (fread(h + 8, 1, 8, f) != 8) break;
            size = 0;
            for (int k = 8; k < 16; k++) size = size << 8 | h[k];
            head = 16;
        }
        if (size < head) break; /* 0: to the end of the file (not an index box), or damaged */
        if (!memcmp(h + 4, "moov", 4)) {
            if (size - head > (64ull << 20)) break; /* no index of a movie colony wrote is this large */
            char *b = malloc(size - head);
            if (b && fread(b, 1, size - head, f) == size - head)
                for (size_t i = 0; !found && i + sizeof tag - 1 <= size - head; i++) found = !memcmp(b + i, tag, sizeof tag - 1);
            free(b);
            break;
        }
        if (fseek(f, (long)(size - head), SEEK_CUR) != 0) break;
    }
    fclose(f);
    return found;
}

int col_out_xmf_is_ours(const char *path)
{
    static const char tag[] = "<!-- colony:";
    return head_has(path, 256, tag, sizeof tag - 1);
}
