/* colony: errors shared by the simulation core and the renderer. */
#ifndef COLONY_ERR_H
#define COLONY_ERR_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include <stdio.h>

/* ---------- errors: a message that collects function:line up the call chain (CLASS style) ---------- */

typedef struct col_err {
    char msg[4096];  /* what went wrong, for the user */
    char where[1024]; /* the call chain, outermost first: "col_run:59 < col_scene_setup:934" */
    int status;      /* exit status the command should use (0: the command's default for failures) */
} col_err;

/* Set the message (replacing any earlier one) and start the chain at "func:line". Returns -1. */
int col_err_set(col_err *e, const char *func, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* Prepend the caller's "func:line" to the chain. Returns -1. */
int col_err_push(col_err *e, const char *func, int line);
/* Print "PREFIX: error: MESSAGE" on stderr, followed by " [CHAIN]" after col_err_debug(1) (colony --debug) or
 * when the failure set no message (a bug). */
void col_err_print(const col_err *e, const char *prefix);
/* Whether col_err_print shows the call chain (default 0: the message alone, for users). */
void col_err_debug(int on);

/* As col_err_set, for a failure that is the user's input (a file that is not a run, a frame it does not have):
 * status 2, the exit status of bad input in every command. Returns -1. */
int col_err_set_input(col_err *e, const char *func, int line, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#define COL_FAIL(e, ...) col_err_set((e), __func__, __LINE__, __VA_ARGS__)
#define COL_FAIL_INPUT(e, ...) col_err_set_input((e), __func__, __LINE__, __VA_ARGS__)
/* Call something that returns 0 on success and fills e on failure; propagate the failure. */
#define COL_TRY(e, call)                                                                           \
    do {                                                                                           \
        if ((call) != 0) return col_err_push((e), __func__, __LINE__);                             \
    } while (0)

#ifdef __cplusplus
}
#endif

#endif
