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
 * COL_SLEEP_WAKE x TOL wakes it (a front that pushes into the bulk, a division beside it). The cells that
 * just fell asleep, next to the awake ones, are the ones checked often.
 *
 * The approximation: an asleep cell neither grows nor moves, where it would at below TOL; the bulk's growth
 * left out, ~TOL chi per unit of front (the tail of the exponential), slows the front by a fraction ~TOL (README
 * "Sleep": measured against sleep = 0, with the seeds' scatter). The decisions are per cell, from the cell's
 * own rates: the same for any thread count; the counters are checkpointed (an exact restart). */
#include "sim.h"

#include <math.h>
#include <stdio.h>

void col_sleep_update(col_sim *s)
{
    if (!(s->sleep_tol > 0)) return;
    const double tv = s->sleep_tol / sqrt(s->theta1), tg = s->sleep_tol; /* u0 = 1/sqrt(Theta1) a/t* */
    const double tv2 = tv * tv, wv2 = COL_SLEEP_WAKE * COL_SLEEP_WAKE * tv2, wg = COL_SLEEP_WAKE * tg;
    uint8_t *calm = s->calm;
    double *vx = s->vx, *vy = s->vy, *da = s->da;
    const long n = (long)s->n;
    long asleep = 0, woke = 0;
#pragma omp parallel for schedule(static) reduction(+ : asleep, woke) if (s->n > s->omp_min)
    for (long i = 0; i < n; i++) {
        if (calm[i] >= COL_ASLEEP) {
            if (!col_sleep_frozen(s, (size_t)i)) { /* due: its rates were computed for the check */
                const double v2 = vx[i] * vx[i] + vy[i] * vy[i], g = fabs(da[i]);
                if (v2 > wv2 || g > wg) {
                    calm[i] = 0, woke++; /* its row in the list is empty: the list is rebuilt below */
                    s->flips[i] = 0, s->pvx[i] = s->pvy[i] = 0; /* the rattling test starts afresh */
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
    s->sleep_wakes += woke;
    if (woke) s->nl.valid = 0;
    s->sleep_cell_steps += (double)n, s->sleep_asleep_steps += (double)asleep;
    s->sleep_mode = 2; /* the step's later evaluations (RKC's stages, relaxations): asleep cells stay frozen */
}

void col_sleep_summary(const col_sim *s, char *buf, size_t size)
{
    if (!(s->sleep_tol > 0)) {
        if (size) buf[0] = 0;
        return;
    }
    snprintf(buf, size, "sleep %g: %.1f %% of cell-steps asleep (skipped by the force loops), %lld wake%s", s->sleep_tol,
             s->sleep_cell_steps > 0 ? 100 * s->sleep_asleep_steps / s->sleep_cell_steps : 0.0,
             (long long)s->sleep_wakes, s->sleep_wakes == 1 ? "" : "s");
}
