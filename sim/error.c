/* Error messages that carry function:line up the call chain (the CLASS convention). */
#include "colony.h"

#include <stdarg.h>
#include <string.h>

int col_err_set(col_err *e, const char *func, int line, const char *fmt, ...)
{
    if (!e) return -1;
    char body[sizeof e->msg - 128];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    snprintf(e->msg, sizeof e->msg, "%s:%d: %s", func, line, body);
    return -1;
}

int col_err_push(col_err *e, const char *func, int line)
{
    if (!e) return -1;
    char old[sizeof e->msg - 128];
    size_t len = strnlen(e->msg, sizeof old - 1); /* keep the head of a long chain */
    memcpy(old, e->msg, len);
    old[len] = 0;
    snprintf(e->msg, sizeof e->msg, "%s:%d < %s", func, line, old);
    return -1;
}
