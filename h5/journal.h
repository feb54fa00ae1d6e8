/* The run writer's flush journal (h5/vfd.c writes it, every colony reader completes it): its format, once.
 * A flush's metadata is written first as records past the end of the file, each (addr, size: little-endian
 * uint64) then its bytes, then a COL_H5J_TRAILER-byte trailer, last in the file: COL_H5J_MAGIC, J (where the
 * records start: the file's end once the flush is in place), the record count, their bytes, and an FNV-1a
 * checksum of the records and the trailer's first 32 bytes. A file that ends in a whole one was killed while
 * the flush was written in place. */
#ifndef COL_H5_JOURNAL_H
#define COL_H5_JOURNAL_H

#include "colony_err.h"

#include <hdf5.h>
#include <stddef.h>
#include <stdint.h>

#define COL_H5J_MAGIC "colJRNL1"
enum { COL_H5J_TRAILER = 40 };

/* pwrite all size bytes of buf at addr, through short writes and EINTR: 0, or -1 with errno (ENOSPC for a write
 * of nothing). The driver's writes and the replay's, one loop. */
int col_h5j_put(int fd, uint64_t addr, size_t size, const void *buf);
/* Write one record (addr, size, data) at p; returns the byte after it. */
unsigned char *col_h5j_record(unsigned char *p, haddr_t addr, size_t size, const void *data);
/* The trailer at t for records rec[0 .. len) at file offset j, nrec of them (its checksum included). */
void col_h5j_trailer(unsigned char *t, uint64_t j, uint64_t nrec, uint64_t len, const unsigned char *rec);
/* Complete the flush a kill interrupted in a file the run writer (h5/vfd.c) wrote: when the file ends in a
 * whole journal (its metadata was being written in place), write it again and cut the journal off. Nothing
 * when another process holds the file (a running writer's journal is its own), when it is not writable here,
 * or when it ends in no journal or a cut one (then it is the previous flush's state already). 1 when it
 * completed a flush, 0 when there was nothing to do, -1 (e filled) when the writes failed. */
int col_h5i_complete_flush(const char *path, col_err *e);

#endif
