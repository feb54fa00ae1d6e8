/* Sleeping cells: the cost of a step follows the colony's active layer, not its area.
 *
 * Behind the front of a colony whose growth is inhibited by pressure, growth and speed fall as ~exp(-depth/chi)
 * (measured on scenes/default.ini: 3-5 % of full growth and of u0 4 chi behind the front): the jammed bulk
 * hardly grows or moves, yet every step integrated it. With [run] sleep = TOL > 0, a cell whose speed stays
 * below TOL u0 and whose growth rate stays below TOL (full growth = 1 a nu) for COL_SLEEP_CALM steps in a row
 * falls asleep: frozen (its rates 0), and skipped by the force loops, so a step costs what its awake cells and
 * their contacts cost (sleeping bodies, as in rigid-body engines). An awake cell still feels an asleep
 * neighbour: the neighbour is in the grid, only its own sum is not taken. An asleep cell is checked (its
 * rates computed) every COL_SLEEP_CHECK steps at first, and half as often after each check that finds it calm,
 * down to every COL_SLEEP_CHECK << (COL_SLEEP_LEVELS - 1) steps; a check that finds its speed or growth above
 * COL_SLEEP_WAKE x TOL wakes it; so does an awake neighbour touching it that moves faster than COL_SLEEP_PUSH x
 * TOL u0 (a front that pushes into the bulk, a division beside it), at once. The cells that just fell asleep,
 * next to the awake ones, are the ones checked often.
 *
 * The approximation: an asleep cell neither grows nor moves, where it would at below TOL; the bulk's growth
 * left out, ~TOL chi per unit of front (the tail of the exponential), slows the front by a fraction ~TOL (README
 * "Sleep": measured against sleep = 0, with the seeds' scatter). The decisions are per cell, from the cell's
 * own rates: the same for any thread count; the counters are checkpointed (an exact restart). */
#include "sim.h"
#include "geometry.h"

#include <math.h>
#include <stdio.h>

/* Wake cell j: awake from now, its rattling test afresh, out of the resting grid (it will move); appended to
 * the live list when append is set (else the caller's loop visits it anyway). */
static void wake_cell(col_sim *s, int j, int append)
{
    col_nlist *l = &s->nl;
    s->calm[j] = 0;
    s->flips[j] = 0, s->pvx[j] = s->pvy[j] = 0;
    if ((size_t)j < s->rest_n) s->rest_in[j] = 0;
    if (!append || (l->listed && l->listed[j])) return; /* listed already: it fell asleep since the build, or was due */
    if (l->nlive < l->live_cap) l->live[l->nlive++] = j, l->listed[j] = 1;
    else l->live_n = 0; /* no room: the loops visit every cell until the next build */
}

/* Whether awake cell i moves faster than the wake threshold (asleep cells' rates are 0 here). Its growth is
 * left to the neighbours' own checks: in a jammed bulk the growth rates scatter by several tolerances from cell
 * to cell (a 1 % spread of overlaps is a 10 % spread of growth at Theta2 = 10), and waking on them kept the
 * bulk of Fig. 4b's channel awake. */
static inline int moving(const col_sim *s, long i, double wv2)
{
    return s->vx[i] * s->vx[i] + s->vy[i] * s->vy[i] > wv2;
}

/* Mark the asleep cells that touch cell i as woken, from its row of the neighbour list (updated by this step's
 * first evaluation). */
static void mark_touched_list(const col_sim *s, long i)
{
    const col_nlist *l = &s->nl;
    for (int m = l->off[i]; m < l->off[i + 1]; m++) {
        const int j = l->list[m];
        uint8_t cj;
#pragma omp atomic read
        cj = s->calm[j];
        if (cj < COL_ASLEEP) continue; /* (other threads mark asleep cells only: either value decides alike) */
        double dx, dy;
        col_sep(s, (size_t)i, (size_t)j, &dx, &dy);
        const double sr = s->a[i] + s->a[j];
        if (dx * dx + dy * dy < sr * sr) {
#pragma omp atomic write
            s->calm[j] = COL_SLEEP_WOKEN;
        }
    }
}

/* A moving cell (faster than COL_SLEEP_PUSH tolerances) wakes the asleep cells it touches: the front pushing
 * into the bulk, a division's daughters shoving their neighbours, at once rather than at the neighbours' next
 * checks, which come seldom under integrators whose steps are long (rkc1's are 15 x Euler's on Fig. 4b's
 * channel: without these wakes its front stalled, L = 124.0 a at t = 10 against 133.5 a exact). Decided from
 * the rates of this evaluation alone (a woken cell's are 0: nothing cascades within a step), so the same cells
 * wake for any thread count and either neighbour source (both test contact, a_i + a_j). The cells visited are
 * idx[0 .. m) (all when idx is NULL); the woken ones are appended to the live list when there is one. Returns
 * the cells woken. */
static long wake_touched(col_sim *s, const int *idx, long m, double wv2)
{
    col_nlist *l = &s->nl;
    long woke = 0;
    if (s->rates_from_grid == 2 && idx) { /* rates from the resting cells' grids: the cells that touch one */
        for (long q = 0; q < m; q++) {
            const long i = idx[q];
            if (s->calm[i] >= COL_ASLEEP || !s->touch[i] || !moving(s, i, wv2)) continue;
            int row[COL_SPLIT_ROW + 1]; /* and the build's spare slot */
            const int len = col_split_candidates(s, (size_t)i, row, COL_SPLIT_ROW);
            for (int p = 0; p < len && p < COL_SPLIT_ROW; p++) {
                const int j = row[p];
                if (s->calm[j] < COL_ASLEEP) continue;
                double dx, dy;
                col_sep(s, (size_t)i, (size_t)j, &dx, &dy);
                const double sr = s->a[i] + s->a[j];
                if (dx * dx + dy * dy >= sr * sr) continue;
                wake_cell(s, j, 1), woke++;
            }
        }
        return woke;
    }
    /* else the list of this evaluation (while cells sleep the rates come from one of the two; without either,
     * no neighbour wakes: the cells' own checks still come) */
    if (s->rates_from_grid || !(s->nl.valid && s->nl.n == s->n)) return 0;
#pragma omp parallel for schedule(static) if ((size_t)m > s->omp_min / COL_OMP_ROWS_DIV)
    for (long q = 0; q < m; q++) {
        const long i = idx ? idx[q] : q;
        uint8_t ci;
#pragma omp atomic read
        ci = s->calm[i];
        if (ci >= COL_SLEEP_WOKEN || !moving(s, i, wv2)) continue;
        mark_touched_list(s, i);
    }
    if (idx) { /* the marked cells are in the moving cells' rows: collected there, in a fixed order */
        for (long q = 0; q < m; q++) {
            const long i = idx[q];
            if (s->calm[i] >= COL_SLEEP_WOKEN || !moving(s, i, wv2)) continue;
            for (int p = l->off[i]; p < l->off[i + 1]; p++) {
                const int j = l->list[p];
                if (s->calm[j] == COL_SLEEP_WOKEN) wake_cell(s, j, 1), woke++;
            }
        }
        return woke;
    }
    const long n = (long)s->n;
    l->live_n = 0; /* woken cells not listed: every cell until the next build */
#pragma omp parallel for schedule(static) reduction(+ : woke) if (s->n > s->omp_min)
    for (long i = 0; i < n; i++)
        if (s->calm[i] == COL_SLEEP_WOKEN) wake_cell(s, (int)i, 0), woke++;
    return woke;
}

void col_sleep_update(col_sim *s)
{
    if (!(s->sleep_tol > 0)) return;
    const double tv = s->sleep_tol / sqrt(s->theta1), tg = s->sleep_tol; /* u0 = 1/sqrt(Theta1) a/t* */
    const double tv2 = tv * tv, wv2 = COL_SLEEP_WAKE * COL_SLEEP_WAKE * tv2, wg = COL_SLEEP_WAKE * tg;
    uint8_t *calm = s->calm;
    double *vx = s->vx, *vy = s->vy, *da = s->da;
    const long n = (long)s->n;
    /* the cells that can be awake or due (the others asleep and frozen: counted, not visited) */
    size_t nl = 0;
    const int *live = col_sleep_live(s, &nl);
    const long m = live ? (long)nl : n;
    long asleep = live ? n - m : 0, woke = 0;
#pragma omp parallel for schedule(static) reduction(+ : asleep, woke) if ((size_t)m > s->omp_min)
    for (long q = 0; q < m; q++) {
        const long i = live ? live[q] : q;
        if (calm[i] >= COL_ASLEEP) {
            if (!col_sleep_frozen(s, (size_t)i)) { /* due: its rates were computed for the check */
                const double v2 = vx[i] * vx[i] + vy[i] * vy[i], g = fabs(da[i]);
                if (v2 > wv2 || g > wg) { /* its row in the list is empty: the list is rebuilt below */
                    wake_cell(s, (int)i, 0), woke++; /* live already */
                    continue;
                }
                if (calm[i] < COL_ASLEEP + COL_SLEEP_LEVELS - 1) calm[i]++; /* checked less often from now on */
                vx[i] = vy[i] = da[i] = 0;
            } /* else frozen: the force loop left its rates 0 */
            asleep++;
            continue;
        }
        const double v2 = vx[i] * vx[i] + vy[i] * vy[i], g = fabs(da[i]);
        if (v2 < tv2 && g < tg) {
            if (++calm[i] >= COL_SLEEP_CALM) {
                calm[i] = COL_ASLEEP, vx[i] = vy[i] = da[i] = 0, asleep++;
                s->flips[i] = 0, s->pvx[i] = s->pvy[i] = 0; /* no stale reversal count at its wake */
            }
        } else {
            calm[i] = 0;
        }
    }
    if (asleep > 0) {
        const long passed = wake_touched(s, live, m, COL_SLEEP_PUSH * COL_SLEEP_PUSH * tv2);
        woke += passed, asleep -= passed;
    }
    s->sleep_wakes += woke;
    if (woke) s->nl.valid = 0;
    s->sleep_cell_steps += (double)n, s->sleep_asleep_steps += (double)asleep;
    s->sleep_mode = 2; /* the step's later evaluations (RKC's stages, relaxations): asleep cells stay frozen */
}

double col_sleep_asleep_fraction(const col_sim *s)
{
    return s->sleep_cell_steps > 0 ? s->sleep_asleep_steps / s->sleep_cell_steps : 0;
}

void col_sleep_summary(const col_sim *s, char *buf, size_t size)
{
    if (!(s->sleep_tol > 0)) {
        if (size) buf[0] = 0;
        return;
    }
    snprintf(buf, size, "sleep %g: %.1f %% of cell-steps asleep (their force sums and list rows not computed: that "
             "share of the exact run's pair work saved), %lld wake%s", s->sleep_tol,
             100 * col_sleep_asleep_fraction(s),
             (long long)s->sleep_wakes, s->sleep_wakes == 1 ? "" : "s");
}
