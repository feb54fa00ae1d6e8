/* One option parser for every command of colony (and colony bench): options are matched by name, and each
 * value is read whole and checked against its range; a bad or missing value is reported with the command,
 * the option, the value and what was expected, and the command exits with status 2. Numbers follow the
 * rule of scene values (col_parse_number): "2.5x", " 5", "inf" and "nan" are not numbers, and an integer
 * option takes an integral value only ("1e6" is one, "2.5" is not). */
#include "app.h"

#include <limits.h>
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <errno.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

void colony_opts_init(colony_opts *o, const char *cmd, int argc, char **argv)
{
    memset(o, 0, sizeof *o);
    o->cmd = cmd;
    o->argc = argc;
    o->argv = argv;
    o->k = -1;
}

int colony_opts_fail(colony_opts *o, const char *fmt, ...)
{
    if (o->err) return -1; /* the first problem only */
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "%s: ", o->cmd);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    o->err = 1;
    return -1;
}

int colony_check_in(const char *cmd, const char *const *inputs, int n)
{
    for (int i = 0; i < n; i++)
        if (inputs[i] && access(inputs[i], R_OK) != 0) {
            fprintf(stderr, "%s: cannot open %s: %s\n", cmd, inputs[i], strerror(errno));
            return 1;
        }
    return 0;
}

static void remove_parts_and_die(int sig)
{
    col_out_remove_claimed(); /* async-signal-safe: unlink of the .parts this process made */
    signal(sig, SIG_DFL);
    raise(sig);
}

void colony_remove_parts_on_signal(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = remove_parts_and_die;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

int colony_opts_next(colony_opts *o)
{
    if (!o->err && o->name && o->inline_value && !o->taken)
        colony_opts_fail(o, "%s: takes no value, got '%s'", o->name, o->arg);
    if (o->err || o->k + 1 >= o->argc) return 0;
    o->arg = o->argv[++o->k];
    o->name = NULL;
    o->inline_value = NULL;
    o->taken = 0;
    return 1;
}

int colony_opt_is_operand(const colony_opts *o) { return !(o->arg[0] == '-' && o->arg[1]); }

int colony_opt(colony_opts *o, const char *name, const char *alias)
{
    const size_t n = strlen(name);
    if (alias && !strcmp(o->arg, alias)) {
        o->name = alias;
        return 1;
    }
    if (strncmp(o->arg, name, n) || (o->arg[n] && (o->arg[n] != '=' || strncmp(name, "--", 2)))) return 0;
    o->name = name;
    o->inline_value = o->arg[n] ? o->arg + n + 1 : NULL; /* --name=value */
    return 1;
}

int colony_opt_operand(colony_opts *o, const char **slots, int n, const char *what)
{
    if (!colony_opt_is_operand(o)) return 0;
    for (int i = 0; i < n; i++)
        if (!slots[i]) return slots[i] = o->arg, 1;
    if (n == 1) colony_opts_fail(o, "more than one %s given ('%s' and '%s')", what, slots[0], o->arg);
    else colony_opts_fail(o, "unexpected argument '%s' (expected %s)", o->arg, what);
    return 1;
}

void colony_opt_unknown(colony_opts *o)
{
    colony_opts_fail(o, "unknown option '%s' (see %s --help)", o->arg, o->cmd);
}

/* The current option's value, or NULL after "missing value (expected ...)". */
static const char *value(colony_opts *o, const char *expected)
{
    o->taken = 1;
    if (o->inline_value) return o->inline_value;
    if (o->k + 1 < o->argc) return o->argv[++o->k];
    colony_opts_fail(o, "%s: missing value (expected %s)", o->name, expected);
    return NULL;
}

static int bad_value(colony_opts *o, const char *expected, const char *v)
{
    return colony_opts_fail(o, "%s: expected %s, got '%s'", o->name, expected, v);
}

const char *colony_opt_str(colony_opts *o) { return value(o, "a value"); }

/* v as an integer in lo..hi: 0, or -1 */
static int integer(const char *v, long lo, long hi, long *out)
{
    double x;
    char why[256];
    const col_range r = {(double)lo, (double)hi, 1, 1};
    if (col_parse_number(v, &r, &x, why, sizeof why) != 0 || x != floor(x) || x < LONG_MIN || x >= -(double)LONG_MIN)
        return -1;
    if ((long)x < lo || (long)x > hi) return -1; /* the ends rounded to doubles */
    *out = (long)x;
    return 0;
}

static void integer_text(long lo, long hi, char *buf, size_t n)
{
    if (lo == LONG_MIN && hi == LONG_MAX) snprintf(buf, n, "an integer");
    else if (hi == LONG_MAX) snprintf(buf, n, "an integer >= %ld", lo);
    else snprintf(buf, n, "an integer in %ld..%ld", lo, hi);
}

int colony_opt_long(colony_opts *o, long *out, long lo, long hi)
{
    char ex[96];
    integer_text(lo, hi, ex, sizeof ex);
    const char *v = value(o, ex);
    if (!v) return -1;
    if (integer(v, lo, hi, out) != 0) return bad_value(o, ex, v);
    return 0;
}

int colony_opt_int(colony_opts *o, int *out, int lo, int hi)
{
    long l;
    if (colony_opt_long(o, &l, lo, hi) != 0) return -1;
    *out = (int)l;
    return 0;
}

int colony_opt_frame(colony_opts *o, long *frame)
{
    static const char ex[] = "an integer or 'last'";
    const char *v = value(o, ex);
    if (!v) return -1;
    if (!strcmp(v, "last")) return *frame = -1, 0;
    if (integer(v, LONG_MIN, LONG_MAX, frame) != 0) return bad_value(o, ex, v);
    return 0;
}

int colony_opt_num(colony_opts *o, double *out, col_range r)
{
    const char *v = value(o, "a number");
    char why[512];
    if (!v) return -1;
    if (col_parse_number(v, &r, out, why, sizeof why) != 0) return colony_opts_fail(o, "%s: %s", o->name, why);
    return 0;
}

int colony_opt_choice(colony_opts *o, const char *const *words)
{
    char ex[256] = "";
    size_t len = 0;
    for (int i = 0; words[i] && len < sizeof ex; i++)
        len += (size_t)snprintf(ex + len, sizeof ex - len, "%s%s", i == 0 ? "" : words[i + 1] ? ", " : " or ", words[i]);
    const char *v = value(o, ex);
    if (!v) return -1;
    for (int i = 0; words[i]; i++)
        if (!strcmp(v, words[i])) return i;
    return bad_value(o, ex, v);
}

int colony_opt_size(colony_opts *o, int *w, int *h, int flags)
{
    char ex[96];
    snprintf(ex, sizeof ex, "%s%sWxH with 16..8192 pixels", flags & COLONY_SIZE_EVEN ? "even " : "",
             flags & COLONY_SIZE_W_ALONE ? "W or " : "");
    const char *v = value(o, ex);
    if (!v) return -1;
    char part[32];
    const char *x = strchr(v, 'x');
    long lw, lh = 0;
    snprintf(part, sizeof part, "%.*s", x ? (int)(x - v) : (int)strlen(v), v);
    int bad = strlen(v) >= sizeof part || integer(part, 16, 8192, &lw) != 0 ||
              (x ? integer(x + 1, 16, 8192, &lh) != 0 : !(flags & COLONY_SIZE_W_ALONE));
    if (!bad && (flags & COLONY_SIZE_EVEN)) bad = (lw & 1) || (lh & 1);
    if (bad) return bad_value(o, ex, v);
    *w = (int)lw, *h = (int)lh;
    return 0;
}

int colony_opt_pair(colony_opts *o, double pair[2])
{
    static const char ex[] = "LO:HI, two numbers with LO < HI";
    static const col_range any = {-INFINITY, INFINITY, 1, 1};
    const char *v = value(o, ex);
    if (!v) return -1;
    const char *colon = strchr(v, ':');
    char lo[64], why[256];
    if (!colon || (size_t)(colon - v) >= sizeof lo) return bad_value(o, ex, v);
    snprintf(lo, sizeof lo, "%.*s", (int)(colon - v), v);
    if (col_parse_number(lo, &any, &pair[0], why, sizeof why) || col_parse_number(colon + 1, &any, &pair[1], why, sizeof why))
        return bad_value(o, ex, v);
    if (!(pair[0] < pair[1])) return bad_value(o, ex, v); /* an empty or reversed range maps nothing */
    return 0;
}

int colony_opt_list(colony_opts *o, double *out, int min, int max, col_range r, int zero_ok)
{
    char ex[96];
    snprintf(ex, sizeof ex, "%d to %d comma-separated numbers%s", min, max, zero_ok ? ", or 0 for none" : "");
    const char *v = value(o, ex);
    if (!v) return -1;
    if (zero_ok && !strcmp(v, "0")) return 0;
    int n = 0;
    for (const char *s = v;; n++) {
        const size_t len = strcspn(s, ",");
        char item[64], why[256];
        if (n == max || len >= sizeof item) return bad_value(o, ex, v);
        snprintf(item, sizeof item, "%.*s", (int)len, s);
        if (col_parse_number(item, &r, &out[n], why, sizeof why) != 0)
            return colony_opts_fail(o, "%s: '%s': %s", o->name, v, why);
        if (!s[len]) break;
        s += len + 1;
    }
    if (n + 1 < min) return bad_value(o, ex, v);
    return n + 1;
}

int colony_opt_field(colony_opts *o, const char **field)
{
    static const char *const fields[] = {"size", "overlap", "speed", "vradial", "type", "clone", NULL};
    const int k = colony_opt_choice(o, fields);
    if (k < 0) return -1;
    *field = fields[k];
    return 0;
}

int colony_opt_cmap(colony_opts *o, const char **cmap)
{
    static const char *const maps[] = {"viridis", "magma", "cividis", "gray", "diverging", NULL};
    const int k = colony_opt_choice(o, maps);
    if (k < 0) return -1;
    *cmap = maps[k];
    return 0;
}

/* the table: each flag, its group, its value and its help line */
static const struct picture_flag {
    const char *name, *value;
    unsigned group;
    const char *help;
} picture_flags[] = {
    {"--color", "FIELD", COLONY_PIC_IMAGE,
     "size (a over [1/sqrt2, 1], default), overlap (d_i/d_c over [0, 1]), speed (|v|/u0 over [0, 1]),\n"
     "vradial (radial, free, or y, channel, velocity / u0 over [-1, 1] on the diverging map), type\n"
     "(active/passive), clone (lineage: the founder's id, 10 colours)"},
    {"--cmap", "MAP", COLONY_PIC_IMAGE, "viridis (default), magma, cividis, gray, diverging"},
    {"--range", "LO:HI", COLONY_PIC_IMAGE,
     "value range of the map instead of the field's default (values outside are drawn in the end\n"
     "colours; the colour bar marks them with a triangle and the summary gives their fraction)"},
    {"--size", "W[xH]", COLONY_PIC_IMAGE,
     "image size in pixels (default 1024 wide, height from the colony's aspect; panel: each square\n"
     "tile, default 360; movies: even)"},
    {"--outline", NULL, COLONY_PIC_IMAGE, "a dark outline around each disc"},
    {"--bare", NULL, COLONY_PIC_IMAGE, "no legend, scale bar or text: the discs alone"},
    {"--background", "B", COLONY_PIC_IMAGE, "white (default) or black, behind the discs"},
    {"--sinusoid", NULL, COLONY_PIC_IMAGE,
     "the front's selected Fourier mode drawn over it (colony analyze RUN fingers), as in Fig. 4b"},
    {"--fps", "N", COLONY_PIC_MOVIE, "movie frames per second (default 10)"},
    {"--crf", "Q", COLONY_PIC_MOVIE, "x264 quality, 0..51, lower is better (default 20)"},
    {"--preset", "P", COLONY_PIC_MOVIE, "x264 preset (default veryfast: encodes faster than llvmpipe renders)"},
    {"--follow", NULL, COLONY_PIC_MOVIE, "refit the view to each frame instead of fixing it to the final extent"},
    {"--frame", "K", COLONY_PIC_FRAME, "the stored frame, negative from the end (default -1 or last: the last)"},
    {"--at", "X", COLONY_PIC_FRAME, "the stored frame whose R/chi (L/chi) is closest to X, instead of --frame"},
};

static const char *group_use(unsigned g)
{
    return g == COLONY_PIC_MOVIE ? "a movie's" : g == COLONY_PIC_FRAME ? "one frame's (colony render, colony panel)" : "a picture's";
}

int colony_opt_picture(colony_opts *o, colony_picture_opts *p)
{
    static const char *const backgrounds[] = {"white", "black", NULL};
    size_t k = 0;
    const size_t nf = sizeof picture_flags / sizeof *picture_flags;
    while (k < nf && !colony_opt(o, picture_flags[k].name, NULL)) k++;
    if (k == nf) return 0;
    const struct picture_flag *f = &picture_flags[k];
    if (!p->given) p->given = f->name;
    p->given_groups |= f->group;
    if (!(p->groups & f->group)) {
        colony_opts_fail(o, "%s does not apply to %s: it is %s option", f->name, p->cmd, group_use(f->group));
        return 1;
    }
    const char *n = f->name;
    if (!strcmp(n, "--color")) colony_opt_field(o, &p->field);
    else if (!strcmp(n, "--cmap")) colony_opt_cmap(o, &p->cmap);
    else if (!strcmp(n, "--range")) p->rangep = colony_opt_pair(o, p->range) ? NULL : p->range;
    else if (!strcmp(n, "--size")) colony_opt_size(o, &p->w, &p->h, COLONY_SIZE_W_ALONE);
    else if (!strcmp(n, "--outline")) p->outline = 1;
    else if (!strcmp(n, "--bare")) p->bare = 1;
    else if (!strcmp(n, "--background")) {
        const int b = colony_opt_choice(o, backgrounds);
        if (b >= 0) p->black = b == 1;
    } else if (!strcmp(n, "--sinusoid")) p->sinusoid = 1;
    else if (!strcmp(n, "--fps")) colony_opt_int(o, &p->fps, 1, 240);
    else if (!strcmp(n, "--crf")) colony_opt_int(o, &p->crf, 0, 51);
    else if (!strcmp(n, "--preset")) {
        static const char *const presets[] = {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow",
                                              "slower", "veryslow", "placebo", NULL};
        const int q = colony_opt_choice(o, presets);
        if (q >= 0) p->preset = presets[q];
    } else if (!strcmp(n, "--follow")) p->follow = 1;
    else if ((!strcmp(n, "--frame") && !isnan(p->at)) || (!strcmp(n, "--at") && p->frame_given))
        colony_opts_fail(o, "--frame and --at both pick the frame: give one");
    else if (!strcmp(n, "--frame")) p->frame_given = 1, colony_opt_frame(o, &p->frame);
    else if (!strcmp(n, "--at")) colony_opt_num(o, &p->at, COLONY_NONNEG);
    return 1;
}

void colony_picture_usage(FILE *f, const colony_picture_opts *p)
{
    for (size_t k = 0; k < sizeof picture_flags / sizeof *picture_flags; k++) {
        const struct picture_flag *q = &picture_flags[k];
        if (!(p->groups & q->group)) continue;
        char head[40];
        snprintf(head, sizeof head, "%s%s%s", q->name, q->value ? " " : "", q->value ? q->value : "");
        fprintf(f, "  %-17s", head);
        for (const char *s = q->help; *s; s++) {
            fputc(*s, f);
            if (*s == '\n') fprintf(f, "  %-17s", "");
        }
        fputc('\n', f);
    }
}

int colony_picture_frame(const colony_picture_opts *p, col_h5_reader *rd, long *frame, col_err *e)
{
    *frame = p->frame;
    if (isnan(p->at)) return 0;
    const size_t n = col_h5_reader_nframes(rd);
    long best = -1;
    double d = INFINITY;
    for (size_t k = 0; k < n; k++) {
        col_frame fr;
        if (col_h5_reader_frame(rd, (long)k, &fr, e)) return col_err_push(e, __func__, __LINE__);
        const col_cells c = col_cells_of_frame(&fr);
        const double s = col_cells_size(&c) / col_chi(fr.theta1);
        if (fabs(s - p->at) < d) d = fabs(s - p->at), best = (long)k;
        col_frame_free(&fr);
    }
    *frame = best;
    return 0;
}

int colony_default_threads(int threads, const char **from)
{
    *from = threads > 0 ? "--threads" : NULL;
    const char *omp = getenv("OMP_NUM_THREADS");
    char *end = NULL;
    const long on = omp ? strtol(omp, &end, 10) : 0;
    if (threads <= 0 && omp && end != omp && on > 0) *from = "OMP_NUM_THREADS"; /* a count OpenMP takes (a list's first) */
    else if (threads <= 0) {
        const char *slurm = getenv("SLURM_CPUS_PER_TASK");
        const long n = slurm ? strtol(slurm, &end, 10) : 0;
        if (slurm && *end == 0 && n > 0 && n <= 4096) threads = (int)n;
    }
    if (threads > 0) omp_set_num_threads(threads);
    return omp_get_max_threads();
}

const char *colony_opt_file(colony_opts *o, const char *ext)
{
    const char *v = colony_opt_str(o);
    if (!v) return NULL;
    const size_t l = strlen(v), el = strlen(ext);
    if (l > el && !strcasecmp(v + l - el, ext)) return v;
    colony_opts_fail(o, "%s %s: expected a file name ending in %s (the format follows the extension; %s is the one "
                        "this option writes)", o->name, v, ext, ext);
    return NULL;
}

/* JSON has no NaN or infinity: a value printed as nan or inf after ": " becomes null */
void colony_json_printf(const char *fmt, ...)
{
    char buf[4096], out[4096];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    size_t o = 0;
    for (const char *p = buf; *p && o + 8 < sizeof out;) {
        const char *q = p[0] == ':' && p[1] == ' ' ? p + 2 : NULL;
        if (q && *q == '-') q++;
        if (q && (!strncmp(q, "nan", 3) || !strncmp(q, "inf", 3))) {
            memcpy(out + o, ": null", 6), o += 6;
            p = q + 3;
            continue;
        }
        out[o++] = *p++;
    }
    out[o] = 0;
    fputs(out, stdout);
}

void colony_json_str(const char *v)
{
    if (!v) {
        fputs("null", stdout);
        return;
    }
    putchar('"');
    for (const unsigned char *p = (const unsigned char *)v; *p; p++) {
        if (*p == '"' || *p == '\\') printf("\\%c", *p);
        else if (*p < 0x20) printf("\\u%04x", *p);
        else putchar(*p);
    }
    putchar('"');
}

/* "all" or "0,10:20,-1" into a mask of nf frames; 0, or -1 naming the problem */
int colony_parse_frames(const char *spec, size_t nf, unsigned char *mask, char *why, size_t n)
{
    if (!strcmp(spec, "all")) {
        memset(mask, 1, nf);
        return 0;
    }
    memset(mask, 0, nf);
    char *copy = strdup(spec), *save = NULL;
    if (!copy) return snprintf(why, n, "out of memory"), -1;
    int rc = 0;
    for (char *tok = strtok_r(copy, ",", &save); tok && !rc; tok = strtok_r(NULL, ",", &save)) {
        char *end;
        long a = strtol(tok, &end, 10), b = a;
        if (end == tok) rc = -1;
        else if (*end == ':') {
            char *e2;
            b = strtol(end + 1, &e2, 10);
            if (e2 == end + 1 || *e2) rc = -1;
        } else if (*end) rc = -1;
        if (rc) {
            snprintf(why, n, "'%s' is not a frame index or range (e.g. 0,10:20,-1)", tok);
            break;
        }
        if (a < 0) a += (long)nf;
        if (b < 0) b += (long)nf;
        if (a < 0 || b < 0 || a >= (long)nf || b >= (long)nf || b < a) {
            snprintf(why, n, "'%s' is outside the run's frames 0..%zu (or a range that ends before it starts)", tok,
                     nf ? nf - 1 : 0);
            rc = -1;
            break;
        }
        for (long k = a; k <= b; k++) mask[k] = 1;
    }
    free(copy);
    return rc;
}
