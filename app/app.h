/* The colony command (app/): its subcommands, their option parser and what they share. */
#ifndef COLONY_APP_H
#define COLONY_APP_H
#include "sim/analysis.h"
#include "render/render.h"
#include "api/run.h"
#include "sim/outfile.h"

/* What a command shows on stderr (app/report.c). */
typedef struct colony_terminal {
    int quiet;              /* only set-up facts and errors: no progress, warnings or summary */
    double every;           /* stderr not a terminal: a plain progress line every this many seconds (0: none) */
    double start, last;     /* the reporter's own clock (zero to start) */
} colony_terminal;
/* The reporter of the terminal: messages on stderr ("colony: ..."), and unless quiet a live progress line on a
 * terminal or a plain one every t->every seconds in a log. t must outlive the reporter. */
col_reporter colony_terminal_reporter(colony_terminal *t);
/* Print e ("PREFIX: error: ...") and return the command's exit status for it: e->status when set (2, bad input),
 * else 1 (a failure while running). */
int colony_fail(const col_err *e, const char *prefix);
/* A channel run with a passive slab whose front has passed it (more than COLONY_SLAB_PASSED of the passive particles
 * behind the front in its last frame, colony analyze fingers' infiltrated fraction): a warning on stderr that the
 * theory's slab ahead of a flat front (Eq. (11) with q_I, Eq. (12)) no longer describes it. Silent otherwise. */
void colony_slab_warning(const char *run);
#define COLONY_SLAB_PASSED 0.5 /* most of the slab behind the front: it no longer holds the front back as one layer */
/* The threads a command uses: threads (--threads) when > 0, else OMP_NUM_THREADS (OpenMP reads it), else
 * SLURM_CPUS_PER_TASK (a Slurm job's allocation), else every core. Sets OpenMP's count and returns it; *from
 * names the user's explicit choice ("--threads", "OMP_NUM_THREADS"), NULL when the count is a most (the cores
 * or the allocation), within which a run chooses by measurement. */
int colony_default_threads(int threads, const char **from);

#include <math.h>
#include <stdio.h>

/* ---------- options (app/opts.c): one parser for every command ----------
 *
 *     colony_opts o;
 *     colony_opts_init(&o, "colony movie", argc, argv);
 *     while (colony_opts_next(&o)) {
 *         if (colony_opt(&o, "--help", "-h")) return usage(stdout), 0;
 *         else if (colony_opt(&o, "--fps", NULL)) colony_opt_int(&o, &fps, 1, 240);
 *         else if (!colony_opt_operand(&o, &run, 1, "run")) colony_opt_unknown(&o);
 *     }
 *     if (o.err) return 2;
 *
 * A value is the next argument, or the text after '=' in --name=value. Every problem prints "CMD: ..." with
 * the option, the value and what was expected, sets err and ends the loop; the command then exits with 2. */
typedef struct colony_opts {
    const char *cmd;          /* "colony movie": the prefix of messages */
    int argc, k;              /* argv[k] is the current argument */
    char **argv;
    const char *arg;          /* the current argument */
    const char *name;         /* the option it matched, NULL until one does */
    const char *inline_value; /* the value of --name=value, else NULL */
    int taken;                /* a value was read for it */
    int err;                  /* a problem was reported */
} colony_opts;

void colony_opts_init(colony_opts *o, const char *cmd, int argc, char **argv);
/* Step to the next argument: 1, or 0 at the end or after a problem. */
int colony_opts_next(colony_opts *o);
/* The current argument is option name ("--output", also as --output=V) or its alias ("-o", may be NULL). */
int colony_opt(colony_opts *o, const char *name, const char *alias);
/* The current argument is not an option ("-" alone is not one). */
int colony_opt_is_operand(const colony_opts *o);
/* If it is an operand, store it in the first empty one of n slots (too many: a problem naming what) and
 * return 1; else 0. */
int colony_opt_operand(colony_opts *o, const char **slots, int n, const char *what);
/* Report the current argument as an unknown option. */
void colony_opt_unknown(colony_opts *o);
/* Report a problem: "CMD: " and the message. Returns -1. */
int colony_opts_fail(colony_opts *o, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Before a command reads: can each of the n inputs be read? If not, "CMD: cannot open INPUT: reason" is reported
 * and 1 returned (the command exits with 2). */
int colony_check_in(const char *cmd, const char *const *inputs, int n);
/* SIGINT or SIGTERM from here on removes the .parts this process made and has not finished (col_out_begin's:
 * another process's are never touched), and ends the process as the signal would (movie, render, panel, join,
 * export). */
void colony_remove_parts_on_signal(void);
/* The value readers: 0 (colony_opt_choice: the word's index; colony_opt_list: the count), or -1 after
 * reporting the problem. */
const char *colony_opt_str(colony_opts *o); /* any text; NULL after a problem */
/* an output file whose name ends in ext (".png", ".mp4", any case): the format follows the extension, so any
 * other is refused rather than written mislabelled */
const char *colony_opt_file(colony_opts *o, const char *ext);
int colony_opt_int(colony_opts *o, int *v, int lo, int hi);
int colony_opt_long(colony_opts *o, long *v, long lo, long hi);
int colony_opt_num(colony_opts *o, double *v, col_range r);
/* a frame: an index (negative from the end) or "last" (-1) */
int colony_opt_frame(colony_opts *o, long *frame);
int colony_opt_choice(colony_opts *o, const char *const *words); /* NULL-terminated */
/* a colour field of the renders: size, overlap, speed, vradial, type or clone */
int colony_opt_field(colony_opts *o, const char **field);
/* a colour map: viridis, magma, cividis, gray or diverging */
int colony_opt_cmap(colony_opts *o, const char **cmap);
enum { COLONY_SIZE_W_ALONE = 1, COLONY_SIZE_EVEN = 2 };
/* WxH, or W alone (h = 0) with COLONY_SIZE_W_ALONE; 16..8192 pixels each */
int colony_opt_size(colony_opts *o, int *w, int *h, int flags);
/* LO:HI, two numbers */
int colony_opt_pair(colony_opts *o, double pair[2]);
/* The picture options, one table for every command that draws (render, movie, panel, run --movie): the same flag
 * means the same thing everywhere. A command takes some groups; a flag of another group is refused with what it
 * is for, not ignored. */
enum {
    COLONY_PIC_IMAGE = 1, /* --color, --cmap, --range, --size, --outline, --bare, --background, --sinusoid */
    COLONY_PIC_MOVIE = 2, /* --fps, --crf, --preset, --follow */
    COLONY_PIC_FRAME = 4, /* --frame K | --at X: which stored frame */
};
typedef struct colony_picture_opts {
    unsigned groups;        /* the groups this command takes */
    const char *cmd;        /* "colony panel": named when a flag does not apply */
    const char *field;      /* --color: the colour field ("size") */
    const char *cmap;       /* --cmap: NULL for the field's default map */
    double range[2];
    const double *rangep;   /* --range: points at range, NULL for the field's default range */
    int w, h;               /* --size: 1024 (panel: the tile, 360), and 0 for the height from the colony's aspect */
    int outline, bare;      /* --outline: disc outlines; --bare: no legend, scale bar or text */
    int black;              /* --background black (default white) */
    int sinusoid;           /* --sinusoid: the front's selected mode drawn over it */
    int fps, crf;           /* --fps (10), --crf (20) */
    const char *preset;     /* --preset: x264's ("veryfast") */
    int follow;             /* --follow: the view refitted to every frame, not fixed to the final extent */
    long frame;             /* --frame: a stored frame (-1, the last) */
    double at;              /* --at: the frame whose R/chi (L/chi) is closest to this (NaN: not given) */
    const char *given;      /* the first picture option given, NULL for none */
    unsigned given_groups;  /* the groups of the options given */
    int frame_given;        /* --frame was given */
} colony_picture_opts;
colony_picture_opts colony_picture_defaults(const char *cmd, unsigned groups);
/* If the current argument is a picture option, read it into p (or report that it does not apply) and return 1;
 * else 0. */
int colony_opt_picture(colony_opts *o, colony_picture_opts *p);
/* The help lines of the groups p takes, as every command prints them. */
void colony_picture_usage(FILE *f, const colony_picture_opts *p);
/* The frame index --frame or --at picks among the frames of an open run into *frame (negative from the end, -1 the
 * last); -1 with e filled when --at is given and a frame cannot be read, else 0. */
int colony_picture_frame(const colony_picture_opts *p, col_h5_reader *rd, long *frame, col_err *e);
/* printf to stdout for JSON: a "key": value whose value prints as nan or inf (either sign) becomes null (JSON has
 * neither); for the --json outputs of analyze and theory. At most 4 KiB a call. */
void colony_json_printf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* v as a JSON string on stdout (quoted, escaped), or null for NULL */
void colony_json_str(const char *v);
/* A --frames LIST ("all", or indices and inclusive ranges, negative from the end: "0,10:20,-1") into mask[nf]
 * (1 for each frame named); 0, or -1 with why naming the token that is wrong. */
int colony_parse_frames(const char *spec, size_t nf, unsigned char *mask, char *why, size_t n);
/* min..max comma-separated numbers within r (or "0" for none when zero_ok) into v */
int colony_opt_list(colony_opts *o, double *v, int min, int max, col_range r, int zero_ok);
#define COLONY_ANY ((col_range){-INFINITY, INFINITY, 1, 1})
#define COLONY_POSITIVE ((col_range){0, INFINITY, 0, 0})
#define COLONY_NONNEG ((col_range){0, INFINITY, 1, 0})

/* ---------- commands ---------- */

/* Exit statuses of colony run (and of a sweep's runs, recorded in its manifest); docs/running.md, "Batch runs". */
enum {
    COLONY_EXIT_DONE = 0,       /* a stop condition of the scene */
    COLONY_EXIT_FAILED = 1,     /* a runtime error: /run/status says which */
    COLONY_EXIT_USAGE = 2,      /* bad usage, scene or input, or an existing output without --force */
    COLONY_EXIT_WALL_TIME = 75, /* stopped by [run] wall_time (EX_TEMPFAIL): continue with --restart */
    COLONY_EXIT_SIGNAL = 128,   /* + the signal: interrupted (SIGINT 130, SIGTERM 143) */
};

/* ---------- outputs (app/output.c): every file a command writes, under sim/outfile.h's rules ---------- */

/* What an output is: the kinds colony recognises as its own (which it may write again without --force) */
typedef enum colony_kind {
    COLONY_OUT_DATA,      /* a run, a joined run, an export: replaced only with --force */
    COLONY_OUT_PNG,       /* a picture: a colony PNG is replaced, another file needs --force */
    COLONY_OUT_MP4,       /* a movie: likewise */
    COLONY_OUT_XMF,       /* an XDMF file: likewise */
    COLONY_OUT_COMPANION  /* an XDMF file's XMF.hdf5: colony's when its XMF is */
} colony_kind;
/* Before a command writes path: not one of the n inputs, and not an existing file unless force or colony's own
 * of that kind. If not, "CMD: why" is reported and 1 returned (the command exits with 2). */
int colony_check_out(const char *cmd, const char *path, int force, colony_kind kind, const char *const *inputs, int n);
/* A PNG written as PATH.part and renamed over path when complete. */
int colony_png_out(const char *path, const colr_image *im, const char *const *keys, const char *const *values, int n,
                   col_err *e);
/* A movie written as PATH.part, renamed over path by colony_movie_close. */
typedef struct colony_movie {
    colr_mp4 *mp4;
    col_out out;
} colony_movie;
int colony_movie_open(colony_movie *m, const char *path, int w, int h, const colony_picture_opts *pic, col_err *e);
int colony_movie_add(colony_movie *m, const colr_image *im, col_err *e);
int colony_movie_close(colony_movie *m, col_err *e);
void colony_movie_abort(colony_movie *m); /* a movie not finished: removed, an earlier one of that name stays */
/* RUN.xmf for RUN.h5 (.hdf5, .he5; another name: NAME.xmf, never the run itself), allocated. */
char *colony_xmf_name(const char *run);
/* 1 when XMF.hdf5 is colony's: its XMF is. */
int colony_companion_is_ours(const char *companion);
/* Before a run renders into DIR (--frames): every frame_*.png there colony's own (or force), DIR a folder. */
int colony_check_frames_dir(const char *cmd, const char *dir, int force);
/* Before a command writes XMF and XMF.hdf5: colony_check_out of both. */
int colony_xdmf_check(const char *cmd, const char *xmf, int force, const char *const *inputs, int n);

/* colony run SCENE ... (app/run_cmd.c) */
int colony_cmd_run(int argc, char **argv);
/* colony sweep FILE -o DIR: a grid of runs (app/sweep/sweep_cmd.c) */
int colony_cmd_sweep(int argc, char **argv);
/* colony join: one file from a run and its continuations (app/join_cmd.c) */
int colony_cmd_join(int argc, char **argv);
/* colony export RUN.h5 --format F -o OUT (app/export_cmd.c) */
int colony_cmd_export(int argc, char **argv);
/* RUN.xmf and RUN.xmf.hdf5 (colony_xmf_name) beside RUN.h5: its frames for ParaView, VisIt and meshio; *xmf the
 * .xmf's name (allocated, the caller frees it). What colony run, colony join and a sweep's runs write when they
 * end. 0; 1 (e says why: a warning) when a file of those names is in the way (not colony's, and not force);
 * -1 on an error. */
int colony_xdmf_beside(const char *run, int force, char **xmf, col_err *e);
/* colony render RUN.h5 ... */
int colony_cmd_render(int argc, char **argv);
/* colony movie RUN.h5 ... */
int colony_cmd_movie(int argc, char **argv);
/* colony analyze RUN.h5 WHAT [options] */
int colony_cmd_analyze(int argc, char **argv);
/* colony theory WHAT [options] */
int colony_cmd_theory(int argc, char **argv);
/* colony panel RUN.h5... -o OUT.png */
int colony_cmd_panel(int argc, char **argv);
/* Colour values of a frame's cells for FIELD (size, overlap, speed, vradial: value; type, clone: rgb).
 * Returns 0 for values (with their default range and map), 1 for explicit colours, -1 on error. */
int colony_field_values(const col_frame *fr, const char *field, float *value, unsigned char *rgb, double *lo,
                        double *hi, const char **cmap, col_err *e);
/* The colours of the categorical fields: a particle type's (active green, passive grey), and the index into
 * colr_palette of a clone's (its founder's id mod 10: neighbours in a row, or in a disc of up to 19, differ). */
void colony_type_rgb(int type, unsigned char rgb[3]);
int colony_clone_colour(int64_t clone);
/* A frame's cells as discs with their colours and style, buffers reused from frame to frame. */
typedef struct colony_discset {
    float *buf;             /* x, y, r, value: 4 n floats */
    unsigned char *rgb;     /* 3 n */
    size_t cap;
    colr_discs d;
    colr_style st;          /* map, range, white background, dark outline colour */
    int categorical;        /* the field gives colours (type, clone), not values */
    size_t below, above;    /* values outside the colour range (clipped to its ends) */
} colony_discset;
/* Fill ds for FIELD of fr: the field's range unless range (lo, hi) is given, the map cmap_name or the field's
 * default, an outline of outline_px pixels. -1 with e filled on a bad field or map. */
int colony_discset_fill(colony_discset *ds, const col_frame *fr, const char *field, const char *cmap_name,
                        const double *range, float outline_px, col_err *e);
void colony_discset_free(colony_discset *ds);
/* A frame drawn as colony render draws it (app/decorate.c): the height from the colony's aspect when pic->h is 0 (both sizes made
 * even, into pic), the discs coloured by pic->field, the view fitted, the legend and scale bar unless bare, the
 * front's mode with pic->sinusoid (*sinusoid_rc 1: the front has none). *c is created unless given (a context of
 * pic's size); im is allocated; the caller frees c, im and ds. */
int colony_picture_draw(const col_frame *fr, colony_picture_opts *pic, colr_ctx **c, colr_image *im, colony_discset *ds,
                        colr_view *v, int *sinusoid_rc, col_err *e);
/* World rectangle showing the whole frame in a w x h image (channel: the full periodic width). */
void colony_fit_view(const col_frame *fr, int w, int h, colr_view *v);
void colony_fit_view_inner(const col_frame *fr, int w, int h, colr_view *v);
/* The same, keeping bands of top and bottom pixels free of discs (for the text, legend and scale bar). */
void colony_fit_view_bands(const col_frame *fr, int w, int h, int top, int bottom, colr_view *v);
/* Font size of the overlays for an image of height h; the bands are 2 (top) and 5 (bottom) of these (the legend with its title and ticks fits the bottom one). */
int colony_band_px(int h);
/* Time and R/chi (or L/chi), the field's legend (its clipped ends marked: colr_legend's extend), a scale bar in
 * a and chi and a channel's wall, drawn on im. */
int colony_decorate(colr_image *im, const col_frame *fr, const char *field, const colony_discset *ds, const colr_view *v,
                    col_err *e);
/* A channel's wall (y = 0) as a bar across the width, when the view shows it: dark on a light background bg,
 * light on a dark one. */
void colony_draw_wall(colr_image *im, const col_frame *fr, const colr_view *v, const unsigned char bg[3]);
/* The keys of a categorical field's legend (type, clone): up to 12 colours (rgb, 3 each), labels and the title;
 * returns their number. Clones: one key per founder present when at most 10 with distinct colours, else the ten
 * colours as founder id mod 10 (also when fr is NULL); a passive key when fr has passive particles (fr NULL:
 * when passive is set). */
size_t colony_legend_keys(const col_frame *fr, int passive, const char *field, unsigned char *rgb, char (*lab)[24],
                          const char **title);
/* The front's selected Fourier mode (colony analyze fingers) drawn over it as a sinusoid (the paper's Fig. 4b):
 * mean + A cos(2 pi m x / span - phi) over the width (channel) or about the centroid (free). Returns 1 when
 * the front has no selected mode (nothing drawn), 0 when drawn, -1 on error. */
int colony_draw_front_mode(colr_image *im, const col_frame *fr, const colr_view *v, col_err *e);
/* Image height for width w from the frame's aspect (channel: the whole width), between w/4 and 2w. */
int colony_default_height(const col_frame *fr, int w);
/* The scale bar's length in a for a view: 1, 2 or 5 x 10^k, at most a fifth of the width. */
double colony_scalebar_length(const colr_view *v);
/* The same, round in chi instead (1, 2 or 5 times a power of ten chi; in a): for panels, whose tiles differ in chi. */
double colony_scalebar_length_chi(const colr_view *v, double chi);
/* In-situ rendering state of colony run (app/insitu.c). */
typedef struct colony_insitu {
    colr_ctx *ctx;
    colr_image im;
    colony_movie mv;        /* its .mp4 when started */
    const char *movie;      /* NULL: no movie */
    int force;              /* --force: a PNG in the way that is not colony's may be replaced */
    const char *frames_dir; /* NULL: no PNGs */
    const char *scene;
    colony_picture_opts pic;/* the picture and movie options (--color, --size, --fps, ...) */
    int w, h;
    size_t count;
    double final_size;      /* > 0: the stop condition's R or L (a), for a view fixed over the whole movie */
    double box[4];          /* with final_size: the view's extent so far (x0, y0, x1, y1; a), which only grows */
    int have_box;
    colony_discset ds;      /* reused from frame to frame */
} colony_insitu;
/* The renders of a simulation (colony_options.on_frame), opened at its first frame: the scene's stop condition
 * (stop_R_chi, stop_L_chi) fixes the view to a colony of that size unless pic->follow; without one the view
 * follows the colony. A size given as W alone takes the height from that final extent (square without one). */
int colony_insitu_open(colony_insitu *r, const char *movie, const char *frames_dir, const colony_picture_opts *pic,
                       int force, col_err *e);
/* The colony_options.on_frame callback: render the state to the movie and/or a PNG. */
int colony_insitu_frame(const colony_sim *sim, void *ctx, col_err *e);
int colony_insitu_close(colony_insitu *r, col_err *e);
#endif
