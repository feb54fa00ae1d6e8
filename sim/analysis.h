/* colony: measuring runs (public interface). The analyses of `colony analyze` as a library: they take a view of
 * cells (of a live simulation or of a stored frame) or arrays read from a run, and return their results in
 * structs; they print nothing and write no file. Lengths in a, times in t*, unless a field says chi or u0. */
#ifndef COL_ANALYSIS_H
#define COL_ANALYSIS_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include "sim.h"
#include "frame.h"

/* ---------- a view of cells (sim/cells.c) ---------- */

/* The cells of a col_sim or of a stored col_frame, read in place (nothing is copied). Vector fields are strided:
 * cell i is at (x[i * stride], y[i * stride]) and has velocity (vx[i * stride], vy[i * stride]); stride is 1 for a
 * col_sim (separate arrays) and 2 for a frame (x, y interleaved). Optional fields are NULL when absent. */
typedef struct col_cells {
    size_t n;
    size_t stride;
    const double *x, *y;          /* centre positions */
    const double *radius;
    const uint8_t *type;          /* COL_ACTIVE or COL_PASSIVE */
    const double *vx, *vy;        /* dr_i/dt (sim: when its rates are current) */
    const double *overlap;        /* d_i (sim: when its rates are current) */
    const int32_t *generation;
    const int64_t *id, *clone;
    double t;
    /* the run's parameters */
    double theta1, theta2;
    double width;                 /* channel width (a) */
    double beta;                  /* mu_out / mu (frame: NaN without a medium) */
    int channel;                  /* 1: channel geometry */
} col_cells;

col_cells col_cells_of_sim(const col_sim *s);
col_cells col_cells_of_frame(const col_frame *fr);

/* The Methods' "Colony size" over active centres: R = (1/2)(max(a, Dx) + max(a, Dy))/2 (0 without active cells)
 * and L = max(a, max y_i); col_cells_size is R for a free colony and L for a channel. */
double col_cells_R(const col_cells *c);
double col_cells_L(const col_cells *c);
double col_cells_size(const col_cells *c);
/* Centroid of the active centres (0, 0 without any); returns their number. */
size_t col_cells_centroid(const col_cells *c, double *cx, double *cy);

/* ---------- analyses (sim/analysis.c) ---------- */

/* What a measurement is compared with: the run's parameters and, from its scene, its medium. */
typedef struct col_run_model {
    double theta1;                /* chi = Theta1^(-1/2) / 2, u0 = Theta1^(-1/2) */
    int channel;
    double width;                 /* channel width (a) */
    int medium;                   /* 1: the run has a passive medium (a free colony's then has no closed form) */
    double beta, Lambda;          /* the medium's mu_out / mu and (channel) slab thickness in chi */
} col_run_model;

/* Wavelength of the periodogram peak of y (n samples spaced h, Hann window), over 4001 wavelengths spaced
 * geometrically in [lmin, lmax]. */
double col_spectral_peak(const double *y, size_t n, double h, double lmin, double lmax);
/* Slope of y(t) by least squares over the samples with |t_j - t_k| <= w; NaN with fewer than 3. */
double col_local_slope(const double *t, const double *y, size_t n, size_t k, double w);

/* The front: size R(t) or L(t) and its speed against the theory at the same size. */
typedef struct col_front {
    size_t n;                     /* samples (those of the input) */
    double *size;                 /* size / chi */
    double *speed;                /* local-slope d size / dt (half-width window) / u0 */
    double *speed_theory;         /* u0 I1/I0 or u0 tanh (channel; with a medium its flux law), / u0; NaN: none */
    double late_from_size;        /* the late samples: size >= this (2/3 of the largest size, chi) */
    double late_speed;            /* one least-squares slope over the late samples / u0 (NaN with < 3) */
    double late_speed_theory;     /* the theory averaged over the same samples (NaN without any) */
} col_front;
/* From the series t[k], size[k] (a) of n samples. */
int col_front_analyze(const double *t, const double *size, size_t n, double window, const col_run_model *m,
                      col_front *f, col_err *e);
void col_front_free(col_front *f);

/* Growth: the area's rate and, in the channel, the intensive rate g = dA/dt / (w chi) (nu/a). */
typedef struct col_growth {
    size_t n;
    double *dAdt;                 /* local-slope dA/dt */
    double *g, *g_theory;         /* channel; NaN in a free colony */
    double g_late, g_late_theory; /* means over the finite g of the last third of the samples (NaN: none) */
} col_growth;
/* From the series t[k], area[k] and size[k] (a). */
int col_growth_analyze(const double *t, const double *area, const double *size, size_t n, double window,
                       const col_run_model *m, col_growth *g, col_err *e);
void col_growth_free(col_growth *g);

/* One frame's stored profile bins (rows of /profiles for that frame); fields not stored are NULL. */
typedef struct col_profile_bins {
    size_t n;
    const double *lo, *hi, *count;
    const double *overlap, *velocity, *sxx, *sxy, *syy, *pressure;
} col_profile_bins;
/* Those bins in the theory's units beside the Bessel (free) or cosh (channel) solution at the frame's size. */
typedef struct col_profiles {
    size_t n;
    double size;                  /* the frame's R/chi or L/chi */
    double *r;                    /* bin centre / chi */
    double *d, *u;                /* d/d_c (d_c = 1/Theta2), u/u0; NaN when not stored */
    double *p, *sxx, *sxy, *syy;  /* / p_c = 1/(2 pi Theta2); NaN when not stored */
    double *d_theory, *u_theory;  /* p/p_c (= d/d_c) and u/u0 of the theory */
    int bins;                     /* bins in the errors: count >= 5, r <= size */
    double rms_d, rms_u;          /* rms over them of d - d_theory and u - u_theory (NaN without any) */
} col_profiles;
/* The frame c supplies the size and the parameters. */
int col_profiles_analyze(const col_cells *c, const col_profile_bins *b, col_profiles *p, col_err *e);
void col_profiles_free(col_profiles *p);

/* Rings of a free colony: the spacing of the radial modulation of cell size, and the cycle time of front cells. */
typedef struct col_rings {
    double cx, cy;                /* centroid of the active cells */
    double R;                     /* largest distance of an active centre from it */
    double spacing;               /* periodogram peak of the mean radius in 0.5 a annuli over 0.3 R .. R - 1 a,
                                   * wavelengths 2 a .. half that range */
    double t_c;                   /* mean cycle time of front cells (NaN without any) */
    size_t cycles;                /* cycles in that mean */
} col_rings;
/* The radial profile of cell size (SPEC section 4, Fig. 1d): the active cells' mean radius in annuli of width h
 * about their centroid, out to the farthest active centre R. */
typedef struct col_size_profile {
    double cx, cy, R, h;          /* centroid, extent and annulus width (a) */
    size_t n;                     /* annuli */
    double *r;                    /* n: the annulus' middle radius (a) */
    double *mean;                 /* n: mean cell radius there (a); NaN in an empty annulus */
    double *count;                /* n: cells there */
} col_size_profile;
int col_size_profile_analyze(const col_cells *c, double h, col_size_profile *p, col_err *e);
void col_size_profile_free(col_size_profile *p);
/* The division log as stored (/divisions, two rows per division, one per daughter), as doubles. */
typedef struct col_division_log {
    size_t n;
    const double *time, *id, *parent;
    const double *pos;            /* n x 2 */
} col_division_log;
/* The spacing (and cx, cy, R) from the cells of a free colony; fails when R is too small for 8 annuli. */
int col_rings_spacing(const col_cells *c, col_rings *r, col_err *e);
/* t_c and cycles: a cell born within 1 a of the front (series_R, sampled at series_t, ns samples), once R > 2 chi,
 * cycles in its daughters' birth time minus its own; distances from r->cx, r->cy. */
int col_rings_cycle_time(const col_division_log *d, const double *series_t, const double *series_R, size_t ns,
                         double chi, col_rings *r, col_err *e);

/* Fingers: the front's height profile and its Fourier modes. */
typedef struct col_fingers {
    double span;                  /* length of the front: channel width or 2 pi R (a) */
    size_t ncols;                 /* columns (channel) or arcs (free) of about 1 a, at least 8 */
    double *height;               /* outermost active centre per column (empty ones: the lowest height seen) */
    double mean, roughness;       /* mean height and its rms deviation */
    size_t nmodes;                /* ncols / 2 */
    double *wavelength, *amplitude; /* of mode m = 1 .. nmodes at [m - 1]: span / m and its amplitude A_m */
    double *phase;                /* phi_m in (-pi, pi]: height ~ mean + sum_m A_m cos(2 pi m x / span - phi_m), x the
                                   * columns' centres (channel: x in a; free: the arc from angle -pi) */
    double median;                /* median amplitude */
    int mode;                     /* selected mode: the largest of wavelength >= 4 a if above 3 x the median, else 0 */
    double mode_wavelength, mode_amplitude; /* NaN when mode = 0 */
    size_t passive;               /* passive particles in the frame */
    size_t infiltrated;           /* of them, those whose centre lies more than 1 a below the front of its 1 a column
                                   * (the outermost active centre there, or the lowest front height when the column
                                   * has none): inside the colony (main text, the Theta2 remark). Particles against a
                                   * steep finger flank count too */
} col_fingers;
/* From the active cells of c: heights over x (channel) or over the angle about the centroid (free). */
int col_fingers_analyze(const col_cells *c, col_fingers *f, col_err *e);
/* The modes of a given front of ncols heights spanning span (a), into f (which takes a copy of height). */
int col_fingers_modes(const double *height, size_t ncols, double span, col_fingers *f, col_err *e);
void col_fingers_free(col_fingers *f);

/* Clones at the front: the lineages (clone = founder's id) that reach it, and the boundaries of their sectors
 * (gene surfing: the front's sectors coarsen as it advances). */
typedef struct col_clones {
    double span;                  /* length of the front: channel width or 2 pi R (a) */
    size_t ncols;                 /* columns (channel) or arcs (free) of about 1 a, as col_fingers */
    size_t front_columns;         /* of them, those holding an active cell */
    size_t clones;                /* distinct clones among all active cells (no cell dies: the founders') */
    size_t front_clones;          /* distinct clones of the outermost active cells of the columns */
    size_t boundaries;            /* occupied neighbour columns (periodic) whose outermost cells differ in clone */
    size_t sectors;               /* boundaries, or 1 when there are none */
    double *boundary;             /* their positions along the front (a from x = 0, or from the angle -pi) */
} col_clones;
/* From the active cells of c (and their clone labels: a frame without them is an error). */
int col_clones_analyze(const col_cells *c, col_clones *k, col_err *e);
void col_clones_free(col_clones *k);

#ifdef __cplusplus
}
#endif

#endif
