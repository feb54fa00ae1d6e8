/* The terminal's reporter: what colony's commands show on stderr of the library's messages and progress. */
#include "app.h"

#include <stdio.h>
#include <unistd.h>

static void term_log(col_log_level level, const char *msg, void *user)
{
    const int quiet = *(const int *)user;
    if (quiet && level != COL_LOG_INFO) return; /* -q: no warnings about dt, no closing statistics */
    fprintf(stderr, "colony: %s%s\n", level == COL_LOG_WARNING ? "warning: " : "", msg);
}

static void term_progress(const col_progress *p, void *user)
{
    (void)user;
    if (p->final) fprintf(stderr, "\n");
    else if (p->task[0] == 'm')
        fprintf(stderr, "\r  preparing the medium: %zu particles, step %6d, largest overlap %.3g a (target %.3g)   ",
                p->particles, p->step, p->overlap, p->target);
    else
        fprintf(stderr, "\r  t = %8.3f  N = %8zu  %s/chi = %6.3f  %8.0f steps/s  ETA %6.0f s   ", p->t, p->active,
                p->channel ? "L" : "R", p->size_chi, p->steps_per_s, p->eta);
    fflush(stderr);
}

col_reporter colony_terminal_reporter(const int *quiet)
{
    return (col_reporter){.log = term_log, .progress = *quiet || !isatty(2) ? NULL : term_progress, .user = (void *)quiet};
}
