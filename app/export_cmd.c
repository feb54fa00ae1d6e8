/* colony export: a run's frames in the text formats particle viewers and codes read: extended XYZ (OVITO,
 * ASE, VMD) and LAMMPS text dumps (LAMMPS read_dump and rerun, OVITO). Lengths in a, times in t*, the plane
 * z = 0. */
#include "app.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <strings.h>

static void usage(FILE *f)
{
    fprintf(f,
            "usage: colony export RUN.h5 --format extxyz|lammps-dump|lammps-data|xdmf [--frames LIST] -o OUT [--force]\n"
            "\n"
            "Write a run's stored frames as text for particle tools, one block a frame, every number exact\n"
            "(%%.17g): positions and radii in a (the plane z = 0), times in t*.\n"
            "  extxyz       extended XYZ (OVITO, ASE, VMD): a Properties= header naming every column (species C\n"
            "               for active cells and Ar for passive particles, pos, radius, type 0 active / 1 passive,\n"
            "               id, clone, and the run's stored fields: velocity, overlap, generation, growth; with\n"
            "               the velocity also masses = 1 and momenta = the velocity, so that ASE's\n"
            "               atoms.get_velocities() is it), Time=, and for a channel Lattice= with pbc=\"T F F\"\n"
            "  lammps-dump  a LAMMPS text dump: ITEM: TIMESTEP (the run's step), NUMBER OF ATOMS, BOX BOUNDS\n"
            "               (a channel pp ff pp, else ff ff pp), ATOMS id type x y z radius ... with LAMMPS'\n"
            "               conventions: id = the cell's id + 1, type = 1 active, 2 passive. read_dump takes the\n"
            "               TIMESTEP, which this command prints for each frame it writes; it reads no radius\n"
            "  lammps-data  one frame (--frames K; default the last) as a LAMMPS data file that read_data loads\n"
            "               with: units lj, dimension 2, atom_style sphere, boundary p f p (a channel: x periodic\n"
            "               over its width, the box's x its width) or f f p (free); Atoms id type diameter density\n"
            "               x y z (diameter 2 a_i, density 1), Velocities id vx vy vz wx wy wz when stored\n"
            "  xdmf         OUT.xmf for ParaView, VisIt and meshio, and OUT.xmf.hdf5: views of the run's frames\n"
            "               (HDF5 virtual datasets, nothing copied) as a time series of point sets with radius,\n"
            "               type, id, clone and the stored fields; keep it beside the run (colony run writes\n"
            "               RUN.xmf by default); --frames does not apply\n"
            "\n"
            "  --frames LIST  frames to write: all (default), or indices and ranges, e.g. 0,10:20,-1 (negative\n"
            "                 from the end, ranges inclusive)\n"
            "  -o OUT         the output file (written as OUT.part, renamed when complete); never the run, nor\n"
            "                 for xdmf is OUT.hdf5\n"
            "  --force        replace an existing OUT (without it an existing file is refused, exit 2; an\n"
            "                 XDMF colony wrote is replaced)\n");
}


/* The columns after the fixed ones (position, radius, type, id, clone): every other field frames may hold
 * (COL_CELL_FIELDS), when the run stored it, in the table's order; a pair as three columns (z = 0). */
enum { K_F64, K_I64, K_I32, K_U8, K_U16 };
typedef struct extra_field {
    int f;           /* COL_CF_* */
    const char *name;
    int width, kind;
    unsigned frames; /* 0: frames never hold it */
} extra_field;
#define EX1(m, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) {COL_CF_##m, #ds, 1, K_##kind, frames},
#define EX2(m, m2, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) {COL_CF_##m, #ds, 2, K_##kind, frames},
static const extra_field EXTRA[] = {COL_CELL_FIELDS(EX1, EX2)};
#undef EX1
#undef EX2
enum { NEXTRA = sizeof EXTRA / sizeof *EXTRA };

static int extra(const col_frame *fr, int q)
{
    const int f = EXTRA[q].f;
    return EXTRA[q].frames && f != COL_CF_x && f != COL_CF_a && f != COL_CF_type && f != COL_CF_id &&
           f != COL_CF_clone && col_frame_field(fr, f);
}

/* extxyz's ":name:R:3" (LAMMPS: " vx vy vz" for velocity, " name_x name_y name_z" for another pair, " name") */
static void extra_header(FILE *f, const col_frame *fr, int lammps)
{
    for (int q = 0; q < NEXTRA; q++) {
        if (!extra(fr, q)) continue;
        const extra_field *x = &EXTRA[q];
        if (!lammps) fprintf(f, ":%s:%c:%d", x->name, x->kind == K_F64 ? 'R' : 'I', x->width > 1 ? 3 : 1);
        else if (x->f == COL_CF_vx) fprintf(f, " vx vy vz");
        else if (x->width > 1) fprintf(f, " %s_x %s_y %s_z", x->name, x->name, x->name);
        else fprintf(f, " %s", x->name);
    }
}

static void extra_values(FILE *f, const col_frame *fr, size_t i)
{
    for (int q = 0; q < NEXTRA; q++) {
        if (!extra(fr, q)) continue;
        const extra_field *x = &EXTRA[q];
        const void *d = col_frame_field(fr, x->f);
        for (int c = 0; c < x->width; c++) {
            const size_t k = i * (size_t)x->width + (size_t)c;
            switch (x->kind) {
            case K_F64: fprintf(f, " %.17g", ((const double *)d)[k]); break;
            case K_I64: fprintf(f, " %lld", (long long)((const int64_t *)d)[k]); break;
            case K_I32: fprintf(f, " %d", ((const int32_t *)d)[k]); break;
            case K_U8: fprintf(f, " %d", ((const uint8_t *)d)[k]); break;
            default: fprintf(f, " %d", ((const uint16_t *)d)[k]); break;
            }
        }
        if (x->width > 1) fprintf(f, " 0");
    }
}

static void extxyz_frame(FILE *f, const col_frame *fr)
{
    fprintf(f, "%zu\n", fr->n);
    if (fr->channel) {
        double ymax = 1;
        for (size_t i = 0; i < fr->n; i++) ymax = fmax(ymax, fr->position[2 * i + 1] + fr->radius[i]);
        fprintf(f, "Lattice=\"%.17g 0 0 0 %.17g 0 0 0 1\" pbc=\"T F F\" ", fr->width, ymax);
    } else {
        fprintf(f, "pbc=\"F F F\" ");
    }
    /* species: a chemical symbol each (ASE takes no other), C for the cells, Ar (inert) for the passive medium */
    fprintf(f, "Properties=species:S:1:pos:R:3:radius:R:1:type:I:1:id:I:1:clone:I:1%s",
            fr->velocity ? ":masses:R:1:momenta:R:3" : "");
    extra_header(f, fr, 0);
    fprintf(f, " Time=%.17g frame=%zu theta1=%.17g theta2=%.17g units=\"length a, time t*\"\n", fr->t, fr->index,
            fr->theta1, fr->theta2);
    for (size_t i = 0; i < fr->n; i++) {
        fprintf(f, "%s %.17g %.17g 0 %.17g %d %lld %lld", fr->type[i] == COL_ACTIVE ? "C" : "Ar", fr->position[2 * i],
                fr->position[2 * i + 1], fr->radius[i], fr->type[i], (long long)(fr->id ? fr->id[i] : (int64_t)i),
                (long long)(fr->clone ? fr->clone[i] : -1));
        if (fr->velocity) fprintf(f, " 1 %.17g %.17g 0", fr->velocity[2 * i], fr->velocity[2 * i + 1]);
        extra_values(f, fr, i);
        fputc('\n', f);
    }
}

/* A LAMMPS box about a frame's discs, widened by margin (a fraction of its extent, at least of 1 a): a channel's x
 * is its periodic width and its y starts at the wall */
static void lammps_box(const col_frame *fr, double margin, double *x0, double *x1, double *y0, double *y1)
{
    *x0 = *y0 = INFINITY, *x1 = *y1 = -INFINITY;
    for (size_t i = 0; i < fr->n; i++) {
        const double r = fr->radius[i];
        *x0 = fmin(*x0, fr->position[2 * i] - r), *x1 = fmax(*x1, fr->position[2 * i] + r);
        *y0 = fmin(*y0, fr->position[2 * i + 1] - r), *y1 = fmax(*y1, fr->position[2 * i + 1] + r);
    }
    if (fr->n == 0) *x0 = *y0 = -1, *x1 = *y1 = 1;
    const double m = margin * fmax(1, fmax(*x1 - *x0, *y1 - *y0));
    *x0 -= m, *x1 += m, *y0 -= m, *y1 += m;
    if (fr->channel) *x0 = 0, *x1 = fr->width, *y0 = fmin(*y0, 0);
}

static void dump_frame(FILE *f, const col_frame *fr, long long step)
{
    double x0, x1, y0, y1;
    lammps_box(fr, 0, &x0, &x1, &y0, &y1);
    fprintf(f, "ITEM: TIMESTEP\n%lld\nITEM: NUMBER OF ATOMS\n%zu\n", step, fr->n);
    fprintf(f, "ITEM: BOX BOUNDS %s\n%.17g %.17g\n%.17g %.17g\n-0.5 0.5\n", fr->channel ? "pp ff pp" : "ff ff pp", x0, x1,
            y0, y1);
    fprintf(f, "ITEM: ATOMS id type x y z radius clone");
    extra_header(f, fr, 1);
    fputc('\n', f);
    for (size_t i = 0; i < fr->n; i++) {
        fprintf(f, "%lld %d %.17g %.17g 0 %.17g %lld", (long long)(fr->id ? fr->id[i] : (int64_t)i) + 1, fr->type[i] + 1,
                fr->position[2 * i], fr->position[2 * i + 1], fr->radius[i], (long long)(fr->clone ? fr->clone[i] : -1));
        extra_values(f, fr, i);
        fputc('\n', f);
    }
}

/* One frame as a LAMMPS data file (atom_style sphere, 2-D): read_data takes it under dimension 2 with the
 * boundary the header names */
static void data_frame(FILE *f, const col_frame *fr, long long step, const char *run)
{
    double x0, x1, y0, y1;
    lammps_box(fr, 1e-6, &x0, &x1, &y0, &y1); /* a margin: LAMMPS wants every atom strictly inside a non-periodic box */
    fprintf(f, "LAMMPS data file from colony: %s frame %zu, t = %.17g t*, step %lld (units lj: lengths a, times t*; "
               "read with dimension 2, atom_style sphere, boundary %s)\n\n", run, fr->index, fr->t, step,
            fr->channel ? "p f p" : "f f p");
    fprintf(f, "%zu atoms\n2 atom types\n\n%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\n", fr->n, x0, x1, y0,
            y1);
    fprintf(f, "Atoms # sphere\n\n");
    for (size_t i = 0; i < fr->n; i++)
        fprintf(f, "%lld %d %.17g 1 %.17g %.17g 0\n", (long long)(fr->id ? fr->id[i] : (int64_t)i) + 1, fr->type[i] + 1,
                2 * fr->radius[i], fr->position[2 * i], fr->position[2 * i + 1]);
    if (fr->velocity) {
        fprintf(f, "\nVelocities\n\n");
        for (size_t i = 0; i < fr->n; i++)
            fprintf(f, "%lld %.17g %.17g 0 0 0 0\n", (long long)(fr->id ? fr->id[i] : (int64_t)i) + 1, fr->velocity[2 * i],
                    fr->velocity[2 * i + 1]);
    }
}

int colony_cmd_export(int argc, char **argv)
{
    static const char *const formats[] = {"extxyz", "lammps-dump", "xdmf", "lammps-data", NULL};
    const char *run = NULL, *out = NULL, *frames = NULL;
    int format = -1, force = 0;
    colony_opts o;
    colony_opts_init(&o, "colony export", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            usage(stdout);
            return 0;
        } else if (colony_opt(&o, "--output", "-o")) out = colony_opt_str(&o);
        else if (colony_opt(&o, "--format", NULL)) format = colony_opt_choice(&o, formats);
        else if (colony_opt(&o, "--frames", NULL)) frames = colony_opt_str(&o);
        else if (colony_opt(&o, "--force", NULL)) force = 1;
        else if (!colony_opt_operand(&o, &run, 1, "run")) colony_opt_unknown(&o);
    }
    if (o.err) return 2;
    if (!run || !out || format < 0) {
        fprintf(stderr, "colony export: %s\n", !run ? "no run file" : !out ? "-o OUT is required" : "--format is required");
        fprintf(stderr, "usage: colony export RUN.h5 --format extxyz|lammps-dump|lammps-data|xdmf [--frames LIST] -o OUT [--force]\n");
        return 2;
    }
    if (colony_check_in("colony export", &run, 1)) return 2;
    if (format == 2 ? colony_xdmf_check("colony export", out, force, &run, 1)
                    : colony_check_out("colony export", out, force, COLONY_OUT_DATA, &run, 1))
        return 2;
    if (format == 2) {
        col_err xe = {0};
        if (frames && strcmp(frames, "all")) {
            fprintf(stderr, "colony export: --frames goes with extxyz, lammps-dump and lammps-data (the XDMF describes every frame)\n");
            return 2;
        }
        colony_remove_parts_on_signal();
        if (col_h5_write_xdmf(run, out, &xe)) {
            col_err_print(&xe, "colony export");
            return xe.status ? xe.status : 1;
        }
        fprintf(stderr, "colony: %s -> %s and %s.hdf5 (views of the run's frames)\n", run, out, out);
        return 0;
    }
    col_err e = {0};
    col_h5_reader *rd = NULL;
    double *steps = NULL; /* the steps come from the reader's checked index */
    if (col_h5_reader_open(&rd, run, &e)) {
        col_h5_reader_close(rd);
        return colony_fail(&e, "colony export"); /* 2: not a run (e.status), as render and movie */
    }
    const size_t nf = col_h5_reader_nframes(rd);
    unsigned char *mask = calloc(nf + 1, 1);
    char why[256];
    if (!frames) frames = format == 3 ? "-1" : "all"; /* a data file is one configuration: by default the last */
    if (!mask || colony_parse_frames(frames, nf, mask, why, sizeof why)) {
        fprintf(stderr, "colony export: --frames %s: %s\n", frames, mask ? why : "out of memory");
        free(mask), free(steps);
        col_h5_reader_close(rd);
        return 2;
    }
    size_t chosen = 0;
    for (size_t k = 0; k < nf; k++) chosen += mask[k];
    if (!chosen || (format == 3 && chosen > 1)) {
        fprintf(stderr, "colony export: --frames %s: %s\n", frames,
                chosen ? "a LAMMPS data file holds one frame: choose one (--frames K; default the last)" : "no frame chosen");
        free(mask), free(steps);
        col_h5_reader_close(rd);
        return 2;
    }
    col_out co;
    if (col_out_begin(&co, out, NULL, &e)) {
        col_err_print(&e, "colony export");
        free(mask), free(steps);
        col_h5_reader_close(rd);
        return e.status ? e.status : 1;
    }
    const char *part = co.part;
    colony_remove_parts_on_signal();
    FILE *f = fopen(part, "w");
    int rc = 0;
    size_t written = 0;
    if (!f) rc = COL_FAIL(&e, "cannot write %s: %s", part, strerror(errno));
    for (size_t k = 0; !rc && k < nf; k++) {
        if (!mask[k]) continue;
        col_frame fr;
        if (col_h5_reader_frame(rd, (long)k, &fr, &e)) {
            rc = -1;
            break;
        }
        const long long st = col_h5_reader_step(rd, k), step = st >= 0 ? st : (long long)k;
        if (format == 0) extxyz_frame(f, &fr);
        else if (format == 3) data_frame(f, &fr, step, run);
        else dump_frame(f, &fr, step);
        if (format == 1 && chosen <= 8) /* read_dump names a frame by its TIMESTEP, the run's step */
            fprintf(stderr, "colony: frame %zu (t = %.6g): TIMESTEP %lld (LAMMPS: read_dump %s %lld x y ...)\n", k, fr.t, step,
                    out, step);
        col_frame_free(&fr);
        written++;
        if (ferror(f)) rc = COL_FAIL(&e, "cannot write %s", part);
    }
    if (f && (fclose(f) != 0) && !rc) rc = COL_FAIL(&e, "cannot write %s", part);
    if (rc) col_out_abort(&co);
    else rc = col_out_commit(&co, &e);
    if (rc) {
        col_err_print(&e, "colony export");
    } else {
        fprintf(stderr, "colony: %zu frame%s of %s as %s -> %s\n", written, written == 1 ? "" : "s", run, formats[format],
                out);
    }
    free(mask), free(steps);
    col_h5_reader_close(rd);
    return rc ? (e.status ? e.status : 1) : 0; /* 2: an output in the way (col_out_begin) */
}
