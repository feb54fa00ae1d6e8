/* The public simulation handle (include/colony.h): a scene and the run driver's runner (api/run.c), so that a
 * program's run is `colony run`'s, cut into as many advances as it likes. */
#include "api.h"
#include "sim/outfile.h"
#include "run.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

struct colony_sim {
    col_scene sc;          /* owned: the runner points into it */
    col_runner *run;
    char *output;
    int (*on_frame)(const colony_sim *sim, void *ctx, col_err *e);
    void *on_frame_ctx;
    int64_t rates_step;    /* the step whose rates the state holds (velocity, overlap, growth), -1: none */
    double *buf[COL_NCELLFIELDS]; /* pairs interleaved for colony_cells, n x 2 */
    size_t cap[COL_NCELLFIELDS];
};

/* the runner calls back with its col_sim: the program gets its handle, and the frame's rates are current */
static int frame_adapter(const col_sim *s, void *ctx, col_err *e)
{
    colony_sim *sim = ctx;
    sim->rates_step = s->step;
    return sim->on_frame(sim, sim->on_frame_ctx, e);
}

static int open_scene(colony_sim **out, colony_sim *sim, const colony_options *o, const char *restart, long frame,
                      col_err *e)
{
    const colony_options none = {0};
    if (!o) o = &none;
    sim->rates_step = -1;
    if (o->output && !(sim->output = strdup(o->output))) {
        colony_close(sim, NULL);
        return COL_FAIL(e, "out of memory");
    }
    col_run_opts ro = {.out_path = sim->output, .report = o->report, .interrupt = o->interrupt,
                       .restart = restart, .restart_frame = frame, .threads = o->threads > 0 ? o->threads : 0,
                       .threads_from = o->threads_from};
    if (o->on_frame) {
        sim->on_frame = o->on_frame, sim->on_frame_ctx = o->on_frame_ctx;
        ro.on_frame = frame_adapter, ro.on_frame_ctx = sim;
    }
    if (col_runner_open(&sim->run, &sim->sc, &ro, e)) {
        const int status = e->status;
        if (sim->run) {
            col_err ignored;
            col_runner_close(sim->run, NULL, &ignored); /* its file records the error */
            sim->run = NULL;
        }
        colony_close(sim, NULL);
        e->status = status;
        return col_err_push(e, __func__, __LINE__);
    }
    *out = sim;
    return 0;
}

int colony_open_text(colony_sim **out, const char *name, const char *text, const colony_options *o, col_err *e)
{
    *out = NULL;
    COL_TRY(e, col_init(e));
    colony_sim *sim = calloc(1, sizeof *sim);
    if (!sim) return COL_FAIL(e, "out of memory");
    if (col_scene_load_text(&sim->sc, name, text, NULL, o ? (char *const *)o->sets : NULL, o ? o->nsets : 0, e)) {
        free(sim);
        if (!e->status) e->status = 2;
        return col_err_push(e, __func__, __LINE__);
    }
    COL_TRY(e, open_scene(out, sim, o, NULL, 0, e));
    return 0;
}

int colony_open(colony_sim **out, const char *scene, const colony_options *o, col_err *e)
{
    *out = NULL;
    if (!scene) return COL_FAIL(e, "no scene: a file's path or a scene's INI text");
    if (strchr(scene, '\n')) COL_TRY(e, colony_open_text(out, o && o->scene_name ? o->scene_name : "<text>", scene, o, e));
    else {
        COL_TRY(e, col_init(e));
        colony_sim *sim = calloc(1, sizeof *sim);
        if (!sim) return COL_FAIL(e, "out of memory");
        if (col_scene_load(&sim->sc, scene, o ? (char *const *)o->sets : NULL, o ? o->nsets : 0, e)) {
            free(sim);
            if (!e->status) e->status = 2;
            return col_err_push(e, __func__, __LINE__);
        }
        COL_TRY(e, open_scene(out, sim, o, NULL, 0, e));
    }
    return 0;
}

int colony_restart(colony_sim **out, const char *run, long frame, const colony_options *o, col_err *e)
{
    *out = NULL;
    COL_TRY(e, col_init(e));
    colony_sim *sim = calloc(1, sizeof *sim);
    if (!sim) return COL_FAIL(e, "out of memory");
    /* the scene's name in messages and in the continuation's file, as colony run --restart's */
    char *name = o && o->scene_name ? strdup(o->scene_name) : col_str_cat(run, "[scene_source]");
    if (!name) {
        free(sim);
        return COL_FAIL(e, "out of memory");
    }
    const int lrc = col_scene_load_run(&sim->sc, run, name, o ? (char *const *)o->sets : NULL, o ? o->nsets : 0, e);
    free(name); /* the scene keeps its own copy */
    if (lrc) {
        free(sim);
        if (!e->status) e->status = 2;
        return col_err_push(e, __func__, __LINE__);
    }
    COL_TRY(e, open_scene(out, sim, o, run, frame, e));
    return 0;
}

static int advance(colony_sim *sim, col_until until, double value, col_err *e)
{
    if (!sim || !sim->run) return COL_FAIL(e, "the simulation is not open");
    COL_TRY(e, col_runner_advance(sim->run, until, value, e));
    return 0;
}

int colony_run(colony_sim *sim, col_err *e) { return advance(sim, COL_UNTIL_STOP, 0, e); }

int colony_advance(colony_sim *sim, double t, col_err *e)
{
    if (!isfinite(t)) return COL_FAIL(e, "colony_advance: t = %g: expected a finite time", t);
    return advance(sim, COL_UNTIL_T, t, e);
}

int colony_step(colony_sim *sim, long n, col_err *e)
{
    if (n < 0) return COL_FAIL(e, "colony_step: n = %ld: expected a number of steps >= 0", n);
    return advance(sim, COL_UNTIL_STEPS, (double)n, e);
}

const char *colony_stopped(const colony_sim *sim) { return sim && sim->run ? col_runner_stopped(sim->run) : NULL; }

void colony_observe(const colony_sim *sim, colony_state *st)
{
    memset(st, 0, sizeof *st);
    if (!sim || !sim->run) return;
    const col_sim *s = col_runner_sim_const(sim->run);
    const int channel = s->geometry == COL_GEOM_CHANNEL;
    st->t = s->t, st->steps = s->step, st->dt = s->dt, st->n = s->n, st->active = col_count_active(s);
    st->channel = channel;
    st->size = channel ? col_length_L(s) : col_radius_R(s);
    st->chi = col_chi(s->theta1);
    st->size_chi = st->size / st->chi;
    st->area = col_area(s);
    st->theta1 = s->theta1, st->theta2 = s->theta2;
    st->width = channel ? s->width : 0;
    st->beta = sim->sc.has_medium ? sim->sc.beta : NAN;
    st->wall_seconds = col_runner_wall(sim->run);
}

/* the col_sim member(s) of field f */
static void members(const col_sim *s, int f, const void **a, const void **b)
{
    *a = *b = NULL;
    switch (f) {
#define M1(m, ...)                                                                                 \
    case COL_CF_##m: *a = s->m; break;
#define M2(m, m2, ...)                                                                             \
    case COL_CF_##m: *a = s->m, *b = s->m2; break;
        COL_CELL_FIELDS(M1, M2)
#undef M1
#undef M2
    default: break;
    }
}

int colony_get(const colony_sim *sim, const char *name, char *value, size_t n, col_err *e)
{
    if (!sim) return COL_FAIL(e, "the simulation is not open");
    if (!name || !value || n == 0) return COL_FAIL(e, "colony_get: a name and a buffer are needed");
    COL_TRY(e, col_scene_get(&sim->sc, name, value, n, e));
    return 0;
}

const char *colony_scene_text(const colony_sim *sim) { return sim ? sim->sc.text : NULL; }

int colony_cells(const colony_sim *csim, const char *name, colony_array *out, col_err *e)
{
    colony_sim *sim = (colony_sim *)csim; /* the rates and the interleaved pairs are a cache of the state */
    memset(out, 0, sizeof *out);
    if (!sim || !sim->run) return COL_FAIL(e, "the simulation is not open");
    const colony_field_info *fi = colony_field_find(name, e);
    if (!fi) return col_err_push(e, __func__, __LINE__);
    col_sim *s = col_runner_sim(sim->run);
    const int rate = fi->frames != COL_FRAMES_ALWAYS; /* velocity, overlap, growth: rates of the state */
    if (rate && sim->rates_step != s->step) {
        /* a quiet evaluation: the run's list and order stay, so it goes on as without this read */
        COL_TRY(e, col_forces_quiet(s, e));
        sim->rates_step = s->step;
    }
    const void *a, *b;
    members(s, fi->field, &a, &b);
    out->type = fi->type, out->n = s->n, out->width = (size_t)fi->width, out->units = fi->units;
    if (fi->width == 1) {
        out->data = a;
        return 0;
    }
    double **buf = &sim->buf[fi->field];
    if (sim->cap[fi->field] < s->n) {
        double *nb = realloc(*buf, (s->n ? s->n : 1) * 2 * sizeof **buf);
        if (!nb) return COL_FAIL(e, "out of memory for %zu cells' %s", s->n, name);
        *buf = nb, sim->cap[fi->field] = s->n;
    }
    const double *x = a, *y = b;
    for (size_t i = 0; i < s->n; i++) (*buf)[2 * i] = x[i], (*buf)[2 * i + 1] = y[i];
    out->data = *buf;
    return 0;
}

int colony_write_frame(colony_sim *sim, col_err *e)
{
    if (!sim || !sim->run) return COL_FAIL(e, "the simulation is not open");
    COL_TRY(e, col_runner_frame(sim->run, e));
    sim->rates_step = col_runner_sim(sim->run)->step;
    return 0;
}

int colony_write_restart(colony_sim *sim, col_err *e)
{
    if (!sim || !sim->run) return COL_FAIL(e, "the simulation is not open");
    COL_TRY(e, col_runner_checkpoint(sim->run, e));
    return 0;
}

int colony_save(colony_sim *sim, const char *path, col_err *e)
{
    if (!sim || !sim->run) return COL_FAIL(e, "the simulation is not open");
    if (!path || !*path) return COL_FAIL(e, "colony_save: no path");
    if (sim->output && !strcmp(path, sim->output))
        return COL_FAIL(e, "%s is this simulation's output: save to another file", path);
    COL_TRY(e, col_runner_save(sim->run, path, e));
    sim->rates_step = col_runner_sim(sim->run)->step;
    return 0;
}

int colony_close(colony_sim *sim, col_err *e)
{
    if (!sim) return 0;
    int rc = 0;
    if (sim->run) {
        col_err local;
        rc = col_runner_close(sim->run, NULL, e ? e : &local);
    }
    col_scene_free(&sim->sc);
    for (int f = 0; f < COL_NCELLFIELDS; f++) free(sim->buf[f]);
    free(sim->output);
    free(sim);
    return rc;
}

int colony_frame_of_sim(const colony_sim *sim, col_frame *fr, col_err *e)
{
    memset(fr, 0, sizeof *fr);
    colony_state st;
    colony_observe(sim, &st);
    fr->t = st.t, fr->n = st.n;
    fr->theta1 = st.theta1, fr->theta2 = st.theta2, fr->width = st.width, fr->channel = st.channel, fr->beta = st.beta;
    colony_array pos, vel, rad, typ, id, clone, ovl, gen, gro;
    if (colony_cells(sim, "position", &pos, e) || colony_cells(sim, "velocity", &vel, e) ||
        colony_cells(sim, "radius", &rad, e) || colony_cells(sim, "type", &typ, e) || colony_cells(sim, "id", &id, e) ||
        colony_cells(sim, "clone", &clone, e) || colony_cells(sim, "overlap", &ovl, e) ||
        colony_cells(sim, "generation", &gen, e) || colony_cells(sim, "growth", &gro, e))
        return col_err_push(e, __func__, __LINE__);
    fr->position = (double *)pos.data, fr->velocity = (double *)vel.data, fr->radius = (double *)rad.data;
    fr->type = (uint8_t *)typ.data, fr->id = (int64_t *)id.data, fr->clone = (int64_t *)clone.data;
    fr->overlap = (double *)ovl.data, fr->generation = (int32_t *)gen.data, fr->growth = (double *)gro.data;
    fr->scene = sim->sc.text;
    return 0;
}
