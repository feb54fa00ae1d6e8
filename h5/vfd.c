/* The file driver of the run writer: POSIX I/O like HDF5's sec2 driver, but the superblock reaches the disk
 * before the metadata of the same flush. The file is a plain HDF5 file (no driver information block): every
 * reader opens it with the default driver.
 *
 * Why: HDF5 1.10 flushes the superblock, which records the end of the allocated space (EOA), after all
 * other metadata. Metadata that points at space allocated since the last flush is therefore on disk before
 * the EOA that covers it; a SIGKILL in between leaves a file whose readers fail with "addr overflow" until
 * `h5clear --increment` (measured: 4 in 1000 kills, bench/kill_loop.sh). This driver holds every metadata
 * write back until the superblock is written, then writes the superblock first (after extending the file
 * to its EOA, so that no reader sees a "truncated file") and the held metadata after it. A kill before the
 * superblock leaves the previous flush's consistent state (with raw data written beyond its EOA, which
 * nothing references); a kill after it, the new EOA over the old metadata being replaced. Held writes are
 * also written out at the driver's flush and close, and reads see them (HDF5 reads back what it evicted).
 * Raw data goes to disk at once, as with sec2.
 * A failed write (a full disk) is reported once; from then on the file on disk is left as it was and every
 * write is only held, so that HDF5 can still close its objects (it crashed at exit otherwise), and the
 * writer, asking col_h5i_ordered_failed, does not put the file in place. The space a superblock's EOA
 * covers is reserved (posix_fallocate) before the superblock is written: the metadata after it cannot meet
 * a full disk, so the file on disk is always one flush's consistent state. */
#include "schema.h"

#include <errno.h>
#include <stddef.h>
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
} ordered_file;

#define FAIL_ERRNO(msg)                                                                            \
    do {                                                                                           \
        H5Epush2(H5E_DEFAULT, __FILE__, __func__, __LINE__, H5E_ERR_CLS, H5E_VFL, H5E_WRITEERROR,      \
                 "%s: %s", (msg), strerror(errno));                                                \
        return -1;                                                                                 \
    } while (0)

static int put(int fd, haddr_t addr, size_t size, const void *buf)
{
    const unsigned char *p = buf;
    while (size > 0) {
        const ssize_t w = pwrite(fd, p, size, (off_t)addr);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            if (w == 0) errno = ENOSPC;
            return -1;
        }
        p += w, addr += (haddr_t)w, size -= (size_t)w;
    }
    return 0;
}

/* Write the held metadata out, in the order HDF5 wrote it. After a failed write (a full disk) the ones not
 * yet written stay held, the failed one first. */
static herr_t release(ordered_file *f)
{
    if (f->failed) return 0;
    size_t i = 0;
    for (; i < f->nheld; i++) {
        held *h = &f->held[i];
        if (put(f->fd, h->addr, h->size, h->data) < 0) break;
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
    f->fd = fd;
    f->eof = (haddr_t)st.st_size;
    f->fault_order = fault.window && fault.hdf5_order;
    f->dev = st.st_dev;
    f->ino = st.st_ino;
    return &f->pub;
}

static herr_t ord_close(H5FD_t *file)
{
    ordered_file *f = (ordered_file *)file;
    herr_t rc = release(f);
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
        if (put(f->fd, addr, size, buf) < 0) {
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
        if (f->fault_order) { /* HDF5's order: metadata, [the window], superblock */
            if (release(f) < 0) return -1;
            fault.window(n, fault.ctx);
        }
        if (put(f->fd, addr, size, buf) < 0) {
            f->failed = 1;
            FAIL_ERRNO("colony file driver: writing the superblock");
        }
        if (f->fault_order) return 0;
        if (fault.window) fault.window(n, fault.ctx); /* this driver's order: superblock, [the window], metadata */
        return release(f);
    }
    if (f->nheld == f->capheld) {
        const size_t c = f->capheld ? 2 * f->capheld : 64;
        held *n = realloc(f->held, c * sizeof *n);
        if (!n) FAIL_ERRNO("colony file driver: out of memory");
        f->held = n, f->capheld = c;
    }
    held *h = &f->held[f->nheld];
    if (!(h->data = malloc(size ? size : 1))) FAIL_ERRNO("colony file driver: out of memory");
    memcpy(h->data, buf, size);
    h->addr = addr, h->size = size;
    f->nheld++;
    return 0;
}

static herr_t ord_flush(H5FD_t *file, hid_t dxpl, hbool_t closing)
{
    (void)dxpl, (void)closing;
    return release((ordered_file *)file);
}

static herr_t ord_truncate(H5FD_t *file, hid_t dxpl, hbool_t closing)
{
    (void)dxpl, (void)closing;
    ordered_file *f = (ordered_file *)file;
    if (release(f) < 0) return -1;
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
