/* colony: the per-cell fields of a simulation, described once.
 *
 * COL_CELL_FIELDS(X, X2) lists every per-cell array of col_sim. X describes a field of one column, X2 a
 * field of two (an (x, y) pair of members, stored interleaved as an n x 2 dataset):
 *   X (m,     ctype, kind, units, comment, flags, divlog, frames, init, dataset, frames_desc, ckpt_desc)
 *   X2(m, m2, ctype, kind, units, comment, flags, divlog, frames, init, dataset, frames_desc, ckpt_desc)
 * m, m2        the col_sim members (arrays of s->cap entries, s->n in use)
 * ctype, kind  C element type and the HDF5 type it is stored as (F64, I64, I32, U8, U16: little-endian)
 * units        the "units" attribute of its datasets
 * comment      what the member holds (the struct's comment)
 * flags        COL_F_*: permuted by col_sim_sort, stored in the checkpoint (since the first version)
 * divlog       COL_DIVLOG or COL_NOLOG: copied to the division log for each daughter, or not
 * frames       whether /cells/<dataset> is in the frames: COL_FRAMES_ALWAYS, 0 (never), or the
 *              COL_FIELD_* bit of [output] fields that asks for it
 * init         the value a new cell gets (col_sim_add, whose arguments then set x, y, a, type, id and
 *              clone), and a field a checkpoint lacks; an expression in s, the col_sim
 * dataset      the dataset's name in /cells and /checkpoint
 * frames_desc, ckpt_desc  the "description" attributes of /cells/<dataset> and /checkpoint/<dataset>
 * The order is the order of the datasets in the file (the /cells ones as [output] fields lists them).
 * Everything that walks the cells walks this list: allocation, free and growth (sim/state.c), the
 * grid-order permutation (sim/neighbors.c), col_sim_add, the division log (sim/division.c), frames and
 * checkpoint writing and reading (sim/h5_*.c) and docs/file-format.md's schema table (tests/test_schema_doc.c). */
#ifndef COL_FIELDS_H
#define COL_FIELDS_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include <stddef.h>

#define COL_F_SORT 1u   /* permuted into grid order by col_sim_sort */
#define COL_F_CKPT 2u   /* stored in /checkpoint: an exact restart needs it */
#define COL_F_LATE 4u   /* added to the checkpoint later: older files lack it, a restart then gives it init */
/* divlog column: COL_DIVLOG, copied to the division log (s->divlog, same member name) for each daughter,
 * or COL_NOLOG. Each is a macro that keeps or drops its argument: code for the logged members only. */
#define COL_DIVLOG(...) __VA_ARGS__
#define COL_NOLOG(...)
#define COL_FRAMES_ALWAYS 0x80000000u /* frames column: in every frame, whatever [output] fields says */

/* clang-format off */
#define COL_CELL_FIELDS(X, X2)                                                                 \
    X2(x, y, double, F64, "a", "centre positions",                                             \
      COL_F_SORT | COL_F_CKPT, COL_DIVLOG, COL_FRAMES_ALWAYS, 0, position,                     \
      "cell centre (x, y), all frames concatenated (rows per /frames/offset); channel: x in "  \
      "[0, width) periodic, wall at y = 0",                                                    \
      "checkpoint: cell centre (x, y)")                                                        \
    X(a, double, F64, "a", "radii",                                                            \
      COL_F_SORT | COL_F_CKPT, COL_NOLOG, COL_FRAMES_ALWAYS, 0, radius,                        \
      "cell radius a_i",                                                                       \
      "checkpoint: cell radius")                                                               \
    X(type, uint8_t, U8, "1", "COL_ACTIVE or COL_PASSIVE",                                     \
      COL_F_SORT | COL_F_CKPT, COL_NOLOG, COL_FRAMES_ALWAYS, 0, type,                          \
      "0 = active (grows, divides), 1 = passive (medium)",                                     \
      "checkpoint: 0 = active, 1 = passive")                                                   \
    X(id, int64_t, I64, "1", "unique id (never reused)",                                       \
      COL_F_SORT | COL_F_CKPT, COL_DIVLOG, COL_FRAMES_ALWAYS, 0, id,                           \
      "unique cell id, never reused",                                                          \
      "checkpoint: unique cell id")                                                            \
    X(clone, int64_t, I64, "1", "lineage label, inherited on division (-1 for passive)",       \
      COL_F_SORT | COL_F_CKPT, COL_NOLOG, COL_FRAMES_ALWAYS, 0, clone,                         \
      "lineage label, inherited on division (id of the founding cell)",                        \
      "checkpoint: lineage label")                                                             \
    X2(vx, vy, double, F64, "a/t*", "dr_i/dt (a rate of the current state: col_forces)",       \
      COL_F_SORT, COL_NOLOG, COL_FIELD_VELOCITY, 0, velocity,                                  \
      "velocity dr_i/dt (vx, vy) of the stored state; scale by u0 = 1/sqrt(theta1)",           \
      "")                                                                                      \
    X(d, double, F64, "a", "total overlap d_i (pairs + wall; col_forces)",                     \
      COL_F_SORT, COL_NOLOG, COL_FIELD_OVERLAP, 0, overlap,                                    \
      "total overlap d_i = sum_j d_ij H(d_ij) (+ wall overlap); scale by d_c = 1/theta2",      \
      "")                                                                                      \
    X(parent, int64_t, I64, "1", "id of the mother, -1 for initial cells",                     \
      COL_F_SORT | COL_F_CKPT, COL_DIVLOG, 0, -1, parent,                                      \
      "",                                                                                      \
      "checkpoint: mother's id, -1 for initial cells")                                         \
    X(gen, int32_t, I32, "1", "generation: mother's + 1",                                      \
      COL_F_SORT | COL_F_CKPT, COL_DIVLOG, COL_FIELD_GENERATION, 0, generation,                \
      "generation: 0 for initial cells, mother's + 1",                                         \
      "checkpoint: generation")                                                                \
    X(da, double, F64, "a/t*", "da_i/dt (0 for passive; col_forces)",                          \
      COL_F_SORT, COL_NOLOG, COL_FIELD_GROWTH, 0, growth,                                      \
      "growth rate da_i/dt = 1 - theta2 d_i (active cells; 0 for passive)",                    \
      "")                                                                                      \
    X(birth, double, F64, "t* = a/nu", "time of birth",                                        \
      COL_F_SORT | COL_F_CKPT, COL_NOLOG, 0, s->t, birth,                                      \
      "",                                                                                      \
      "checkpoint: time of birth")                                                             \
    X2(pvx, pvy, double, F64, "a/t*", "rattling detection: previous velocity",                 \
      COL_F_SORT | COL_F_CKPT | COL_F_LATE, COL_NOLOG, 0, 0, health_velocity,                  \
      "",                                                                                      \
      "checkpoint: velocity at the previous step start (rattling test)")                       \
    X(flips, uint16_t, U16, "1", "rattling detection: count of consecutive reversals",         \
      COL_F_SORT | COL_F_CKPT | COL_F_LATE, COL_NOLOG, 0, 0, health_reversals,                 \
      "",                                                                                      \
      "checkpoint: consecutive growing velocity reversals (rattling test; under rkc a rattle " \
      "raises the stage margin, so an exact restart needs them)")                             \
    X(calm, uint8_t, U8, "1", "sleep: steps in a row below the tolerance; COL_ASLEEP + check level once asleep", \
      COL_F_SORT | COL_F_CKPT | COL_F_LATE, COL_NOLOG, 0, 0, sleep_calm,                       \
      "",                                                                                      \
      "checkpoint: [run] sleep: steps in a row the cell's speed and growth stayed below the "  \
      "tolerance; 128 + L once asleep, checked every 16 x 2^L steps")
/* clang-format on */

/* COL_CF_<m>: the index of each field in the list (a pair by its first member), COL_NCELLFIELDS of them. */
#define COL_CF_ENUM_(m, ...) COL_CF_##m,
#define COL_CF_ENUM2_(m, m2, ...) COL_CF_##m,
enum { COL_CELL_FIELDS(COL_CF_ENUM_, COL_CF_ENUM2_) COL_NCELLFIELDS };
#undef COL_CF_ENUM_
#undef COL_CF_ENUM2_

/* The col_sim members, as X-macro helpers for the struct (sim/sim.h). */
#define COL_CF_MEMBER_(m, ctype, ...) ctype *m;
#define COL_CF_MEMBER2_(m, m2, ctype, ...) ctype *m, *m2;
/* ... col_frame's (sim/frame.h): one array per field, named as its dataset (a pair's interleaved, n x 2) */
#define COL_CF_FRAME_MEMBER_(m, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) ctype *ds;
#define COL_CF_FRAME_MEMBER2_(m, m2, ctype, kind, units, comment, flags, divlog, frames, init, ds, ...) ctype *ds;
/* ... and the division log's (the COL_DIVLOG ones) */
#define COL_CF_LOGGED_MEMBER_(m, ctype, kind, units, comment, flags, divlog, ...) divlog(ctype *m;)
#define COL_CF_LOGGED_MEMBER2_(m, m2, ctype, kind, units, comment, flags, divlog, ...) divlog(ctype *m, *m2;)

/* COL_EACH_MEMBER expands the statement COL_EACH(m) for every member (both of a pair), COL_EACH_SORTED for
 * those col_sim_sort permutes, COL_EACH_LOGGED for those the division log copies: define COL_EACH before,
 * #undef it after. */
#define COL_EACH_MEMBER COL_CELL_FIELDS(COL_EACH1_, COL_EACH2_)
#define COL_EACH1_(m, ...) COL_EACH(m)
#define COL_EACH2_(m, m2, ...) COL_EACH(m) COL_EACH(m2)
#define COL_EACH_SORTED COL_CELL_FIELDS(COL_SORTED1_, COL_SORTED2_)
#define COL_SORTED1_(m, ctype, kind, units, comment, flags, ...)                                  \
    if ((flags) & COL_F_SORT) { COL_EACH(m) }
#define COL_SORTED2_(m, m2, ctype, kind, units, comment, flags, ...)                              \
    if ((flags) & COL_F_SORT) { COL_EACH(m) COL_EACH(m2) }
#define COL_EACH_LOGGED COL_CELL_FIELDS(COL_LOGGED1_, COL_LOGGED2_)
#define COL_LOGGED1_(m, ctype, kind, units, comment, flags, divlog, ...) divlog(COL_EACH(m))
#define COL_LOGGED2_(m, m2, ctype, kind, units, comment, flags, divlog, ...) divlog(COL_EACH(m) COL_EACH(m2))

struct col_sim;
/* Give cells [i0, i1) of field f (COL_CF_*, or -1 for every field) the value of the list's init column. */
void col_sim_init_cells(struct col_sim *s, int f, size_t i0, size_t i1);

/* The binned profile fields (col_profile, sim/observables.c), described once: the col_profile member, the
 * /profiles dataset it is stored as, its units, its description (docs/file-format.md's schema table), and the [output]
 * profiles bit that stores it (0: every run with profiles). A new profile field is a row here and its
 * computation in col_profile_compute; allocation, storage, the schema and its documentation follow. */
/* clang-format off */
#define COL_PROFILE_FIELDS(X)                                                                      \
    X(lo, lo, "a", "inner bin edge: distance from /profiles/centre (annuli, free) or y (slabs, channel)", 0) \
    X(hi, hi, "a", "outer bin edge: distance from /profiles/centre (annuli, free) or y (slabs, channel)", 0) \
    X(count, count, "cells", "active cells whose centre lies in the bin", 0)                       \
    X(overlap, overlap, "a", "mean total overlap d_i of the bin's active cells; scale by d_c = 1/theta2", \
      COL_PROF_OVERLAP)                                                                            \
    X(velocity, velocity, "a/t*",                                                                  \
      "mean velocity of the bin's active cells: radial component (free) or y component (channel); " \
      "scale by u0 = 1/sqrt(theta1)", COL_PROF_VELOCITY)                                           \
    X(radius, radius, "a", "mean radius a_i of the bin's active cells", COL_PROF_RADIUS)          \
    X(sxx, sigma_xx, "K (= 1)",                                                                    \
      "virial stress sigma^xx = -(K/(2 A_bin)) sum_{i in bin} sum_j (a_i + a_j - d_ij) d_ij "      \
      "rhat^x rhat^x H(d_ij)", COL_PROF_STRESS)                                                    \
    X(sxy, sigma_xy, "K (= 1)",                                                                    \
      "virial stress sigma^xy = -(K/(2 A_bin)) sum_{i in bin} sum_j (a_i + a_j - d_ij) d_ij "      \
      "rhat^x rhat^y H(d_ij)", COL_PROF_STRESS)                                                    \
    X(syy, sigma_yy, "K (= 1)",                                                                    \
      "virial stress sigma^yy = -(K/(2 A_bin)) sum_{i in bin} sum_j (a_i + a_j - d_ij) d_ij "      \
      "rhat^y rhat^y H(d_ij)", COL_PROF_STRESS)                                                    \
    X(pressure, pressure, "K (= 1)", "pressure p = -(sigma^xx + sigma^yy)/2", COL_PROF_STRESS)
/* clang-format on */
#define COL_PF_ENUM_(m, ...) COL_PF_##m,
enum { COL_PROFILE_FIELDS(COL_PF_ENUM_) COL_NPROFILEFIELDS };
#undef COL_PF_ENUM_
#define COL_PF_MEMBER_(m, ...) double *m;

#ifdef __cplusplus
}
#endif

#endif
