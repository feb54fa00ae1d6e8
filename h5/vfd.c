/* The file driver of the run writer: POSIX I/O like HDF5's sec2 driver, but the superblock reaches the disk
 * before the metadata of the same flush, and a flush's metadata is journalled first, so that a kill inside it
 * leaves a file the next reader completes. The file is a plain HDF5 file (no driver information block): every
 * reader opens it with the default driver.
 *
 * Why: HDF5 1.10 flushes the superblock, which records the end of the allocated space (EOA), after all
 * other metadata. Metadata that points at space allocated since the last flush is therefore on disk before
 * the EOA that covers it; a SIGKILL in between leaves a file whose readers fail with "addr overflow" until
 * `h5clear --increment` (measured: 4 in 1000 kills, bench/kill_loop.sh). This driver holds every metadata
 * write back until the superblock is written, then writes the superblock first (after extending the file
 * to its EOA, so that no reader sees a "truncated file") and the held metadata after it. A kill before the
 * superblock leaves the previous flush's consistent state (with raw data written beyond its EOA, which
 * nothing references). A kill while the metadata is written in place leaves some of it new and some old (an
 * object header pointing at a B-tree node not yet written: "wrong B-tree signature", measured: 1 in 200
 * kills, bench/kill_restart.sh). So the superblock and the held metadata are first written as one journal
 * past the end of the file (records addr, size, bytes, then a trailer with a checksum), then in place, and
 * the file is cut back to its end: a kill before the journal is whole leaves the previous state (the
 * trailer, written last, does not check), a kill after it a journal that col_h5i_complete_flush, called by
 * every colony reader, replays (the same bytes again: any number of times). Held writes are
 * also written out at the driver's flush and close, and reads see them (HDF5 reads back what it evicted).
 * Raw data goes to disk at once, as with sec2.
 * A failed write (a full disk) is reported once; from then on the file on disk is left as it was and every
 * write is only held, so that HDF5 can still close its objects (it crashed at exit otherwise), and the
 * writer, asking col_h5i_ordered_failed, does not put the file in place. The space a superblock's EOA
 * covers is reserved (posix_fallocate) before the superblock is written: the metadata after it cannot meet
 * a full disk, so the file on disk is always one flush's consistent state. */
#include "journal.h"
#include "schema.h"

#include <errno.h>
#include <stddef.h>
#include <stdint.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

static col_h5_fault fault; /* set by the program (colony's main for tests/test_h5_kill.sh), none by default */

void col_h5_set_fault(const col_h5_fault *f) { fault = f ? *f : (col_h5_fault){0}; }

typedef struct held {
    haddr_t addr;
    size_t size;
    unsigned char *data;
} held;

typedef struct ordered_file {
    H5FD_t pub; /* must be first */
    int fd;
    haddr_t eoa, eof; /* eof: the physical end, as written */
    dev_t dev;
    ino_t ino;
    held *held;
    size_t nheld, capheld;
    int failed; /* a write failed (a full disk): the file stays as it was, and what follows is only held */
    long supers;      /* superblock writes so far */
    int fault_order;  /* fault injection (col_h5_set_fault): the metadata before the superblock, as HDF5 does */
    int own_lock;     /* the writer's flock, taken at open and kept to the close (HDF5's unlock leaves it) */
} ordered_file;

#define FAIL_ERRNO(msg)                                                                            \
    do {                                                                                           \
        H5Epush2(H5E_DEFAULT, __FILE__, __func__, __LINE__, H5E_ERR_CLS, H5E_VFL, H5E_WRITEERROR,      \
                 "%s: %s", (msg), strerror(errno));                                                \
        return -1;                                                                                 \
    } while (0)

/* Write the held metadata out, in the order HDF5 wrote it. After a failed write (a full disk) the ones not
 * yet written stay held, the failed one first. */
static herr_t release(ordered_file *f)
{
    if (f->failed) return 0;
    size_t i = 0;
    for (; i < f->nheld; i++) {
        held *h = &f->held[i];
        if (col_h5j_put(f->fd, h->addr, h->size, h->data) < 0) break;
        if (h->addr + h->size > f->eof) f->eof = h->addr + h->size;
        free(h->data);
    }
    const int failed = i < f->nheld;
    const int err = errno;
    if (i > 0 && i < f->nheld) memmove(f->held, f->held + i, (f->nheld - i) * sizeof *f->held);
    f->nheld -= i;
    errno = err;
    if (failed) {
        f->failed = 1;
        FAIL_ERRNO("colony file driver: writing metadata");
    }
    return 0;
}

/* ---------- the flush's journal, past the end of the file ---------- */

/* Write every held write as one journal at *j, the end of the file: after the allocated space and everything
 * written; its space, and the space of the held writes past the end, reserved first (a full disk fails here,
 * before the file is touched). */
static int journal_write(ordered_file *f, haddr_t *j)
{
    haddr_t end = f->eoa > f->eof ? f->eoa : f->eof;
    size_t len = 0;
    for (size_t i = 0; i < f->nheld; i++) {
        len += 16 + f->held[i].size;
        if (f->held[i].addr + f->held[i].size > end) end = f->held[i].addr + f->held[i].size;
    }
    unsigned char *b = malloc(len + COL_H5J_TRAILER);
    if (!b) {
        errno = ENOMEM;
        return -1;
    }
    unsigned char *p = b;
    for (size_t i = 0; i < f->nheld; i++) p = col_h5j_record(p, f->held[i].addr, f->held[i].size, f->held[i].data);
    col_h5j_trailer(p, end, f->nheld, len, b);
    /* the held writes' own ranges too: below the end there may be holes (raw data written past a gap) */
    int r = posix_fallocate(f->fd, (off_t)f->eof, (off_t)(end + len + COL_H5J_TRAILER - f->eof));
    for (size_t i = 0; r == 0 && i < f->nheld; i++)
        if (f->held[i].size && f->held[i].addr < f->eof) r = posix_fallocate(f->fd, (off_t)f->held[i].addr, (off_t)f->held[i].size);
    if (r != 0) errno = r;
    else r = col_h5j_put(f->fd, end, len + COL_H5J_TRAILER, b);
    free(b);
    if (r != 0) return -1;
    *j = end;
    return 0;
}

/* Keep a metadata write until the next commit (the superblock first: in place it goes first). */
static herr_t hold(ordered_file *f, haddr_t addr, size_t size, const void *buf)
{
    if (f->nheld == f->capheld) {
        const size_t c = f->capheld ? 2 * f->capheld : 64;
        held *n = realloc(f->held, c * sizeof *n);
        if (!n) FAIL_ERRNO("colony file driver: out of memory");
        f->held = n, f->capheld = c;
    }
    held h = {addr, size, malloc(size ? size : 1)};
    if (!h.data) FAIL_ERRNO("colony file driver: out of memory");
    memcpy(h.data, buf, size);
    if (addr == 0 && f->nheld) {
        memmove(f->held + 1, f->held, f->nheld * sizeof *f->held);
        f->held[0] = h;
    } else {
        f->held[f->nheld] = h;
    }
    f->nheld++;
    return 0;
}

/* The held writes to the file: journalled past its end, then in place, then the journal cut off. window: the
 * superblock write this is (fault injection: killed with half of it in place), 0 for a flush or close. */
static herr_t commit(ordered_file *f, long window)
{
    if (f->failed || !f->nheld) return 0;
    haddr_t j;
    if (journal_write(f, &j) < 0) {
        f->failed = 1;
        FAIL_ERRNO("colony file driver: writing the flush's journal");
    }
    if (window && fault.window) {
        for (size_t i = 0; i < f->nheld / 2; i++)
            if (col_h5j_put(f->fd, f->held[i].addr, f->held[i].size, f->held[i].data) < 0) break;
        fault.window(window, fault.ctx);
    }
    if (release(f) < 0) return -1; /* the journal stays: the next reader completes the flush */
    if (ftruncate(f->fd, (off_t)j) < 0) {
        f->failed = 1;
        FAIL_ERRNO("colony file driver: removing the flush's journal");
    }
    f->eof = j;
    return 0;
}

static H5FD_t *ord_open(const char *name, unsigned flags, hid_t fapl, haddr_t maxaddr)
{
    (void)fapl, (void)maxaddr;
    int o = (flags & H5F_ACC_RDWR) ? O_RDWR : O_RDONLY;
    if (flags & H5F_ACC_TRUNC) o |= O_TRUNC;
    if (flags & H5F_ACC_CREAT) o |= O_CREAT;
    if (flags & H5F_ACC_EXCL) o |= O_EXCL;
    const int fd = open(name, o, 0666);
    if (fd < 0) {
        H5Epush2(H5E_DEFAULT, __FILE__, __func__, __LINE__, H5E_ERR_CLS, H5E_VFL, H5E_CANTOPENFILE, "cannot open %s: %s",
                 name, strerror(errno));
        return NULL;
    }
    struct stat st;
    ordered_file *f = calloc(1, sizeof *f);
    if (!f || fstat(fd, &st) < 0) {
        free(f);
        close(fd);
        H5Epush2(H5E_DEFAULT, __FILE__, __func__, __LINE__, H5E_ERR_CLS, H5E_VFL, H5E_CANTOPENFILE, "cannot open %s",
                 name);
        return NULL;
    }
    /* the writer's own lock, whatever HDF5_USE_FILE_LOCKING says: a reader replays a journal only of a file no one
     * holds (h5/journal.c), so a live writer's journal must never look abandoned */
    if ((flags & H5F_ACC_RDWR) && flock(fd, LOCK_EX | LOCK_NB) < 0 && errno != ENOSYS) {
        const int err = errno;
        free(f);
        close(fd);
        H5Epush2(H5E_DEFAULT, __FILE__, __func__, __LINE__, H5E_ERR_CLS, H5E_VFL, H5E_CANTLOCKFILE,
                 "cannot lock %s (another process writes it?): %s", name, strerror(err));
        return NULL;
    }
    f->fd = fd;
    f->own_lock = (flags & H5F_ACC_RDWR) != 0;
    f->eof = (haddr_t)st.st_size;
    f->fault_order = fault.window && fault.hdf5_order;
    f->dev = st.st_dev;
    f->ino = st.st_ino;
    return &f->pub;
}

static herr_t ord_close(H5FD_t *file)
{
    ordered_file *f = (ordered_file *)file;
    herr_t rc = commit(f, 0);
    for (size_t i = 0; i < f->nheld; i++) free(f->held[i].data); /* not writable: the error is reported */
    free(f->held);
    if (close(f->fd) < 0 && rc == 0) {
        rc = -1;
        H5Epush2(H5E_DEFAULT, __FILE__, __func__, __LINE__, H5E_ERR_CLS, H5E_VFL, H5E_CANTCLOSEFILE, "close: %s",
                 strerror(errno));
    }
    free(f);
    return rc;
}

static int ord_cmp(const H5FD_t *a, const H5FD_t *b)
{
    const ordered_file *f = (const ordered_file *)a, *g = (const ordered_file *)b;
    if (f->dev != g->dev) return f->dev < g->dev ? -1 : 1;
    if (f->ino != g->ino) return f->ino < g->ino ? -1 : 1;
    return 0;
}

static herr_t ord_query(const H5FD_t *file, unsigned long *flags)
{
    (void)file;
    /* not ACCUMULATE_METADATA: the accumulator would merge the superblock with the metadata after it into
     * one untyped write */
    *flags = H5FD_FEAT_AGGREGATE_METADATA | H5FD_FEAT_AGGREGATE_SMALLDATA | H5FD_FEAT_DATA_SIEVE |
             H5FD_FEAT_POSIX_COMPAT_HANDLE | H5FD_FEAT_DEFAULT_VFD_COMPATIBLE |
             H5FD_FEAT_SUPPORTS_SWMR_IO; /* POSIX I/O as sec2: what H5Fincrement_filesize asks of a driver */
    return 0;
}

static haddr_t ord_get_eoa(const H5FD_t *file, H5FD_mem_t type)
{
    (void)type;
    return ((const ordered_file *)file)->eoa;
}

static herr_t ord_set_eoa(H5FD_t *file, H5FD_mem_t type, haddr_t addr)
{
    (void)type;
    ((ordered_file *)file)->eoa = addr;
    return 0;
}

static haddr_t ord_get_eof(const H5FD_t *file, H5FD_mem_t type)
{
    (void)type;
    const ordered_file *f = (const ordered_file *)file;
    haddr_t end = f->eof;
    for (size_t i = 0; i < f->nheld; i++)
        if (f->held[i].addr + f->held[i].size > end) end = f->held[i].addr + f->held[i].size;
    return end;
}

static herr_t ord_get_handle(H5FD_t *file, hid_t fapl, void **handle)
{
    (void)fapl;
    *handle = &((ordered_file *)file)->fd;
    return 0;
}

static herr_t ord_read(H5FD_t *file, H5FD_mem_t type, hid_t dxpl, haddr_t addr, size_t size, void *buf)
{
    (void)type, (void)dxpl;
    ordered_file *f = (ordered_file *)file;
    unsigned char *p = buf;
    size_t done = 0;
    while (done < size) { /* past the physical end reads as zeros, as with sec2 */
        const ssize_t r = pread(f->fd, p + done, size - done, (off_t)(addr + done));
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) FAIL_ERRNO("colony file driver: read");
        if (r == 0) {
            memset(p + done, 0, size - done);
            break;
        }
        done += (size_t)r;
    }
    for (size_t i = 0; i < f->nheld; i++) { /* what is held overrides the disk, later over earlier */
        const held *h = &f->held[i];
        const haddr_t lo = h->addr > addr ? h->addr : addr;
        const haddr_t hi = h->addr + h->size < addr + size ? h->addr + h->size : addr + size;
        if (lo < hi) memcpy(p + (lo - addr), h->data + (lo - h->addr), (size_t)(hi - lo));
    }
    return 0;
}

static herr_t ord_write(H5FD_t *file, H5FD_mem_t type, hid_t dxpl, haddr_t addr, size_t size, const void *buf)
{
    (void)dxpl;
    ordered_file *f = (ordered_file *)file;
    if (!f->failed && type == H5FD_MEM_DRAW) { /* raw data: at once (nothing on disk references it yet) */
        if (col_h5j_put(f->fd, addr, size, buf) < 0) {
            f->failed = 1;
            FAIL_ERRNO("colony file driver: writing data");
        }
        if (addr + size > f->eof) f->eof = addr + size;
        return 0;
    }
    if (!f->failed && type == H5FD_MEM_SUPER && addr == 0) { /* the file's EOA on disk first, then what it covers */
        if (f->eof < f->eoa) {
            /* the space reserved, so that the metadata written after the superblock cannot meet a full disk */
            const int r = posix_fallocate(f->fd, (off_t)f->eof, (off_t)(f->eoa - f->eof));
            if (r != 0) {
                f->failed = 1;
                errno = r;
                FAIL_ERRNO("colony file driver: reserving space");
            }
            f->eof = f->eoa;
        }
        const long n = ++f->supers;
        if (f->fault_order) { /* HDF5's order, no journal: metadata, [the window], superblock */
            if (release(f) < 0) return -1;
            fault.window(n, fault.ctx);
            if (col_h5j_put(f->fd, addr, size, buf) < 0) {
                f->failed = 1;
                FAIL_ERRNO("colony file driver: writing the superblock");
            }
            return 0;
        }
        if (hold(f, addr, size, buf) < 0) return -1;
        return commit(f, n); /* the fault window: the superblock and half the metadata in place, the rest not */
    }
    return hold(f, addr, size, buf);
}

static herr_t ord_flush(H5FD_t *file, hid_t dxpl, hbool_t closing)
{
    (void)dxpl, (void)closing;
    return commit((ordered_file *)file, 0);
}

static herr_t ord_truncate(H5FD_t *file, hid_t dxpl, hbool_t closing)
{
    (void)dxpl, (void)closing;
    ordered_file *f = (ordered_file *)file;
    if (commit(f, 0) < 0) return -1;
    if (f->failed) return 0; /* the file stays as it was when the write failed */
    if (f->eoa != f->eof) {
        if (ftruncate(f->fd, (off_t)f->eoa) < 0) FAIL_ERRNO("colony file driver: setting the file size");
        f->eof = f->eoa;
    }
    return 0;
}

static herr_t ord_lock(H5FD_t *file, hbool_t rw)
{
    ordered_file *f = (ordered_file *)file;
    if (flock(f->fd, (rw ? LOCK_EX : LOCK_SH) | LOCK_NB) < 0) {
        if (errno == ENOSYS) return 0; /* a file system without locks, as sec2 allows */
        H5Epush2(H5E_DEFAULT, __FILE__, __func__, __LINE__, H5E_ERR_CLS, H5E_VFL, H5E_CANTLOCKFILE,
                 "unable to lock the file (another process writes or reads it?): %s", strerror(errno));
        return -1;
    }
    return 0;
}

static herr_t ord_unlock(H5FD_t *file)
{
    ordered_file *f = (ordered_file *)file;
    if (f->own_lock) return 0; /* a writer's file stays locked until it is closed */
    if (flock(f->fd, LOCK_UN) < 0 && errno != ENOSYS) FAIL_ERRNO("colony file driver: unlock");
    return 0;
}

static const H5FD_class_t ordered_class = {
    .name = "colony_ordered",
    .maxaddr = (haddr_t)INT64_MAX,
    .fc_degree = H5F_CLOSE_WEAK,
    .open = ord_open,
    .close = ord_close,
    .cmp = ord_cmp,
    .query = ord_query,
    .get_eoa = ord_get_eoa,
    .set_eoa = ord_set_eoa,
    .get_eof = ord_get_eof,
    .get_handle = ord_get_handle,
    .read = ord_read,
    .write = ord_write,
    .flush = ord_flush,
    .truncate = ord_truncate,
    .lock = ord_lock,
    .unlock = ord_unlock,
    .fl_map = {H5FD_MEM_DEFAULT, H5FD_MEM_DEFAULT, H5FD_MEM_DEFAULT, H5FD_MEM_DEFAULT, H5FD_MEM_DEFAULT,
               H5FD_MEM_DEFAULT, H5FD_MEM_DEFAULT},
};

int col_h5i_ordered_failed(hid_t file)
{
    void *handle = NULL;
    if (H5Fget_vfd_handle(file, H5P_DEFAULT, &handle) < 0 || !handle) {
        H5Eclear2(H5E_DEFAULT);
        return 0;
    }
    const ordered_file *f = (const ordered_file *)((const char *)handle - offsetof(ordered_file, fd));
    return f->pub.cls && f->pub.cls->name && !strcmp(f->pub.cls->name, ordered_class.name) && f->failed;
}

int col_h5i_use_ordered_driver(hid_t fapl, col_err *e)
{
    static hid_t id = H5I_INVALID_HID;
    if (id < 0 && (id = H5FDregister(&ordered_class)) < 0)
        return col_h5i_fail(e, __func__, __LINE__, "H5FDregister", (h5obj){H5I_INVALID_HID, "colony_ordered", NULL},
                            NULL);
    if (H5Pset_driver(fapl, id, NULL) < 0)
        return col_h5i_fail(e, __func__, __LINE__, "H5Pset_driver", (h5obj){H5I_INVALID_HID, "colony_ordered", NULL},
                            NULL);
    return 0;
}
