/* The terminal's reporter: what colony's commands show on stderr of the library's messages and progress:
 * a live line (carriage returns) on a terminal; in a batch log (stderr a file or a pipe) a plain line every
 * so many seconds, which a log keeps readable. */
#include "app.h"

#include <math.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void term_log(col_log_level level, const char *msg, void *user)
{
    const colony_terminal *t = user;
    if (t->quiet && level != COL_LOG_INFO) return; /* -q: no warnings about dt, no closing statistics */
    fprintf(stderr, "colony: %s%s\n", level == COL_LOG_WARNING ? "warning: " : "", msg);
}

/* "12 s", "0.34 s" below 10 s (a second's rounding is most of what is left), "unknown" while not known, then
 * " (BASIS)" while the ETA is uncertain */
static const char *eta_text(const col_progress *p, char *buf, size_t n)
{
    int k;
    if (!isfinite(p->eta) || p->eta < 0) k = snprintf(buf, n, "unknown");
    else k = snprintf(buf, n, p->eta < 10 ? "%.2g s" : "%.0f s", p->eta);
    if (p->eta_basis && k > 0 && (size_t)k < n) snprintf(buf + k, n - (size_t)k, " (%s)", p->eta_basis);
    return buf;
}

static void term_progress(const col_progress *p, void *user)
{
    (void)user;
    char eb[128];
    if (p->final) fprintf(stderr, "\n");
    else if (p->task[0] == 'm')
        fprintf(stderr, "\r  preparing the medium: %zu particles, step %6d, largest overlap %.3g a (target %.3g)   ",
                p->particles, p->step, p->overlap, p->target);
    else
        fprintf(stderr, "\r  t = %8.3f  N = %8zu  %s/chi = %6.3f  %8.0f steps/s  ETA %8s\033[K", p->t, p->active,
                p->channel ? "L" : "R", p->size_chi, p->steps_per_s, eta_text(p, eb, sizeof eb));
    fflush(stderr);
}

/* a batch log: one plain line every t->every seconds (the first after that long), none for final reports */
static void log_progress(const col_progress *p, void *user)
{
    colony_terminal *t = user;
    char eb[128];
    const double now = wall_now();
    if (t->start == 0) t->start = t->last = now;
    if (p->final || now - t->last < t->every) return;
    t->last = now;
    if (p->task[0] == 'm')
        fprintf(stderr, "colony: progress: %.0f s: preparing the medium: %zu particles, step %d, largest overlap %.3g a "
                        "(target %.3g)\n", now - t->start, p->particles, p->step, p->overlap, p->target);
    else
        fprintf(stderr, "colony: progress: %.0f s: t = %.4g, N = %zu, %s/chi = %.4g, %.0f steps/s, ETA %s\n",
                now - t->start, p->t, p->active, p->channel ? "L" : "R", p->size_chi, p->steps_per_s,
                eta_text(p, eb, sizeof eb));
    fflush(stderr);
}

col_reporter colony_terminal_reporter(colony_terminal *t)
{
    void (*progress)(const col_progress *, void *) = NULL;
    if (!t->quiet) progress = isatty(2) ? term_progress : t->every > 0 ? log_progress : NULL;
    return (col_reporter){.log = term_log, .progress = progress, .user = t};
}

int colony_fail(const col_err *e, const char *prefix)
{
    col_err_print(e, prefix);
    return e->status ? e->status : 1;
}
