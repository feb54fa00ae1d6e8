/* Scenes (SPEC section 7): INI text parsed with libinih, validated key by key, then the --set overrides,
 * then the checks that involve several keys. Every key is documented in scenes/README.md.
 *
 * libinih (as Debian builds it) does not pass line numbers to the handler, so the file is read into
 * memory and fed to ini_parse_stream() by our own reader, which counts lines; the handler reads that
 * counter. The reader also sees every section header, so unknown or empty sections are caught even though
 * inih only calls the handler for key = value pairs.
 *
 * Errors name where the offending value came from: "FILE:LINE" for a key in the file, "--set S.K=V" for an
 * override, or "FILE" alone for a key that is missing. */
#define _POSIX_C_SOURCE 200809L /* strcasecmp, strdup */

#include "colony_run.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* A scene is a short hand-written file; anything much larger is a mistake (a wrong path). */
#define SCENE_MAX_BYTES (1 << 20)

/* ---------- the keys ---------- */

enum { S_MODEL, S_GEOMETRY, S_MEDIUM, S_INIT, S_RUN, S_OUTPUT, S_COUNT };
static const char *const section_names[S_COUNT] = {"model", "geometry", "medium", "init", "run", "output"};

enum {
    K_THETA1, K_THETA2,
    K_TYPE, K_WIDTH,
    K_BETA, K_THICKNESS, K_RADIUS, K_GAP, K_PACKING, K_FRAC_LARGE,
    K_CELLS,
    K_SEED, K_DT, K_ALLOW_UNSTABLE_DT, K_INTEGRATOR, K_T_END, K_STOP_R_CHI, K_STOP_L_CHI, K_MAX_CELLS,
    K_WALL_TIME,
    K_FRAME_DT, K_SERIES_DT, K_FIELDS, K_PROFILES, K_PROFILE_WIDTH, K_CHECKPOINT_WALL,
    K_COUNT
};

/* Numeric range of a key: lo/hi with open or closed ends; hi = INFINITY for "no upper bound". */
typedef struct {
    double lo, hi;
    int lo_closed, hi_closed;
} range;

static const range R_POS = {0, INFINITY, 0, 0};
static const range R_NONNEG = {0, INFINITY, 1, 0};

static const struct keydef {
    int sec;
    const char *name;
} keys[K_COUNT] = {
    [K_THETA1] = {S_MODEL, "theta1"},
    [K_THETA2] = {S_MODEL, "theta2"},
    [K_TYPE] = {S_GEOMETRY, "type"},
    [K_WIDTH] = {S_GEOMETRY, "width"},
    [K_BETA] = {S_MEDIUM, "beta"},
    [K_THICKNESS] = {S_MEDIUM, "thickness"},
    [K_RADIUS] = {S_MEDIUM, "radius"},
    [K_GAP] = {S_MEDIUM, "gap"},
    [K_PACKING] = {S_MEDIUM, "packing"},
    [K_FRAC_LARGE] = {S_MEDIUM, "frac_large"},
    [K_CELLS] = {S_INIT, "cells"},
    [K_SEED] = {S_RUN, "seed"},
    [K_DT] = {S_RUN, "dt"},
    [K_ALLOW_UNSTABLE_DT] = {S_RUN, "allow_unstable_dt"},
    [K_INTEGRATOR] = {S_RUN, "integrator"},
    [K_T_END] = {S_RUN, "t_end"},
    [K_STOP_R_CHI] = {S_RUN, "stop_R_chi"},
    [K_STOP_L_CHI] = {S_RUN, "stop_L_chi"},
    [K_MAX_CELLS] = {S_RUN, "max_cells"},
    [K_WALL_TIME] = {S_RUN, "wall_time"},
    [K_FRAME_DT] = {S_OUTPUT, "frame_dt"},
    [K_SERIES_DT] = {S_OUTPUT, "series_dt"},
    [K_FIELDS] = {S_OUTPUT, "fields"},
    [K_PROFILES] = {S_OUTPUT, "profiles"},
    [K_PROFILE_WIDTH] = {S_OUTPUT, "profile_width"},
    [K_CHECKPOINT_WALL] = {S_OUTPUT, "checkpoint_wall"},
};

static int find_section(const char *name)
{
    for (int s = 0; s < S_COUNT; s++)
        if (strcmp(section_names[s], name) == 0) return s;
    return -1;
}

static int find_key(int sec, const char *name)
{
    for (int k = 0; k < K_COUNT; k++)
        if (keys[k].sec == sec && strcmp(keys[k].name, name) == 0) return k;
    return -1;
}

/* "theta1, theta2": the keys of a section, for "unknown key" messages. */
static void known_keys(int sec, char *buf, size_t n)
{
    size_t len = 0;
    buf[0] = '\0';
    for (int k = 0; k < K_COUNT; k++) {
        if (keys[k].sec != sec) continue;
        int w = snprintf(buf + len, n - len, "%s%s", len ? ", " : "", keys[k].name);
        if (w < 0 || (size_t)w >= n - len) return;
        len += (size_t)w;
    }
}

static void known_sections(char *buf, size_t n)
{
    size_t len = 0;
    buf[0] = '\0';
    for (int s = 0; s < S_COUNT; s++) {
        int w = snprintf(buf + len, n - len, "%s%s", len ? ", " : "", section_names[s]);
        if (w < 0 || (size_t)w >= n - len) return;
        len += (size_t)w;
    }
}

/* ---------- parsing context (shared by the reader and the handler) ---------- */

typedef struct {
    col_scene *sc;
    const char *text;      /* what the reader feeds to inih */
    size_t len, pos;
    int lineno;            /* line the reader handed out last, i.e. the one inih is processing */

    int err;               /* an error has been recorded in msg; the reader then stops the parse */
    int err_line;          /* line of that error (0: not tied to a line) */
    char msg[sizeof(((col_err *)0)->msg) - 256];

    int key_line[K_COUNT];          /* line where the file gives each key, 0 if it does not */
    const char *key_set[K_COUNT];   /* the --set that last gave the key, NULL if none */
    int sec_line[S_COUNT];          /* first header line of each section, 0 if absent */

    /* locate mode (col_scene_setup): only find where key `want` was given; no validation */
    int locate, want;
    int found_line;
    char found_set[512];
} ctx;

static void ctx_fail(ctx *c, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void ctx_fail(ctx *c, int line, const char *fmt, ...)
{
    if (c->err) return; /* keep the first error: later ones are often consequences */
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->msg, sizeof c->msg, fmt, ap);
    va_end(ap);
    c->err = 1;
    c->err_line = line;
}

/* Where key k's current value came from: "--set S.K=V", "FILE:LINE", or "FILE" when never given. */
static void origin(const ctx *c, int k, char *buf, size_t n)
{
    if (c->key_set[k])
        snprintf(buf, n, "--set %s", c->key_set[k]);
    else if (c->key_line[k])
        snprintf(buf, n, "%s:%d", c->sc->path, c->key_line[k]);
    else
        snprintf(buf, n, "%s", c->sc->path);
}

/* Values are quoted back in messages; a runaway value is cut so the message stays readable. */
static const char *shown(const char *v, char *buf, size_t n)
{
    size_t len = strlen(v);
    if (len < n) return v;
    snprintf(buf, n, "%.*s...", (int)(n - 4), v);
    return buf;
}

/* ---------- value parsers: 0 on success, else -1 with `why` = "expected ..., got '...'" ---------- */

static int parse_number(const char *v, double *out)
{
    if (!*v || isspace((unsigned char)*v)) return -1;
    char *end;
    errno = 0;
    double x = strtod(v, &end);
    /* the whole value must be the number: "1e-3x" or "1e-3 2" are mistakes, not 1e-3 */
    if (end == v || *end != '\0' || !isfinite(x)) return -1;
    *out = x;
    return 0;
}

static void range_text(const range *r, char *buf, size_t n)
{
    if (isinf(r->hi))
        snprintf(buf, n, "a number %s %g", r->lo_closed ? ">=" : ">", r->lo);
    else
        snprintf(buf, n, "a number in %c%g, %g%c", r->lo_closed ? '[' : '(', r->lo, r->hi,
                 r->hi_closed ? ']' : ')');
}

static int in_range(double x, const range *r)
{
    if (r->lo_closed ? !(x >= r->lo) : !(x > r->lo)) return 0;
    if (!isinf(r->hi) && (r->hi_closed ? !(x <= r->hi) : !(x < r->hi))) return 0;
    return 1;
}

static int num_value(const char *v, const range *r, double *out, char *why, size_t n)
{
    double x;
    char rt[96], vb[128];
    if (parse_number(v, &x) != 0 || !in_range(x, r)) {
        range_text(r, rt, sizeof rt);
        snprintf(why, n, "expected %s, got '%s'", rt, shown(v, vb, sizeof vb));
        return -1;
    }
    *out = x;
    return 0;
}

static int bool_value(const char *v, int *out, char *why, size_t n)
{
    static const char *const yes[] = {"true", "yes", "1", "on"}, *const no[] = {"false", "no", "0", "off"};
    for (size_t i = 0; i < sizeof yes / sizeof *yes; i++) {
        if (strcasecmp(v, yes[i]) == 0) return *out = 1, 0;
        if (strcasecmp(v, no[i]) == 0) return *out = 0, 0;
    }
    char vb[128];
    snprintf(why, n, "expected true or false (or yes/no, 1/0), got '%s'", shown(v, vb, sizeof vb));
    return -1;
}

/* Look a word up in a NULL-terminated list (case-insensitive); index or -1. */
static int word_index(const char *v, const char *const *words)
{
    for (int i = 0; words[i]; i++)
        if (strcasecmp(v, words[i]) == 0) return i;
    return -1;
}

/* A comma and/or blank separated list of words from `words` (bit i for words[i]); "none" alone gives 0
 * and, when all_ok, "all" alone gives every bit. */
static int list_value(const char *v, const char *const *words, const unsigned *bits, int all_ok,
                      unsigned *out, char *why, size_t n)
{
    char allowed[256] = "", vb[128];
    size_t len = 0;
    for (int i = 0; words[i]; i++) {
        int w = snprintf(allowed + len, sizeof allowed - len, "%s%s", i ? ", " : "", words[i]);
        if (w > 0 && (size_t)w < sizeof allowed - len) len += (size_t)w;
    }
    char *copy = strdup(v);
    if (!copy) {
        snprintf(why, n, "out of memory");
        return -1;
    }
    unsigned acc = 0, all = 0;
    int count = 0, special = 0, saw_all = 0, bad = 0;
    char badword[96] = "";
    char *save = NULL;
    for (char *tok = strtok_r(copy, ", \t", &save); tok; tok = strtok_r(NULL, ", \t", &save)) {
        count++;
        if (strcasecmp(tok, "none") == 0 || (all_ok && strcasecmp(tok, "all") == 0)) {
            special++;
            saw_all = saw_all || strcasecmp(tok, "all") == 0;
            continue;
        }
        int i = word_index(tok, words);
        if (i < 0) {
            if (!bad) snprintf(badword, sizeof badword, "%s", tok);
            bad = 1;
            continue;
        }
        acc |= bits[i];
    }
    for (int i = 0; words[i]; i++) all |= bits[i];
    free(copy);
    if (bad || count == 0 || (special && count > 1)) {
        const char *what = bad ? "unknown word" : count == 0 ? "empty list" : "'none'/'all' must stand alone";
        snprintf(why, n, "expected a comma/space separated list of %s, or 'none'%s, got '%s' (%s%s%s%s)",
                 allowed, all_ok ? " or 'all'" : "", shown(v, vb, sizeof vb), what, bad ? " '" : "",
                 bad ? badword : "", bad ? "'" : "");
        return -1;
    }
    *out = saw_all ? all : acc;
    return 0;
}

static const char *const field_words[] = {"velocity", "overlap", "generation", "growth", NULL};
static const unsigned field_bits[] = {COL_FIELD_VELOCITY, COL_FIELD_OVERLAP, COL_FIELD_GENERATION,
                                      COL_FIELD_GROWTH};
static const char *const profile_words[] = {"overlap", "velocity", "stress", "radius", NULL};
static const unsigned profile_bits[] = {COL_PROF_OVERLAP, COL_PROF_VELOCITY, COL_PROF_STRESS, COL_PROF_RADIUS};

/* Parse value v of key k into the scene. */
static int set_value(col_scene *sc, int k, const char *v, char *why, size_t n)
{
    char vb[128];
    double x;
    switch (k) {
    case K_THETA1: return num_value(v, &R_POS, &sc->theta1, why, n);
    case K_THETA2: return num_value(v, &R_POS, &sc->theta2, why, n);
    case K_TYPE: {
        static const char *const w[] = {"free", "channel", NULL};
        int i = word_index(v, w);
        if (i < 0) {
            snprintf(why, n, "expected free or channel, got '%s'", shown(v, vb, sizeof vb));
            return -1;
        }
        sc->geometry = i == 0 ? COL_GEOM_FREE : COL_GEOM_CHANNEL;
        return 0;
    }
    case K_WIDTH: {
        /* below ~5 a the row has a handful of cells and the periodic images interact across the width */
        static const range r = {5, INFINITY, 1, 0};
        return num_value(v, &r, &sc->width, why, n);
    }
    case K_BETA: return num_value(v, &R_POS, &sc->beta, why, n);
    case K_THICKNESS: return num_value(v, &R_POS, &sc->medium_thickness, why, n);
    case K_RADIUS: return num_value(v, &R_POS, &sc->medium_radius, why, n);
    case K_GAP: return num_value(v, &R_NONNEG, &sc->medium_gap, why, n);
    case K_PACKING: {
        /* below 0.3 the "relaxed" medium is a dilute gas with no contacts; above 0.95 random placement
         * of bidisperse discs cannot relax to small overlaps */
        static const range r = {0.3, 0.95, 0, 1};
        return num_value(v, &r, &sc->medium_packing, why, n);
    }
    case K_FRAC_LARGE: {
        static const range r = {0, 1, 1, 1};
        return num_value(v, &r, &sc->medium_frac_large, why, n);
    }
    case K_CELLS: {
        static const char *const w[] = {"single", "row", NULL};
        int i = word_index(v, w);
        if (i < 0) {
            snprintf(why, n, "expected single or row, got '%s'", shown(v, vb, sizeof vb));
            return -1;
        }
        sc->init_cells = i == 0 ? COL_INIT_SINGLE : COL_INIT_ROW;
        return 0;
    }
    case K_SEED: {
        /* digits only: strtoull would silently wrap "-1" to 2^64-1 */
        int ok = *v != '\0';
        for (const char *p = v; *p; p++) ok = ok && isdigit((unsigned char)*p);
        unsigned long long u = 0;
        if (ok) {
            errno = 0;
            u = strtoull(v, NULL, 10);
            ok = errno != ERANGE;
        }
        if (!ok) {
            snprintf(why, n, "expected a non-negative integer below 2^64, got '%s'", shown(v, vb, sizeof vb));
            return -1;
        }
        sc->seed = (uint64_t)u;
        return 0;
    }
    case K_DT:
        if (strcasecmp(v, "auto") == 0) {
            sc->dt_auto = 1;
            sc->dt = 0;
            return 0;
        }
        if (parse_number(v, &x) != 0 || !(x > 0)) {
            snprintf(why, n, "expected a number > 0 or 'auto', got '%s'", shown(v, vb, sizeof vb));
            return -1;
        }
        sc->dt_auto = 0;
        sc->dt = x;
        return 0;
    case K_ALLOW_UNSTABLE_DT: return bool_value(v, &sc->allow_unstable_dt, why, n);
    case K_INTEGRATOR:
        if (strlen(v) >= sizeof sc->integrator || !col_integrator_find(v)) {
            snprintf(why, n, "expected the name of an integrator (e.g. euler), got '%s'", shown(v, vb, sizeof vb));
            return -1;
        }
        snprintf(sc->integrator, sizeof sc->integrator, "%s", v);
        return 0;
    case K_T_END: return num_value(v, &R_POS, &sc->t_end, why, n);
    case K_STOP_R_CHI: return num_value(v, &R_POS, &sc->stop_R_chi, why, n);
    case K_STOP_L_CHI: return num_value(v, &R_POS, &sc->stop_L_chi, why, n);
    case K_MAX_CELLS:
        /* integral values written as 1e6 are accepted; 1e15 keeps the conversion to long exact */
        if (parse_number(v, &x) != 0 || !(x >= 1) || x != floor(x) || x > 1e15) {
            snprintf(why, n, "expected a positive integer, got '%s'", shown(v, vb, sizeof vb));
            return -1;
        }
        sc->max_cells = (long)x;
        return 0;
    case K_WALL_TIME: return num_value(v, &R_POS, &sc->wall_time, why, n);
    case K_FRAME_DT: return num_value(v, &R_NONNEG, &sc->frame_dt, why, n);
    case K_SERIES_DT: return num_value(v, &R_NONNEG, &sc->series_dt, why, n);
    case K_FIELDS: return list_value(v, field_words, field_bits, 0, &sc->fields, why, n);
    case K_PROFILES: return list_value(v, profile_words, profile_bits, 1, &sc->profiles, why, n);
    case K_PROFILE_WIDTH: return num_value(v, &R_POS, &sc->profile_width, why, n);
    case K_CHECKPOINT_WALL: return num_value(v, &R_NONNEG, &sc->checkpoint_wall, why, n);
    default: snprintf(why, n, "internal error: no parser for key %d", k); return -1;
    }
}

/* ---------- the reader and the handler ---------- */

/* fgets() over the in-memory text, one line per call, counting lines. Leading blanks are dropped so that
 * an indented line is an ordinary line (inih would otherwise take it as a multi-line continuation of the
 * previous value, and report it as a confusing duplicate key). Section headers are checked here. */
static char *reader(char *str, int num, void *stream)
{
    ctx *c = stream;
    if (c->err || c->pos >= c->len || num < 4) return NULL;
    const char *p = c->text + c->pos;
    const char *nl = memchr(p, '\n', c->len - c->pos);
    size_t n = nl ? (size_t)(nl - p) : c->len - c->pos;
    c->pos += n + (nl ? 1 : 0);
    c->lineno++;
    if (c->lineno == 1 && n >= 3 && memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3, n -= 3; /* UTF-8 BOM */
    while (n && isspace((unsigned char)*p)) p++, n--;
    while (n && isspace((unsigned char)p[n - 1])) n--; /* also drops the '\r' of CRLF files */

    if (c->locate) {
        /* the overrides are kept at the end of the text as "; --set S.K=V" comments */
        static const char tag[] = "; --set ";
        const size_t tl = sizeof tag - 1;
        if (n > tl && memcmp(p, tag, tl) == 0) {
            const struct keydef *kd = &keys[c->want];
            char want[128];
            int w = snprintf(want, sizeof want, "%s.%s", section_names[kd->sec], kd->name);
            const char *q = p + tl, *eq = memchr(q, '=', n - tl);
            if (eq && w > 0) {
                const char *a = q, *b = eq;
                while (a < b && isspace((unsigned char)*a)) a++;
                while (b > a && isspace((unsigned char)b[-1])) b--;
                if ((size_t)(b - a) == (size_t)w && memcmp(a, want, (size_t)w) == 0)
                    snprintf(c->found_set, sizeof c->found_set, "%.*s", (int)(n - tl), q);
            }
        }
    }

    if (n && *p == '[') {
        const char *close = memchr(p, ']', n);
        if (close) {
            const char *a = p + 1, *b = close;
            while (a < b && isspace((unsigned char)*a)) a++;
            while (b > a && isspace((unsigned char)b[-1])) b--;
            char name[64];
            snprintf(name, sizeof name, "%.*s", (int)(b - a), a);
            /* after the header only a comment may follow; inih would silently ignore anything else */
            const char *rest = close + 1, *end = p + n;
            while (rest < end && isspace((unsigned char)*rest)) rest++;
            if (!c->locate && rest < end && *rest != ';' && *rest != '#') {
                ctx_fail(c, c->lineno, "%s:%d: syntax error: unexpected text '%.*s' after [%s]", c->sc->path,
                         c->lineno, (int)(end - rest), rest, name);
                return NULL;
            }
            int s = find_section(name);
            if (s < 0 && !c->locate) {
                char known[128];
                known_sections(known, sizeof known);
                ctx_fail(c, c->lineno, "%s:%d: unknown section [%.*s] (known: %s)", c->sc->path, c->lineno,
                         (int)(b - a), a, known);
                return NULL;
            }
            if (s >= 0 && !c->sec_line[s]) c->sec_line[s] = c->lineno;
            /* hand inih the normalised header ("[ model ]" -> "[model]") so its section names are ours */
            snprintf(str, (size_t)num, "[%s]\n", s >= 0 ? section_names[s] : "");
            return str;
        }
        /* no ']': passed on unchanged, inih reports it as a syntax error */
    }
    if (n + 2 > (size_t)num) {
        if (n && (*p == ';' || *p == '#')) { /* a long comment is harmless: its text is never used */
            snprintf(str, (size_t)num, ";\n");
            return str;
        }
        if (!c->locate) {
            ctx_fail(c, c->lineno, "%s:%d: line too long (%zu characters; at most %d)", c->sc->path, c->lineno,
                     n, num - 2);
            return NULL;
        }
        n = (size_t)num - 2;
    }
    memcpy(str, p, n);
    str[n] = '\n';
    str[n + 1] = '\0';
    return str;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    ctx *c = user;
    if (c->err) return 0;
    const int s = find_section(section);
    const int k = s >= 0 ? find_key(s, name) : -1;
    if (c->locate) {
        if (k == c->want && !c->found_line) c->found_line = c->lineno;
        return 1;
    }
    const char *path = c->sc->path;
    if (s < 0) { /* the reader rejects unknown headers, so this is a key before the first header */
        char known[128];
        known_sections(known, sizeof known);
        ctx_fail(c, c->lineno, "%s:%d: key '%s' is outside any section (put it under a header; sections: %s)",
                 path, c->lineno, name, known);
        return 0;
    }
    if (k < 0) {
        char known[256];
        known_keys(s, known, sizeof known);
        ctx_fail(c, c->lineno, "%s:%d: unknown key '%s' in [%s] (known: %s)", path, c->lineno, name,
                 section_names[s], known);
        return 0;
    }
    if (c->key_line[k]) {
        ctx_fail(c, c->lineno, "%s:%d: [%s] %s: duplicate key (first given at line %d)", path, c->lineno,
                 section_names[s], name, c->key_line[k]);
        return 0;
    }
    c->key_line[k] = c->lineno;
    char why[512];
    if (set_value(c->sc, k, value, why, sizeof why) != 0) {
        ctx_fail(c, c->lineno, "%s:%d: [%s] %s: %s", path, c->lineno, section_names[s], name, why);
        return 0;
    }
    return 1;
}

/* Text of line `line` of t (for syntax error messages). */
static void line_text(const char *t, int line, char *buf, size_t n)
{
    for (int l = 1; l < line && *t; l++) {
        const char *nl = strchr(t, '\n');
        if (!nl) {
            t += strlen(t);
            break;
        }
        t = nl + 1;
    }
    while (*t == ' ' || *t == '\t') t++;
    size_t len = strcspn(t, "\r\n");
    if (len > n - 4) {
        snprintf(buf, n, "%.*s...", (int)(n - 4), t);
        return;
    }
    snprintf(buf, n, "%.*s", (int)len, t);
}

/* Run inih over c->text. 0 on success; otherwise c->msg holds the first error in file order. */
static int parse_text(ctx *c)
{
    int rc = ini_parse_stream(reader, c, handler, c);
    if (c->locate) return 0;
    if (rc == -2) {
        c->err = 0;
        ctx_fail(c, 0, "%s: out of memory while parsing", c->sc->path);
        return -1;
    }
    /* inih keeps going after a syntax error and returns the first failing line; our own errors stop the
     * reader at once, so a syntax error reported on an earlier line is the first problem of the file */
    if (rc > 0 && (!c->err || rc < c->err_line)) {
        char lt[160];
        line_text(c->text, rc, lt, sizeof lt);
        c->err = 0;
        ctx_fail(c, rc, "%s:%d: syntax error: expected '[section]', 'key = value' or a comment, got '%s'",
                 c->sc->path, rc, lt);
        return -1;
    }
    return c->err ? -1 : 0;
}

/* ---------- loading ---------- */

static int read_file(const char *path, char **out, size_t *len, char *why, size_t n)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(why, n, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    size_t cap = 4096, used = 0;
    char *buf = malloc(cap);
    if (!buf) {
        fclose(f);
        snprintf(why, n, "%s: out of memory", path);
        return -1;
    }
    for (;;) {
        if (used + 1 >= cap) {
            if (cap >= SCENE_MAX_BYTES) {
                snprintf(why, n, "%s: cannot open: larger than %d bytes, not a scene file", path, SCENE_MAX_BYTES);
                goto fail;
            }
            char *nb = realloc(buf, cap * 2);
            if (!nb) {
                snprintf(why, n, "%s: out of memory", path);
                goto fail;
            }
            buf = nb, cap *= 2;
        }
        size_t got = fread(buf + used, 1, cap - 1 - used, f);
        used += got;
        if (got == 0) {
            if (ferror(f)) {
                snprintf(why, n, "%s: cannot open: %s", path, strerror(errno));
                goto fail;
            }
            break;
        }
    }
    fclose(f);
    buf[used] = '\0';
    if (memchr(buf, '\0', used)) {
        snprintf(why, n, "%s: cannot open: contains a NUL byte, not a text file", path);
        free(buf);
        return -1;
    }
    *out = buf;
    *len = used;
    return 0;
fail:
    fclose(f);
    free(buf);
    return -1;
}

/* Append s to the growing text. */
static int text_append(char **t, size_t *len, const char *s)
{
    size_t sl = strlen(s);
    char *nt = realloc(*t, *len + sl + 1);
    if (!nt) return -1;
    memcpy(nt + *len, s, sl + 1);
    *t = nt;
    *len += sl;
    return 0;
}

/* Split "section.key=value" (blanks around each part ignored). */
static int split_override(const char *o, char *sec, size_t ns, char *key, size_t nk, const char **value)
{
    const char *eq = strchr(o, '=');
    if (!eq || strchr(o, '\n')) return -1;
    const char *a = o, *b = eq;
    while (a < b && isspace((unsigned char)*a)) a++;
    while (b > a && isspace((unsigned char)b[-1])) b--;
    const char *dot = memchr(a, '.', (size_t)(b - a));
    if (!dot || dot == a || dot + 1 == b) return -1;
    const char *se = dot, *ks = dot + 1;
    while (se > a && isspace((unsigned char)se[-1])) se--;
    while (ks < b && isspace((unsigned char)*ks)) ks++;
    if (se == a || ks == b || (size_t)(se - a) >= ns || (size_t)(b - ks) >= nk) return -1;
    snprintf(sec, ns, "%.*s", (int)(se - a), a);
    snprintf(key, nk, "%.*s", (int)(b - ks), ks);
    *value = eq + 1;
    return 0;
}

static int apply_override(ctx *c, const char *o)
{
    char sec[64], key[64], val[1024];
    const char *v;
    if (split_override(o, sec, sizeof sec, key, sizeof key, &v) != 0) {
        ctx_fail(c, 0, "--set %s: malformed override, expected section.key=value (e.g. --set run.seed=7)", o);
        return -1;
    }
    while (isspace((unsigned char)*v)) v++;
    snprintf(val, sizeof val, "%s", v);
    for (size_t n = strlen(val); n && isspace((unsigned char)val[n - 1]);) val[--n] = '\0';
    const int s = find_section(sec);
    if (s < 0) {
        char known[128];
        known_sections(known, sizeof known);
        ctx_fail(c, 0, "--set %s: unknown section [%s] (known: %s)", o, sec, known);
        return -1;
    }
    const int k = find_key(s, key);
    if (k < 0) {
        char known[256];
        known_keys(s, known, sizeof known);
        ctx_fail(c, 0, "--set %s: unknown key '%s' in [%s] (known: %s)", o, key, sec, known);
        return -1;
    }
    char why[512];
    if (set_value(c->sc, k, val, why, sizeof why) != 0) {
        ctx_fail(c, 0, "--set %s: [%s] %s: %s", o, sec, key, why);
        return -1;
    }
    c->key_set[k] = o; /* a later --set of the same key wins, like a later option on a command line */
    return 0;
}

static int given(const ctx *c, int k) { return c->key_line[k] || c->key_set[k]; }

/* "where: [sec] key: what" for key k. */
static void key_fail(ctx *c, int k, const char *what)
{
    char where[1100];
    origin(c, k, where, sizeof where);
    ctx_fail(c, c->key_line[k], "%s: [%s] %s: %s", where, section_names[keys[k].sec], keys[k].name, what);
}

/* The checks that involve several keys, once the file and every override are in. */
static int cross_check(ctx *c)
{
    col_scene *sc = c->sc;
    const int channel = sc->geometry == COL_GEOM_CHANNEL;
    char why[512];

    static const int required[] = {K_THETA1, K_THETA2, K_TYPE};
    for (size_t i = 0; i < sizeof required / sizeof *required; i++)
        if (!given(c, required[i])) return key_fail(c, required[i], "required key missing"), -1;

    if (channel && !given(c, K_WIDTH))
        return key_fail(c, K_WIDTH, "required key missing (required for geometry type = channel)"), -1;
    if (!channel && given(c, K_WIDTH))
        return key_fail(c, K_WIDTH, "only valid for geometry type = channel (a free colony has no width)"), -1;

    /* the medium exists if its section appears in the file or any of its keys is set */
    sc->has_medium = c->sec_line[S_MEDIUM] != 0;
    for (int k = 0; k < K_COUNT; k++)
        if (keys[k].sec == S_MEDIUM && given(c, k)) sc->has_medium = 1;
    if (sc->has_medium) {
        char because[128];
        if (c->sec_line[S_MEDIUM])
            snprintf(because, sizeof because, "the [medium] section at line %d enables the medium",
                     c->sec_line[S_MEDIUM]);
        else
            snprintf(because, sizeof because, "a --set medium.* override enables the medium");
        if (!given(c, K_BETA)) {
            snprintf(why, sizeof why, "required key missing (%s)", because);
            return key_fail(c, K_BETA, why), -1;
        }
        if (channel && !given(c, K_THICKNESS)) {
            snprintf(why, sizeof why, "required key missing (channel geometry: slab thickness in chi; %s)", because);
            return key_fail(c, K_THICKNESS, why), -1;
        }
        if (!channel && !given(c, K_RADIUS)) {
            snprintf(why, sizeof why, "required key missing (free geometry: outer radius in chi; %s)", because);
            return key_fail(c, K_RADIUS, why), -1;
        }
        if (channel && given(c, K_RADIUS))
            return key_fail(c, K_RADIUS, "only valid for geometry type = free (a channel uses thickness)"), -1;
        if (!channel && given(c, K_THICKNESS))
            return key_fail(c, K_THICKNESS, "only valid for geometry type = channel (a free colony uses radius)"), -1;
    }

    if (sc->init_cells == COL_INIT_ROW && !channel)
        return key_fail(c, K_CELLS, "row is only valid for geometry type = channel (it spans the width)"), -1;
    if (sc->init_cells == COL_INIT_DEFAULT) sc->init_cells = channel ? COL_INIT_ROW : COL_INIT_SINGLE;

    if (channel && given(c, K_STOP_R_CHI))
        return key_fail(c, K_STOP_R_CHI, "only valid for geometry type = free (use stop_L_chi in a channel)"), -1;
    if (!channel && given(c, K_STOP_L_CHI))
        return key_fail(c, K_STOP_L_CHI, "only valid for geometry type = channel (use stop_R_chi for a free colony)"), -1;
    if (!(sc->t_end > 0 || sc->stop_R_chi > 0 || sc->stop_L_chi > 0 || sc->max_cells > 0 || sc->wall_time > 0)) {
        if (c->sec_line[S_RUN])
            ctx_fail(c, c->sec_line[S_RUN], "%s:%d: [run]: no stop condition (give at least one of t_end, %s, max_cells, wall_time)",
                     sc->path, c->sec_line[S_RUN], channel ? "stop_L_chi" : "stop_R_chi");
        else
            ctx_fail(c, 0, "%s: [run]: no stop condition (give at least one of t_end, %s, max_cells, wall_time)",
                     sc->path, channel ? "stop_L_chi" : "stop_R_chi");
        return -1;
    }
    return 0;
}

static void scene_defaults(col_scene *sc)
{
    sc->medium_gap = 0.5;
    sc->medium_packing = 0.85;
    sc->medium_frac_large = 0.5;
    sc->init_cells = COL_INIT_DEFAULT;
    sc->seed = 1;
    sc->dt_auto = 1;
    snprintf(sc->integrator, sizeof sc->integrator, "euler");
    sc->series_dt = 0.1;
    sc->checkpoint_wall = 600;
}

static int load_text(col_scene *sc, const char *path, char *text, size_t len, char *const *sets, int nsets, col_err *e)
{
    ctx *c = calloc(1, sizeof *c); /* a few kB: kept off the stack */
    if (!c) {
        free(text);
        return COL_FAIL(e, "out of memory");
    }
    c->sc = sc;
    c->text = text;
    c->len = len;
    int rc = parse_text(c);
    for (int i = 0; rc == 0 && i < nsets; i++) rc = apply_override(c, sets[i]);
    if (rc == 0) rc = cross_check(c);

    sc->source = rc == 0 ? strdup(text) : NULL;
    if (rc == 0 && !sc->source) rc = -2;
    size_t olen = 0;
    for (int i = 0; rc == 0 && i < nsets; i++) olen += strlen(sets[i]) + 1;
    sc->overrides = rc == 0 ? calloc(olen + 1, 1) : NULL;
    if (rc == 0 && !sc->overrides) rc = -2;
    for (int i = 0; rc == 0 && i < nsets; i++) strcat(strcat(sc->overrides, sets[i]), "\n");
    /* the scene's text for the output file: the file as read, then the overrides as comments */
    if (rc == 0 && len && text[len - 1] != '\n' && text_append(&text, &len, "\n")) rc = -2;
    for (int i = 0; rc == 0 && i < nsets; i++)
        if (text_append(&text, &len, "; --set ") || text_append(&text, &len, sets[i]) ||
            text_append(&text, &len, "\n"))
            rc = -2;

    if (rc != 0) {
        if (rc == -2) ctx_fail(c, 0, "%s: out of memory", path);
        COL_FAIL(e, "%s", c->msg);
        free(c);
        free(text);
        free(sc->source);
        free(sc->overrides);
        memset(sc, 0, sizeof *sc); /* nothing left to free; col_scene_free() stays safe */
        return -1;
    }
    free(c);
    sc->text = text;
    return 0;
}

int col_scene_load(col_scene *sc, const char *path, char *const *sets, int nsets, col_err *e)
{
    memset(sc, 0, sizeof *sc);
    if (strlen(path) >= sizeof sc->path) return COL_FAIL(e, "%.200s...: cannot open: path too long", path);
    snprintf(sc->path, sizeof sc->path, "%s", path);
    scene_defaults(sc);
    char why[1400];
    char *text = NULL;
    size_t len = 0;
    if (read_file(path, &text, &len, why, sizeof why) != 0) return COL_FAIL(e, "%s", why);
    return load_text(sc, path, text, len, sets, nsets, e);
}

int col_scene_load_text(col_scene *sc, const char *name, const char *text_in, const char *overrides, char *const *sets,
                        int nsets, col_err *e)
{
    memset(sc, 0, sizeof *sc);
    snprintf(sc->path, sizeof sc->path, "%s", name);
    scene_defaults(sc);
    int nold = 0;
    for (const char *p = overrides; p && *p; p++) nold += *p == '\n' || p[1] == 0;
    char **all = calloc((size_t)(nold + nsets) + 1, sizeof *all);
    char *text = strdup(text_in), *ov = overrides ? strdup(overrides) : NULL;
    if (!all || !text || (overrides && !ov)) {
        free(all), free(text), free(ov);
        return COL_FAIL(e, "out of memory");
    }
    int k = 0;
    char *save = NULL;
    for (char *tok = ov ? strtok_r(ov, "\n", &save) : NULL; tok; tok = strtok_r(NULL, "\n", &save))
        if (*tok) all[k++] = tok; /* every stored override, not only the first */
    for (int i = 0; i < nsets; i++) all[k + i] = sets[i];
    const int rc = load_text(sc, name, text, strlen(text), all, k + nsets, e); /* takes text */
    free(all);
    free(ov);
    return rc;
}

void col_scene_free(col_scene *sc)
{
    if (!sc) return;
    free(sc->text);
    free(sc->source);
    free(sc->overrides);
    sc->text = sc->source = sc->overrides = NULL;
}

/* Where key k of a loaded scene was given ("--set ...", "FILE:LINE" or "FILE"), found by parsing the
 * stored text again: the scene struct keeps values, not their lines. */
static void locate_key(const col_scene *sc, int k, char *buf, size_t n)
{
    ctx *c = calloc(1, sizeof *c);
    if (!c || !sc->text) {
        free(c);
        snprintf(buf, n, "%s", sc->path);
        return;
    }
    c->sc = (col_scene *)sc; /* locate mode never writes to the scene */
    c->text = sc->text;
    c->len = strlen(sc->text);
    c->locate = 1;
    c->want = k;
    (void)parse_text(c);
    if (c->found_set[0])
        snprintf(buf, n, "--set %s", c->found_set);
    else if (c->found_line)
        snprintf(buf, n, "%s:%d", sc->path, c->found_line);
    else
        snprintf(buf, n, "%s", sc->path);
    free(c);
}

int col_scene_setup(const col_scene *sc, col_sim *s, const col_reporter *report, const volatile int *interrupt,
                    col_err *e)
{
    const double beta = sc->has_medium ? sc->beta : 1.0;
    if (col_sim_init(s, sc->theta1, sc->theta2, beta, sc->geometry, sc->width, sc->seed, e) != 0) {
        col_sim_free(s);
        return col_err_push(e, __func__, __LINE__);
    }
    int init = sc->init_cells;
    if (init == COL_INIT_DEFAULT) init = sc->geometry == COL_GEOM_CHANNEL ? COL_INIT_ROW : COL_INIT_SINGLE;
    if ((init == COL_INIT_ROW ? col_init_row(s, e) : col_init_single(s, e)) != 0) {
        col_sim_free(s);
        return col_err_push(e, __func__, __LINE__);
    }
    if (!sc->has_medium) return 0;

    /* The medium starts `gap` beyond the outermost point of the initial colony. */
    const double chi = col_chi(sc->theta1);
    const int channel = sc->geometry == COL_GEOM_CHANNEL;
    double extent = 0;
    for (size_t i = 0; i < s->n; i++) {
        const double r = channel ? s->y[i] + s->a[i] : hypot(s->x[i], s->y[i]) + s->a[i];
        if (r > extent) extent = r;
    }
    col_medium_spec m = {
        .inner = extent + sc->medium_gap,
        .packing = sc->medium_packing,
        .frac_large = sc->medium_frac_large,
        .relax_tol = 0.02,
        .relax_force = 1e-4,
        .relax_max_steps = 20000,
    };
    m.outer = channel ? m.inner + sc->medium_thickness * chi : sc->medium_radius * chi;
    /* the largest particles have diameter 2: a thinner region cannot hold a single one */
    if (!(m.outer > m.inner + 2)) {
        const int k = channel ? K_THICKNESS : K_RADIUS;
        char where[1100];
        locate_key(sc, k, where, sizeof where);
        col_sim_free(s);
        if (channel)
            return COL_FAIL(e,
                            "%s: [medium] thickness: the slab would be thinner than one particle: %g chi = %g a "
                            "(chi = %g a) must exceed 2 a",
                            where, sc->medium_thickness, sc->medium_thickness * chi, chi);
        return COL_FAIL(e,
                        "%s: [medium] radius: the annulus would be thinner than one particle: outer radius "
                        "%g chi = %g a (chi = %g a) must exceed inner radius %g a (colony %g a + gap %g a) + 2 a",
                        where, sc->medium_radius, m.outer, chi, m.inner, extent, sc->medium_gap);
    }
    int steps = 0;
    double maxov = 0;
    const size_t n_active = s->n;
    m.report = report;
    m.interrupt = interrupt;
    if (col_medium_build(s, &m, &steps, &maxov, e) != 0) {
        col_sim_free(s);
        return col_err_push(e, __func__, __LINE__);
    }
    col_report(report, COL_LOG_INFO, "medium: %zu passive particles in %s %.4g..%.4g a, relaxed in %d steps, largest overlap %.3g a",
            s->n - n_active, channel ? "y =" : "r =", m.inner, m.outer, steps, maxov);
    return 0;
}
