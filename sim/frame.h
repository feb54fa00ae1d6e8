/* colony: a frame of a run as data (what the file format reads into, the analyses and the pictures take;
 * sim/cells.c frees it). Its cells are the field table's (COL_CELL_FIELDS, sim/fields.h): a new per-cell field is
 * one row there, and is read back (h5/reader.c), freed, and given to programs (api/, the Python module) with it. */
#ifndef COL_FRAME_H
#define COL_FRAME_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include "fields.h"

#include <stddef.h>
#include <stdint.h>

/* One stored frame with the run's parameters (what renderers and analyses need). */
typedef struct col_frame {
    size_t index, nframes;  /* this frame, and how many complete frames the file has */
    double t;
    size_t n;
    /* every field of COL_CELL_FIELDS, named as its dataset, n rows (a pair n x 2, interleaved): position,
     * radius, type (always), id, clone, velocity, overlap, generation, growth, ...; NULL where the run did not
     * store it (a field without a frames column, e.g. parent or birth, never is) */
    COL_CELL_FIELDS(COL_CF_FRAME_MEMBER_, COL_CF_FRAME_MEMBER2_)
    double theta1, theta2, width;
    double beta;            /* NaN without a medium */
    int channel;
    char *scene;            /* the scene text */
} col_frame;
/* offsetof(col_frame, its member) for each field COL_CF_*, and that member */
extern const size_t col_frame_offset[COL_NCELLFIELDS];
static inline void *col_frame_field(const col_frame *fr, int f) { return *(void *const *)((const char *)fr + col_frame_offset[f]); }
static inline void col_frame_set(col_frame *fr, int f, void *v) { *(void **)((char *)fr + col_frame_offset[f]) = v; }
void col_frame_free(col_frame *fr);

#ifdef __cplusplus
}
#endif

#endif
