/* colony: simulation core, public interface.
 *
 * Dimensionless units throughout: length a (division radius) = 1, growth speed nu = 1, time t* = a/nu = 1.
 * The model is SPEC.md section 2, i.e. the paper's main-text Eqs. (1)-(2) in scaled form (Supplement S1):
 *   dr_i/dt = -(Theta2 / (Theta1_i a_i)) sum_j d_ij H(d_ij) rhat_ij   (+ wall push)
 *   da_i/dt = 1 - Theta2 d_i,   d_i = sum_j d_ij H(d_ij) (+ wall overlap)
 *
 * Prefixes: every name visible outside its file carries the prefix of the part that owns it.
 *   col_, COL_         the simulation library: sim/ and include/colony.h, colony_run.h, colony_theory.h
 *                      (col_th_ for the continuum theory), and the errors it shares with the renderer
 *                      (include/colony_err.h: col_err, COL_FAIL, COL_TRY)
 *   colr_, COLR_       the renderer: render/ and include/colony_render.h
 *   colony_, COLONY_   the colony program: its commands, option parser and benchmarks (app/, bench/)
 * Header guards are the header's file name in capitals (COLONY_RUN_H); static names take no prefix.
 */
#ifndef COLONY_H
#define COLONY_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define COL_VERSION "0.1.0"

#include "colony_err.h"

/* ---------- model ---------- */

typedef enum { COL_GEOM_FREE = 0, COL_GEOM_CHANNEL = 1 } col_geometry;
enum { COL_ACTIVE = 0, COL_PASSIVE = 1 };

/* Per-cell fields that a run may store in its frames (bit flags). */
enum { COL_FIELD_VELOCITY = 1, COL_FIELD_OVERLAP = 2, COL_FIELD_GENERATION = 4, COL_FIELD_GROWTH = 8 };
/* Binned profiles that a run may store (bit flags). */
enum {
    COL_PROF_OVERLAP = 1,
    COL_PROF_VELOCITY = 2,
    COL_PROF_STRESS = 4, /* sigma_xx, sigma_xy, sigma_yy and pressure */
    COL_PROF_RADIUS = 8
};

#define COL_A_DAUGHTER 0.70710678118654752440 /* 1/sqrt(2): daughter radius of a mother at a = 1 (and of initial cells) */

/* Cell-list neighbour grid (sim/neighbors.c). Particles are counting-sorted by grid cell; within a cell
 * they keep increasing index order, so every traversal is in a fixed order whatever the thread count. */
typedef struct col_grid {
    double x0, y0;   /* lower-left corner of the grid */
    double cs;       /* cell side in y, >= 2 * (largest radius): interacting pairs are in adjacent cells */
    double csx;      /* cell side in x (channel: width / nx, >= cs) */
    int nx, ny;      /* cells along x and y */
    int periodic_x;  /* channel: columns wrap, distances by minimum image over width */
    double width;    /* periodic width (channel) */
    size_t ncell_cap, n_cap;
    int *start;      /* nx*ny+1 offsets into order[] */
    int *order;      /* particle indices sorted by cell */
    int *cell;       /* cell index of each particle */
    double *xs, *ys, *as; /* positions and radii gathered in sorted order (contiguous inner loops) */
    int ncols;       /* distinct neighbour column offsets (3, or fewer when nx < 3) */
    int cols[3];
} col_grid;

/* Verlet neighbour list (sim/neighbors.c): row i holds the cells that were within a_i + a_j + skin of
 * cell i at the last build, as array indices in the grid's fixed traversal order. Every contact is in it
 * while no cell has moved plus grown by more than skin/2 since the build and no cell was added, removed
 * or reordered; col_nlist_update() checks that and rebuilds when it fails. */
typedef struct col_nlist {
    double skin;           /* list radius beyond contact (a); COL_SKIN unless set */
    int stride;            /* slots per row (grows when a row overflows) */
    size_t n, cap;         /* cells at the build, rows allocated */
    int *cnt;              /* entries of row i (build scratch) */
    int *nbr;              /* build scratch: row i at nbr[i * stride + m], m < cnt[i] */
    int *off;              /* n + 1 offsets: row i is list[off[i] .. off[i+1]) */
    int *list;             /* the rows, packed (what the force loops read) */
    size_t list_cap;
    double *x0, *y0, *a0;  /* positions and radii at the build */
    int valid;             /* 0: rebuild at the next update */
    int since_sort;        /* builds since the cells were last sorted into grid order */
    int64_t builds;        /* builds so far (statistics) */
    int streak;            /* consecutive steps that began with divisions */
    int hold_order;        /* 1: builds must not sort the cells (an integrator holds per-cell scratch) */
    int grid_when_dividing;/* 1 (integrators with one force evaluation per step): while streak >= 2, take
                            * rates straight from the grid instead of building a list that the next
                            * step's divisions would void */
} col_nlist;

/* Stiffest-mode bookkeeping for dt = auto (sim/stability.c). */
typedef struct col_dtctl {
    int automatic;          /* 1: dt follows the current state's stability bound */
    double safety;          /* dt = safety * bound */
    double lambda;          /* latest estimate of the stiffest |eigenvalue| of the Jacobian */
    int64_t last_step;      /* step of the latest estimate */
    size_t last_n;          /* cell count at the latest estimate */
    double margin;          /* RKC: the stages cover margin x |lambda_max| (COL_RKC_MARGIN; raised by the health
                             * check when a cell rattles, since the estimate missed a mode) */
    int raises;             /* times the margin was raised */
} col_dtctl;

/* One run's entire state: parameters, cells (structure of arrays), derived rates, bookkeeping. */
typedef struct col_sim {
    /* parameters */
    double theta1;          /* Theta1 = mu a / gamma (active cells) */
    double theta2;          /* Theta2 = K a / (gamma nu) */
    double beta;            /* passive drag ratio mu_out / mu; passive Theta1_i = beta * Theta1 */
    col_geometry geometry;  /* free plane or channel */
    double width;           /* channel width w (periodic in x), 0 for free */
    uint64_t seed;          /* keys every random draw */

    /* cells */
    size_t n, cap;          /* count and allocated capacity */
    double *x, *y;          /* centre positions */
    double *a;              /* radii */
    uint8_t *type;          /* COL_ACTIVE or COL_PASSIVE */
    int64_t *id;            /* unique id (never reused) */
    int64_t *clone;         /* lineage label, inherited on division */
    int64_t *parent;        /* id of the mother, -1 for initial cells */
    int32_t *gen;           /* generation: mother's + 1 */
    double *birth;          /* time of birth */

    /* rates of the current state, filled by col_forces() */
    double *vx, *vy;        /* dr_i/dt */
    double *da;             /* da_i/dt (0 for passive) */
    double *d;              /* total overlap d_i (pairs + wall) */

    /* rattling detection: previous velocity and count of consecutive reversals */
    double *pvx, *pvy;
    uint16_t *flips;

    double t;               /* time, in t* */
    int64_t step;           /* steps taken */
    int64_t next_id;        /* next unused id */
    double dt;              /* current time step */
    double dt_bound;        /* Euler stability bound used for the current dt */
    col_dtctl dtctl;

    size_t omp_min;         /* cell count from which loops go parallel (COL_OMP_MIN) */
    col_grid grid;          /* cell list of the latest neighbour-list build */
    col_nlist nl;           /* Verlet neighbour list used by the force loops */
    int rates_valid;        /* vx, vy, da, d are the rates of the current state */
    int mechanics_only;     /* 1: radii fixed, no divisions (benchmarks of the mechanics alone) */
    int health_pending;     /* 1: the next force evaluation also runs the health test (once per step) */
    int health_ready;       /* 1: health_bad holds that test's result for the current rates */
    long health_bad;        /* lowest unhealthy cell index, or n */
    int integrator_needs_lambda; /* 1: the integrator reads dtctl.lambda (stabilised methods) */
    int rkc_stages;         /* stages of the latest RKC step */
    int rkc_relax_steps;    /* Euler substeps after the divisions of the latest RKC step */
    int64_t rkc_rejected;   /* RKC steps rejected so far (a cell moved too far: see integrator_rkc.c) */
    int64_t force_evals;    /* force evaluations so far (all integrators; statistics for the run summary) */
    int64_t rkc_relax_total;/* RKC division-relaxation substeps so far */
    double *work;           /* integrator scratch (RKC: 9 n doubles) */
    size_t work_cap;

    /* divisions since the last col_divlog_clear(): one row per daughter */
    struct {
        size_t n, cap;
        double *time, *x, *y;
        int64_t *id, *parent;
        int32_t *gen;
    } divlog;
} col_sim;

/* ---------- state (sim/state.c) ---------- */

/* Allocate an empty simulation with the given parameters. beta is ignored unless passive cells exist. */
int col_sim_init(col_sim *s, double theta1, double theta2, double beta, col_geometry geom, double width,
                 uint64_t seed, col_err *e);
void col_sim_free(col_sim *s);
/* Append a cell; returns its index or -1 on allocation failure (e filled). */
long col_sim_add(col_sim *s, double x, double y, double a, int type, int64_t clone, col_err *e);
/* Make room for at least cap cells. */
int col_sim_reserve(col_sim *s, size_t cap, col_err *e);
/* Wrap x into [0, width) in the channel. */
void col_sim_wrap(col_sim *s);
/* Euler stability bound estimated for a dense packing (no state needed), 2 / (COL_LAMBDA_DENSE Theta2/Theta1_min). */
double col_dt_bound_nominal(const col_sim *s);

/* ---------- random numbers (sim/rng.c) ---------- */

/* Counter-based uniform deviate in [0,1): a pure function of (seed, key, stream); no shared state. */
double col_rng_uniform(uint64_t seed, uint64_t key, uint64_t stream);

/* ---------- neighbours (sim/neighbors.c) ---------- */

/* Build the cell list for the current positions. */
int col_grid_build(col_grid *g, const col_sim *s, col_err *e);
void col_grid_free(col_grid *g);
/* Permute all per-cell arrays into the order of the current grid (memory locality; see neighbors.c). */
int col_sim_sort(col_sim *s, col_err *e);
/* Every this many list builds the cells are first sorted into grid order. */
#define COL_SORT_EVERY 16
/* Default Verlet skin (a): measured fastest of 0.1-0.6 on growing colonies (bench throughput --skin). */
#define COL_SKIN 0.3
/* Make s->nl valid for the current state: rebuild (grid, maybe sort, list) only when needed.
 * Returns 1 if it rebuilt, 0 if the list was still valid, -1 on error. */
int col_nlist_update(col_sim *s, col_err *e);
void col_nlist_free(col_nlist *l);
/* Rebuild the list a checkpoint describes: built at positions xy0 (x, y interleaved) and radii a0, with
 * its build counters; the cells are already in their checkpointed order. */
int col_nlist_restore(col_sim *s, const double *xy0, const double *a0, int since_sort, int64_t builds, col_err *e);
/* Call f(i, j, ctx) for every ordered pair i != j with centre distance < a_i + a_j; needs the rates of the
 * current state (col_forces() leaves a valid list or a current grid). */
void col_foreach_contact(const col_sim *s, void (*f)(size_t, size_t, void *), void *ctx);

/* ---------- forces (sim/forces.c) ---------- */

/* Below this many cells (default of col_sim.omp_min) the loops run on one thread: a parallel region
 * costs more than it saves. The result is the same either way. */
#define COL_OMP_MIN 2000


/* Overlaps, velocities and growth rates of the current state (updates the neighbour list). Parallel over
 * cells, bit-identical for any thread count. */
int col_forces(col_sim *s, col_err *e);
/* Minimum-image separation vector from i to j. */
void col_separation(const col_sim *s, size_t i, size_t j, double *dx, double *dy);
/* Jacobian of the rates (dx, dy, da per cell, 3n vector) applied to v, into out; needs a valid list. */
void col_jacobian_apply(const col_sim *s, const double *v, double *out);

/* ---------- stability (sim/stability.c) ---------- */

#define COL_LAMBDA_DENSE 7.3   /* measured stiffest |eigenvalue| of a dense colony, in Theta2/Theta1 */
#define COL_DT_SAFETY 0.5      /* dt = auto takes this fraction of the stability bound */
#define COL_RATTLE_STEPS 8     /* consecutive velocity reversals that count as rattling */

/* Power-iteration estimate of the stiffest |eigenvalue| of the Jacobian at the current state. */
int col_stiffness(col_sim *s, double *lambda, col_err *e);
/* Check rates for non-finite values and rattling; on failure e names the step, the cell and the cause. */
int col_check_health(col_sim *s, col_err *e);

/* ---------- division (sim/division.c) ---------- */

/* Replace every active cell with a > 1 by two touching daughters of radius a/sqrt(2) (the mother's area).
 * Returns the number of divisions or -1. */
long col_divide(col_sim *s, col_err *e);
void col_divlog_clear(col_sim *s);

/* ---------- integrators (sim/integrator_*.c) ---------- */

typedef struct col_integrator {
    const char *name;
    /* Advance the state by one step of s->dt (divisions already done). */
    int (*step)(col_sim *s, col_err *e);
    int evals_per_step;    /* force evaluations per step (0: varies) */
    int needs_lambda;      /* 1: reads dtctl.lambda (stage count from the stiffest mode); dt by accuracy */
    double skin;           /* Verlet skin a run starts with (a): the cells' travel per step sets the best one */
    double dt_auto;        /* needs_lambda: the step dt = auto takes (t*), chosen by accuracy; 0 otherwise */
} col_integrator;

extern const col_integrator col_integrator_euler;
/* Second-order Runge-Kutta-Chebyshev (sim/integrator_rkc.c): dt by accuracy, stages by stability. */
extern const col_integrator col_integrator_rkc;
/* First-order Runge-Kutta-Chebyshev (damped Chebyshev-Euler): about 3x the stable interval of RKC2 for
 * the same stages, first order like the division splitting that every integrator shares. */
extern const col_integrator col_integrator_rkc1;
#define COL_RKC_MAX_STAGES 1000
#define COL_RKC_SKIN 1.0       /* Verlet skin for rkc and rkc1: cells travel up to u0 dt ~ 0.2-0.4 a per step (at
                                * Theta1 = 1e-4, dt = 2e-3 to 4e-3); measured fastest of 0.3, 0.6, 1.0, 1.5 */
#define COL_RKC_MARGIN 1.2     /* initial margin: stages cover this multiple of the estimated |lambda_max| */
#define COL_RKC_MARGIN_MAX 8   /* a rattle raises the margin x 1.5, capped here; a rattle at the cap stops the run */
#define COL_RKC_REFRESH 20     /* steps between estimates of |lambda_max| (also on N doubling) */
#define COL_RKC_DT_AUTO 5e-4   /* dt = auto with rkc (t*): see README, "Choosing an integrator" */
#define COL_RKC1_DT_AUTO 2e-3  /* dt = auto with rkc1 (t*): the same */
#define COL_RKC_RELAX 10       /* pair relaxation times resolved by Euler after divisions (integrator_rkc.c) */
#define COL_RKC_VCALM 5        /* a step moving a cell further than this many u0 dt (+ 1/sqrt 2 a) is redone
                                * after another COL_RKC_RELAX pair times of Euler relaxation */
/* Real stability boundary beta(s) of an s-stage RKC step of the given order (1 or 2): stable for
 * dt |lambda| <= beta(s), ~ 1.93 s^2 (order 1) or ~ 0.65 s^2 (order 2). */
double col_rkc_beta(int order, int s);
/* The stability function R(z) of an s-stage RKC step of the given order: one step of y' = lambda y from
 * y = 1 with h lambda = z, through the same coefficients as the integrator (tests check it). */
double col_rkc_stability(int order, int s, double z);
/* Fewest stages (>= 2) with beta(s) >= h_lambda, or -1 if more than COL_RKC_MAX_STAGES are needed. */
int col_rkc_stages(int order, double h_lambda);
/* Look up an integrator by name, NULL if unknown. */
const col_integrator *col_integrator_find(const char *name);
/* Set up a fresh state (not a restart, which keeps its checkpoint's) for integrator in: its Verlet skin. */
void col_integrator_prepare(col_sim *s, const col_integrator *in);
/* Explicit Euler's update r += dt dr/dt, a += dt da/dt from the current rates (no wrap, rates left stale). */
void col_euler_advance(col_sim *s, double dt);

/* One whole step: divisions, dt update (auto), integrator step, health check. */
int col_step(col_sim *s, const col_integrator *in, col_err *e);

/* ---------- geometry and initial conditions (sim/geometry.c) ---------- */

/* One active cell of radius 1/sqrt(2) at the origin. */
int col_init_single(col_sim *s, col_err *e);
/* A row of touching active cells of radius 1/sqrt(2) on the wall across the width, each lifted by a
 * random offset in [0, COL_ROW_JITTER) drawn from the seed (a perfectly regular row jams sideways). */
#define COL_ROW_JITTER 0.35
int col_init_row(col_sim *s, col_err *e);

/* Passive medium (sim/medium.c): a relaxed dense bidisperse packing (radii 1 and 1/sqrt 2). */
typedef struct col_medium_spec {
    double inner;          /* free: inner radius of the annulus (a); channel: lower edge of the slab (a) */
    double outer;          /* free: outer radius (a); channel: upper edge (a) */
    double packing;        /* target area fraction before relaxation */
    double frac_large;     /* fraction of particles of radius 1 */
    double relax_tol;      /* relaxation stops when the largest overlap is below this (a), */
    double relax_force;    /* or when the largest unbalanced force is below this (K a): jammed and at rest */
    int relax_max_steps;   /* and gives up (with a warning) after this many steps */
    int progress;          /* 1: a progress line on stderr while relaxing */
    const volatile int *interrupt; /* non-NULL and non-zero: stop relaxing with an error (Ctrl-C) */
} col_medium_spec;
/* Place and relax the medium; *steps_out and *max_overlap_out report the relaxation. */
int col_medium_build(col_sim *s, const col_medium_spec *m, int *steps_out, double *max_overlap_out,
                     col_err *e);

/* ---------- observables (sim/observables.c) ---------- */

/* R (free, Methods "Colony size"): (1/2)(max(1, Dx) + max(1, Dy))/2 over active centres. */
double col_radius_R(const col_sim *s);
/* L (channel): max(1, max y_i) over active cells. */
double col_length_L(const col_sim *s);
/* A = sum over active cells of pi a_i^2. */
double col_area(const col_sim *s);
size_t col_count_active(const col_sim *s);

/* Binned profiles: annuli about the active centroid (free) or slabs in y (channel). */
typedef struct col_profile {
    size_t nbins, cap;
    double width;          /* bin width (a) */
    double cx, cy;         /* centre of the annuli (free) */
    double *lo, *hi;       /* bin edges */
    double *count;         /* cells whose centre lies in the bin */
    double *overlap;       /* mean d_i */
    double *velocity;      /* mean radial (free) or y (channel) velocity */
    double *sxx, *sxy, *syy, *pressure; /* virial stress, p = -(sxx + syy)/2 */
    double *radius;        /* mean a_i */
} col_profile;
/* Bin width of the Methods: 5 if Theta1 < 1e-2, else 1. */
double col_profile_default_width(const col_sim *s);
/* Compute profiles of active cells from the current rates (col_forces() must be current). */
int col_profile_compute(const col_sim *s, double width, col_profile *p, col_err *e);
void col_profile_free(col_profile *p);

/* ---------- continuum constants (sim/theory.c) ---------- */

double col_chi(double theta1);   /* chi = Theta1^(-1/2) / 2 */
double col_u0(double theta1);    /* u0 = Theta1^(-1/2) */

#endif
