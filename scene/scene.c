/* Scenes (SPEC section 7): INI text parsed with libinih, validated key by key, then the --set overrides,
 * then the checks that involve several keys.
 *
 * One table, keys[] below, describes every key once: its section, name, type, where its value goes in
 * col_scene, its range or words, its default, when it is required, which geometry it belongs to and its
 * documentation. Parsing, validation, defaults, the "known:" lists of messages and the key section of
 * scenes/README.md (col_scene_doc(), `colony help scene`; tests/test_scene_doc.sh checks they agree) all
 * come from it.
 *
 * libinih (as Debian builds it) does not pass line numbers to the handler, so the file is read into
 * memory and fed to ini_parse_stream() by our own reader, which counts lines; the handler reads that
 * counter. The reader also sees every section header, so unknown or empty sections are caught even though
 * inih only calls the handler for key = value pairs.
 *
 * Errors name where the offending value came from: "FILE:LINE" for a key in the file, "--set S.K=V" for an
 * override, or "FILE" alone for a key that is missing. */
#define _POSIX_C_SOURCE 200809L /* strcasecmp, strdup, open_memstream */

#include "scene/scene.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

/* A scene is a short hand-written file; anything much larger is a mistake (a wrong path). */
#define SCENE_MAX_BYTES (1 << 20)

/* ---------- the sections and the keys ---------- */

enum { S_MODEL, S_GEOMETRY, S_MEDIUM, S_INIT, S_RUN, S_OUTPUT, S_COUNT };

static const struct secdef {
    const char *name;
    const char *when;    /* when a scene needs the section (documentation) */
    const char *enables; /* what the section's presence enables ("the medium"); only then are its keys required */
    const char *intro, *outro; /* documentation before and after its keys */
} sections[S_COUNT] = {
    [S_MODEL] = {"model", "required", NULL, NULL,
                 "The stable explicit step scales like Theta1/Theta2 (and like beta Theta1/Theta2 with a medium of "
                 "beta < 1), so small Theta1 and large Theta2 are the slow, stiff cases."},
    [S_GEOMETRY] = {"geometry", "required", NULL, NULL, NULL},
    [S_MEDIUM] = {"medium", "optional", "the medium",
                  "The section's presence (even with no keys, or any `--set medium.*` override) puts a passive medium "
                  "around the colony: a disordered, dense packing of non-growing particles of radii 1 and 1/sqrt(2), "
                  "placed at random and relaxed before the run starts (same seed, same packing). Passive particles move "
                  "with Theta1_i = beta Theta1 and never grow or divide; overlap with them slows the cells' growth. The "
                  "medium's outer edge is free. Without the section there is no medium (and beta = 1 is passed to the "
                  "core, where it has no effect).",
                  "The region must be wider than one large particle (outer > inner + 2 a); otherwise the run stops with "
                  "an error citing `radius` or `thickness`. After preparation the run prints one line with the particle "
                  "count, the relaxation steps and the largest remaining overlap."},
    [S_INIT] = {"init", "optional", NULL, NULL, NULL},
    [S_RUN] = {"run", "required: it must hold a stop condition", NULL, NULL,
               "At least one of `t_end`, `stop_R_chi`, `stop_L_chi`, `max_cells`, `wall_time` is required; the run "
               "ends at the first one met, and records which. Useful rule of thumb: R (or L) reaches k chi at about "
               "t ~ k/2 + 2 t* whatever Theta1, since the front moves at u0 = 2 chi per t* once R > chi."},
    [S_OUTPUT] = {"output", "optional", NULL, NULL, NULL},
};

enum {
    K_THETA1, K_THETA2,
    K_TYPE, K_WIDTH,
    K_BETA, K_THICKNESS, K_RADIUS, K_GAP, K_PACKING, K_FRAC_LARGE,
    K_CELLS, K_DEPTH, K_AMPLITUDE, K_MODE, K_FOUNDERS,
    K_SEED, K_DT, K_ALLOW_UNSTABLE_DT, K_INTEGRATOR, K_RELAX, K_T_END, K_STOP_R_CHI, K_STOP_L_CHI, K_MAX_CELLS,
    K_WALL_TIME,
    K_FRAME_DT, K_SERIES_DT, K_FIELDS, K_PROFILES, K_PROFILE_WIDTH, K_CHECKPOINT_WALL, K_RESTART_POINTS,
    K_COUNT
};

typedef enum {
    T_NUMBER,      /* double within .r */
    T_NUMBER_AUTO, /* double within .r, or 'auto', which sets the int at .aux (a number clears it) */
    T_COUNT,       /* long: an integral value >= 1 (1e6 is accepted), up to 1e15 so that it converts exactly */
    T_SEED,        /* uint64_t: digits only (strtoull would silently wrap "-1" to 2^64-1) */
    T_BOOL,        /* int */
    T_WORD,        /* int: .values[i] for .words[i] */
    T_FLAGS,       /* unsigned: the OR of .values[i] over a list of .words; 'none'; 'all' when .all */
    T_INTEGRATOR,  /* char[]: the name of an integrator */
} key_type;

/* Where a key (or a word of it) belongs. */
enum { BOTH, FREE_ONLY, CHANNEL_ONLY };

struct keydef {
    int sec;
    const char *name;
    key_type type;
    size_t off, aux;            /* the value in col_scene; T_NUMBER_AUTO: its 'auto' flag */
    col_range r;                /* T_NUMBER, T_NUMBER_AUTO */
    const char *const *words;   /* T_WORD, T_FLAGS: NULL-terminated, case-insensitive */
    const unsigned *values;     /* the value (T_WORD) or bit (T_FLAGS) of each word */
    const int *word_only;       /* T_WORD: where each word is valid (NULL: everywhere) */
    int all;                    /* T_FLAGS: 'all' gives every bit */
    const char *def;            /* default, parsed like a given value; NULL: zero, i.e. unset */
    const char *def_doc;        /* the default as documented when it is a rule, not a value */
    int need, need_in;          /* required (in that geometry; and when the section is present) */
    const char *need_why;       /* said when it is missing */
    int only;                   /* valid only in that geometry */
    const char *only_why;       /* said when it is given elsewhere (also for word_only) */
    const char *units;          /* NULL: dimensionless */
    const char *doc;
};

/* offsetof(col_scene, f), and a compile error unless field f has type T */
#define AT(f, T) (offsetof(col_scene, f) + 0 * sizeof(char[_Generic(((col_scene *)0)->f, T: 1, default: -1)]))
#define NUMBER(f, lo, hi, lo_closed, hi_closed) .type = T_NUMBER, .off = AT(f, double), .r = {lo, hi, lo_closed, hi_closed}
#define POSITIVE(f) NUMBER(f, 0, INFINITY, 0, 0)
#define NONNEG(f) NUMBER(f, 0, INFINITY, 1, 0)
#define WORDS(...) .words = (const char *const[]){__VA_ARGS__, NULL}
#define VALUES(...) .values = (const unsigned[]){__VA_ARGS__}

_Static_assert(sizeof(col_geometry) == sizeof(int), "[geometry] type is stored as an int");

static const struct keydef keys[K_COUNT] = {
    [K_THETA1] = {S_MODEL, "theta1", POSITIVE(theta1), .need = 1,
                  .doc = "Theta1 = mu a / gamma, the ratio of friction to growth viscosity. Sets chi = Theta1^(-1/2)/2 a "
                         "and u0 = Theta1^(-1/2) a/t*. Theta1 = 1/(4 chi^2) picks a chi."},
    [K_THETA2] = {S_MODEL, "theta2", POSITIVE(theta2), .need = 1,
                  .doc = "Theta2 = K a / (gamma nu), the stiffness: growth stops at total overlap d_c = 1/Theta2 a."},

    [K_TYPE] = {S_GEOMETRY, "type", .type = T_WORD, .off = AT(geometry, col_geometry), WORDS("free", "channel"),
                VALUES(COL_GEOM_FREE, COL_GEOM_CHANNEL), .need = 1,
                .doc = "`free`: the unbounded plane. `channel`: periodic in x with width `width` (minimum image), a wall "
                       "at y = 0, open towards +y."},
    /* below ~5 a the row has a handful of cells and the periodic images interact across the width */
    [K_WIDTH] = {S_GEOMETRY, "width", NUMBER(width, 5, INFINITY, 1, 0), .need = 1, .need_in = CHANNEL_ONLY,
                 .need_why = "required for geometry type = channel", .only = CHANNEL_ONLY,
                 .only_why = "a free colony has no width", .units = "a",
                 .doc = "Channel width w. Need not be an integer; the initial row spreads its cells evenly across it."},

    [K_BETA] = {S_MEDIUM, "beta", POSITIVE(beta), .need = 1,
                .doc = "Drag ratio mu_out/mu. beta < 1: the paper's proliferation-driven instability; beta > 1: "
                       "Saffman-Taylor-like fingering."},
    [K_THICKNESS] = {S_MEDIUM, "thickness", POSITIVE(medium_thickness), .need = 1, .need_in = CHANNEL_ONLY,
                     .need_why = "channel geometry: slab thickness in chi", .only = CHANNEL_ONLY,
                     .only_why = "a free colony uses radius", .units = "chi",
                     .doc = "Slab thickness, the paper's Lambda: the slab spans y from its inner edge to inner + "
                            "thickness x chi."},
    [K_RADIUS] = {S_MEDIUM, "radius", POSITIVE(medium_radius), .need = 1, .need_in = FREE_ONLY,
                  .need_why = "free geometry: outer radius in chi", .only = FREE_ONLY,
                  .only_why = "a channel uses thickness", .units = "chi",
                  .doc = "Outer radius of the annulus, from the origin: outer = radius x chi (in a)."},
    [K_GAP] = {S_MEDIUM, "gap", NONNEG(medium_gap), .def = "0.5", .units = "a",
               .doc = "Distance between the initial colony and the medium's inner edge. The inner edge is at (largest "
                      "|r_i| + a_i of the initial cells) + gap for free, (largest y_i + a_i) + gap for channel."},
    /* below 0.3 the "relaxed" medium is a dilute gas with no contacts; above 0.95 random placement of
     * bidisperse discs cannot relax to small overlaps */
    [K_PACKING] = {S_MEDIUM, "packing", NUMBER(medium_packing, 0.3, 0.95, 0, 1), .def = "0.85",
                   .doc = "Area fraction of the random placement (number of particles = packing x region area / mean "
                          "particle area). Relaxation (overdamped, dt = 0.1) then runs until the largest total overlap "
                          "of a particle is below 0.02 a, or every particle is in force balance (unbalanced force < "
                          "1e-4 K a), or 20000 steps; the run prints which. A soft wall at the inner edge keeps the "
                          "colony's space clear while preparing; the outer edge is free, as in the run, so a placement "
                          "above jamming spreads a little outward (measured in a slab 30 a thick placed at 0.85: "
                          "relaxed in 8200 steps, largest overlap 0.02 a, outermost particle 2.7 a past the edge)."},
    [K_FRAC_LARGE] = {S_MEDIUM, "frac_large", NUMBER(medium_frac_large, 0, 1, 1, 1), .def = "0.5",
                      .doc = "Fraction of particles of radius 1 (the rest have 1/sqrt(2)); 0.5 is the paper's equal "
                             "numbers."},

    /* unset (COL_INIT_DEFAULT) until cross_check() picks it from the geometry */
    [K_CELLS] = {S_INIT, "cells", .type = T_WORD, .off = AT(init_cells, int), WORDS("single", "row", "block", "disc"),
                 VALUES(COL_INIT_SINGLE, COL_INIT_ROW, COL_INIT_BLOCK, COL_INIT_DISC),
                 .word_only = (const int[]){BOTH, CHANNEL_ONLY, CHANNEL_ONLY, FREE_ONLY},
                 .only_why = "row and block span a channel's width, disc grows into the open plane",
                 .def_doc = "`single` for free, `row` for channel",
                 .doc = "`single`: one active cell of radius 1/sqrt(2) at the origin. `row`: touching cells of radius "
                        "1/sqrt(2) on the wall across the width, each lifted off the wall by a random offset below "
                        "0.35 a drawn from the seed (`COL_ROW_JITTER`): a perfectly regular row jams sideways, its "
                        "cells stuck at a ~ 0.96 until round-off buckles it (measured: first generation complete at "
                        "t = 1.4 for a flat row, 0.6 with lifts below 0.05 a, 0.4 with lifts below 0.35 a; free growth "
                        "divides at 0.293). The lift also raises L0 and, in a channel with a medium, the medium's inner "
                        "edge. In a channel, `single` puts the cell at the origin, centred on the wall, from which it "
                        "is pushed off. `block`: a colony already `depth` chi deep whose front carries a seeded sinusoid "
                        "h(x) = depth + amplitude cos(2 pi mode x / width), for measuring the dispersion relation (main "
                        "text Eq. 12): cells on a triangular lattice of spacing 2 a below h(x), radii drawn uniformly in "
                        "[1/sqrt 2, 1) from the seed (every phase of the cycle, no burst of synchronous divisions), none "
                        "overlapping; a medium's slab then starts `gap` above h(x) + 1 a, following the sinusoid. `disc`: "
                        "`founders` cells on the sites of a triangular lattice of spacing 2 a nearest the origin, radii "
                        "drawn uniformly in [1/sqrt 2, 1) from the seed, none overlapping. Every initial cell founds "
                        "its own clone (its id, inherited by all its descendants: `--color clone`, `colony analyze "
                        "RUN clones`); so does every cell of a `row` and of a `block`."},
    /* 3 chi: the flat front's speed u0 tanh(L/chi) is then within 0.5 % of u0, the theory's travelling front */
    [K_DEPTH] = {S_INIT, "depth", POSITIVE(init_depth), .def = "3", .units = "chi", .only = CHANNEL_ONLY,
                 .only_why = "a block lies on the wall",
                 .doc = "`block` only: the mean height of the block's front above the wall."},
    [K_AMPLITUDE] = {S_INIT, "amplitude", NONNEG(init_amplitude), .def = "0", .units = "a", .only = CHANNEL_ONLY,
                     .only_why = "a block lies on the wall",
                     .doc = "`block` only: amplitude of the seeded sinusoid of the front; at most depth - 1 a, so that "
                            "the block has a row everywhere, and of slope 2 pi mode amplitude / width at most 1 (the "
                            "slab above it is prepared against a wall that pushes along y only). Linear theory needs "
                            "amplitude << width / (2 pi mode)."},
    [K_MODE] = {S_INIT, "mode", .type = T_COUNT, .off = AT(init_mode, long), .def = "1", .only = CHANNEL_ONLY,
                .only_why = "a block lies on the wall",
                .doc = "`block` only: the seeded sinusoid's mode number m, wavelength width / m (at least 4 a: shorter "
                       "is the size of the cells themselves)."},
    /* 10 000: a disc of radius ~100 a, already a colony; the lineage statistics want a few to a few hundred */
    [K_FOUNDERS] = {S_INIT, "founders", .type = T_COUNT, .off = AT(init_founders, long), .def = "7", .only = FREE_ONLY,
                    .only_why = "a channel's row already has a founder per cell",
                    .doc = "`disc` only: the number of founder cells (at most 10000); 7 fill a hexagon, 19 the next "
                           "shell."},

    [K_SEED] = {S_RUN, "seed", .type = T_SEED, .off = AT(seed, uint64_t), .def = "1",
                .doc = "Keys every random draw (division angles, row lifts, the medium). Same scene and seed: the same "
                       "run, whatever the thread count."},
    [K_DT] = {S_RUN, "dt", .type = T_NUMBER_AUTO, .off = AT(dt, double), .aux = AT(dt_auto, int),
              .r = {0, INFINITY, 0, 0}, .def = "auto", .units = "t*",
              .doc = "Time step. With `euler`: `auto` follows the explicit Euler stability bound of the current state "
                     "(0.5 of it, re-estimated as the colony grows, capped at 0.01); an explicit dt above the bound of "
                     "the initial state is refused unless `allow_unstable_dt` is true. With `rkc` and `rkc1`: dt is set "
                     "by accuracy alone (any dt is stable: the stage count follows the stiffness); `auto` takes 5e-4 "
                     "(`rkc`) or 2e-3 (`rkc1`), the steps measured to stay at Euler's error on Theta2/Theta1 = 1e5 "
                     "colonies, see \"Choosing an integrator\" in the README."},
    [K_ALLOW_UNSTABLE_DT] = {S_RUN, "allow_unstable_dt", .type = T_BOOL, .off = AT(allow_unstable_dt, int),
                             .def = "false",
                             .doc = "Accept an explicit `dt` above the stability bound (for experiments on the "
                                    "integrator). Such a run stops when a cell rattles (velocity reversed on 8 "
                                    "consecutive steps without decaying) or a value turns non-finite; a step so large "
                                    "that the state is wrong within fewer steps is not caught: you asked for it. An "
                                    "explicit dt within 20 % below the bound gets a warning: the bound drops as the "
                                    "colony compresses (by 10 % and more when compressed cells shrink)."},
    [K_INTEGRATOR] = {S_RUN, "integrator", .type = T_INTEGRATOR, .off = AT(integrator, char *), .def = "auto",
                      .doc = "Time integrator. `auto` (the default) takes the method with the least work per unit time "
                             "that the methods predict for a large dividing colony of the scene's Theta1, Theta2, beta "
                             "and dt, from a cost model fitted to measured wall times (euler up to Theta2/(Theta1 "
                             "beta) ~ 5e2, rkc1 above; the run summary, `colony run --check` and the file's "
                             "`integrator` and `integrator_reason` attributes say what it chose and why). `euler`: the paper's explicit Euler scheme, the reference; its step is "
                             "bounded by 2/(7.3 Theta2/Theta1). `rkc1`: first-order Runge-Kutta-Chebyshev for stiff "
                             "cases (Theta2/(Theta1 beta) above ~5e2), the fastest there: each step of dt takes s ~ sqrt(dt "
                             "|lambda_max| / 1.68) force evaluations. `rkc`: the second-order variant, s ~ sqrt(dt "
                             "|lambda_max| / 0.65). With both, the division transients at a step's start are resolved "
                             "by Euler substeps first. See the README, \"Choosing an integrator\"."},
    [K_RELAX] = {S_RUN, "relax", .type = T_WORD, .off = AT(relax_local, int), WORDS("global", "local"), VALUES(0, 1),
                 .def = "global",
                 .doc = "How `rkc` and `rkc1` resolve the transient after divisions (Euler has none to resolve). "
                        "`global`: Euler substeps on every particle, spending that time of the step. `local` "
                        "(experimental): the same substeps on the daughters and the neighbours they reach in that many "
                        "contacts only, in no time, then the slow motion of those substeps taken back out; cheaper where "
                        "most of the colony is far from any division (a deep channel), measured against `global` in the "
                        "README (\"Choosing an integrator\")."},
    [K_T_END] = {S_RUN, "t_end", POSITIVE(t_end), .units = "t*",
                 .doc = "Stop at the end of the first step with t >= t_end (whole steps only, so the overshoot is below "
                        "dt and a restart continues the run exactly)."},
    [K_STOP_R_CHI] = {S_RUN, "stop_R_chi", POSITIVE(stop_R_chi), .only = FREE_ONLY,
                      .only_why = "use stop_L_chi in a channel", .units = "chi",
                      .doc = "Stop when the colony radius R (Methods: mean half-extent of the active centres) reaches "
                             "stop_R_chi x chi."},
    [K_STOP_L_CHI] = {S_RUN, "stop_L_chi", POSITIVE(stop_L_chi), .only = CHANNEL_ONLY,
                      .only_why = "use stop_R_chi for a free colony", .units = "chi",
                      .doc = "Stop when the front L = max(1, max y_i) over active cells reaches stop_L_chi x chi."},
    [K_MAX_CELLS] = {S_RUN, "max_cells", .type = T_COUNT, .off = AT(max_cells, long), .units = "cells",
                     .doc = "Stop when the number of active cells reaches max_cells."},
    [K_WALL_TIME] = {S_RUN, "wall_time", POSITIVE(wall_time), .units = "seconds",
                     .doc = "Stop after this much wall-clock time (a budget; the end point then depends on the "
                            "machine)."},

    [K_FRAME_DT] = {S_OUTPUT, "frame_dt", NONNEG(frame_dt), .def = "0", .units = "t*",
                    .doc = "Time between stored frames (cell positions, radii, types, ids, clones, plus `fields`). 0: "
                           "the initial and final frames only."},
    [K_SERIES_DT] = {S_OUTPUT, "series_dt", NONNEG(series_dt), .def = "0.1", .units = "t*",
                     .doc = "Time between time-series samples (t, N, R or L, area A, ...). 0: every step."},
    [K_FIELDS] = {S_OUTPUT, "fields", .type = T_FLAGS, .off = AT(fields, unsigned),
                  WORDS("velocity", "overlap", "generation", "growth"),
                  VALUES(COL_FIELD_VELOCITY, COL_FIELD_OVERLAP, COL_FIELD_GENERATION, COL_FIELD_GROWTH), .def = "none",
                  .doc = "Extra per-cell datasets in every frame: velocity (dr/dt), total overlap d_i, generation, "
                         "growth rate da/dt. Comma and/or blank separated."},
    [K_PROFILES] = {S_OUTPUT, "profiles", .type = T_FLAGS, .off = AT(profiles, unsigned),
                    WORDS("overlap", "velocity", "stress", "radius"),
                    VALUES(COL_PROF_OVERLAP, COL_PROF_VELOCITY, COL_PROF_STRESS, COL_PROF_RADIUS), .all = 1,
                    .def = "none",
                    .doc = "Binned profiles stored with every frame: annuli about the centroid (free) or slabs in y "
                           "(channel). `stress` is the virial sigma_xx, sigma_xy, sigma_yy and the pressure; `radius` "
                           "the mean cell radius (the rings of Fig. 1d)."},
    [K_PROFILE_WIDTH] = {S_OUTPUT, "profile_width", POSITIVE(profile_width), .def_doc = "the Methods' rule",
                         .units = "a", .doc = "Bin width of the profiles; unset: 5 a if Theta1 < 1e-2, else 1 a."},
    [K_CHECKPOINT_WALL] = {S_OUTPUT, "checkpoint_wall", NONNEG(checkpoint_wall), .def = "600",
                           .units = "s (wall clock)",
                           .doc = "Write the restart checkpoint this often while running, so that a killed run can be "
                                  "continued with `colony run --restart` from its last checkpoint; 0: only when the run "
                                  "ends. With restart_points = frames every frame is a restart point too."},
    [K_RESTART_POINTS] = {S_OUTPUT, "restart_points", .type = T_WORD, .off = AT(restart_frames, int),
                          WORDS("frames", "checkpoint"), VALUES(1, 0), .def = "frames",
                          .doc = "frames: every stored frame is an exact restart point (/restart: the state that "
                                 "/cells lacks, +38 % of file size on scenes/default.ini), so a run killed even by "
                                 "SIGKILL continues from its last complete frame, and `--restart RUN --frame K` from "
                                 "any frame. checkpoint: only the checkpoint is (written at the end and every "
                                 "checkpoint_wall seconds): smaller files, and a SIGKILL loses up to checkpoint_wall "
                                 "of the run."},
};

static int find_section(const char *name)
{
    for (int s = 0; s < S_COUNT; s++)
        if (strcmp(sections[s].name, name) == 0) return s;
    return -1;
}

static int find_key(int sec, const char *name)
{
    for (int k = 0; k < K_COUNT; k++)
        if (keys[k].sec == sec && strcmp(keys[k].name, name) == 0) return k;
    return -1;
}

/* "theta1, theta2": the keys of a section (or every section's name, sec < 0), for "unknown" messages. */
static void known_names(int sec, char *buf, size_t n)
{
    size_t len = 0;
    buf[0] = '\0';
    for (int k = 0; k < (sec < 0 ? S_COUNT : K_COUNT); k++) {
        if (sec >= 0 && keys[k].sec != sec) continue;
        int w = snprintf(buf + len, n - len, "%s%s", len ? ", " : "", sec < 0 ? sections[k].name : keys[k].name);
        if (w < 0 || (size_t)w >= n - len) return;
        len += (size_t)w;
    }
}

/* The word of key k that stands for value v ("channel" for COL_GEOM_CHANNEL of [geometry] type). */
static const char *word_of(int k, unsigned v)
{
    for (int i = 0; keys[k].words[i]; i++)
        if (keys[k].values[i] == v) return keys[k].words[i];
    return "?";
}

static const char *geometry_name(int where)
{
    return word_of(K_TYPE, where == CHANNEL_ONLY ? COL_GEOM_CHANNEL : COL_GEOM_FREE);
}

/* ---------- parsing context (shared by the reader and the handler) ---------- */

typedef struct {
    col_scene *sc;
    const char *text;      /* what the reader feeds to inih */
    size_t len, pos;
    int lineno;            /* line the reader handed out last, i.e. the one inih is processing */

    int err;               /* an error has been recorded in msg; the reader then stops the parse */
    int err_line;          /* line of that error (0: not tied to a line) */
    char msg[sizeof(((col_err *)0)->msg) - 256];

    int key_line[K_COUNT];          /* line where the file gives each key, 0 if it does not */
    const char *key_set[K_COUNT];   /* the --set that last gave the key, NULL if none */
    int sec_line[S_COUNT];          /* first header line of each section, 0 if absent */

    /* locate mode (col_scene_setup): only find where key `want` was given; no validation */
    int locate, want;
    int found_line;
    char found_set[512];
} ctx;

static void ctx_fail(ctx *c, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void ctx_fail(ctx *c, int line, const char *fmt, ...)
{
    if (c->err) return; /* keep the first error: later ones are often consequences */
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(c->msg, sizeof c->msg, fmt, ap);
    va_end(ap);
    c->err = 1;
    c->err_line = line;
}

/* Where key k's current value came from: "--set S.K=V", "FILE:LINE", or "FILE" when never given. */
static void origin(const ctx *c, int k, char *buf, size_t n)
{
    if (c->key_set[k])
        snprintf(buf, n, "--set %s", c->key_set[k]);
    else if (c->key_line[k])
        snprintf(buf, n, "%s:%d", c->sc->path, c->key_line[k]);
    else
        snprintf(buf, n, "%s", c->sc->path);
}

/* Values are quoted back in messages; a runaway value is cut so the message stays readable. */
static const char *shown(const char *v, char *buf, size_t n)
{
    size_t len = strlen(v);
    if (len < n) return v;
    snprintf(buf, n, "%.*s...", (int)(n - 4), v);
    return buf;
}


/* ---------- value parsers ---------- */

static int parse_number(const char *v, double *out)
{
    if (!*v || isspace((unsigned char)*v)) return -1;
    /* decimal only: strtod would also read hexadecimal ("0x1p-7"), which no scene or option means */
    for (const char *c = v; *c; c++)
        if (*c == 'x' || *c == 'X') return -1;
    char *end;
    errno = 0;
    double x = strtod(v, &end);
    /* the whole value must be the number: "1e-3x" or "1e-3 2" are mistakes, not 1e-3 */
    if (end == v || *end != '\0' || !isfinite(x)) return -1;
    *out = x;
    return 0;
}

/* "a number > 0", "a number in (0.3, 0.95]", "a number" */
static void range_text(const col_range *r, char *buf, size_t n)
{
    if (!isinf(r->lo) && !isinf(r->hi))
        snprintf(buf, n, "a number in %c%g, %g%c", r->lo_closed ? '[' : '(', r->lo, r->hi, r->hi_closed ? ']' : ')');
    else if (!isinf(r->lo))
        snprintf(buf, n, "a number %s %g", r->lo_closed ? ">=" : ">", r->lo);
    else if (!isinf(r->hi))
        snprintf(buf, n, "a number %s %g", r->hi_closed ? "<=" : "<", r->hi);
    else
        snprintf(buf, n, "a number");
}

static int in_range(double x, const col_range *r)
{
    if (!isinf(r->lo) && (r->lo_closed ? !(x >= r->lo) : !(x > r->lo))) return 0;
    if (!isinf(r->hi) && (r->hi_closed ? !(x <= r->hi) : !(x < r->hi))) return 0;
    return 1;
}

int col_parse_number(const char *v, const col_range *r, double *out, char *why, size_t n)
{
    double x;
    if (parse_number(v, &x) == 0 && in_range(x, r)) {
        *out = x;
        return 0;
    }
    char rt[96], vb[128];
    range_text(r, rt, sizeof rt);
    snprintf(why, n, "expected %s, got '%s'", rt, shown(v, vb, sizeof vb));
    return -1;
}

/* Look a word up in a NULL-terminated list (case-insensitive); index or -1. */
static int word_index(const char *v, const char *const *words)
{
    for (int i = 0; words[i]; i++)
        if (strcasecmp(v, words[i]) == 0) return i;
    return -1;
}

/* "free or channel", "`velocity`, `overlap`, `growth`": the words, each in quote, the last one after last_sep. */
static void word_list(const char *const *words, const char *quote, const char *last_sep, char *buf, size_t n)
{
    size_t len = 0;
    buf[0] = '\0';
    for (int i = 0; words[i]; i++) {
        int w = snprintf(buf + len, n - len, "%s%s%s%s", i == 0 ? "" : words[i + 1] ? ", " : last_sep, quote, words[i],
                         quote);
        if (w < 0 || (size_t)w >= n - len) return;
        len += (size_t)w;
    }
}

/* A comma and/or blank separated list of the words of kd; "none" alone gives 0 and, when kd->all, "all" alone
 * gives every bit. 0, -1 with the reason in detail, or -2 when out of memory. */
static int list_value(const char *v, const struct keydef *kd, unsigned *out, char *detail, size_t n)
{
    char *copy = strdup(v);
    if (!copy) return -2;
    unsigned acc = 0, all = 0;
    int count = 0, special = 0, saw_all = 0, bad = 0;
    char badword[96] = "";
    char *save = NULL;
    for (char *tok = strtok_r(copy, ", \t", &save); tok; tok = strtok_r(NULL, ", \t", &save)) {
        count++;
        if (strcasecmp(tok, "none") == 0 || (kd->all && strcasecmp(tok, "all") == 0)) {
            special++;
            saw_all = saw_all || strcasecmp(tok, "all") == 0;
            continue;
        }
        int i = word_index(tok, kd->words);
        if (i < 0) {
            if (!bad) snprintf(badword, sizeof badword, "%s", tok);
            bad = 1;
            continue;
        }
        acc |= kd->values[i];
    }
    for (int i = 0; kd->words[i]; i++) all |= kd->values[i];
    free(copy);
    if (bad || count == 0 || (special && count > 1)) {
        const char *what = bad ? "unknown word" : count == 0 ? "empty list" : "'none'/'all' must stand alone";
        snprintf(detail, n, " (%s%s%s%s)", what, bad ? " '" : "", bad ? badword : "", bad ? "'" : "");
        return -1;
    }
    *out = saw_all ? all : acc;
    return 0;
}

/* How the fixed-form types are said in messages ("expected ...") and in the documentation. */
static const struct {
    const char *expect, *doc;
} fixed_forms[] = {
    [T_COUNT] = {"a positive integer", "positive integer"},
    [T_SEED] = {"a non-negative integer below 2^64", "integer in [0, 2^64)"},
    [T_BOOL] = {"true or false (or yes/no, 1/0)", "boolean"},
};

/* What a value of kd must be: for messages ("a number > 0 or 'auto'", "free or channel"), or for the
 * documentation ("number > 0, or `auto`", "`free` or `channel`"). */
static void value_form(const struct keydef *kd, int doc, char *buf, size_t n)
{
    char t[256];
    switch (kd->type) {
    case T_NUMBER:
    case T_NUMBER_AUTO:
        range_text(&kd->r, t, sizeof t);
        snprintf(buf, n, "%s%s", doc ? t + 2 : t, kd->type == T_NUMBER ? "" : doc ? ", or `auto`" : " or 'auto'");
        return;
    case T_WORD:
        word_list(kd->words, doc ? "`" : "", " or ", buf, n);
        return;
    case T_FLAGS:
        word_list(kd->words, doc ? "`" : "", ", ", t, sizeof t);
        if (doc)
            snprintf(buf, n, "list from %s, %sor `none`", t, kd->all ? "or `all`, " : "");
        else
            snprintf(buf, n, "a comma/space separated list of %s, or 'none'%s", t, kd->all ? " or 'all'" : "");
        return;
    case T_INTEGRATOR: { /* the names of the integrators' table, so a new method appears here by itself */
        const char *names[16] = {"auto"};
        for (size_t q = 0; q + 2 < sizeof names / sizeof *names && col_integrator_at(q); q++)
            names[q + 1] = col_integrator_at(q)->name;
        word_list(names, doc ? "`" : "", " or ", buf, n);
        return;
    }
    default:
        snprintf(buf, n, "%s", doc ? fixed_forms[kd->type].doc : fixed_forms[kd->type].expect);
    }
}

/* Parse value v of key k into the scene: 0, or -1 with why = "expected ..., got '...'". */
static int set_value(col_scene *sc, int k, const char *v, char *why, size_t n)
{
    const struct keydef *kd = &keys[k];
    char *at = (char *)sc + kd->off;
    char detail[160] = "";
    double x;
    switch (kd->type) {
    case T_NUMBER:
        if (col_parse_number(v, &kd->r, &x, why, n) != 0) return -1;
        memcpy(at, &x, sizeof x);
        return 0;
    case T_NUMBER_AUTO: {
        const int is_auto = strcasecmp(v, "auto") == 0;
        if (is_auto) x = 0;
        else if (parse_number(v, &x) != 0 || !in_range(x, &kd->r)) break;
        memcpy(at, &x, sizeof x);
        memcpy((char *)sc + kd->aux, &is_auto, sizeof is_auto);
        return 0;
    }
    case T_COUNT: {
        /* 1e15 keeps the conversion to long exact */
        if (parse_number(v, &x) != 0 || !(x >= 1) || x != floor(x) || x > 1e15) break;
        const long l = (long)x;
        memcpy(at, &l, sizeof l);
        return 0;
    }
    case T_SEED: {
        int ok = *v != '\0';
        for (const char *p = v; *p; p++) ok = ok && isdigit((unsigned char)*p);
        if (!ok) break;
        errno = 0;
        const uint64_t u = (uint64_t)strtoull(v, NULL, 10);
        if (errno == ERANGE) break;
        memcpy(at, &u, sizeof u);
        return 0;
    }
    case T_BOOL: {
        static const char *const yes[] = {"true", "yes", "1", "on", NULL}, *const no[] = {"false", "no", "0", "off", NULL};
        const int b = word_index(v, yes) >= 0 ? 1 : word_index(v, no) >= 0 ? 0 : -1;
        if (b < 0) break;
        memcpy(at, &b, sizeof b);
        return 0;
    }
    case T_WORD: {
        const int i = word_index(v, kd->words);
        if (i < 0) break;
        const int w = (int)kd->values[i];
        memcpy(at, &w, sizeof w);
        return 0;
    }
    case T_FLAGS: {
        unsigned bits;
        const int rc = list_value(v, kd, &bits, detail, sizeof detail);
        if (rc == -2) {
            snprintf(why, n, "out of memory");
            return -1;
        }
        if (rc != 0) break;
        memcpy(at, &bits, sizeof bits);
        return 0;
    }
    case T_INTEGRATOR: {
        const size_t cap = sizeof ((col_scene *)0)->integrator; /* the one key of this type */
        if (strlen(v) >= cap || (!col_integrator_find(v) && strcmp(v, "auto") != 0)) break;
        snprintf(at, cap, "%s", v);
        return 0;
    }
    }
    char form[320], vb[128];
    value_form(kd, 0, form, sizeof form);
    snprintf(why, n, "expected %s, got '%s'%s", form, shown(v, vb, sizeof vb), detail);
    return -1;
}

/* ---------- the reader and the handler ---------- */

/* fgets() over the in-memory text, one line per call, counting lines. Leading blanks are dropped so that
 * an indented line is an ordinary line (inih would otherwise take it as a multi-line continuation of the
 * previous value, and report it as a confusing duplicate key). Section headers are checked here. */
static char *reader(char *str, int num, void *stream)
{
    ctx *c = stream;
    if (c->err || c->pos >= c->len || num < 4) return NULL;
    const char *p = c->text + c->pos;
    const char *nl = memchr(p, '\n', c->len - c->pos);
    size_t n = nl ? (size_t)(nl - p) : c->len - c->pos;
    c->pos += n + (nl ? 1 : 0);
    c->lineno++;
    if (c->lineno == 1 && n >= 3 && memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3, n -= 3; /* UTF-8 BOM */
    while (n && isspace((unsigned char)*p)) p++, n--;
    while (n && isspace((unsigned char)p[n - 1])) n--; /* also drops the '\r' of CRLF files */

    if (c->locate) {
        /* the overrides are kept at the end of the text as "; --set S.K=V" comments */
        static const char tag[] = "; --set ";
        const size_t tl = sizeof tag - 1;
        if (n > tl && memcmp(p, tag, tl) == 0) {
            const struct keydef *kd = &keys[c->want];
            char want[128];
            int w = snprintf(want, sizeof want, "%s.%s", sections[kd->sec].name, kd->name);
            const char *q = p + tl, *eq = memchr(q, '=', n - tl);
            if (eq && w > 0) {
                const char *a = q, *b = eq;
                while (a < b && isspace((unsigned char)*a)) a++;
                while (b > a && isspace((unsigned char)b[-1])) b--;
                if ((size_t)(b - a) == (size_t)w && memcmp(a, want, (size_t)w) == 0)
                    snprintf(c->found_set, sizeof c->found_set, "%.*s", (int)(n - tl), q);
            }
        }
    }

    if (n && *p == '[') {
        const char *close = memchr(p, ']', n);
        if (close) {
            const char *a = p + 1, *b = close;
            while (a < b && isspace((unsigned char)*a)) a++;
            while (b > a && isspace((unsigned char)b[-1])) b--;
            char name[64];
            snprintf(name, sizeof name, "%.*s", (int)(b - a), a);
            /* after the header only a comment may follow; inih would silently ignore anything else */
            const char *rest = close + 1, *end = p + n;
            while (rest < end && isspace((unsigned char)*rest)) rest++;
            if (!c->locate && rest < end && *rest != ';' && *rest != '#') {
                ctx_fail(c, c->lineno, "%s:%d: syntax error: unexpected text '%.*s' after [%s]", c->sc->path,
                         c->lineno, (int)(end - rest), rest, name);
                return NULL;
            }
            int s = find_section(name);
            if (s < 0 && !c->locate) {
                char known[128];
                known_names(-1, known, sizeof known);
                ctx_fail(c, c->lineno, "%s:%d: unknown section [%.*s] (known: %s)", c->sc->path, c->lineno,
                         (int)(b - a), a, known);
                return NULL;
            }
            if (s >= 0 && !c->sec_line[s]) c->sec_line[s] = c->lineno;
            /* hand inih the normalised header ("[ model ]" -> "[model]") so its section names are ours */
            snprintf(str, (size_t)num, "[%s]\n", s >= 0 ? sections[s].name : "");
            return str;
        }
        /* no ']': passed on unchanged, inih reports it as a syntax error */
    }
    if (n + 2 > (size_t)num) {
        if (n && (*p == ';' || *p == '#')) { /* a long comment is harmless: its text is never used */
            snprintf(str, (size_t)num, ";\n");
            return str;
        }
        if (!c->locate) {
            ctx_fail(c, c->lineno, "%s:%d: line too long (%zu characters; at most %d)", c->sc->path, c->lineno,
                     n, num - 2);
            return NULL;
        }
        n = (size_t)num - 2;
    }
    memcpy(str, p, n);
    str[n] = '\n';
    str[n + 1] = '\0';
    return str;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
    ctx *c = user;
    if (c->err) return 0;
    const int s = find_section(section);
    const int k = s >= 0 ? find_key(s, name) : -1;
    if (c->locate) {
        if (k == c->want && !c->found_line) c->found_line = c->lineno;
        return 1;
    }
    const char *path = c->sc->path;
    if (s < 0) { /* the reader rejects unknown headers, so this is a key before the first header */
        char known[128];
        known_names(-1, known, sizeof known);
        ctx_fail(c, c->lineno, "%s:%d: key '%s' is outside any section (put it under a header; sections: %s)",
                 path, c->lineno, name, known);
        return 0;
    }
    if (k < 0) {
        char known[256];
        known_names(s, known, sizeof known);
        ctx_fail(c, c->lineno, "%s:%d: unknown key '%s' in [%s] (known: %s)", path, c->lineno, name,
                 sections[s].name, known);
        return 0;
    }
    if (c->key_line[k]) {
        ctx_fail(c, c->lineno, "%s:%d: [%s] %s: duplicate key (first given at line %d)", path, c->lineno,
                 sections[s].name, name, c->key_line[k]);
        return 0;
    }
    c->key_line[k] = c->lineno;
    char why[512];
    if (set_value(c->sc, k, value, why, sizeof why) != 0) {
        ctx_fail(c, c->lineno, "%s:%d: [%s] %s: %s", path, c->lineno, sections[s].name, name, why);
        return 0;
    }
    return 1;
}

/* Text of line `line` of t (for syntax error messages). */
static void line_text(const char *t, int line, char *buf, size_t n)
{
    for (int l = 1; l < line && *t; l++) {
        const char *nl = strchr(t, '\n');
        if (!nl) {
            t += strlen(t);
            break;
        }
        t = nl + 1;
    }
    while (*t == ' ' || *t == '\t') t++;
    size_t len = strcspn(t, "\r\n");
    if (len > n - 4) {
        snprintf(buf, n, "%.*s...", (int)(n - 4), t);
        return;
    }
    snprintf(buf, n, "%.*s", (int)len, t);
}

/* Run inih over c->text. 0 on success; otherwise c->msg holds the first error in file order. */
static int parse_text(ctx *c)
{
    int rc = ini_parse_stream(reader, c, handler, c);
    if (c->locate) return 0;
    if (rc == -2) {
        c->err = 0;
        ctx_fail(c, 0, "%s: out of memory while parsing", c->sc->path);
        return -1;
    }
    /* inih keeps going after a syntax error and returns the first failing line; our own errors stop the
     * reader at once, so a syntax error reported on an earlier line is the first problem of the file */
    if (rc > 0 && (!c->err || rc < c->err_line)) {
        char lt[160];
        line_text(c->text, rc, lt, sizeof lt);
        c->err = 0;
        ctx_fail(c, rc, "%s:%d: syntax error: expected '[section]', 'key = value' or a comment, got '%s'",
                 c->sc->path, rc, lt);
        return -1;
    }
    return c->err ? -1 : 0;
}

/* ---------- loading ---------- */

static int read_file(const char *path, char **out, size_t *len, char *why, size_t n)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(why, n, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    size_t cap = 4096, used = 0;
    char *buf = malloc(cap);
    if (!buf) {
        fclose(f);
        snprintf(why, n, "%s: out of memory", path);
        return -1;
    }
    for (;;) {
        if (used + 1 >= cap) {
            if (cap >= SCENE_MAX_BYTES) {
                snprintf(why, n, "%s: cannot open: larger than %d bytes, not a scene file", path, SCENE_MAX_BYTES);
                goto fail;
            }
            char *nb = realloc(buf, cap * 2);
            if (!nb) {
                snprintf(why, n, "%s: out of memory", path);
                goto fail;
            }
            buf = nb, cap *= 2;
        }
        size_t got = fread(buf + used, 1, cap - 1 - used, f);
        used += got;
        if (got == 0) {
            if (ferror(f)) {
                snprintf(why, n, "%s: cannot open: %s", path, strerror(errno));
                goto fail;
            }
            break;
        }
    }
    fclose(f);
    buf[used] = '\0';
    if (memchr(buf, '\0', used)) {
        snprintf(why, n, "%s: cannot open: contains a NUL byte, not a text file", path);
        free(buf);
        return -1;
    }
    *out = buf;
    *len = used;
    return 0;
fail:
    fclose(f);
    free(buf);
    return -1;
}

/* Append s to the growing text. */
static int text_append(char **t, size_t *len, const char *s)
{
    size_t sl = strlen(s);
    char *nt = realloc(*t, *len + sl + 1);
    if (!nt) return -1;
    memcpy(nt + *len, s, sl + 1);
    *t = nt;
    *len += sl;
    return 0;
}

/* Split "section.key=value" (blanks around each part ignored). */
static int split_override(const char *o, char *sec, size_t ns, char *key, size_t nk, const char **value)
{
    const char *eq = strchr(o, '=');
    if (!eq || strchr(o, '\n')) return -1;
    const char *a = o, *b = eq;
    while (a < b && isspace((unsigned char)*a)) a++;
    while (b > a && isspace((unsigned char)b[-1])) b--;
    const char *dot = memchr(a, '.', (size_t)(b - a));
    if (!dot || dot == a || dot + 1 == b) return -1;
    const char *se = dot, *ks = dot + 1;
    while (se > a && isspace((unsigned char)se[-1])) se--;
    while (ks < b && isspace((unsigned char)*ks)) ks++;
    if (se == a || ks == b || (size_t)(se - a) >= ns || (size_t)(b - ks) >= nk) return -1;
    snprintf(sec, ns, "%.*s", (int)(se - a), a);
    snprintf(key, nk, "%.*s", (int)(b - ks), ks);
    *value = eq + 1;
    return 0;
}

static int apply_override(ctx *c, const char *o)
{
    char sec[64], key[64], val[1024];
    const char *v;
    if (split_override(o, sec, sizeof sec, key, sizeof key, &v) != 0) {
        ctx_fail(c, 0, "--set %s: malformed override, expected section.key=value (e.g. --set run.seed=7)", o);
        return -1;
    }
    while (isspace((unsigned char)*v)) v++;
    snprintf(val, sizeof val, "%s", v);
    for (size_t n = strlen(val); n && isspace((unsigned char)val[n - 1]);) val[--n] = '\0';
    const int s = find_section(sec);
    if (s < 0) {
        char known[128];
        known_names(-1, known, sizeof known);
        ctx_fail(c, 0, "--set %s: unknown section [%s] (known: %s)", o, sec, known);
        return -1;
    }
    const int k = find_key(s, key);
    if (k < 0) {
        char known[256];
        known_names(s, known, sizeof known);
        ctx_fail(c, 0, "--set %s: unknown key '%s' in [%s] (known: %s)", o, key, sec, known);
        return -1;
    }
    char why[512];
    if (set_value(c->sc, k, val, why, sizeof why) != 0) {
        ctx_fail(c, 0, "--set %s: [%s] %s: %s", o, sec, key, why);
        return -1;
    }
    c->key_set[k] = o; /* a later --set of the same key wins, like a later option on a command line */
    return 0;
}


static int given(const ctx *c, int k) { return c->key_line[k] || c->key_set[k]; }

/* A section is present when its header appears in the file or any of its keys is given. */
static int present(const ctx *c, int s)
{
    if (c->sec_line[s]) return 1;
    for (int k = 0; k < K_COUNT; k++)
        if (keys[k].sec == s && given(c, k)) return 1;
    return 0;
}

static int fits(int where, int channel) { return where == BOTH || (where == CHANNEL_ONLY) == channel; }

/* "where: [sec] key: what" for key k. */
static void key_fail(ctx *c, int k, const char *what)
{
    char where[1100];
    origin(c, k, where, sizeof where);
    ctx_fail(c, c->key_line[k], "%s: [%s] %s: %s", where, sections[keys[k].sec].name, keys[k].name, what);
}

/* Key k is required here and not given: report it. */
static int missing(ctx *c, int k, int channel)
{
    const struct keydef *kd = &keys[k];
    const struct secdef *sd = &sections[kd->sec];
    if (given(c, k) || !kd->need || !fits(kd->need_in, channel) || (sd->enables && !present(c, kd->sec))) return 0;
    char because[160] = "", why[512];
    if (sd->enables && c->sec_line[kd->sec])
        snprintf(because, sizeof because, "the [%s] section at line %d enables %s", sd->name, c->sec_line[kd->sec],
                 sd->enables);
    else if (sd->enables)
        snprintf(because, sizeof because, "a --set %s.* override enables %s", sd->name, sd->enables);
    const char *a = kd->need_why ? kd->need_why : "";
    if (*a || *because)
        snprintf(why, sizeof why, "required key missing (%s%s%s)", a, *a && *because ? "; " : "", because);
    else
        snprintf(why, sizeof why, "required key missing");
    key_fail(c, k, why);
    return 1;
}

/* Key k (or the word it was given) belongs to the other geometry: report it. */
static int misplaced(ctx *c, int k, int channel)
{
    const struct keydef *kd = &keys[k];
    if (!given(c, k)) return 0;
    int where = kd->only, word = -1;
    if (kd->word_only) {
        int v;
        memcpy(&v, (const char *)c->sc + kd->off, sizeof v);
        for (int i = 0; kd->words[i]; i++)
            if ((int)kd->values[i] == v) word = i, where = kd->word_only[i];
    }
    if (fits(where, channel)) return 0;
    char why[512];
    snprintf(why, sizeof why, "%s%sonly valid for geometry type = %s (%s)", word >= 0 ? kd->words[word] : "",
             word >= 0 ? " is " : "", geometry_name(where), kd->only_why);
    key_fail(c, k, why);
    return 1;
}

/* The checks that involve several keys, once the file and every override are in: section by section, its
 * required keys that are missing, then its keys (or words) given for the other geometry; then a stop
 * condition. */
double col_scene_initial_cells(const col_scene *sc)
{
    const double chi = col_chi(sc->theta1), dense = 1 / (M_PI * 0.7 * 0.7); /* per a^2: no radius is below 0.7 a */
    if (sc->geometry == COL_GEOM_CHANNEL)
        return sc->init_cells == COL_INIT_BLOCK ? sc->width * sc->init_depth * chi * dense : sc->width;
    return sc->init_cells == COL_INIT_DISC ? (double)sc->init_founders : 1;
}

double col_scene_disc_radius(const col_scene *sc)
{
    /* the lattice holds one site per 2 sqrt 3 a^2: N founders fill a disc of that area */
    return sqrt(2 * sqrt(3.0) * (double)sc->init_founders / M_PI);
}

double col_scene_initial_particles(const col_scene *sc)
{
    const double chi = col_chi(sc->theta1), dense = 1 / (M_PI * 0.7 * 0.7); /* per a^2: no radius is below 0.7 a */
    double n = col_scene_initial_cells(sc);
    if (sc->has_medium)
        n += sc->geometry == COL_GEOM_CHANNEL ? sc->width * sc->medium_thickness * chi * sc->medium_packing * dense
                                              : M_PI * pow(sc->medium_radius * chi, 2) * sc->medium_packing * dense;
    return n;
}

/* Sizes that pass every key's range but would overflow or exhaust the machine once the run starts: the
 * initial state's particles and memory, time intervals that cannot advance t, and profile bins. */
static int size_check(ctx *c, int channel)
{
    col_scene *sc = c->sc;
    char what[512];
    const double n = col_scene_initial_particles(sc), bytes = n * COL_BYTES_PER_PARTICLE;
    const double mem = (double)sysconf(_SC_PHYS_PAGES) * (double)sysconf(_SC_PAGESIZE);
    if (!(n <= (double)COL_MAX_PARTICLES) || (mem > 0 && !(bytes <= mem))) {
        const int k = sc->has_medium ? (channel ? K_THICKNESS : K_RADIUS) : K_WIDTH;
        snprintf(what, sizeof what, "the initial state would hold ~%.3g particles, ~%.3g bytes (at most %.3g particles; "
                 "this machine has %.3g bytes)", n, bytes, (double)COL_MAX_PARTICLES, mem);
        key_fail(c, given(c, k) || k != K_WIDTH ? k : K_WIDTH, what);
        return -1;
    }
    /* t advances by steps of at least 2^-50 of itself up to t_end (or 1 t* without one) */
    const double tmax = sc->t_end > 0 ? (sc->t_end > 1 ? sc->t_end : 1) : 1, tiny = tmax * 0x1p-50;
    static const int tk[] = {K_DT, K_FRAME_DT, K_SERIES_DT};
    const double tv[] = {sc->dt_auto ? 0 : sc->dt, sc->frame_dt, sc->series_dt};
    for (int q = 0; q < 3; q++)
        if (tv[q] > 0 && tv[q] < tiny) {
            snprintf(what, sizeof what, "%g t* cannot advance t past %g (below 2^-50 of it)", tv[q], tmax);
            key_fail(c, tk[q], what);
            return -1;
        }
    /* profile bins across the largest extent the scene states (the run checks each frame too) */
    const double chi = col_chi(sc->theta1);
    double extent = channel ? (sc->stop_L_chi > 0 ? sc->stop_L_chi * chi : 0) : (sc->stop_R_chi > 0 ? sc->stop_R_chi * chi : 0);
    if (sc->has_medium)
        extent = fmax(extent, channel ? (sc->init_depth + sc->medium_thickness) * chi : sc->medium_radius * chi);
    if (sc->profiles && sc->profile_width > 0 && !(extent / sc->profile_width < COL_PROFILE_MAX_BINS)) {
        snprintf(what, sizeof what, "%g a bins across %g a would be %.3g bins a frame, more than %g", sc->profile_width,
                 extent, extent / sc->profile_width, (double)COL_PROFILE_MAX_BINS);
        key_fail(c, K_PROFILE_WIDTH, what);
        return -1;
    }
    return 0;
}

static int cross_check(ctx *c)
{
    col_scene *sc = c->sc;
    const int channel = sc->geometry == COL_GEOM_CHANNEL;
    sc->has_medium = present(c, S_MEDIUM);
    for (int s = 0; s < S_COUNT; s++) {
        for (int k = 0; k < K_COUNT; k++)
            if (keys[k].sec == s && missing(c, k, channel)) return -1;
        for (int k = 0; k < K_COUNT; k++)
            if (keys[k].sec == s && misplaced(c, k, channel)) return -1;
    }
    if (sc->init_cells == COL_INIT_DEFAULT) sc->init_cells = channel ? COL_INIT_ROW : COL_INIT_SINGLE;
    if (sc->init_cells != COL_INIT_BLOCK)
        for (int k = K_DEPTH; k <= K_MODE; k++)
            if (given(c, k)) {
                key_fail(c, k, "only valid with [init] cells = block (the seeded front)");
                return -1;
            }
    if (sc->init_cells != COL_INIT_DISC && given(c, K_FOUNDERS)) {
        key_fail(c, K_FOUNDERS, "only valid with [init] cells = disc (the founders of a free colony)");
        return -1;
    }
    if (sc->init_cells == COL_INIT_DISC && sc->init_founders > 10000) {
        key_fail(c, K_FOUNDERS, "at most 10000 founders (a disc of radius ~100 a is a colony already)");
        return -1;
    }
    if (sc->init_cells == COL_INIT_DISC && given(c, K_STOP_R_CHI)) {
        /* the disc's R (Methods) is about its lattice radius: a stop inside it ends at once */
        const double R0 = col_scene_disc_radius(sc), chi = col_chi(sc->theta1);
        if (!(sc->stop_R_chi * chi > R0)) {
            char what[256];
            snprintf(what, sizeof what, "%g chi = %g a is inside the initial disc of %ld founders (radius ~%.3g a): the "
                     "run would end at once", sc->stop_R_chi, sc->stop_R_chi * chi, sc->init_founders, R0);
            key_fail(c, K_STOP_R_CHI, what);
            return -1;
        }
    }
    if (sc->init_cells == COL_INIT_BLOCK) {
        char what[256];
        const double depth = sc->init_depth * col_chi(sc->theta1);
        if (!(sc->init_amplitude <= depth - 1)) {
            snprintf(what, sizeof what, "%g a exceeds depth - 1 a = %g a (depth %g chi, chi = %g a): the block would have "
                     "no row at the troughs", sc->init_amplitude, depth - 1, sc->init_depth, col_chi(sc->theta1));
            key_fail(c, given(c, K_AMPLITUDE) ? K_AMPLITUDE : K_DEPTH, what);
            return -1;
        }
        const double slope = 2 * M_PI * (double)sc->init_mode * sc->init_amplitude / sc->width;
        if (!(slope <= 1)) {
            snprintf(what, sizeof what, "the seeded cosine's slope 2 pi mode amplitude / width = %g exceeds 1 (the slab "
                     "above it is prepared against a wall that pushes along y only)", slope);
            key_fail(c, given(c, K_AMPLITUDE) ? K_AMPLITUDE : K_MODE, what);
            return -1;
        }
        if (!(sc->width / (double)sc->init_mode >= 4)) {
            snprintf(what, sizeof what, "wavelength width / mode = %g / %ld = %g a is below 4 a, the cells' own size",
                     sc->width, sc->init_mode, sc->width / (double)sc->init_mode);
            key_fail(c, K_MODE, what);
            return -1;
        }
    }

    if (size_check(c, channel)) return -1;
    if (!(sc->t_end > 0 || sc->stop_R_chi > 0 || sc->stop_L_chi > 0 || sc->max_cells > 0 || sc->wall_time > 0)) {
        if (c->sec_line[S_RUN])
            ctx_fail(c, c->sec_line[S_RUN], "%s:%d: [run]: no stop condition (give at least one of t_end, %s, max_cells, wall_time)",
                     sc->path, c->sec_line[S_RUN], channel ? "stop_L_chi" : "stop_R_chi");
        else
            ctx_fail(c, 0, "%s: [run]: no stop condition (give at least one of t_end, %s, max_cells, wall_time)",
                     sc->path, channel ? "stop_L_chi" : "stop_R_chi");
        return -1;
    }
    return 0;
}

/* Every key's default, parsed like a given value (a bad default in the table fails every load). */
int col_scene_get(const col_scene *sc, const char *name, char *buf, size_t n, col_err *e)
{
    char sec[64], key[64];
    const char *dot = strchr(name, '.');
    if (!dot || (size_t)(dot - name) >= sizeof sec || strlen(dot + 1) >= sizeof key)
        return COL_FAIL(e, "'%s': expected section.key (e.g. run.stop_R_chi)", name);
    snprintf(sec, sizeof sec, "%.*s", (int)(dot - name), name);
    snprintf(key, sizeof key, "%s", dot + 1);
    const int s = find_section(sec);
    char known[1024];
    if (s < 0) {
        known_names(-1, known, sizeof known);
        return COL_FAIL(e, "'%s': no section [%s] (the sections are %s)", name, sec, known);
    }
    const int k = find_key(s, key);
    if (k < 0) {
        known_names(s, known, sizeof known);
        return COL_FAIL(e, "'%s': no key %s in [%s] (its keys are %s)", name, key, sec, known);
    }
    const struct keydef *kd = &keys[k];
    const char *at = (const char *)sc + kd->off;
    switch (kd->type) {
    case T_NUMBER_AUTO:
        if (*(const int *)((const char *)sc + kd->aux)) {
            snprintf(buf, n, "auto");
            break;
        }
        /* fall through */
    case T_NUMBER: snprintf(buf, n, "%.17g", *(const double *)at); break;
    case T_COUNT: snprintf(buf, n, "%ld", *(const long *)at); break;
    case T_SEED: snprintf(buf, n, "%llu", (unsigned long long)*(const uint64_t *)at); break;
    case T_BOOL: snprintf(buf, n, "%s", *(const int *)at ? "true" : "false"); break;
    case T_WORD: snprintf(buf, n, "%s", word_of(k, (unsigned)*(const int *)at)); break;
    case T_FLAGS: {
        const unsigned v = *(const unsigned *)at;
        size_t len = 0;
        buf[0] = 0;
        for (int i = 0; kd->words[i]; i++)
            if (v & kd->values[i] && len < n)
                len += (size_t)snprintf(buf + len, n - len, "%s%s", len ? ", " : "", kd->words[i]);
        if (!v) snprintf(buf, n, "none");
        break;
    }
    case T_INTEGRATOR: snprintf(buf, n, "%s", at); break;
    }
    return 0;
}

static int scene_defaults(col_scene *sc, col_err *e)
{
    char why[512];
    for (int k = 0; k < K_COUNT; k++)
        if (keys[k].def && set_value(sc, k, keys[k].def, why, sizeof why) != 0)
            return COL_FAIL(e, "internal error: the default of [%s] %s: %s", sections[keys[k].sec].name, keys[k].name, why);
    return 0;
}

static int load_text(col_scene *sc, const char *path, char *text, size_t len, char *const *sets, int nsets, col_err *e)
{
    ctx *c = calloc(1, sizeof *c); /* a few kB: kept off the stack */
    if (!c) {
        free(text);
        return COL_FAIL(e, "out of memory");
    }
    c->sc = sc;
    c->text = text;
    c->len = len;
    int rc = parse_text(c);
    for (int i = 0; rc == 0 && i < nsets; i++) rc = apply_override(c, sets[i]);
    if (rc == 0) rc = cross_check(c);

    sc->source = rc == 0 ? strdup(text) : NULL;
    if (rc == 0 && !sc->source) rc = -2;
    size_t olen = 0;
    for (int i = 0; rc == 0 && i < nsets; i++) olen += strlen(sets[i]) + 1;
    sc->overrides = rc == 0 ? calloc(olen + 1, 1) : NULL;
    if (rc == 0 && !sc->overrides) rc = -2;
    for (int i = 0; rc == 0 && i < nsets; i++) strcat(strcat(sc->overrides, sets[i]), "\n");
    /* the scene's text for the output file: the file as read, then the overrides as comments */
    if (rc == 0 && len && text[len - 1] != '\n' && text_append(&text, &len, "\n")) rc = -2;
    for (int i = 0; rc == 0 && i < nsets; i++)
        if (text_append(&text, &len, "; --set ") || text_append(&text, &len, sets[i]) ||
            text_append(&text, &len, "\n"))
            rc = -2;

    if (rc != 0) {
        if (rc == -2) ctx_fail(c, 0, "%s: out of memory", path);
        COL_FAIL(e, "%s", c->msg);
        free(c);
        free(text);
        free(sc->source);
        free(sc->overrides);
        memset(sc, 0, sizeof *sc); /* nothing left to free; col_scene_free() stays safe */
        return -1;
    }
    free(c);
    sc->text = text;
    return 0;
}

int col_scene_load(col_scene *sc, const char *path, char *const *sets, int nsets, col_err *e)
{
    memset(sc, 0, sizeof *sc);
    if (strlen(path) >= sizeof sc->path) return COL_FAIL(e, "%.200s...: cannot open: path too long", path);
    snprintf(sc->path, sizeof sc->path, "%s", path);
    if (scene_defaults(sc, e) != 0) return -1;
    char why[1400];
    char *text = NULL;
    size_t len = 0;
    if (read_file(path, &text, &len, why, sizeof why) != 0) return COL_FAIL(e, "%s", why);
    return load_text(sc, path, text, len, sets, nsets, e);
}

int col_scene_load_text(col_scene *sc, const char *name, const char *text_in, const char *overrides, char *const *sets,
                        int nsets, col_err *e)
{
    memset(sc, 0, sizeof *sc);
    snprintf(sc->path, sizeof sc->path, "%s", name);
    if (scene_defaults(sc, e) != 0) return -1;
    int nold = 0;
    for (const char *p = overrides; p && *p; p++) nold += *p == '\n' || p[1] == 0;
    char **all = calloc((size_t)(nold + nsets) + 1, sizeof *all);
    char *text = strdup(text_in), *ov = overrides ? strdup(overrides) : NULL;
    if (!all || !text || (overrides && !ov)) {
        free(all), free(text), free(ov);
        return COL_FAIL(e, "out of memory");
    }
    int k = 0;
    char *save = NULL;
    for (char *tok = ov ? strtok_r(ov, "\n", &save) : NULL; tok; tok = strtok_r(NULL, "\n", &save))
        if (*tok) all[k++] = tok; /* every stored override, not only the first */
    for (int i = 0; i < nsets; i++) all[k + i] = sets[i];
    const int rc = load_text(sc, name, text, strlen(text), all, k + nsets, e); /* takes text */
    free(all);
    free(ov);
    return rc;
}

void col_scene_free(col_scene *sc)
{
    if (!sc) return;
    free(sc->text);
    free(sc->source);
    free(sc->overrides);
    sc->text = sc->source = sc->overrides = NULL;
}

/* Where key k of a loaded scene was given ("--set ...", "FILE:LINE" or "FILE"), found by parsing the
 * stored text again: the scene struct keeps values, not their lines. */
static void locate_key(const col_scene *sc, int k, char *buf, size_t n)
{
    ctx *c = calloc(1, sizeof *c);
    if (!c || !sc->text) {
        free(c);
        snprintf(buf, n, "%s", sc->path);
        return;
    }
    c->sc = (col_scene *)sc; /* locate mode never writes to the scene */
    c->text = sc->text;
    c->len = strlen(sc->text);
    c->locate = 1;
    c->want = k;
    (void)parse_text(c);
    if (c->found_set[0])
        snprintf(buf, n, "--set %s", c->found_set);
    else if (c->found_line)
        snprintf(buf, n, "%s:%d", sc->path, c->found_line);
    else
        snprintf(buf, n, "%s", sc->path);
    free(c);
}

int col_scene_setup(const col_scene *sc, col_sim *s, const col_reporter *report, const volatile int *interrupt,
                    col_err *e)
{
    const double beta = sc->has_medium ? sc->beta : 1.0;
    if (col_sim_init(s, sc->theta1, sc->theta2, beta, sc->geometry, sc->width, sc->seed, e) != 0) {
        col_sim_free(s);
        return col_err_push(e, __func__, __LINE__);
    }
    int init = sc->init_cells;
    if (init == COL_INIT_DEFAULT) init = sc->geometry == COL_GEOM_CHANNEL ? COL_INIT_ROW : COL_INIT_SINGLE;
    const double chi = col_chi(sc->theta1);
    const int rc = init == COL_INIT_ROW     ? col_init_row(s, e)
                   : init == COL_INIT_BLOCK ? col_init_block(s, sc->init_depth * chi, sc->init_amplitude, sc->init_mode, e)
                   : init == COL_INIT_DISC  ? col_init_disc(s, sc->init_founders, e)
                                            : col_init_single(s, e);
    if (rc != 0) {
        col_sim_free(s);
        return col_err_push(e, __func__, __LINE__);
    }
    if (!sc->has_medium) return 0;

    /* The medium starts `gap` beyond the outermost point of the initial colony; over a block, `gap` beyond
     * the seeded front h(x) + 1 a (no block cell reaches higher), following it. */
    const int channel = sc->geometry == COL_GEOM_CHANNEL;
    double extent = 0;
    for (size_t i = 0; i < s->n; i++) {
        const double r = channel ? s->y[i] + s->a[i] : hypot(s->x[i], s->y[i]) + s->a[i];
        if (r > extent) extent = r;
    }
    col_medium_spec m = {
        .inner = extent + sc->medium_gap,
        .packing = sc->medium_packing,
        .frac_large = sc->medium_frac_large,
        .relax_tol = 0.02,
        .relax_force = 1e-4,
        .relax_max_steps = 20000,
    };
    if (init == COL_INIT_BLOCK) {
        m.inner = sc->init_depth * chi + 1 + sc->medium_gap;
        m.amplitude = sc->init_amplitude, m.mode = sc->init_mode;
    }
    m.outer = channel ? m.inner + sc->medium_thickness * chi : sc->medium_radius * chi;
    /* the largest particles have diameter 2: a thinner region cannot hold a single one */
    if (!(m.outer > m.inner + 2)) {
        const int k = channel ? K_THICKNESS : K_RADIUS;
        char where[1100];
        locate_key(sc, k, where, sizeof where);
        col_sim_free(s);
        if (channel)
            return COL_FAIL(e,
                            "%s: [medium] thickness: the slab would be thinner than one particle: %g chi = %g a "
                            "(chi = %g a) must exceed 2 a",
                            where, sc->medium_thickness, sc->medium_thickness * chi, chi);
        return COL_FAIL(e,
                        "%s: [medium] radius: the annulus would be thinner than one particle: outer radius "
                        "%g chi = %g a (chi = %g a) must exceed inner radius %g a (colony %g a + gap %g a) + 2 a",
                        where, sc->medium_radius, m.outer, chi, m.inner, extent, sc->medium_gap);
    }
    int steps = 0;
    double maxov = 0;
    const size_t n_active = s->n;
    m.report = report;
    m.interrupt = interrupt;
    if (col_medium_build(s, &m, &steps, &maxov, e) != 0) {
        col_sim_free(s);
        return col_err_push(e, __func__, __LINE__);
    }
    col_report(report, COL_LOG_INFO, "medium: %zu passive particles in %s %.4g..%.4g a, relaxed in %d steps, largest overlap %.3g a",
            s->n - n_active, channel ? "y =" : "r =", m.inner, m.outer, steps, maxov);
    return 0;
}

/* ---------- documentation (the key section of scenes/README.md) ---------- */

#define DOC_WIDTH 100

/* The default column: a value (returns 1), or a rule, "required ..." or "—" (returns 0). */
static int default_doc(const struct keydef *kd, char *buf, size_t n)
{
    const struct secdef *sd = &sections[kd->sec];
    double x;
    if (kd->def_doc) snprintf(buf, n, "%s", kd->def_doc);
    else if (kd->need && kd->need_in != BOTH) snprintf(buf, n, "required for %s", geometry_name(kd->need_in));
    else if (kd->need && sd->enables) snprintf(buf, n, "required if %s is present", sd->enables);
    else if (kd->need) snprintf(buf, n, "required");
    else if (!kd->def) snprintf(buf, n, "—");
    else if (parse_number(kd->def, &x) == 0) return snprintf(buf, n, "%s", kd->def), 1;
    else return snprintf(buf, n, "`%s`", kd->def), 1;
    return 0;
}

/* The geometry column: "both", "channel only", "`row`: channel only"; NULL when the key fits both. */
static const char *where_doc(const struct keydef *kd, char *buf, size_t n)
{
    if (kd->only) return snprintf(buf, n, "%s only", geometry_name(kd->only)), buf;
    size_t len = 0;
    buf[0] = '\0';
    for (int i = 0; kd->word_only && kd->words[i]; i++)
        if (kd->word_only[i] != BOTH && len < n)
            len += (size_t)snprintf(buf + len, n - len, "%s`%s`: %s only", len ? "; " : "", kd->words[i],
                                    geometry_name(kd->word_only[i]));
    return len ? buf : NULL;
}

/* Does any key of section s belong to one geometry (the section's table then has a geometry column)? */
static int has_where(int s)
{
    char buf[128];
    for (int k = 0; k < K_COUNT; k++)
        if (keys[k].sec == s && where_doc(&keys[k], buf, sizeof buf)) return 1;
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
    const struct secdef *sd = &sections[s];
    const int geo = has_where(s);
    fprintf(f, "### [%s] (%s)\n\n", sd->name, sd->when);
    if (sd->intro) wrap(f, sd->intro, 0, 0), fputc('\n', f);
    fprintf(f, "| key | type, range | default | units | meaning |%s\n", geo ? " geometry |" : "");
    fprintf(f, "|---|---|---|---|---|%s\n", geo ? "---|" : "");
    for (int k = 0; k < K_COUNT; k++) {
        const struct keydef *kd = &keys[k];
        if (kd->sec != s) continue;
        char form[320], def[128], where[128], name[64];
        value_form(kd, 1, form, sizeof form);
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
    const struct secdef *sd = &sections[s];
    fprintf(f, "[%s] (%s)\n", sd->name, sd->when);
    if (sd->intro) fputs("\n  ", f), wrap(f, sd->intro, 2, 2);
    for (int k = 0; k < K_COUNT; k++) {
        const struct keydef *kd = &keys[k];
        if (kd->sec != s) continue;
        /* "gap = number >= 0 (default 0.5; in a)" */
        char form[320], def[136] = "default ", units[80], where[128], line[1024];
        const char *notes[3];
        int nn = 0;
        value_form(kd, 1, form, sizeof form);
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

double col_scene_beta_min(const col_scene *sc) { return sc->has_medium && sc->beta < 1 ? sc->beta : 1.0; }

const col_integrator *col_scene_integrator(const col_scene *sc, char *why, size_t n)
{
    if (strcmp(sc->integrator, "auto") != 0) {
        snprintf(why, n, "named by the scene");
        return col_integrator_find(sc->integrator);
    }
    const col_cost_query q = {sc->theta1, sc->theta2, col_scene_beta_min(sc), sc->dt_auto ? 0 : sc->dt};
    return col_integrator_auto(&q, why, n);
}
