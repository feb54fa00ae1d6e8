/* Reading scenes (SPEC section 7): INI text parsed with libinih, validated key by key, then the --set overrides,
 * then the checks that involve several keys.
 *

 * One table, col_sk_keys (scene/keys.c), describes every key once: its section, name, type, where its value goes in
 * col_scene, its range or words, its default, when it is required, which geometry it belongs to and its
 * documentation. Parsing, validation, defaults, the "known:" lists of messages and the key section of
 * scenes/README.md (col_scene_doc(), `colony help scene`; tests/test_scene_doc.sh checks they agree) all
 * come from it.
 *
 * libinih (as Debian builds it) does not pass line numbers to the handler, so the file is read into
 * memory and fed to ini_parse_stream() by our own reader, which counts lines; the handler reads that
 * counter. The reader also sees every section header, so unknown or empty sections are caught even though
 * inih only calls the handler for key = value pairs.
 *
 * Errors name where the offending value came from: "FILE:LINE" for a key in the file, "--set S.K=V" for an
 * override, or "FILE" alone for a key that is missing. */
#define _POSIX_C_SOURCE 200809L /* strcasecmp, strdup, open_memstream */

#include "keys.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

/* A scene is a short hand-written file; anything much larger is a mistake (a wrong path). */
#define SCENE_MAX_BYTES (1 << 20)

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

/* ---------- value parsers ---------- */

static int in_range(double x, const col_range *r)
{
    if (!isinf(r->lo) && (r->lo_closed ? !(x >= r->lo) : !(x > r->lo))) return 0;
    if (!isinf(r->hi) && (r->hi_closed ? !(x <= r->hi) : !(x < r->hi))) return 0;
    return 1;
}

int col_parse_number(const char *v, const col_range *r, double *out, char *why, size_t n)
{
    double x;
    if (col_sk_parse_number(v, &x) == 0 && in_range(x, r)) {
        *out = x;
        return 0;
    }
    char rt[96], vb[128];
    col_sk_range_text(r, rt, sizeof rt);
    snprintf(why, n, "expected %s, got '%s'", rt, shown(v, vb, sizeof vb));
    return -1;
}

/* Look a word up in a NULL-terminated list (case-insensitive); index or -1. */
static int word_index(const char *v, const char *const *words)
{
    for (int i = 0; words[i]; i++)
        if (strcasecmp(v, words[i]) == 0) return i;
    return -1;
}

/* A comma and/or blank separated list of the words of kd; "none" alone gives 0 and, when kd->all, "all" alone
 * gives every bit. 0, -1 with the reason in detail, or -2 when out of memory. */
static int list_value(const char *v, const struct keydef *kd, unsigned *out, char *detail, size_t n)
{
    char *copy = strdup(v);
    if (!copy) return -2;
    unsigned acc = 0, all = 0;
    int count = 0, special = 0, saw_all = 0, bad = 0;
    char badword[96] = "";
    char *save = NULL;
    for (char *tok = strtok_r(copy, ", \t", &save); tok; tok = strtok_r(NULL, ", \t", &save)) {
        count++;
        if (strcasecmp(tok, "none") == 0 || (kd->all && strcasecmp(tok, "all") == 0)) {
            special++;
            saw_all = saw_all || strcasecmp(tok, "all") == 0;
            continue;
        }
        int i = word_index(tok, kd->words);
        if (i < 0) {
            if (!bad) snprintf(badword, sizeof badword, "%s", tok);
            bad = 1;
            continue;
        }
        acc |= kd->values[i];
    }
    for (int i = 0; kd->words[i]; i++) all |= kd->values[i];
    free(copy);
    if (bad || count == 0 || (special && count > 1)) {
        const char *what = bad ? "unknown word" : count == 0 ? "empty list" : "'none'/'all' must stand alone";
        snprintf(detail, n, " (%s%s%s%s)", what, bad ? " '" : "", bad ? badword : "", bad ? "'" : "");
        return -1;
    }
    *out = saw_all ? all : acc;
    return 0;
}

/* Parse value v of key k into the scene: 0, or -1 with why = "expected ..., got '...'". */
static int set_value(col_scene *sc, int k, const char *v, char *why, size_t n)
{
    const struct keydef *kd = &col_sk_keys[k];
    char *at = (char *)sc + kd->off;
    char detail[160] = "";
    double x;
    switch (kd->type) {
    case T_NUMBER:
        if (col_parse_number(v, &kd->r, &x, why, n) != 0) return -1;
        memcpy(at, &x, sizeof x);
        return 0;
    case T_NUMBER_AUTO: {
        const int is_auto = strcasecmp(v, "auto") == 0;
        if (is_auto) x = 0;
        else if (col_sk_parse_number(v, &x) != 0 || !in_range(x, &kd->r)) break;
        memcpy(at, &x, sizeof x);
        memcpy((char *)sc + kd->aux, &is_auto, sizeof is_auto);
        return 0;
    }
    case T_COUNT: {
        /* 1e15 keeps the conversion to long exact */
        if (col_sk_parse_number(v, &x) != 0 || !(x >= 1) || x != floor(x) || x > 1e15) break;
        const long l = (long)x;
        memcpy(at, &l, sizeof l);
        return 0;
    }
    case T_SEED: {
        int ok = *v != '\0';
        for (const char *p = v; *p; p++) ok = ok && isdigit((unsigned char)*p);
        if (!ok) break;
        errno = 0;
        const uint64_t u = (uint64_t)strtoull(v, NULL, 10);
        if (errno == ERANGE) break;
        memcpy(at, &u, sizeof u);
        return 0;
    }
    case T_BOOL: {
        static const char *const yes[] = {"true", "yes", "1", "on", NULL}, *const no[] = {"false", "no", "0", "off", NULL};
        const int b = word_index(v, yes) >= 0 ? 1 : word_index(v, no) >= 0 ? 0 : -1;
        if (b < 0) break;
        memcpy(at, &b, sizeof b);
        return 0;
    }
    case T_WORD: {
        const int i = word_index(v, kd->words);
        if (i < 0) break;
        const int w = (int)kd->values[i];
        memcpy(at, &w, sizeof w);
        return 0;
    }
    case T_FLAGS: {
        unsigned bits;
        const int rc = list_value(v, kd, &bits, detail, sizeof detail);
        if (rc == -2) {
            snprintf(why, n, "out of memory");
            return -1;
        }
        if (rc != 0) break;
        memcpy(at, &bits, sizeof bits);
        return 0;
    }
    case T_INTEGRATOR: {
        const size_t cap = sizeof ((col_scene *)0)->integrator; /* the one key of this type */
        if (strlen(v) >= cap || (!col_integrator_find(v) && strcmp(v, "auto") != 0)) break;
        snprintf(at, cap, "%s", v);
        return 0;
    }
    }
    char form[320], vb[128];
    col_sk_value_form(kd, 0, form, sizeof form);
    snprintf(why, n, "expected %s, got '%s'%s", form, shown(v, vb, sizeof vb), detail);
    return -1;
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
            const struct keydef *kd = &col_sk_keys[c->want];
            char want[128];
            int w = snprintf(want, sizeof want, "%s.%s", col_sk_sections[kd->sec].name, kd->name);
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
            int s = col_sk_find_section(name);
            if (s < 0 && !c->locate) {
                char known[128];
                col_sk_known_names(-1, known, sizeof known);
                ctx_fail(c, c->lineno, "%s:%d: unknown section [%.*s] (known: %s)", c->sc->path, c->lineno,
                         (int)(b - a), a, known);
                return NULL;
            }
            if (s >= 0 && !c->sec_line[s]) c->sec_line[s] = c->lineno;
            /* hand inih the normalised header ("[ model ]" -> "[model]") so its section names are ours */
            snprintf(str, (size_t)num, "[%s]\n", s >= 0 ? col_sk_sections[s].name : "");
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
    const int s = col_sk_find_section(section);
    const int k = s >= 0 ? col_sk_find_key(s, name) : -1;
    if (c->locate) {
        if (k == c->want && !c->found_line) c->found_line = c->lineno;
        return 1;
    }
    const char *path = c->sc->path;
    if (s < 0) { /* the reader rejects unknown headers, so this is a key before the first header */
        char known[128];
        col_sk_known_names(-1, known, sizeof known);
        ctx_fail(c, c->lineno, "%s:%d: key '%s' is outside any section (put it under a header; sections: %s)",
                 path, c->lineno, name, known);
        return 0;
    }
    if (k < 0) {
        char known[256];
        col_sk_known_names(s, known, sizeof known);
        ctx_fail(c, c->lineno, "%s:%d: unknown key '%s' in [%s] (known: %s)", path, c->lineno, name,
                 col_sk_sections[s].name, known);
        return 0;
    }
    if (c->key_line[k]) {
        ctx_fail(c, c->lineno, "%s:%d: [%s] %s: duplicate key (first given at line %d)", path, c->lineno,
                 col_sk_sections[s].name, name, c->key_line[k]);
        return 0;
    }
    c->key_line[k] = c->lineno;
    char why[512];
    if (set_value(c->sc, k, value, why, sizeof why) != 0) {
        ctx_fail(c, c->lineno, "%s:%d: [%s] %s: %s", path, c->lineno, col_sk_sections[s].name, name, why);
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
    const int s = col_sk_find_section(sec);
    if (s < 0) {
        char known[128];
        col_sk_known_names(-1, known, sizeof known);
        ctx_fail(c, 0, "--set %s: unknown section [%s] (known: %s)", o, sec, known);
        return -1;
    }
    const int k = col_sk_find_key(s, key);
    if (k < 0) {
        char known[256];
        col_sk_known_names(s, known, sizeof known);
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

/* A section is present when its header appears in the file or any of its keys is given. */
static int present(const ctx *c, int s)
{
    if (c->sec_line[s]) return 1;
    for (int k = 0; k < K_COUNT; k++)
        if (col_sk_keys[k].sec == s && given(c, k)) return 1;
    return 0;
}

static int fits(int where, int channel) { return where == BOTH || (where == CHANNEL_ONLY) == channel; }

/* "where: [sec] key: what" for key k. */
static void key_fail(ctx *c, int k, const char *what)
{
    char where[1100];
    origin(c, k, where, sizeof where);
    ctx_fail(c, c->key_line[k], "%s: [%s] %s: %s", where, col_sk_sections[col_sk_keys[k].sec].name, col_sk_keys[k].name, what);
}

/* Key k is required here and not given: report it. */
static int missing(ctx *c, int k, int channel)
{
    const struct keydef *kd = &col_sk_keys[k];
    const struct secdef *sd = &col_sk_sections[kd->sec];
    if (given(c, k) || !kd->need || !fits(kd->need_in, channel) || (sd->enables && !present(c, kd->sec))) return 0;
    char because[160] = "", why[512];
    if (sd->enables && c->sec_line[kd->sec])
        snprintf(because, sizeof because, "the [%s] section at line %d enables %s", sd->name, c->sec_line[kd->sec],
                 sd->enables);
    else if (sd->enables)
        snprintf(because, sizeof because, "a --set %s.* override enables %s", sd->name, sd->enables);
    const char *a = kd->need_why ? kd->need_why : "";
    if (*a || *because)
        snprintf(why, sizeof why, "required key missing (%s%s%s)", a, *a && *because ? "; " : "", because);
    else
        snprintf(why, sizeof why, "required key missing");
    key_fail(c, k, why);
    return 1;
}

/* Key k (or the word it was given) belongs to the other geometry: report it. */
static int misplaced(ctx *c, int k, int channel)
{
    const struct keydef *kd = &col_sk_keys[k];
    if (!given(c, k)) return 0;
    int where = kd->only, word = -1;
    if (kd->word_only) {
        int v;
        memcpy(&v, (const char *)c->sc + kd->off, sizeof v);
        for (int i = 0; kd->words[i]; i++)
            if ((int)kd->values[i] == v) word = i, where = kd->word_only[i];
    }
    if (fits(where, channel)) return 0;
    char why[512];
    snprintf(why, sizeof why, "%s%sonly valid for geometry type = %s (%s)", word >= 0 ? kd->words[word] : "",
             word >= 0 ? " is " : "", col_sk_geometry_name(where), kd->only_why);
    key_fail(c, k, why);
    return 1;
}

/* Sizes that pass every key's range but would overflow or exhaust the machine once the run starts: the
 * initial state's particles and memory, time intervals that cannot advance t, and profile bins. */
static int size_check(ctx *c, int channel)
{
    col_scene *sc = c->sc;
    char what[512];
    const double n = col_scene_initial_particles(sc), bytes = n * COL_BYTES_PER_PARTICLE;
    const double mem = (double)sysconf(_SC_PHYS_PAGES) * (double)sysconf(_SC_PAGESIZE);
    if (!(n <= (double)COL_MAX_PARTICLES) || (mem > 0 && !(bytes <= mem))) {
        const int k = sc->has_medium ? (channel ? K_THICKNESS : K_RADIUS) : K_WIDTH;
        snprintf(what, sizeof what, "the initial state would hold ~%.3g particles, ~%.3g bytes (at most %.3g particles; "
                 "this machine has %.3g bytes)", n, bytes, (double)COL_MAX_PARTICLES, mem);
        key_fail(c, given(c, k) || k != K_WIDTH ? k : K_WIDTH, what);
        return -1;
    }
    /* t advances by steps of at least 2^-50 of itself up to t_end (or 1 t* without one) */
    const double tmax = sc->t_end > 0 ? (sc->t_end > 1 ? sc->t_end : 1) : 1, tiny = tmax * 0x1p-50;
    static const int tk[] = {K_DT, K_FRAME_DT, K_SERIES_DT};
    const double tv[] = {sc->dt_auto ? 0 : sc->dt, sc->frame_dt, sc->series_dt};
    for (int q = 0; q < 3; q++)
        if (tv[q] > 0 && tv[q] < tiny) {
            snprintf(what, sizeof what, "%g t* cannot advance t past %g (below 2^-50 of it)", tv[q], tmax);
            key_fail(c, tk[q], what);
            return -1;
        }
    /* profile bins across the largest extent the scene states (the run checks each frame too) */
    const double chi = col_chi(sc->theta1);
    double extent = channel ? (sc->stop_L_chi > 0 ? sc->stop_L_chi * chi : 0) : (sc->stop_R_chi > 0 ? sc->stop_R_chi * chi : 0);
    if (sc->has_medium)
        extent = fmax(extent, channel ? (sc->init_depth + sc->medium_thickness) * chi : sc->medium_radius * chi);
    if (sc->profiles && sc->profile_width > 0 && !(extent / sc->profile_width < COL_PROFILE_MAX_BINS)) {
        snprintf(what, sizeof what, "%g a bins across %g a would be %.3g bins a frame, more than %g", sc->profile_width,
                 extent, extent / sc->profile_width, (double)COL_PROFILE_MAX_BINS);
        key_fail(c, K_PROFILE_WIDTH, what);
        return -1;
    }
    return 0;
}

/* A run no machine ends, refused at load: values that pass every key's range but whose run, by its estimate (the
 * continuum's front, a dense colony's cells, the method's step; scene/estimate.c), takes more steps or cells than
 * any machine runs, or reaches no stop condition (an absurd Theta1, Theta2 or beta gives an automatic dt near
 * 1e-300, or a colony that never reaches its size). A wall_time bounds any run: such scenes are let through. */
#define ENDS_MAX_STEPS 1e12
#define ENDS_MAX_CELLS 1e10
static int ends_check(ctx *c)
{
    const col_scene *sc = c->sc;
    if (sc->wall_time > 0) return 0;
    col_estimate est;
    col_err ee = {0};
    if (col_scene_estimate(sc, &est, &ee)) return 0; /* no estimate: the run's own checks decide */
    char model[200];
    snprintf(model, sizeof model, "theta1 = %g, theta2 = %g%s", sc->theta1, sc->theta2,
             sc->has_medium ? ", medium beta = " : "");
    if (sc->has_medium) snprintf(model + strlen(model), sizeof model - strlen(model), "%g", sc->beta);
    if (!(est.t < INFINITY)) {
        ctx_fail(c, 0, "%s: [model] %s: the run reaches none of its stop conditions (by the continuum's front): "
                       "give [run] t_end or wall_time", sc->path, model);
        return -1;
    }
    if (!(est.steps <= ENDS_MAX_STEPS) || !(est.cells <= ENDS_MAX_CELLS)) {
        ctx_fail(c, 0, "%s: [model] %s: the run would not end: to %s at t = %.3g t* it takes ~%.3g steps of %.3g t* "
                       "(%s) and ~%.3g cells, more than any machine runs (%.0e steps, %.0e cells): a smaller "
                       "Theta2/(Theta1 beta) or a nearer stop condition (colony run --check estimates a scene), or "
                       "[run] wall_time to run it anyway",
                 sc->path, model, est.stop, est.t, est.steps, est.dt, est.integrator, est.cells, ENDS_MAX_STEPS,
                 ENDS_MAX_CELLS);
        return -1;
    }
    return 0;
}

/* The checks that involve several keys, once the file and every override are in: section by section, its
 * required keys that are missing, then its col_sk_keys (or words) given for the other geometry; then a stop
 * condition. */
static int cross_check(ctx *c)
{
    col_scene *sc = c->sc;
    const int channel = sc->geometry == COL_GEOM_CHANNEL;
    sc->has_medium = present(c, S_MEDIUM);
    for (int s = 0; s < S_COUNT; s++) {
        for (int k = 0; k < K_COUNT; k++)
            if (col_sk_keys[k].sec == s && missing(c, k, channel)) return -1;
        for (int k = 0; k < K_COUNT; k++)
            if (col_sk_keys[k].sec == s && misplaced(c, k, channel)) return -1;
    }
    if (sc->init_cells == COL_INIT_DEFAULT) sc->init_cells = channel ? COL_INIT_ROW : COL_INIT_SINGLE;
    if (sc->init_cells != COL_INIT_BLOCK)
        for (int k = K_DEPTH; k <= K_MODE; k++)
            if (given(c, k)) {
                key_fail(c, k, "only valid with [init] cells = block (the seeded front)");
                return -1;
            }
    if (sc->init_cells != COL_INIT_DISC && given(c, K_FOUNDERS)) {
        key_fail(c, K_FOUNDERS, "only valid with [init] cells = disc (the founders of a free colony)");
        return -1;
    }
    if (sc->init_cells == COL_INIT_DISC && sc->init_founders > 10000) {
        key_fail(c, K_FOUNDERS, "at most 10000 founders (a disc of radius ~100 a is a colony already)");
        return -1;
    }
    if (sc->init_cells == COL_INIT_DISC && given(c, K_STOP_R_CHI)) {
        /* the disc's R (Methods) is about its lattice radius: a stop inside it ends at once */
        const double R0 = col_scene_disc_radius(sc), chi = col_chi(sc->theta1);
        if (!(sc->stop_R_chi * chi > R0)) {
            char what[256];
            snprintf(what, sizeof what, "%g chi = %g a is inside the initial disc of %ld founders (radius ~%.3g a): the "
                     "run would end at once", sc->stop_R_chi, sc->stop_R_chi * chi, sc->init_founders, R0);
            key_fail(c, K_STOP_R_CHI, what);
            return -1;
        }
    }
    if (sc->init_cells == COL_INIT_BLOCK) {
        char what[256];
        const double depth = sc->init_depth * col_chi(sc->theta1);
        if (!(sc->init_amplitude <= depth - 1)) {
            snprintf(what, sizeof what, "%g a exceeds depth - 1 a = %g a (depth %g chi, chi = %g a): the block would have "
                     "no row at the troughs", sc->init_amplitude, depth - 1, sc->init_depth, col_chi(sc->theta1));
            key_fail(c, given(c, K_AMPLITUDE) ? K_AMPLITUDE : K_DEPTH, what);
            return -1;
        }
        const double slope = 2 * M_PI * (double)sc->init_mode * sc->init_amplitude / sc->width;
        if (!(slope <= 1)) {
            snprintf(what, sizeof what, "the seeded cosine's slope 2 pi mode amplitude / width = %g exceeds 1 (the slab "
                     "above it is prepared against a wall that pushes along y only)", slope);
            key_fail(c, given(c, K_AMPLITUDE) ? K_AMPLITUDE : K_MODE, what);
            return -1;
        }
        if (!(sc->width / (double)sc->init_mode >= 4)) {
            snprintf(what, sizeof what, "wavelength width / mode = %g / %ld = %g a is below 4 a, the cells' own size",
                     sc->width, sc->init_mode, sc->width / (double)sc->init_mode);
            key_fail(c, K_MODE, what);
            return -1;
        }
    }

    if (size_check(c, channel)) return -1;
    if (!(sc->t_end > 0 || sc->stop_R_chi > 0 || sc->stop_L_chi > 0 || sc->max_cells > 0 || sc->wall_time > 0)) {
        if (c->sec_line[S_RUN])
            ctx_fail(c, c->sec_line[S_RUN], "%s:%d: [run]: no stop condition (give at least one of t_end, %s, max_cells, wall_time)",
                     sc->path, c->sec_line[S_RUN], channel ? "stop_L_chi" : "stop_R_chi");
        else
            ctx_fail(c, 0, "%s: [run]: no stop condition (give at least one of t_end, %s, max_cells, wall_time)",
                     sc->path, channel ? "stop_L_chi" : "stop_R_chi");
        return -1;
    }
    return ends_check(c);
}

/* Every key's default, parsed like a given value (a bad default in the table fails every load). */
static int scene_defaults(col_scene *sc, col_err *e)
{
    char why[512];
    for (int k = 0; k < K_COUNT; k++)
        if (col_sk_keys[k].def && set_value(sc, k, col_sk_keys[k].def, why, sizeof why) != 0)
            return COL_FAIL(e, "internal error: the default of [%s] %s: %s", col_sk_sections[col_sk_keys[k].sec].name, col_sk_keys[k].name, why);
    return 0;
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
        free(sc->path);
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
    if (!(sc->path = strdup(path))) return COL_FAIL(e, "out of memory");
    char why[1400];
    char *text = NULL;
    size_t len = 0;
    if (scene_defaults(sc, e) != 0) return free(sc->path), sc->path = NULL, -1;
    if (read_file(path, &text, &len, why, sizeof why) != 0) {
        free(sc->path), sc->path = NULL;
        return COL_FAIL(e, "%s", why);
    }
    return load_text(sc, path, text, len, sets, nsets, e);
}

int col_scene_load_text(col_scene *sc, const char *name, const char *text_in, const char *overrides, char *const *sets,
                        int nsets, col_err *e)
{
    memset(sc, 0, sizeof *sc);
    if (!(sc->path = strdup(name))) return COL_FAIL(e, "out of memory");
    if (scene_defaults(sc, e) != 0) return free(sc->path), sc->path = NULL, -1;
    int nold = 0;
    for (const char *p = overrides; p && *p; p++) nold += *p == '\n' || p[1] == 0;
    char **all = calloc((size_t)(nold + nsets) + 1, sizeof *all);
    char *text = strdup(text_in), *ov = overrides ? strdup(overrides) : NULL;
    if (!all || !text || (overrides && !ov)) {
        free(all), free(text), free(ov), free(sc->path), sc->path = NULL;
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
    free(sc->path);
    sc->text = sc->source = sc->overrides = sc->path = NULL;
}

/* Where key k of a loaded scene was given ("--set ...", "FILE:LINE" or "FILE"), found by parsing the
 * stored text again: the scene struct keeps values, not their lines. */
void col_sk_locate_key(const col_scene *sc, int k, char *buf, size_t n)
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
