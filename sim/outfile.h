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
    int claimed; /* part was made by col_out_begin: this process's, removed on failure or a signal */
} col_out;

/* Name the .part of path and make it, empty, this process's own (exclusively, not through a symlink), for the
 * caller to write (truncating it). A .part already there is refused (status 2) when a running process holds
 * its lock, when it is not a regular file, or when keep(part, e) says it holds something to keep (e says
 * what); else it is a failed write's, removed first. keep NULL: an HDF5 file is kept (a run's or a join's),
 * anything else replaced. While claimed, col_out_remove_claimed (a signal handler's) removes it. */
int col_out_begin(col_out *o, const char *path, int (*keep)(const char *part, col_err *e), col_err *e);
/* Name the .part of path only (the run writer claims its .part itself, by the same rules). */
int col_out_name(col_out *o, const char *path, col_err *e);
/* Rename the complete .part over path and free o. On failure the .part is removed. */
int col_out_commit(col_out *o, col_err *e);
/* Remove the .part (a failed write) when this process made it, and free o; a no-op on an o never begun. */
void col_out_abort(col_out *o);
/* Free o, leaving the .part where it is (a failed run's frames, kept for a restart). */
void col_out_keep(col_out *o);
/* Unlink every .part this process has claimed and not yet committed or aborted: async-signal-safe, for a
 * SIGINT or SIGTERM handler. */
void col_out_remove_claimed(void);
/* 1 when a live process holds path's lock (a colony writing it: HDF5 locks the files it writes). */
int col_out_part_in_use(const char *path);
/* 1 when a and b name one file once written: the same folder (after symlinks) and name. */
int col_out_same_target(const char *a, const char *b);

/* a + b, allocated (NULL when out of memory): a path and its suffix, without a fixed buffer. */
char *col_str_cat(const char *a, const char *b);

/* Predicates for col_out_rules.ours: a PNG whose Software text is colony's; an MP4 colony encoded (its comment
 * tag); an XDMF file colony wrote (its first comment). */
int col_out_png_is_ours(const char *path);
int col_out_mp4_is_ours(const char *path);
int col_out_xmf_is_ours(const char *path);

#endif
