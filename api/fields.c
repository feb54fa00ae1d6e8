/* The fields a program reads: every per-cell field a run's frames may store, by its dataset's name, straight
 * from COL_CELL_FIELDS (a new stored field there is readable here with no other line). */
#include "api.h"

#include <string.h>

#define KIND_F64 COLONY_F64
#define KIND_I64 COLONY_I64
#define KIND_I32 COLONY_I32
#define KIND_U8 COLONY_U8
#define KIND_U16 (-1) /* no stored field has it */
#define INFO1(m, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) \
    {#ds, COL_CF_##m, 1, (colony_type)KIND_##kind, units, frames},
#define INFO2(m, m2, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) \
    {#ds, COL_CF_##m, 2, (colony_type)KIND_##kind, units, frames},
static const colony_field_info ALL[] = {COL_CELL_FIELDS(INFO1, INFO2)};
#undef INFO1
#undef INFO2
enum { NALL = sizeof ALL / sizeof *ALL };

/* the k-th stored field (frames != 0), or NULL */
static const colony_field_info *stored(size_t k)
{
    for (size_t q = 0; q < NALL; q++)
        if (ALL[q].frames && k-- == 0) return &ALL[q];
    return NULL;
}

const char *colony_field_name(size_t k)
{
    const colony_field_info *f = stored(k);
    return f ? f->name : NULL;
}

const colony_field_info *colony_field_find(const char *name, col_err *e)
{
    if (!name) name = "(null)";
    char names[512] = "";
    size_t len = 0;
    for (size_t k = 0; stored(k); k++) {
        if (!strcmp(stored(k)->name, name)) return stored(k);
        len += (size_t)snprintf(names + len, sizeof names - len, "%s%s", k ? ", " : "", stored(k)->name);
        if (len >= sizeof names) len = sizeof names - 1;
    }
    COL_FAIL(e, "no cell field '%s' (the fields are %s)", name, names);
    return NULL;
}
