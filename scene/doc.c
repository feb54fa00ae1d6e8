/* The documentation of the scene keys (the key section of scenes/README.md and `colony help scene`), from the
 * table that parses them (scene/keys.c). */
#define _POSIX_C_SOURCE 200809L /* open_memstream */

#include "keys.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---------- documentation (the key section of scenes/README.md) ---------- */

#define DOC_WIDTH 100

/* The default column: a value (returns 1), or a rule, "required ..." or "—" (returns 0). */
static int default_doc(const struct keydef *kd, char *buf, size_t n)
{
    const struct secdef *sd = &col_sk_sections[kd->sec];
    double x;
    if (kd->def_doc) snprintf(buf, n, "%s", kd->def_doc);
    else if (kd->need && kd->need_in != BOTH) snprintf(buf, n, "required for %s", col_sk_geometry_name(kd->need_in));
    else if (kd->need && sd->enables) snprintf(buf, n, "required if %s is present", sd->enables);
    else if (kd->need) snprintf(buf, n, "required");
    else if (!kd->def) snprintf(buf, n, "—");
    else if (col_sk_parse_number(kd->def, &x) == 0) return snprintf(buf, n, "%s", kd->def), 1;
    else return snprintf(buf, n, "`%s`", kd->def), 1;
    return 0;
}

/* The geometry column: "both", "channel only", "`row`: channel only"; NULL when the key fits both. */
static const char *where_doc(const struct keydef *kd, char *buf, size_t n)
{
    if (kd->only) return snprintf(buf, n, "%s only", col_sk_geometry_name(kd->only)), buf;
    size_t len = 0;
    buf[0] = '\0';
    for (int i = 0; kd->word_only && kd->words[i]; i++)
        if (kd->word_only[i] != BOTH && len < n)
            len += (size_t)snprintf(buf + len, n - len, "%s`%s`: %s only", len ? "; " : "", kd->words[i],
                                    col_sk_geometry_name(kd->word_only[i]));
    return len ? buf : NULL;
}

/* Does any key of section s belong to one geometry (the section's table then has a geometry column)? */
static int has_where(int s)
{
    char buf[128];
    for (int k = 0; k < K_COUNT; k++)
        if (col_sk_keys[k].sec == s && where_doc(&col_sk_keys[k], buf, sizeof buf)) return 1;
    return 0;
}

/* Text in lines of at most DOC_WIDTH columns, continued at column indent; col columns are used already. */
static void wrap(FILE *f, const char *s, int indent, int col)
{
    int fresh = 1;
    for (;;) {
        while (*s == ' ') s++;
        const int len = (int)strcspn(s, " ");
        if (!len) break;
        if (!fresh && col + 1 + len > DOC_WIDTH) fprintf(f, "\n%*s", indent, ""), col = indent, fresh = 1;
        if (!fresh) fputc(' ', f), col++;
        fwrite(s, 1, (size_t)len, f);
        col += len, fresh = 0, s += len;
    }
    fputc('\n', f);
}

/* A table cell: '|' would end it. */
static void cell(FILE *f, const char *s)
{
    fputs("| ", f);
    for (; *s; s++) {
        if (*s == '|') fputc('\\', f);
        fputc(*s, f);
    }
    fputc(' ', f);
}

static void doc_markdown(FILE *f, int s)
{
    const struct secdef *sd = &col_sk_sections[s];
    const int geo = has_where(s);
    fprintf(f, "### [%s] (%s)\n\n", sd->name, sd->when);
    if (sd->intro) wrap(f, sd->intro, 0, 0), fputc('\n', f);
    fprintf(f, "| key | type, range | default | units | meaning |%s\n", geo ? " geometry |" : "");
    fprintf(f, "|---|---|---|---|---|%s\n", geo ? "---|" : "");
    for (int k = 0; k < K_COUNT; k++) {
        const struct keydef *kd = &col_sk_keys[k];
        if (kd->sec != s) continue;
        char form[320], def[128], where[128], name[64];
        col_sk_value_form(kd, 1, form, sizeof form);
        default_doc(kd, def, sizeof def);
        snprintf(name, sizeof name, "`%s`", kd->name);
        cell(f, name), cell(f, form), cell(f, def), cell(f, kd->units ? kd->units : "—"), cell(f, kd->doc);
        if (geo) cell(f, where_doc(kd, where, sizeof where) ? where : "both");
        fputs("|\n", f);
    }
    if (sd->outro) fputc('\n', f), wrap(f, sd->outro, 0, 0);
}

static void doc_text(FILE *f, int s)
{
    const struct secdef *sd = &col_sk_sections[s];
    fprintf(f, "[%s] (%s)\n", sd->name, sd->when);
    if (sd->intro) fputs("\n  ", f), wrap(f, sd->intro, 2, 2);
    for (int k = 0; k < K_COUNT; k++) {
        const struct keydef *kd = &col_sk_keys[k];
        if (kd->sec != s) continue;
        /* "gap = number >= 0 (default 0.5; in a)" */
        char form[320], def[136] = "default ", units[80], where[128], line[1024];
        const char *notes[3];
        int nn = 0;
        col_sk_value_form(kd, 1, form, sizeof form);
        const int value = default_doc(kd, def + 8, sizeof def - 8);
        if (strcmp(def + 8, "—")) notes[nn++] = value ? def : def + 8;
        if (kd->units) snprintf(units, sizeof units, "in %s", kd->units), notes[nn++] = units;
        if (where_doc(kd, where, sizeof where)) notes[nn++] = where;
        int len = snprintf(line, sizeof line, "%s = %s", kd->name, form);
        for (int i = 0; i < nn && len < (int)sizeof line; i++)
            len += snprintf(line + len, sizeof line - len, "%s%s%s", i ? "; " : " (", notes[i], i + 1 == nn ? ")" : "");
        fputs("\n  ", f), wrap(f, line, 4, 2);
        fputs("      ", f), wrap(f, kd->doc, 6, 6);
    }
    if (sd->outro) fputs("\n  ", f), wrap(f, sd->outro, 2, 2);
}

char *col_scene_doc(int markdown)
{
    char *buf = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&buf, &len);
    if (!f) return NULL;
    for (int s = 0; s < S_COUNT; s++) {
        if (s) fputc('\n', f);
        (markdown ? doc_markdown : doc_text)(f, s);
    }
    if (fclose(f) != 0) {
        free(buf);
        return NULL;
    }
    return buf;
}
