/* The rules of every file colony writes, in one place (sim/outfile.c): the run's OUT.h5, its XDMF sidecars,
 * join's and export's outputs, the pictures and movies of render, movie, panel and run, a sweep's manifest.
 *   - an output is never one of the command's inputs (the same file: device and inode; or the same name);
 *   - an existing file is replaced only with --force, or when it is one colony wrote that the same command
 *     can write again (a predicate: a picture, a movie or an XDMF colony made), never a user's own file;
 *   - the file is written as PATH.part and renamed over PATH when complete: a failure, a full disk or a kill
 *     leaves an earlier PATH whole (the caller removes the .part on failure, col_out_abort).
 * Paths are allocated to their length: no buffer cuts one. */
#ifndef COL_OUTFILE_H
#define COL_OUTFILE_H

#include "colony_err.h"

#include <stddef.h>

typedef struct col_out_rules {
    int force;                        /* --force: an existing file (not an input) may be replaced */
    const char *const *inputs;        /* the command's input files (NULL entries are skipped) */
    int ninputs;
    int (*ours)(const char *path);    /* 1 when an existing file at path is colony's, of this kind (NULL: none is) */
    const char *what;                 /* what the file is, for messages ("the output", "the XDMF sidecar") */
} col_out_rules;

/* 0 when path may be written under the rules; else -1 with e saying why (status 2: a usage error). */
int col_out_check(const char *path, const col_out_rules *r, col_err *e);

typedef struct col_out {
    char *path; /* the file asked for */
    char *part; /* path + ".part": what is written; col_out_commit renames it to path */
} col_out;

/* Name the .part of path (allocated); writes nothing (the caller creates o->part its own way). */
int col_out_begin(col_out *o, const char *path, col_err *e);
/* Rename the complete .part over path and free o. On failure the .part is removed. */
int col_out_commit(col_out *o, col_err *e);
/* Remove the .part (a failed write) and free o; a no-op on an o never begun. */
void col_out_abort(col_out *o);
/* Free o, leaving the .part where it is (a failed run's frames, kept for a restart). */
void col_out_keep(col_out *o);

/* a + b, allocated (NULL when out of memory): a path and its suffix, without a fixed buffer. */
char *col_str_cat(const char *a, const char *b);

/* Predicates for col_out_rules.ours: a PNG whose Software text is colony's; an MP4 colony encoded (its comment
 * tag); an XDMF file colony wrote (its first comment). */
int col_out_png_is_ours(const char *path);
int col_out_mp4_is_ours(const char *path);
int col_out_xmf_is_ours(const char *path);

#endif
