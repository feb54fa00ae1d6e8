/* colony sweep's model: the sweep file (INI, read by libinih like scenes), the grid's runs and their names,
 * each run's state from its files, the execution of one run (fresh, continued or retried) and the manifest.
 * The schedulers (app/sweep/sweep_cmd.c locally, app/sweep/sweep_mpi.c under MPI) only decide who runs what. */
#include "sweep.h"

#include <errno.h>
#include <fcntl.h>
#include <ini.h>
#include <math.h>
#include <omp.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

const char *colony_job_status_name(colony_job_status s)
{
    static const char *const names[] = {"pending", "running", "done", "failed", "interrupted"};
    return names[s];
}

double colony_sweep_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int colony_sweep_needs_run(const colony_sweep *sw, int j, int retry)
{
    const colony_job_status s = sw->jobs[j].r.status;
    return s == COLONY_JOB_PENDING || s == COLONY_JOB_INTERRUPTED || (s == COLONY_JOB_FAILED && retry);
}

void colony_sweep_plan_text(const colony_sweep *sw, int retry, char *buf, size_t n)
{
    int done = 0, cont = 0, fresh = 0, retried = 0, failed = 0;
    for (int j = 0; j < sw->njobs; j++) {
        const colony_job_status st = sw->jobs[j].r.status;
        const int run = colony_sweep_needs_run(sw, j, retry);
        done += st == COLONY_JOB_DONE, cont += run && st == COLONY_JOB_INTERRUPTED, fresh += run && st == COLONY_JOB_PENDING;
        retried += run && st == COLONY_JOB_FAILED, failed += !run && st == COLONY_JOB_FAILED;
    }
    size_t k = 0;
#define PUT(...) (k += (size_t)snprintf(buf + (k < n ? k : n), k < n ? n - k : 0, __VA_ARGS__))
    PUT("%d done", done);
    if (cont) PUT(", continuing %d (interrupted: each from its latest restart point)", cont);
    if (retried) PUT(", retrying %d failed", retried);
    if (failed) PUT(", %d failed left as they are (--retry-failed runs them again)", failed);
    PUT(", %d to start", fresh);
#undef PUT
}

volatile int colony_sweep_stop;
static void on_signal(int sig)
{
    if (!colony_sweep_stop) colony_sweep_stop = sig;
}

void colony_sweep_catch_signals(void)
{
    struct sigaction sa = {0};
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL), sigaction(SIGTERM, &sa, NULL);
}

int colony_sweep_exit_status(const colony_sweep *sw)
{
    if (colony_sweep_stop) return COLONY_EXIT_SIGNAL + colony_sweep_stop;
    int failed = 0, open = 0;
    for (int j = 0; j < sw->njobs; j++) {
        failed += sw->jobs[j].r.status == COLONY_JOB_FAILED;
        open += sw->jobs[j].r.status == COLONY_JOB_INTERRUPTED || sw->jobs[j].r.status == COLONY_JOB_PENDING;
    }
    return failed ? COLONY_EXIT_FAILED : open ? COLONY_EXIT_WALL_TIME : 0;
}

/* ---------- the sweep file ---------- */

typedef struct parse_ctx {
    colony_sweep *sw;
    FILE *f;
    int line;              /* the line the reader handed out last */
    col_err *e;
    int failed;
    int scene_line, seeds_line;
    int indented;          /* the current line starts with a blank: inih's continuation of the key above */
    char last_key[160];    /* the key of the handler's last call, its section first */
} parse_ctx;

static int fail_at(parse_ctx *c, int line, const char *fmt, const char *a, const char *b)
{
    if (!c->failed) {
        char m[1024];
        snprintf(m, sizeof m, fmt, a, b);
        COL_FAIL(c->e, "%s:%d: %s", c->sw->path, line, m);
        c->e->status = 2;
    }
    c->failed = 1;
    return 0;
}

static char *reader(char *str, int num, void *stream)
{
    parse_ctx *c = stream;
    char *r = fgets(str, num, c->f);
    if (!r) return r;
    c->line++;
    const size_t len = strlen(str);
    if (len + 1 == (size_t)num && str[len - 1] != '\n' && !c->failed) { /* inih's buffer: a line cut in two */
        char lim[32];
        snprintf(lim, sizeof lim, "%d", num - 2);
        fail_at(c, c->line, "line longer than %s characters: continue a list on indented lines below its key%s", lim, "");
    }
    const char *p = str;
    c->indented = p[0] == ' ' || p[0] == '\t';
    while (*p == ' ' || *p == '\t') p++;
    if (*p == '[' && !c->failed) { /* a section is checked on its own line (inih reports it with its first key) */
        const char *end = strchr(p, ']');
        const size_t l = end ? (size_t)(end - p - 1) : 0;
        if (end && !(l == 5 && !strncmp(p + 1, "sweep", 5)) && !(l == 4 && !strncmp(p + 1, "grid", 4)) &&
            !(l == 3 && !strncmp(p + 1, "zip", 3)) && !(l == 3 && !strncmp(p + 1, "set", 3))) {
            char name[64];
            snprintf(name, sizeof name, "%.*s", (int)(l < 60 ? l : 60), p + 1);
            fail_at(c, c->line, "unknown section [%s] (known: [sweep], [grid], [zip], [set])%s", name, "");
        }
    }
    return r;
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t') s++;
    size_t l = strlen(s);
    while (l > 0 && (s[l - 1] == ' ' || s[l - 1] == '\t' || s[l - 1] == '\r' || s[l - 1] == '\n')) s[--l] = 0;
    return s;
}

/* The first repeated string of v[0..n), found by sorting (n log n: a sweep's lists and runs may be long): *pi < *pj
 * the indices of a pair of equal strings, the pair whose later index is least (by_first: whose earlier index is
 * least); 1 when there is one, 0 when all differ, -1 out of memory. */
static const char *const *repeat_base;
static int repeat_cmp(const void *a, const void *b)
{
    const int i = *(const int *)a, j = *(const int *)b, c = strcmp(repeat_base[i], repeat_base[j]);
    return c ? c : (i > j) - (i < j);
}
static int first_repeat(const char *const *v, int n, int by_first, int *pi, int *pj)
{
    if (n < 2) return 0;
    int *idx = malloc((size_t)n * sizeof *idx);
    if (!idx) return -1;
    for (int k = 0; k < n; k++) idx[k] = k;
    repeat_base = v;
    qsort(idx, (size_t)n, sizeof *idx, repeat_cmp);
    int found = 0;
    for (int k = 0; k + 1 < n; k++) {
        if (strcmp(v[idx[k]], v[idx[k + 1]])) continue;
        const int i = idx[k], j = idx[k + 1]; /* a run of equals: its two least indices, in order */
        if (!found || (by_first ? i < *pi : j < *pj)) *pi = i, *pj = j, found = 1;
        while (k + 1 < n && !strcmp(v[idx[k]], v[idx[k + 1]])) k++;
    }
    free(idx);
    return found;
}

/* "a, b, c" into malloc'ed values; 0, or -1 naming the problem */
/* append the comma-separated values of value to the list *out of *n (NULL, 0 for a new one) */
static int split_list(parse_ctx *c, const char *what, const char *value, char ***out, int *n)
{
    char *copy = strdup(value);
    if (!copy) return fail_at(c, c->line, "%s%s: out of memory", what, ""), -1;
    int cap = 1 + *n;
    for (const char *p = value; *p; p++) cap += *p == ',';
    char **v = realloc(*out, (size_t)cap * sizeof *v);
    int k = *n, rc = 0;
    char *save = NULL;
    if (!v) rc = -1;
    for (char *part = copy; v && !rc && part; part = save) {
        save = strchr(part, ',');
        if (save) *save++ = 0;
        part = trim(part);
        if (!*part && !save && k > 0) break; /* a trailing comma: the list goes on on the next, indented line */
        if (!*part) {
            fail_at(c, c->line, "%s: an empty value in the list '%s' (values are separated by commas)", what, value);
            rc = -1;
        }
        if (!rc && !(v[k++] = strdup(part))) rc = -1;
    }
    free(copy);
    if (v) *out = v, *n = k; /* the caller frees the list, whole or not */
    return rc || !v ? -1 : 0;
}

static int add_key(parse_ctx *c, colony_sweep_key **list, int *n, const char *section, const char *name,
                   const char *value)
{
    char id[160];
    snprintf(id, sizeof id, "%s.%s", section, name);
    const int zip = !strcmp(section, "zip");
    if (c->indented && *n > 0 && !strcmp(c->last_key, id) && strcmp(section, "set")) /* a list goes on */
        return split_list(c, name, value, &(*list)[*n - 1].values, &(*list)[*n - 1].nvalues) ? 0 : 1;
    snprintf(c->last_key, sizeof c->last_key, "%s", id);
    const char *dot = strchr(name, '.');
    if (!dot || dot == name || !dot[1] || strchr(dot + 1, '.'))
        return fail_at(c, c->line, "[%s] %s: expected a scene key as section.key (e.g. model.theta1)", section, name);
    for (int q = 0; q < *n; q++)
        if (!strcmp((*list)[q].key, name)) {
            char first[32];
            snprintf(first, sizeof first, "%d", (*list)[q].line);
            return fail_at(c, c->line, "%s: given twice (first at line %s)", name, first);
        }
    colony_sweep_key *l = realloc(*list, (size_t)(*n + 1) * sizeof *l);
    if (!l) return fail_at(c, c->line, "%s%s: out of memory", name, "");
    *list = l;
    colony_sweep_key *k = &l[*n];
    memset(k, 0, sizeof *k);
    k->line = c->line;
    k->zip = zip;
    if (!(k->key = strdup(name))) return fail_at(c, c->line, "%s%s: out of memory", name, "");
    (*n)++;
    if (!strcmp(section, "set")) {
        char *v = strdup(value);
        k->values = malloc(sizeof *k->values);
        if (!v || !k->values) return free(v), fail_at(c, c->line, "%s%s: out of memory", name, "");
        k->values[0] = v, k->nvalues = 1;
        return 1;
    }
    return split_list(c, name, value, &k->values, &k->nvalues) ? 0 : 1;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    parse_ctx *c = user;
    if (c->failed) return 0;
    colony_sweep *sw = c->sw;
    if (!strcmp(section, "sweep")) {
        if (!strcmp(name, "scene")) {
            snprintf(c->last_key, sizeof c->last_key, "sweep.scene");
            if (c->scene_line) return fail_at(c, c->line, "[sweep] scene: given twice%s%s", "", "");
            c->scene_line = c->line;
            if (!*value) return fail_at(c, c->line, "[sweep] scene: expected a scene file%s%s", "", "");
            const char *slash = value[0] == '/' ? NULL : strrchr(sw->path, '/');
            const int dir = slash ? (int)(slash - sw->path + 1) : 0;
            /* a path cut to fit would name another file: refused instead */
            if (snprintf(sw->scene, sizeof sw->scene, "%.*s%s", dir, sw->path, value) >= (int)sizeof sw->scene)
                return fail_at(c, c->line, "[sweep] scene: the path '%.200s...' is too long%s", value, "");
            return 1;
        }
        if (!strcmp(name, "seeds")) {
            const int more = c->indented && !strcmp(c->last_key, "sweep.seeds");
            if (c->seeds_line && !more) return fail_at(c, c->line, "[sweep] seeds: given twice%s%s", "", "");
            if (!more) c->seeds_line = c->line;
            snprintf(c->last_key, sizeof c->last_key, "sweep.seeds");
            const int before = sw->nseeds;
            if (split_list(c, "[sweep] seeds", value, &sw->seeds, &sw->nseeds)) return 0;
            /* each new value a number (a continuation line adds to the list; two that are one number are found
             * once the file is read, colony_sweep_load) */
            for (int q = before; q < sw->nseeds; q++) {
                char *end;
                errno = 0;
                (void)strtoull(sw->seeds[q], &end, 10);
                if (*end || errno || sw->seeds[q][0] == '-')
                    return fail_at(c, c->line, "[sweep] seeds: '%s' is not a non-negative integer%s", sw->seeds[q], "");
            }
            return 1;
        }
        return fail_at(c, c->line, "[sweep]: unknown key '%s' (known: scene, seeds)%s", name, "");
    }
    if (!strcmp(section, "grid")) return add_key(c, &sw->grid, &sw->ngrid, "grid", name, value);
    if (!strcmp(section, "zip")) return add_key(c, &sw->grid, &sw->ngrid, "zip", name, value);
    if (!strcmp(section, "set")) return add_key(c, &sw->set, &sw->nset, "set", name, value);
    if (!*section) return fail_at(c, c->line, "key '%s' is outside any section (sections: [sweep], [grid], [zip], [set])%s", name, "");
    return fail_at(c, c->line, "unknown section [%s] (known: [sweep], [grid], [zip], [set])%s", section, "");
}

/* a file name's part from a value: letters, digits, '.', '+', '-'; anything else '_' */
static void name_part(char *dst, size_t n, const char *v)
{
    size_t k = 0;
    for (; *v && k + 1 < n; v++, k++) {
        const char ch = *v;
        dst[k] = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '.' ||
                         ch == '+' || ch == '-' ? ch : '_';
    }
    dst[k] = 0;
}

/* the short name of grid key q in file names: the part after the '.', or the whole key when two share it */
static void key_label(const colony_sweep *sw, int q, char *dst, size_t n)
{
    const char *shortname = strchr(sw->grid[q].key, '.') + 1;
    int shared = 0;
    for (int r = 0; r < sw->ngrid; r++)
        if (r != q && !strcmp(strchr(sw->grid[r].key, '.') + 1, shortname)) shared = 1;
    name_part(dst, n, shared ? sw->grid[q].key : shortname);
}

/* Which key of the run's overrides a scene error is about: the line that gave it. */
static int line_of(const colony_sweep *sw, const char *msg, int fallback)
{
    for (int q = 0; q < sw->ngrid; q++)
        if (strstr(msg, sw->grid[q].key)) return sw->grid[q].line;
    for (int q = 0; q < sw->nset; q++)
        if (strstr(msg, sw->set[q].key)) return sw->set[q].line;
    return fallback;
}

/* the first [zip] key (its list's position is the zip axis' value), -1 without [zip] */
static int first_zip(const colony_sweep *sw)
{
    for (int q = 0; q < sw->ngrid; q++)
        if (sw->grid[q].zip) return q;
    return -1;
}

int colony_sweep_mkdirs(const char *dir)
{
    if (!*dir) { /* "" + "/runs" would be a folder at the root */
        fprintf(stderr, "colony sweep: -o needs a folder's name (got an empty one)\n");
        return -1;
    }
    char *runs = col_str_cat(dir, "/runs");
    if (!runs) {
        fprintf(stderr, "colony sweep: out of memory\n");
        return -1;
    }
    /* each parent in turn (runs is dir + "/runs": cutting it at each '/' walks dir's parents, then dir, then runs) */
    for (char *p = runs + 1;; p++) {
        const int end = *p == '\0';
        if (*p != '/' && !end) continue;
        const char keep = *p;
        *p = '\0';
        if (mkdir(runs, 0777) && errno != EEXIST) {
            fprintf(stderr, "colony sweep: cannot create %s: %s\n", runs, strerror(errno));
            free(runs);
            return -1;
        }
        *p = keep;
        if (end) break;
    }
    free(runs);
    return 0;
}

/* Appends a, b, c, d to the run name at len and returns the new length, never past the buffer's end (a name
 * that fills it is refused later as longer than 200 characters). */
static size_t name_append(char *name, size_t size, size_t len, const char *a, const char *b, const char *c,
                          const char *d)
{
    if (len >= size - 1) return size - 1;
    const int n = snprintf(name + len, size - len, "%s%s%s%s", a, b, c, d);
    if (n < 0) return len;
    return len + (size_t)n < size - 1 ? len + (size_t)n : size - 1;
}

static int make_jobs(colony_sweep *sw, parse_ctx *c, col_err *e)
{
    long total = sw->nseeds ? sw->nseeds : 1;
    const int zip0 = first_zip(sw);
    for (int q = 0; q < sw->ngrid; q++) {
        if (sw->grid[q].zip && q != zip0) continue; /* [zip]'s keys are one axis: they vary together */
        total *= sw->grid[q].nvalues;
        if (total > 100000) {
            COL_FAIL(e, "%s:%d: the grid has more than 100000 runs", sw->path, sw->grid[q].line);
            e->status = 2;
            return -1;
        }
    }
    sw->jobs = calloc((size_t)total, sizeof *sw->jobs);
    if (!sw->jobs) return COL_FAIL(e, "%s: out of memory for %ld runs", sw->path, total);
    sw->njobs = (int)total;
    for (int j = 0; j < sw->njobs; j++) {
        colony_sweep_job *job = &sw->jobs[j];
        job->value = calloc((size_t)sw->ngrid + 1, sizeof *job->value);
        job->sets = calloc((size_t)(sw->nset + sw->ngrid + 1), sizeof *job->sets);
        if (!job->value || !job->sets) return COL_FAIL(e, "%s: out of memory", sw->path);
        long rest = j;
        const int seed_i = sw->nseeds ? (int)(rest % sw->nseeds) : 0;
        if (sw->nseeds) rest /= sw->nseeds;
        for (int q = sw->ngrid - 1; q >= 0; q--) { /* the first key varies slowest; [zip] is one axis, at its first key's place */
            if (sw->grid[q].zip && q != zip0) continue;
            job->value[q] = (int)(rest % sw->grid[q].nvalues);
            rest /= sw->grid[q].nvalues;
        }
        for (int q = 0; q < sw->ngrid; q++)
            if (sw->grid[q].zip) job->value[q] = job->value[zip0];
        size_t len = 0;
        for (int q = 0; q < sw->nset; q++) {
            if (asprintf(&job->sets[job->nsets++], "%s=%s", sw->set[q].key, sw->set[q].values[0]) < 0)
                return COL_FAIL(e, "out of memory");
        }
        for (int q = 0; q < sw->ngrid; q++) {
            const char *v = sw->grid[q].values[job->value[q]];
            if (asprintf(&job->sets[job->nsets++], "%s=%s", sw->grid[q].key, v) < 0) return COL_FAIL(e, "out of memory");
            char lab[128], val[256];
            key_label(sw, q, lab, sizeof lab);
            name_part(val, sizeof val, v);
            len = name_append(job->name, sizeof job->name, len, q ? "_" : "", lab, "=", val);
        }
        if (sw->nseeds) {
            snprintf(job->seed, sizeof job->seed, "%s", sw->seeds[seed_i]);
            if (asprintf(&job->sets[job->nsets++], "run.seed=%s", job->seed) < 0) return COL_FAIL(e, "out of memory");
            name_append(job->name, sizeof job->name, len, sw->ngrid ? "_" : "", "seed", "=", job->seed);
        } else if (!sw->ngrid) {
            snprintf(job->name, sizeof job->name, "run");
        }
        if (strlen(job->name) > 200) {
            COL_FAIL(e, "%s:%d: the run name '%.60s...' is longer than 200 characters (shorter values or keys)", sw->path,
                     sw->ngrid ? sw->grid[0].line : c->scene_line, job->name);
            e->status = 2;
            return -1;
        }
    }
    const char **names = malloc(((size_t)sw->njobs + 1) * sizeof *names);
    if (!names) return COL_FAIL(e, "out of memory");
    for (int j = 0; j < sw->njobs; j++) names[j] = sw->jobs[j].name;
    int i, k;
    const int rep = first_repeat(names, sw->njobs, 0, &i, &k);
    free(names);
    if (rep < 0) return COL_FAIL(e, "out of memory");
    if (rep) {
        COL_FAIL(e, "%s:%d: two runs would share the file name %s.h5 (values that differ only in characters "
                    "other than letters, digits, '.', '+' and '-')", sw->path, sw->grid[0].line, sw->jobs[k].name);
        e->status = 2;
        return -1;
    }
    return 0;
}

int colony_sweep_load(colony_sweep *sw, const char *path, col_err *e)
{
    memset(sw, 0, sizeof *sw);
    if (strlen(path) >= sizeof sw->path) { /* cut to fit, it would name another file */
        COL_FAIL(e, "%.200s...: the sweep file's path is longer than %zu characters", path, sizeof sw->path - 1);
        e->status = 2;
        return -1;
    }
    snprintf(sw->path, sizeof sw->path, "%s", path);
    parse_ctx c = {.sw = sw, .e = e};
    if (!(c.f = fopen(path, "r"))) {
        COL_FAIL(e, "cannot open %s: %s", path, strerror(errno));
        e->status = 2;
        return -1;
    }
    const int rc = ini_parse_stream(reader, &c, handler, &c);
    fclose(c.f);
    if (c.failed) return -1;
    if (rc) {
        COL_FAIL(e, "%s:%d: syntax error (expected [section] or key = value)", path, rc > 0 ? rc : c.line);
        e->status = 2;
        return -1;
    }
    if (!c.scene_line) {
        COL_FAIL(e, "%s: [sweep] scene: missing (the scene every run starts from, relative to the sweep file)", path);
        e->status = 2;
        return -1;
    }
    const int zip0 = first_zip(sw);
    for (int q = zip0 + 1; zip0 >= 0 && q < sw->ngrid; q++)
        if (sw->grid[q].zip && sw->grid[q].nvalues != sw->grid[zip0].nvalues) {
            COL_FAIL(e, "%s:%d: [zip] %s has %d values, %s (line %d) %d: the keys of [zip] vary together, so their "
                        "lists have the same length", path, sw->grid[q].line, sw->grid[q].key, sw->grid[q].nvalues,
                     sw->grid[zip0].key, sw->grid[zip0].line, sw->grid[zip0].nvalues);
            e->status = 2;
            return -1;
        }
    /* a [grid] list with a value twice, and two [zip] positions with the same values in every key, would be one run
     * twice (found by sorting: a list may be long) */
    for (int q = 0; q < sw->ngrid; q++) {
        int i, j;
        const int rep = sw->grid[q].zip ? 0 : first_repeat((const char *const *)sw->grid[q].values, sw->grid[q].nvalues, 0, &i, &j);
        if (rep < 0) return COL_FAIL(e, "out of memory");
        if (rep) {
            COL_FAIL(e, "%s:%d: %s: the value '%s' is given twice", path, sw->grid[q].line, sw->grid[q].key,
                     sw->grid[q].values[j]);
            e->status = 2;
            return -1;
        }
    }
    if (zip0 >= 0) {
        const int nv = sw->grid[zip0].nvalues;
        char **rows = calloc((size_t)nv + 1, sizeof *rows);
        int rc = rows ? 0 : -1;
        for (int i = 0; !rc && i < nv; i++) { /* position i's values, each ended by a byte no value holds */
            size_t len = 1;
            for (int q = zip0; q < sw->ngrid; q++)
                if (sw->grid[q].zip) len += strlen(sw->grid[q].values[i]) + 1;
            if (!(rows[i] = malloc(len))) rc = -1;
            for (int q = zip0, o = 0; !rc && q < sw->ngrid; q++)
                if (sw->grid[q].zip) o += sprintf(rows[i] + o, "%s\x1f", sw->grid[q].values[i]);
        }
        int i = 0, j = 0;
        const int rep = rc ? -1 : first_repeat((const char *const *)rows, nv, 1, &i, &j);
        for (int k = 0; rows && k < nv; k++) free(rows[k]);
        free(rows);
        if (rep < 0) return COL_FAIL(e, "out of memory");
        if (rep) {
            COL_FAIL(e, "%s:%d: [zip] positions %d and %d have the same values in every key: the same run twice", path,
                     sw->grid[zip0].line, i + 1, j + 1);
            e->status = 2;
            return -1;
        }
    }
    for (int q = 0; q < sw->ngrid; q++)
        for (int r = 0; r < sw->nset; r++)
            if (!strcmp(sw->grid[q].key, sw->set[r].key)) {
                COL_FAIL(e, "%s:%d: [set] %s is also swept in [%s] (line %d)", path, sw->set[r].line, sw->set[r].key,
                         sw->grid[q].zip ? "zip" : "grid", sw->grid[q].line);
                e->status = 2;
                return -1;
            }
    if (sw->nseeds > 1) { /* two seeds equal as numbers ("7", "07") are one: among their canonical forms, sorted */
        char (*canon)[24] = malloc((size_t)sw->nseeds * sizeof *canon);
        const char **cv = malloc((size_t)sw->nseeds * sizeof *cv);
        int i = 0, j = 0, rep = -1;
        if (canon && cv) {
            for (int q = 0; q < sw->nseeds; q++) {
                snprintf(canon[q], sizeof canon[q], "%llu", strtoull(sw->seeds[q], NULL, 10));
                cv[q] = canon[q];
            }
            rep = first_repeat(cv, sw->nseeds, 0, &i, &j);
        }
        free(canon), free(cv);
        if (rep < 0) return COL_FAIL(e, "out of memory");
        if (rep) {
            COL_FAIL(e, "%s:%d: [sweep] seeds: '%s' and '%s' are the same seed", path, c.seeds_line, sw->seeds[i],
                     sw->seeds[j]);
            e->status = 2;
            return -1;
        }
    }
    if (sw->nseeds)
        for (int q = 0; q < sw->ngrid + sw->nset; q++) {
            const colony_sweep_key *k = q < sw->ngrid ? &sw->grid[q] : &sw->set[q - sw->ngrid];
            if (!strcmp(k->key, "run.seed")) {
                COL_FAIL(e, "%s:%d: run.seed: give the seeds with [sweep] seeds (line %d)", path, k->line, c.seeds_line);
                e->status = 2;
                return -1;
            }
        }
    if (access(sw->scene, R_OK) != 0) {
        COL_FAIL(e, "%s:%d: [sweep] scene: cannot open %s: %s", path, c.scene_line, sw->scene, strerror(errno));
        e->status = 2;
        return -1;
    }
    COL_TRY(e, make_jobs(sw, &c, e));
    /* every run's scene is loaded and checked before any runs */
    for (int j = 0; j < sw->njobs; j++) {
        colony_sweep_job *job = &sw->jobs[j];
        col_scene sc;
        col_err se = {0};
        if (col_scene_load(&sc, sw->scene, job->sets, job->nsets, &se)) {
            COL_FAIL(e, "%s:%d: run %s: %s", path, line_of(sw, se.msg, c.scene_line), job->name, se.msg);
            e->status = 2;
            return -1;
        }
        if (!sw->nseeds) snprintf(job->seed, sizeof job->seed, "%llu", (unsigned long long)sc.seed);
        col_estimate est;
        if (col_scene_estimate(&sc, &est, &se)) {
            col_scene_free(&sc);
            COL_FAIL(e, "%s: run %s: %s", path, job->name, se.msg);
            return -1;
        }
        job->work = isfinite(est.work) ? est.work : 0;
        col_scene_free(&sc);
        job->r.job = j;
    }
    return 0;
}

void colony_sweep_free(colony_sweep *sw)
{
    for (int q = 0; q < sw->ngrid + sw->nset; q++) {
        colony_sweep_key *k = q < sw->ngrid ? &sw->grid[q] : &sw->set[q - sw->ngrid];
        for (int v = 0; v < k->nvalues; v++) free(k->values[v]);
        free(k->values), free(k->key);
    }
    for (int q = 0; q < sw->nseeds; q++) free(sw->seeds[q]);
    for (int j = 0; j < sw->njobs; j++) {
        for (int q = 0; q < sw->jobs[j].nsets; q++) free(sw->jobs[j].sets[q]);
        free(sw->jobs[j].sets), free(sw->jobs[j].value);
    }
    free(sw->seeds), free(sw->grid), free(sw->set), free(sw->jobs);
    memset(sw, 0, sizeof *sw);
}

/* ---------- a run's files ----------
 *   DIR/runs/NAME.h5        the run: complete (done, failed or interrupted)
 *   DIR/runs/NAME.h5.part   being written, or left by a kill
 *   DIR/runs/NAME.prev.h5   a killed run's file while it is being continued
 *   DIR/runs/NAME.cont.h5   the continuation, joined into NAME.h5 as soon as it ends */

typedef struct job_paths {
    char *run, *part, *prev, *cont, *contpart; /* allocated to their length (paths_of), freed by paths_free */
} job_paths;

static void paths_free(job_paths *p)
{
    free(p->run), free(p->part), free(p->prev), free(p->cont), free(p->contpart);
    memset(p, 0, sizeof *p);
}

static char *job_path(const char *dir, const char *name, const char *tail)
{
    const size_t l = strlen(dir) + strlen(name) + strlen(tail) + 8;
    char *s = malloc(l);
    if (s) snprintf(s, l, "%s/runs/%s%s", dir, name, tail);
    return s;
}

/* 0, or -1 out of memory (nothing allocated) */
static int paths_of(const colony_sweep *sw, int j, const char *dir, job_paths *p)
{
    const char *n = sw->jobs[j].name;
    p->run = job_path(dir, n, ".h5"), p->part = job_path(dir, n, ".h5.part"), p->prev = job_path(dir, n, ".prev.h5");
    p->cont = job_path(dir, n, ".cont.h5"), p->contpart = job_path(dir, n, ".cont.h5.part");
    if (p->run && p->part && p->prev && p->cont && p->contpart) return 0;
    paths_free(p);
    return -1;
}

static int exists(const char *p) { return access(p, F_OK) == 0; }

static const char *base_name_of(const char *p)
{
    const char *s = strrchr(p, '/');
    return s ? s + 1 : p;
}

/* t, active cells and size of a run's last frame into r */
static void summary_of(const char *path, colony_job_result *r)
{
    colony_file *f;
    colony_frame *fr;
    col_err e = {0};
    if (colony_file_open(&f, path, &e)) return;
    if (colony_file_frame(f, -1, &fr, &e) == 0) {
        colony_state st;
        colony_frame_observe(fr, &st);
        r->t = st.t, r->cells = (double)st.active, r->size_chi = st.size_chi;
        colony_frame_free(fr);
    }
    colony_file_close(f);
}

/* the outcome a finished file records */
static void outcome_of(const char *path, const char *status, colony_job_result *r)
{
    switch (colony_status_outcome(status)) {
    case COLONY_RUN_DONE: r->status = COLONY_JOB_DONE, r->exit = COLONY_EXIT_DONE, r->message[0] = 0; break;
    case COLONY_RUN_WALL_TIME:
        r->status = COLONY_JOB_INTERRUPTED, r->exit = COLONY_EXIT_WALL_TIME, snprintf(r->message, sizeof r->message, "stopped by wall_time");
        break;
    case COLONY_RUN_INTERRUPTED: /* by a signal the file does not record */
        r->status = COLONY_JOB_INTERRUPTED, r->exit = -1, snprintf(r->message, sizeof r->message, "interrupted");
        break;
    case COLONY_RUN_RUNNING: /* a killed run's file */
        r->status = COLONY_JOB_INTERRUPTED, r->exit = -1, snprintf(r->message, sizeof r->message, "killed: the next sweep continues it");
        break;
    default: r->status = COLONY_JOB_FAILED, r->exit = COLONY_EXIT_FAILED, snprintf(r->message, sizeof r->message, "%s", status);
    }
    summary_of(path, r);
}

static void probe(colony_sweep *sw, int j, const job_paths *pp);

void colony_sweep_probe(colony_sweep *sw, int j, const char *dir)
{
    job_paths p;
    if (paths_of(sw, j, dir, &p)) {
        sw->jobs[j].r.status = COLONY_JOB_PENDING; /* out of memory: looked at again when it runs */
        return;
    }
    probe(sw, j, &p);
    paths_free(&p);
}

static void probe(colony_sweep *sw, int j, const job_paths *pp)
{
    const job_paths p = *pp;
    colony_job_result *r = &sw->jobs[j].r;
    const double wall = r->wall_s;
    memset(r, 0, sizeof *r);
    r->job = j, r->wall_s = wall;
    char status[512];
    col_err e = {0};
    if (exists(p.cont) || exists(p.contpart) || exists(p.prev) || exists(p.part)) {
        r->status = COLONY_JOB_INTERRUPTED, r->exit = -1;
        snprintf(r->message, sizeof r->message, "killed: continued from its last frame by the next sweep");
        if (exists(p.part)) summary_of(p.part, r);
    } else if (exists(p.run)) {
        if (col_h5_read_status(p.run, status, sizeof status, &e)) {
            r->status = COLONY_JOB_FAILED, r->exit = COLONY_EXIT_FAILED;
            snprintf(r->message, sizeof r->message, "unreadable: %.440s", e.msg);
        } else {
            outcome_of(p.run, status, r);
        }
    } else {
        r->status = COLONY_JOB_PENDING;
    }
}

/* Join a base and its continuation, then remove both: into the run's file, or, when the continuation was
 * killed (a .part: the chain's status is "running"), into NAME.h5.part, the file a killed run leaves, which
 * the next step continues. 0, or -1 with e (the pieces stay). */
static int consolidate(const job_paths *p, const char *base, const char *cont, col_err *e)
{
    const char *parts[2] = {base, cont};
    const char *out = strcmp(cont, p->contpart) ? p->run : p->part;
    col_h5_join_info info;
    COL_TRY(e, col_h5_join(parts, 2, out, &info, e));
    remove(cont);
    if (strcmp(base, out)) remove(base);
    return 0;
}

static int run_one(const colony_sweep *sw, int j, const char *restart, long frame, const char *out,
                   const volatile int *interrupt, char *stop, size_t nstop, col_err *e)
{
    /* the sweep shares out the cores (--jobs x --threads): each run keeps its count */
    colony_options o = {.output = out, .interrupt = interrupt, .threads = omp_get_max_threads(),
                        .threads_from = "colony sweep"};
    colony_sim *sim;
    if (restart) {
        /* the run's own scene text and overrides, named as its first part named it (the sweep's scene): the
         * joined file's attributes are then those of an uninterrupted run */
        o.scene_name = sw->scene;
        if (colony_restart(&sim, restart, frame, &o, e)) {
            e->status = 0; /* not the scene's fault (exit 2): a file that cannot go on is a failed job */
            return col_err_push(e, __func__, __LINE__);
        }
    } else {
        o.sets = (const char *const *)sw->jobs[j].sets, o.nsets = sw->jobs[j].nsets;
        COL_TRY(e, colony_open(&sim, sw->scene, &o, e));
    }
    int rc = colony_run(sim, e);
    snprintf(stop, nstop, "%s", colony_stopped(sim) ? colony_stopped(sim) : "");
    col_err ce = {0};
    if (colony_close(sim, rc ? NULL : &ce) && !rc) *e = ce, rc = -1;
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}


static void execute(const colony_sweep *sw, int j, int retry, const volatile int *interrupt, colony_job_result *r,
                    const job_paths *pp);

void colony_sweep_execute(const colony_sweep *sw, int j, const char *dir, int retry, const volatile int *interrupt,
                          colony_job_result *r)
{
    job_paths p;
    if (paths_of(sw, j, dir, &p)) {
        memset(r, 0, sizeof *r);
        r->job = j, r->status = COLONY_JOB_FAILED, r->exit = COLONY_EXIT_FAILED;
        snprintf(r->message, sizeof r->message, "out of memory naming its files");
        return;
    }
    execute(sw, j, retry, interrupt, r, &p);
    paths_free(&p);
}

static void execute(const colony_sweep *sw, int j, int retry, const volatile int *interrupt, colony_job_result *r,
                    const job_paths *pp)
{
    const double t0 = colony_sweep_now();
    const job_paths p = *pp;
    memset(r, 0, sizeof *r);
    r->job = j;
    col_err e = {0};
    char status[512] = "";
    /* 1. pieces a killed sweep left: a continuation is joined to its base first. A continuation killed
     * before its first frame cannot be read: it goes, and its base stays. A complete one that cannot be
     * joined (a full disk) stays too: the run is failed with the reason, and the next sweep tries again. */
    const char *base = exists(p.run) ? p.run : exists(p.prev) ? p.prev : NULL;
    const char *cont = exists(p.cont) ? p.cont : exists(p.contpart) ? p.contpart : NULL;
    if (base && cont && consolidate(&p, base, cont, &e)) {
        if (cont == p.cont) {
            r->status = COLONY_JOB_FAILED, r->exit = COLONY_EXIT_FAILED;
            snprintf(r->message, sizeof r->message, "cannot join %.150s into %.100s: %.160s", p.cont, base, e.msg);
            return;
        }
        remove(cont);
        memset(&e, 0, sizeof e);
    }
    if (exists(p.prev) && !exists(p.part)) rename(p.prev, p.part); /* a killed run not continued yet: its file */
    remove(p.prev), remove(p.cont), remove(p.contpart);
    /* 2. what to continue from. A frame on the frame_dt schedule, whose neighbour list was built from the
     * frame's own cells, makes the continuation the uninterrupted run, bit for bit: a killed run's last frame
     * is one; an interrupted run's last frame is its final state, whose list (like a checkpoint's) the
     * uninterrupted run did not rebuild there, so that one continues from the frame before (its chain,
     * joined, then equals the uninterrupted run's file). A file without such frames (restart_points =
     * checkpoint) continues from its checkpoint. */
    const char *restart = NULL;
    long frame = -1;
    if (exists(p.part)) {
        if (exists(p.run)) remove(p.run); /* an earlier complete file (a failed run being retried): the part is newer */
        if (rename(p.part, p.prev) == 0) restart = p.prev;
    } else if (exists(p.run) && col_h5_read_status(p.run, status, sizeof status, &e) == 0) {
        const colony_outcome oc = colony_status_outcome(status);
        if (oc == COLONY_RUN_INTERRUPTED || oc == COLONY_RUN_WALL_TIME) restart = p.run, frame = -2;
        else if (oc == COLONY_RUN_RUNNING) restart = p.run, frame = -1; /* killed: only an older sweep leaves one */
        else if (oc == COLONY_RUN_DONE || !retry) { /* nothing to do: its outcome as the file says */
            outcome_of(p.run, status, r);
            return;
        }
    }
    memset(&e, 0, sizeof e);
    char stop[64] = "";
    int rc;
    char note[200] = "";
    if (restart) {
        rc = run_one(sw, j, restart, frame, p.cont, interrupt, stop, sizeof stop, &e);
        if (rc && !exists(p.cont) && !exists(p.contpart)) { /* that frame is no restart point: the latest one */
            memset(&e, 0, sizeof e);
            rc = run_one(sw, j, restart, COL_RESTART_LATEST, p.cont, interrupt, stop, sizeof stop, &e);
        }
        if (rc && !exists(p.cont) && !exists(p.contpart)) {
            /* no restart point at all (killed as it was created): start afresh, and say so */
            snprintf(note, sizeof note, "no restart point in %.60s (%.80s): started afresh; ", restart, e.msg);
            if (restart == p.prev) remove(p.prev);
            memset(&e, 0, sizeof e);
            restart = NULL;
            rc = run_one(sw, j, NULL, 0, p.run, interrupt, stop, sizeof stop, &e);
        } else if (exists(p.cont)) {
            col_err je = {0};
            if (consolidate(&p, restart, p.cont, &je) && !rc) e = je, rc = -1;
        }
    } else {
        rc = run_one(sw, j, NULL, 0, p.run, interrupt, stop, sizeof stop, &e);
    }
    r->wall_s = colony_sweep_now() - t0;
    if (rc) {
        r->status = COLONY_JOB_FAILED;
        r->exit = e.status ? e.status : COLONY_EXIT_FAILED;
        snprintf(r->message, sizeof r->message, "%s%.270s", note, e.msg);
        if (exists(p.run)) summary_of(p.run, r);
        return;
    }
    const double wall = r->wall_s;
    outcome_of(p.run, stop, r);
    r->wall_s = wall;
    /* NAME.xmf beside it, as colony run writes one (ParaView, meshio); a failure to is said, not fatal */
    char *xmf = NULL;
    col_err xe = {0};
    const int xr = colony_xdmf_beside(p.run, 0, &xmf, &xe);
    if (xr && !note[0]) /* the whole message is long (paths): the manifest says what and which file */
        snprintf(note, sizeof note, "no %.60s: %s; ", xmf ? base_name_of(xmf) : "XDMF",
                 xr > 0 ? "a file in the way is not colony's" : "it could not be written");
    free(xmf);
    if (note[0]) {
        char m[sizeof r->message];
        snprintf(m, sizeof m, "%s%.270s", note, r->message);
        snprintf(r->message, sizeof r->message, "%s", m);
    }
    if (!strcmp(stop, "interrupted") && interrupt && *interrupt) r->exit = COLONY_EXIT_SIGNAL + *interrupt;
}

/* ---------- the manifest ---------- */

static void csv_field(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n\r")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s == '\n' || *s == '\r' ? ' ' : *s, f);
    }
    fputc('"', f);
}

int colony_sweep_write_manifest(const colony_sweep *sw, const char *dir, col_err *e)
{
    /* the sweep's own file in its folder: replaced at every update, as manifest.csv.part renamed when complete */
    char *path = col_str_cat(dir, "/manifest.csv");
    col_out o;
    if (!path || col_out_begin(&o, path, NULL, e)) {
        free(path);
        return COL_FAIL(e, "out of memory");
    }
    free(path);
    const char *tmp = o.part;
    FILE *f = fopen(tmp, "w");
    if (!f) {
        COL_FAIL(e, "cannot write %s: %s", tmp, strerror(errno));
        col_out_abort(&o);
        return -1;
    }
    for (int q = 0; q < sw->ngrid; q++) fprintf(f, "%s,", sw->grid[q].key);
    fprintf(f, "seed,file,status,exit,wall[s],t[t*],cells,size[chi],message\n");
    for (int j = 0; j < sw->njobs; j++) {
        const colony_sweep_job *job = &sw->jobs[j];
        const colony_job_result *r = &job->r;
        for (int q = 0; q < sw->ngrid; q++) {
            csv_field(f, sw->grid[q].values[job->value[q]]);
            fputc(',', f);
        }
        fprintf(f, "%s,runs/%s.h5,%s,", job->seed, job->name, colony_job_status_name(r->status));
        const int ended = r->status != COLONY_JOB_PENDING && r->status != COLONY_JOB_RUNNING;
        if (ended && r->exit >= 0) fprintf(f, "%d", r->exit);
        fputc(',', f);
        if (r->wall_s > 0) fprintf(f, "%.3f", r->wall_s);
        fputc(',', f);
        if (r->t > 0 || r->cells > 0) fprintf(f, "%.6g,%.0f,%.6g,", r->t, r->cells, r->size_chi);
        else fputs(",,,", f);
        csv_field(f, r->message);
        fputc('\n', f);
    }
    const int werr = ferror(f) | (fflush(f) != 0) | (fsync(fileno(f)) != 0);
    if (fclose(f) != 0 || werr) {
        COL_FAIL(e, "cannot write %s: %s", tmp, strerror(errno));
        col_out_abort(&o);
        return -1;
    }
    return col_out_commit(&o, e);
}

/* ---------- order and progress ---------- */

static const colony_sweep *order_of;
static int by_work(const void *a, const void *b)
{
    const int i = *(const int *)a, k = *(const int *)b;
    const double wi = order_of->jobs[i].work, wk = order_of->jobs[k].work;
    if (wi != wk) return wi < wk ? 1 : -1;
    return i - k; /* a stable order for equal predictions */
}

void colony_sweep_order(const colony_sweep *sw, int *idx)
{
    for (int j = 0; j < sw->njobs; j++) idx[j] = j;
    order_of = sw;
    qsort(idx, (size_t)sw->njobs, sizeof *idx, by_work);
}

void colony_sweep_progress(const colony_sweep *sw, double elapsed, int jobs_at_once, int final)
{
    int count[5] = {0};
    double done_work = 0, done_wall = 0;
    for (int j = 0; j < sw->njobs; j++) {
        const colony_sweep_job *job = &sw->jobs[j];
        count[job->r.status]++;
        if (job->r.status == COLONY_JOB_DONE && job->r.wall_s > 0) done_work += job->work, done_wall += job->r.wall_s;
    }
    double per_work = 0; /* wall seconds per predicted evaluation: measured on the runs done so far, else predicted */
    if (done_work > 0) per_work = done_wall / done_work;
    else {
        double sum = 0, w = 0;
        for (int j = 0; j < sw->njobs; j++)
            if (sw->jobs[j].predicted_s > 0) sum += sw->jobs[j].predicted_s, w += sw->jobs[j].work;
        if (w > 0) per_work = sum / w;
    }
    /* what is left: the pending and interrupted runs whole, the running ones less the time they have run */
    double left = 0;
    const double now = colony_sweep_now();
    for (int j = 0; j < sw->njobs; j++) {
        const colony_sweep_job *job = &sw->jobs[j];
        const colony_job_status st = job->r.status;
        if (st == COLONY_JOB_PENDING || st == COLONY_JOB_INTERRUPTED) left += job->work * per_work;
        else if (st == COLONY_JOB_RUNNING) left += fmax(job->work * per_work - (now - job->started), 0);
    }
    char eta[64] = "";
    if (!final && per_work > 0 && left > 0)
        snprintf(eta, sizeof eta, ", ETA ~%.0f s", left / (jobs_at_once > 0 ? jobs_at_once : 1));
    else if (!final && count[COLONY_JOB_RUNNING] > 0)
        snprintf(eta, sizeof eta, ", ETA unknown (the runs left are past their predictions)");
    fprintf(stderr, "colony sweep: %.0f s: %d of %d done, %d running, %d failed, %d interrupted, %d pending%s\n", elapsed,
            count[COLONY_JOB_DONE], sw->njobs, count[COLONY_JOB_RUNNING], count[COLONY_JOB_FAILED],
            count[COLONY_JOB_INTERRUPTED], count[COLONY_JOB_PENDING], eta);
    fflush(stderr);
}

/* ---------- the manifest read back ---------- */

/* one CSV record of line into fields (malloc'ed); quotes as written by csv_field */
static int csv_split(const char *line, char ***out, int *n)
{
    int cap = 8, k = 0;
    char **f = malloc((size_t)cap * sizeof *f);
    size_t len = strlen(line);
    char *buf = malloc(len + 1);
    if (!f || !buf) return free(f), free(buf), -1;
    const char *p = line;
    for (;;) {
        size_t b = 0;
        if (*p == '"') {
            for (p++; *p && !(*p == '"' && p[1] != '"'); p++) {
                if (*p == '"') p++;
                buf[b++] = *p;
            }
            if (*p == '"') p++;
        } else {
            while (*p && *p != ',' && *p != '\n' && *p != '\r') buf[b++] = *p++;
        }
        buf[b] = 0;
        if (k == cap) {
            char **g = realloc(f, (size_t)(cap *= 2) * sizeof *f);
            if (!g) break;
            f = g;
        }
        if (!(f[k++] = strdup(buf))) break;
        if (*p != ',') break;
        p++;
    }
    free(buf);
    *out = f, *n = k;
    return 0;
}

int colony_manifest_read(colony_manifest *m, const char *dir, col_err *e)
{
    memset(m, 0, sizeof *m);
    char *path = col_str_cat(dir, "/manifest.csv");
    if (!path) return COL_FAIL(e, "out of memory");
    FILE *f = fopen(path, "r");
    if (!f) {
        COL_FAIL(e, "cannot open %s: %s (is %s a sweep's -o folder?)", path, strerror(errno), dir);
        free(path);
        return -1;
    }
    char *line = NULL;
    size_t cap = 0;
    int lineno = 0, rc = 0;
    while (getline(&line, &cap, f) > 0) {
        lineno++;
        char **fields;
        int n;
        if (csv_split(line, &fields, &n)) {
            rc = COL_FAIL(e, "%s: out of memory", path);
            break;
        }
        if (lineno == 1) {
            m->head = fields, m->ncols = n;
            continue;
        }
        if (n != m->ncols) {
            for (int q = 0; q < n; q++) free(fields[q]);
            free(fields);
            rc = COL_FAIL(e, "%s:%d: %d fields, the header has %d", path, lineno, n, m->ncols);
            break;
        }
        char ***rows = realloc(m->rows, (size_t)(m->nrows + 1) * sizeof *rows);
        if (!rows) {
            rc = COL_FAIL(e, "%s: out of memory", path);
            break;
        }
        m->rows = rows;
        m->rows[m->nrows++] = fields;
    }
    free(line);
    fclose(f);
    if (!rc && lineno == 0) rc = COL_FAIL(e, "%s: empty", path);
    free(path);
    if (rc) colony_manifest_free(m);
    return rc;
}

int colony_manifest_col(const colony_manifest *m, const char *name)
{
    for (int c = 0; c < m->ncols; c++)
        if (!strcmp(m->head[c], name)) return c;
    return -1;
}

void colony_manifest_free(colony_manifest *m)
{
    for (int r = 0; r < m->nrows; r++) {
        for (int c = 0; c < m->ncols; c++) free(m->rows[r][c]);
        free(m->rows[r]);
    }
    for (int c = 0; c < m->ncols; c++) free(m->head[c]);
    free(m->rows), free(m->head);
    memset(m, 0, sizeof *m);
}

void colony_sweep_take_manifest(colony_sweep *sw, const char *dir)
{
    colony_manifest m;
    col_err e = {0};
    if (colony_manifest_read(&m, dir, &e)) return; /* a first sweep has none */
    /* wall[s] and t[t*], or an earlier manifest's wall_s and t */
    const int cw = colony_manifest_col(&m, "wall[s]") >= 0 ? colony_manifest_col(&m, "wall[s]") : colony_manifest_col(&m, "wall_s");
    const int cf = colony_manifest_col(&m, "file");
    const int cs = colony_manifest_col(&m, "status"), cx = colony_manifest_col(&m, "exit"), cm = colony_manifest_col(&m, "message");
    for (int r = 0; cf >= 0 && cw >= 0 && cs >= 0 && cx >= 0 && cm >= 0 && r < m.nrows; r++)
        for (int j = 0; j < sw->njobs; j++) {
            char file[600];
            snprintf(file, sizeof file, "runs/%s.h5", sw->jobs[j].name);
            if (strcmp(file, m.rows[r][cf])) continue;
            colony_job_result *res = &sw->jobs[j].r;
            res->wall_s = atof(m.rows[r][cw]);
            /* a run that failed before it wrote a file (a dt above the stability bound, say) stays failed */
            const int ct = colony_manifest_col(&m, "t[t*]") >= 0 ? colony_manifest_col(&m, "t[t*]") : colony_manifest_col(&m, "t");
            if (res->status == COLONY_JOB_PENDING && !strcmp(m.rows[r][cs], "failed") && ct >= 0 && !m.rows[r][ct][0]) {
                res->status = COLONY_JOB_FAILED, res->exit = atoi(m.rows[r][cx]);
                snprintf(res->message, sizeof res->message, "%s", m.rows[r][cm]);
            }
        }
    colony_manifest_free(&m);
}

void colony_sweep_start(colony_sweep *sw, int j)
{
    colony_job_result *r = &sw->jobs[j].r;
    if (r->status != COLONY_JOB_INTERRUPTED) r->wall_s = 0; /* a new start: an earlier file's time is not its */
    r->status = COLONY_JOB_RUNNING;
    sw->jobs[j].started = colony_sweep_now();
}

void colony_sweep_record(colony_sweep *sw, const colony_job_result *r)
{
    colony_job_result *old = &sw->jobs[r->job].r;
    const double before = old->wall_s; /* the earlier parts of a continued run (0 for a new start) */
    *old = *r;
    old->wall_s = r->wall_s > 0 ? before + r->wall_s : before;
}
