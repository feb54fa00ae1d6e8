/* Subcommands of the colony command (app/). */
#ifndef COLONY_APP_H
#define COLONY_APP_H
#include "colony_analysis.h"
#include "colony_render.h"
#include "colony_run.h"

/* The reporter of the terminal: messages on stderr ("colony: ..."; with *quiet only set-up facts), a
 * progress line when stderr is a terminal and not quiet. quiet must outlive the reporter. */
col_reporter colony_terminal_reporter(const int *quiet);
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
/* A frame's cells as discs with their colours and style, buffers reused from frame to frame. */
typedef struct colony_discset {
    float *buf;             /* x, y, r, value: 4 n floats */
    unsigned char *rgb;     /* 3 n */
    size_t cap;
    colr_discs d;
    colr_style st;          /* map, range, white background, dark outline colour */
    int categorical;        /* the field gives colours (type, clone), not values */
} colony_discset;
/* Fill ds for FIELD of fr: the field's range unless range ("LO:HI") is given, the map cmap_name or the field's
 * default, an outline of outline_px pixels. -1 with e filled on a bad field, range or map. */
int colony_discset_fill(colony_discset *ds, const col_frame *fr, const char *field, const char *cmap_name, const char *range,
                        float outline_px, col_err *e);
void colony_discset_free(colony_discset *ds);
/* World rectangle showing the whole frame in a w x h image (channel: the full periodic width). */
void colony_fit_view(const col_frame *fr, int w, int h, colr_view *v);
void colony_fit_view_inner(const col_frame *fr, int w, int h, colr_view *v);
/* The same, keeping bands of top and bottom pixels free of discs (for the text, legend and scale bar). */
void colony_fit_view_bands(const col_frame *fr, int w, int h, int top, int bottom, colr_view *v);
/* Font size of the overlays for an image of height h; the bands are 2 (top) and 4 (bottom) of these. */
int colony_band_px(int h);
/* Time and R/chi (or L/chi), the field's legend and a scale bar in a and chi, drawn on im. */
int colony_decorate(colr_image *im, const col_frame *fr, const char *field, const colr_cmap *cm, double lo, double hi,
                    const colr_view *v, col_err *e);
/* Image height for width w from the frame's aspect (channel: the whole width), between w/4 and 2w. */
int colony_default_height(const col_frame *fr, int w);
/* --size W[xH] of render and movie: w defaults to 1024, h to 0 (from the aspect); -1 after a message. */
int colony_parse_size(const char *cmd, const char *size, int *w, int *h);
/* The scale bar's length in a for a view: 1, 2 or 5 x 10^k, at most a fifth of the width. */
double colony_scalebar_length(const colr_view *v);
/* In-situ rendering state of colony run (app/insitu.c). */
typedef struct colony_insitu {
    colr_ctx *ctx;
    colr_image im;
    colr_mp4 *mp4;          /* NULL: no movie */
    const char *frames_dir; /* NULL: no PNGs */
    const char *field, *scene;
    int w, h;
    size_t count;
    double final_size;      /* > 0: the stop condition's R or L (a), for a view fixed over the whole movie */
    colony_discset ds;      /* reused from frame to frame */
} colony_insitu;
/* final_size > 0 fixes the view to a colony of that size (R free, L channel); 0 follows the colony. */
int colony_insitu_open(colony_insitu *r, const char *movie, const char *frames_dir, const char *field, int w, int h,
                       int fps, const char *scene_text, double final_size, col_err *e);
/* The col_run_opts.on_frame callback: render the state to the movie and/or a PNG. */
int colony_insitu_frame(const col_sim *s, void *ctx, col_err *e);
int colony_insitu_close(colony_insitu *r, col_err *e);
#endif
