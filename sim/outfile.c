/* The rules of every file colony writes (sim/outfile.h says them). */
#include "outfile.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

char *col_str_cat(const char *a, const char *b)
{
    const size_t la = strlen(a), lb = strlen(b);
    char *s = malloc(la + lb + 1);
    if (!s) return NULL;
    memcpy(s, a, la);
    memcpy(s + la, b, lb + 1);
    return s;
}

static int head_has(const char *path, size_t n, const char *needle, size_t m);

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
    const char *slash = strrchr(path, '/'); /* its folder must be there: found now, not after the run */
    char *dir = slash ? strndup(path, (size_t)(slash - path) + 1) : strdup(".");
    struct stat st;
    const int no_dir = !dir || stat(dir, &st) != 0 || !S_ISDIR(st.st_mode);
    if (no_dir) {
        COL_FAIL(e, "%s %s: no folder %s to write it in", what, path, dir ? dir : "(out of memory)");
        free(dir);
        e->status = 2;
        return -1;
    }
    free(dir);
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

int col_out_name(col_out *o, const char *path, col_err *e)
{
    o->claimed = 0;
    o->path = strdup(path);
    o->part = col_str_cat(path, ".part");
    if (!o->path || !o->part) {
        free(o->path), free(o->part);
        o->path = o->part = NULL;
        return COL_FAIL(e, "out of memory naming %s", path);
    }
    return 0;
}

/* the .parts this process made and still owns: a signal handler removes them */
enum { NCLAIMED = 16 };
static char *volatile claimed[NCLAIMED];

static void claim(col_out *o)
{
    for (int k = 0; k < NCLAIMED; k++)
        if (!claimed[k]) {
            claimed[k] = o->part;
            break;
        }
    o->claimed = 1;
}

static void unclaim(col_out *o)
{
    for (int k = 0; k < NCLAIMED; k++)
        if (claimed[k] == o->part) claimed[k] = NULL;
    o->claimed = 0;
}

void col_out_remove_claimed(void)
{
    for (int k = 0; k < NCLAIMED; k++) {
        char *p = claimed[k];
        if (p) unlink(p);
    }
}

int col_out_part_in_use(const char *path)
{
    const int fd = open(path, O_RDONLY | O_NOFOLLOW);
    if (fd < 0) return 0;
    const int held = flock(fd, LOCK_EX | LOCK_NB) < 0 && errno == EWOULDBLOCK;
    close(fd); /* our lock, if we got it, goes with the descriptor */
    return held;
}

/* the default of col_out_begin's keep: an HDF5 file (a run's or a join's) is not a failed picture's or text's */
static int keep_hdf5(const char *part, col_err *e)
{
    static const char sig[] = "\x89HDF\r\n\x1a\n";
    if (!head_has(part, 8, sig, 8)) return 0;
    COL_FAIL(e, "%s exists and is an HDF5 file (a run's or a join's, killed): continue it (colony run --restart %s) "
                "or remove it, or choose another name", part, part);
    return 1;
}

int col_out_begin(col_out *o, const char *path, int (*keep)(const char *part, col_err *e), col_err *e)
{
    COL_TRY(e, col_out_name(o, path, e));
    struct stat st;
    const char *why = NULL;
    if (lstat(o->part, &st) == 0) {
        if (!S_ISREG(st.st_mode)) why = "is not a regular file (a link, a folder, a pipe): not colony's to replace";
        else if (col_out_part_in_use(o->part)) why = "is being written by a running colony now (it holds the file's lock)";
        else if ((keep ? keep : keep_hdf5)(o->part, e)) {
            e->status = 2;
            col_out_keep(o);
            return -1;
        }
        if (!why && unlink(o->part) != 0) {
            COL_FAIL(e, "%s: a failed write's file, cannot be replaced: %s", o->part, strerror(errno));
            col_out_keep(o);
            return -1;
        }
    }
    if (why) {
        COL_FAIL(e, "%s %s: wait for it, remove it, or choose another name", o->part, why);
        e->status = 2;
        col_out_keep(o);
        return -1;
    }
    const int fd = open(o->part, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0666);
    if (fd < 0) {
        COL_FAIL(e, "cannot create %s: %s", o->part, strerror(errno));
        col_out_keep(o);
        return -1;
    }
    close(fd);
    claim(o);
    return 0;
}

static void out_free(col_out *o)
{
    if (o->claimed) unclaim(o);
    free(o->path), free(o->part);
    o->path = o->part = NULL;
}

/* the data on disk before the rename that publishes it, and the rename itself after: a power loss then leaves the
 * old file or the new one whole, never a renamed file whose blocks were not written yet */
static void sync_file(const char *path)
{
    const int fd = open(path, O_RDONLY);
    if (fd >= 0) fsync(fd), close(fd);
}

static void sync_folder_of(const char *path)
{
    const char *sl = strrchr(path, '/');
    char *dir = sl ? strndup(path, (size_t)(sl - path) + 1) : strdup(".");
    if (dir) sync_file(dir);
    free(dir);
}

int col_out_commit(col_out *o, col_err *e)
{
    int rc = 0;
    sync_file(o->part);
    if (rename(o->part, o->path) == 0) sync_folder_of(o->path);
    else {
        rc = COL_FAIL(e, "cannot rename %s to %s: %s", o->part, o->path, strerror(errno));
        if (o->claimed) remove(o->part);
    }
    out_free(o);
    return rc;
}

void col_out_keep(col_out *o) { out_free(o); }

void col_out_abort(col_out *o)
{
    if (o->part && o->claimed) remove(o->part); /* only a .part this process made */
    out_free(o);
}

int col_out_same_target(const char *a, const char *b)
{
    if (!strcmp(a, b)) return 1;
    /* the folders after symlinks (they exist: col_out_check made sure), and the names */
    const char *sa = strrchr(a, '/'), *sb = strrchr(b, '/');
    if (strcmp(sa ? sa + 1 : a, sb ? sb + 1 : b)) return 0;
    char *da = sa ? strndup(a, (size_t)(sa - a) + 1) : strdup("."), *db = sb ? strndup(b, (size_t)(sb - b) + 1) : strdup(".");
    char *ra = da ? realpath(da, NULL) : NULL, *rb = db ? realpath(db, NULL) : NULL;
    const int same = ra && rb && !strcmp(ra, rb);
    free(da), free(db), free(ra), free(rb);
    return same;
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
