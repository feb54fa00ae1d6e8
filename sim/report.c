/* Reporting: the library formats messages and progress and hands them to the application's callbacks
 * (col_reporter); it never writes to a terminal or a file itself. */
#include "sim.h"

#include <stdarg.h>

void col_report(const col_reporter *r, col_log_level level, const char *fmt, ...)
{
    if (!r || !r->log) return;
    char msg[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    r->log(level, msg, r->user);
}

void col_report_progress(const col_reporter *r, const col_progress *p)
{
    if (r && r->progress) r->progress(p, r->user);
}
