/* The resting cells' list build (sim/neighbors.c): while cells sleep, the asleep ones are binned once into a
 * grid of their own and each build bins only the others. What must hold, on a channel whose bulk is asleep:
 *
 *   - every contact of every computed cell (awake, or asleep and due for its check) is in its row: checked
 *     against all N^2 pairs, with the list's positions (at its build);
 *   - the rows are sorted by cell index, and the rates do not depend on when the resting grid was built: a
 *     build from a fresh resting grid gives the same rates, bit for bit (what makes a restart exact);
 *   - the rates equal those of the full grid's build (sleep's old path) up to the rounding of a different
 *     order of summation: each rate is a sum of at most a row's length of pair terms, so reordering changes
 *     it by at most (row length) x DBL_EPSILON x the sum of the terms' magnitudes; that sum is bounded here
 *     by 4 x (row length) x the largest rate of any cell (the pair terms of a jammed cell are of the order
 *     of the largest rates, cancelling), a bound of 4 len^2 eps max|rate|. */
#include "check.h"
#include "sim/geometry.h"
#include "sim/sim.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static col_err e;

int main(void)
{
    col_sim s;
    int ok = col_sim_init(&s, 1e-2, 1.0, 1.0, COL_GEOM_CHANNEL, 40, 1, &e) == 0 && col_init_row(&s, &e) == 0;
    s.sleep_tol = 0.03, s.sleep_mode = 2;
    col_sim_set_dt_auto(&s, 0);
    while (ok && s.t < 8) ok = col_step(&s, &e) == 0;
    size_t asleep = 0, in_rest = 0;
    for (size_t i = 0; i < s.n; i++) asleep += s.calm[i] >= COL_ASLEEP, in_rest += i < s.rest_n && s.rest_in[i];
    CHECK(ok && asleep > s.n / 5 && in_rest > 0, "a channel w = 40 a grown to t = %.2f: %zu cells, %zu asleep, %zu in the resting grid%s%s",
          s.t, s.n, asleep, in_rest, ok ? "" : ": ", ok ? "" : e.msg);

    /* the rows of a fresh build, as the step's first evaluation makes them (asleep cells not due: frozen) */
    s.sleep_mode = 2;
    s.nl.valid = 0;
    ok = ok && col_forces_in_order(&s, &e) == 0;
    const size_t n = s.n;
    double *va = malloc(3 * n * sizeof *va), *vb = malloc(3 * n * sizeof *vb);
    for (size_t i = 0; i < n; i++) va[3 * i] = s.vx[i], va[3 * i + 1] = s.vy[i], va[3 * i + 2] = s.da[i];
    long missing = 0, unsorted = 0, computed = 0;
    int longest = 0;
    const col_nlist *l = &s.nl;
    for (size_t i = 0; i < n && ok; i++) {
        if (col_sleep_frozen(&s, i)) continue;
        computed++;
        const int len = l->off[i + 1] - l->off[i];
        longest = len > longest ? len : longest;
        for (int m = l->off[i] + 1; m < l->off[i + 1]; m++) unsorted += l->list[m] <= l->list[m - 1];
        for (size_t j = 0; j < n; j++) {
            if (j == i) continue;
            double dx = l->x0[j] - l->x0[i];
            const double dy = l->y0[j] - l->y0[i], sr = l->a0[i] + l->a0[j];
            dx = col_min_image(dx, s.width, 0.5 * s.width);
            if (dx * dx + dy * dy >= sr * sr) continue;
            int found = 0;
            for (int m = l->off[i]; m < l->off[i + 1] && !found; m++) found = (size_t)l->list[m] == j;
            missing += !found;
        }
    }
    CHECK(ok && computed > 0 && missing == 0 && unsorted == 0,
          "every contact of the %ld computed cells is in its row (against all N^2 pairs): %ld missing; rows sorted "
          "by index: %ld out of order",
          computed, missing, unsorted);

    /* a resting grid built now instead: the same rates, bit for bit */
    s.rest_valid = 0, s.nl.valid = 0;
    ok = ok && col_forces_in_order(&s, &e) == 0;
    long differ = 0;
    for (size_t i = 0; i < n; i++)
        differ += s.vx[i] != va[3 * i] || s.vy[i] != va[3 * i + 1] || s.da[i] != va[3 * i + 2];
    CHECK(ok && differ == 0, "a resting grid built at another step gives the same rates, bit for bit: %ld cells differ",
          differ);

    /* the full grid's build (as with sleep off, the asleep rows left empty): the same up to reordering */
    const double tol_saved = s.sleep_tol;
    s.sleep_tol = 0, s.nl.valid = 0;
    ok = ok && col_forces_in_order(&s, &e) == 0;
    s.sleep_tol = tol_saved;
    for (size_t i = 0; i < n; i++) vb[3 * i] = s.vx[i], vb[3 * i + 1] = s.vy[i], vb[3 * i + 2] = s.da[i];
    double vmax = 0, worst = 0;
    for (size_t q = 0; q < 3 * n; q++) vmax = fmax(vmax, fabs(vb[q]));
    for (size_t q = 0; q < 3 * n; q++) worst = fmax(worst, fabs(va[q] - vb[q]));
    const double bound = 4.0 * longest * longest * DBL_EPSILON * vmax;
    CHECK(ok && worst <= bound,
          "the rates equal the full grid's up to the order of summation: largest difference %.3g, bound %.3g "
          "(4 x %d^2 x eps x max |rate| %.3g)",
          worst, bound, longest, vmax);

    /* the direct path (a dividing colony under Euler: no list, the rows straight from both grids): the awake
     * cells' rates as the list's, up to the same rounding bound (the same order; the list kernel's arithmetic
     * may differ) */
    uint8_t *awake = malloc(n);
    for (size_t i = 0; i < n; i++) awake[i] = s.calm[i] < COL_ASLEEP;
    col_sleep_begin_step(&s);
    s.grid_when_dividing = 1, s.nl.valid = 0; /* a list to rebuild: the direct path instead */
    ok = ok && col_forces_in_order(&s, &e) == 0;
    double worst2 = 0;
    long compared = 0;
    for (size_t i = 0; i < n; i++) {
        if (!awake[i]) continue;
        compared++;
        worst2 = fmax(worst2, fmax(fabs(s.vx[i] - va[3 * i]), fmax(fabs(s.vy[i] - va[3 * i + 1]), fabs(s.da[i] - va[3 * i + 2]))));
    }
    CHECK(ok && s.rates_from_grid == 2 && compared > 0 && worst2 <= bound,
          "the direct path (rates from both grids, no list; taken: %s) gives the list's rates for the %ld awake cells: "
          "largest difference %.3g, bound %.3g",
          s.rates_from_grid == 2 ? "yes" : "no", compared, worst2, bound);
    free(awake);
    free(va), free(vb);
    col_sim_free(&s);
    return check_done();
}
