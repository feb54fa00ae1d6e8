/* Stored runs through the public API (include/colony.h): the run reader (h5/reader.c) behind a handle,
 * and its frames' fields by name (api/fields.c). */
#include "api.h"
#include "sim/analysis.h"
#include "run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct colony_file {
    col_h5_reader *rd;
    char status[512];
    char *source, *overrides;
};

struct colony_frame {
    col_frame fr;
};

int colony_file_open(colony_file **out, const char *path, col_err *e)
{
    *out = NULL;
    COL_TRY(e, col_init(e));
    colony_file *f = calloc(1, sizeof *f);
    if (!f) return COL_FAIL(e, "out of memory");
    if (col_h5_reader_open(&f->rd, path, e) || col_h5_read_status(path, f->status, sizeof f->status, e) ||
        col_h5_read_scene(path, &f->source, &f->overrides, e)) {
        colony_file_close(f);
        return col_err_push(e, __func__, __LINE__);
    }
    *out = f;
    return 0;
}

colony_outcome colony_status_outcome(const char *status)
{
    static const char *const done[] = {"t_end", "stop_R_chi", "stop_L_chi", "max_cells"};
    for (size_t k = 0; k < sizeof done / sizeof *done; k++)
        if (!strcmp(status, done[k])) return COLONY_RUN_DONE;
    if (!strcmp(status, "wall_time")) return COLONY_RUN_WALL_TIME;
    if (!strcmp(status, "interrupted")) return COLONY_RUN_INTERRUPTED;
    if (!strcmp(status, "running")) return COLONY_RUN_RUNNING;
    return COLONY_RUN_FAILED;
}

size_t colony_file_frames(const colony_file *f) { return f ? col_h5_reader_nframes(f->rd) : 0; }
const char *colony_file_status(const colony_file *f) { return f ? f->status : NULL; }
const char *colony_file_scene(const colony_file *f) { return f ? f->source : NULL; }
const char *colony_file_overrides(const colony_file *f) { return f && f->overrides ? f->overrides : ""; }

int colony_file_frame(colony_file *f, long k, colony_frame **out, col_err *e)
{
    *out = NULL;
    if (!f) return COL_FAIL(e, "the run is not open");
    colony_frame *fr = calloc(1, sizeof *fr);
    if (!fr) return COL_FAIL(e, "out of memory");
    if (col_h5_reader_frame(f->rd, k, &fr->fr, e)) {
        free(fr);
        return col_err_push(e, __func__, __LINE__);
    }
    *out = fr;
    return 0;
}

void colony_file_close(colony_file *f)
{
    if (!f) return;
    col_h5_reader_close(f->rd);
    free(f->source);
    free(f->overrides);
    free(f);
}

void colony_frame_observe(const colony_frame *frame, colony_state *st)
{
    memset(st, 0, sizeof *st);
    if (!frame) return;
    const col_frame *fr = &frame->fr;
    const col_cells c = col_cells_of_frame(fr);
    st->t = fr->t, st->n = fr->n, st->channel = fr->channel;
    for (size_t i = 0; i < fr->n; i++)
        if (fr->type[i] == COL_ACTIVE) st->active++, st->area += M_PI * fr->radius[i] * fr->radius[i];
    st->size = col_cells_size(&c);
    st->chi = col_chi(fr->theta1);
    st->size_chi = st->size / st->chi;
    st->theta1 = fr->theta1, st->theta2 = fr->theta2;
    st->width = fr->channel ? fr->width : 0;
    st->beta = fr->beta;
}

int colony_frame_cells(const colony_frame *frame, const char *name, colony_array *out, col_err *e)
{
    memset(out, 0, sizeof *out);
    if (!frame) return COL_FAIL(e, "no frame");
    const colony_field_info *fi = colony_field_find(name, e);
    if (!fi) return col_err_push(e, __func__, __LINE__);
    const col_frame *fr = &frame->fr;
    const void *d = col_frame_field(fr, fi->field);
    if (!d && fr->n > 0)
        return COL_FAIL(e, "frame %zu has no '%s': the run did not store it ([output] fields)", fr->index, name);
    out->data = d, out->type = fi->type, out->n = fr->n, out->width = (size_t)fi->width, out->units = fi->units;
    return 0;
}

void colony_frame_free(colony_frame *fr)
{
    if (!fr) return;
    col_frame_free(&fr->fr);
    free(fr);
}

const col_frame *colony_frame_col(const colony_frame *fr) { return fr ? &fr->fr : NULL; }
