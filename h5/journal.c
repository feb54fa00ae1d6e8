/* The flush journal: its records and trailer, and its replay by the readers (h5/journal.h). No HDF5 calls: the
 * readers run it on the file before HDF5 opens it. */
#include "journal.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

int col_h5j_put(int fd, uint64_t addr, size_t size, const void *buf)
{
    const unsigned char *p = buf;
    while (size > 0) {
        const ssize_t w = pwrite(fd, p, size, (off_t)addr);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            if (w == 0) errno = ENOSPC;
            return -1;
        }
        p += w, addr += (uint64_t)w, size -= (size_t)w;
    }
    return 0;
}


static uint64_t fnv1a(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 0x100000001b3ULL;
    return h;
}

unsigned char *col_h5j_record(unsigned char *p, haddr_t addr, size_t size, const void *data)
{
    const uint64_t a = addr, z = size;
    memcpy(p, &a, 8), memcpy(p + 8, &z, 8), memcpy(p + 16, data, size);
    return p + 16 + size;
}

void col_h5j_trailer(unsigned char *t, uint64_t j, uint64_t nrec, uint64_t len, const unsigned char *rec)
{
    memcpy(t, COL_H5J_MAGIC, 8), memcpy(t + 8, &j, 8), memcpy(t + 16, &nrec, 8), memcpy(t + 24, &len, 8);
    const uint64_t h = fnv1a(fnv1a(0xcbf29ce484222325ULL, rec, (size_t)len), t, 32);
    memcpy(t + 32, &h, 8);
}


/* 1 when the file at path ends in a journal's magic (a read-only look, no lock: a file without one, any
 * finished file, is left alone, so that readers of one file at once do not meet each other's lock) */
static int ends_in_journal(const char *path)
{
    const int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return 0; /* (a link is followed, as H5Fopen follows it; fstat then checks it is a file) */
    struct stat st;
    char m[8];
    const int yes = fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= COL_H5J_TRAILER &&
                    pread(fd, m, 8, st.st_size - COL_H5J_TRAILER) == 8 && !memcmp(m, COL_H5J_MAGIC, 8);
    close(fd);
    return yes;
}

int col_h5i_complete_flush(const char *path, col_err *e)
{
    if (!ends_in_journal(path)) return 0;
    const int fd = open(path, O_RDWR | O_CLOEXEC);
    if (fd < 0) return 0; /* not writable here: read as it is */
    struct stat st;
    unsigned char t[COL_H5J_TRAILER];
    /* a writer holds the file's lock (and a reader its shared one): its journal is its own */
    if (flock(fd, LOCK_EX | LOCK_NB) < 0 || fstat(fd, &st) < 0 || !S_ISREG(st.st_mode) ||
        st.st_size < COL_H5J_TRAILER || pread(fd, t, COL_H5J_TRAILER, st.st_size - COL_H5J_TRAILER) != COL_H5J_TRAILER ||
        memcmp(t, COL_H5J_MAGIC, 8)) {
        close(fd);
        return 0;
    }
    uint64_t j, nrec, len, h;
    memcpy(&j, t + 8, 8), memcpy(&nrec, t + 16, 8), memcpy(&len, t + 24, 8), memcpy(&h, t + 32, 8);
    unsigned char *b = NULL, chk[COL_H5J_TRAILER];
    if (len > (uint64_t)st.st_size || j != (uint64_t)st.st_size - COL_H5J_TRAILER - len || !(b = malloc(len ? len : 1)) ||
        pread(fd, b, len, (off_t)j) != (ssize_t)len) {
        free(b);
        close(fd);
        return 0; /* not a journal this driver wrote */
    }
    col_h5j_trailer(chk, j, nrec, len, b);
    if (memcmp(chk + 32, &h, 8)) { /* a journal the kill cut: the file is still the previous flush's */
        free(b);
        close(fd);
        return 0;
    }
    int bad = 0; /* the records checked whole, then replayed */
    size_t at = 0;
    for (uint64_t k = 0; k < nrec && !bad; k++) {
        uint64_t a, z;
        if (len - at < 16) bad = 1;
        else {
            memcpy(&a, b + at, 8), memcpy(&z, b + at + 8, 8);
            bad = z > len - at - 16 || a > j || z > j - a;
            if (!bad) at += 16 + (size_t)z;
        }
    }
    if (bad || at != len) {
        free(b);
        close(fd);
        return COL_FAIL(e, "%s: the journal of a flush a kill interrupted does not describe the file (%llu records): "
                           "the file is as the kill left it", path, (unsigned long long)nrec);
    }
    int rc = 0;
    at = 0;
    for (uint64_t k = 0; k < nrec && rc == 0; k++) {
        uint64_t a, z;
        memcpy(&a, b + at, 8), memcpy(&z, b + at + 8, 8);
        if (col_h5j_put(fd, a, (size_t)z, b + at + 16) < 0) rc = -1;
        at += 16 + (size_t)z;
    }
    free(b);
    if (rc == 0 && ftruncate(fd, (off_t)j) < 0) rc = -1;
    const int err = errno;
    close(fd);
    if (rc) return COL_FAIL(e, "%s: completing the flush a kill interrupted: %s", path, strerror(err));
    return 1;
}

