/* Error messages that carry function:line up the call chain (the CLASS convention): the message says
 * what went wrong for the user, the chain says where for the developer. */
#include "colony_err.h"

#include <stdarg.h>
#include <string.h>

/* the message and the chain's start, with the status the command should exit with */
static int set_v(col_err *e, const char *func, int line, int status, const char *fmt, va_list ap)
{
    if (!e) return -1;
    vsnprintf(e->msg, sizeof e->msg, fmt, ap);
    snprintf(e->where, sizeof e->where, "%s:%d", func, line);
    e->status = status;
    return -1;
}

int col_err_set(col_err *e, const char *func, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    set_v(e, func, line, 0, fmt, ap);
    va_end(ap);
    return -1;
}

int col_err_set_input(col_err *e, const char *func, int line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    set_v(e, func, line, 2, fmt, ap);
    va_end(ap);
    return -1;
}

int col_err_push(col_err *e, const char *func, int line)
{
    if (!e) return -1;
    char old[sizeof e->where - 128];
    size_t len = strnlen(e->where, sizeof old - 1); /* keep the innermost part of a long chain */
    memcpy(old, e->where, len);
    old[len] = 0;
    snprintf(e->where, sizeof e->where, "%s:%d < %s", func, line, old);
    return -1;
}

static int print_chain; /* col_err_debug: the developer's call chain after every message */

void col_err_debug(int on) { print_chain = on; }

void col_err_print(const col_err *e, const char *prefix)
{
    /* a failure that set no message is colony's bug: say so, with where it was, rather than print nothing */
    if (!e->msg[0])
        fprintf(stderr, "%s: error: failed without saying why (a bug of colony's: please report the command and this "
                        "line) [%s]\n", prefix, e->where);
    else if (print_chain) fprintf(stderr, "%s: error: %s [%s]\n", prefix, e->msg, e->where);
    else fprintf(stderr, "%s: error: %s\n", prefix, e->msg);
}
