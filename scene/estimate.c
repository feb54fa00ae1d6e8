/* What a run will cost before it runs: the stop condition it reaches first, when, at what size and cell
 * count, in how many steps and how much work (colony run --check; colony sweep orders its runs by it and
 * scales its ETA). The colony's size follows the continuum theory (Eqs. (10), (11); a channel into a passive
 * slab: Supplement S4), its cell count a dense packing's density, and the work the integrators' own cost
 * model (col_integrator.cost, force evaluations per t* through a Verlet list). */
#include "scene/scene.h"
#include "colony_theory.h"

#include <math.h>
#include <omp.h>
#include <string.h>

/* dlambda/dt of the front, lambda = R/chi or L/chi in chi per t* (u0 / chi = 2 / t*) */
double col_estimate_front_rate(const col_scene *sc, double lam)
{
    if (sc->geometry == COL_GEOM_CHANNEL)
        return 2 * (sc->has_medium ? col_th_channel_speed_medium(lam, sc->beta, sc->medium_thickness)
                                   : col_th_channel_speed(lam));
    return 2 * col_th_front_speed(lam); /* a passive annulus slows it: the estimate is then low */
}

double col_colony_density(double theta2) { return 0.395 + 0.105 / theta2; }

/* active cells of a colony of size lam chi */
static double cells_of(const col_scene *sc, double lam)
{
    const double chi = col_chi(sc->theta1), rho = col_colony_density(sc->theta2);
    if (sc->geometry == COL_GEOM_CHANNEL) return rho * sc->width * lam * chi;
    return fmax(1, rho * M_PI * pow(lam * chi, 2));
}

static double scene_dt(const col_scene *sc, const col_integrator *in)
{
    if (!sc->dt_auto) return sc->dt;
    if (!strcmp(in->name, "rkc")) return COL_RKC_DT_AUTO;
    if (!strcmp(in->name, "rkc1")) return COL_RKC1_DT_AUTO;
    const double bound = col_dt_bound_dense(sc->theta1, sc->theta2, col_scene_beta_min(sc));
    return col_dt_explicit_auto(bound, COL_DT_SAFETY);
}

/* The march in u = ln lambda (the early growth is exponential, the late one linear: dt/du = lambda / rate) from
 * time t and size lam (chi) to the first stop condition: when (*t), at what size (*lam), and the time integral
 * *cell_time of the particles, n_scale x cells_of(lam) active cells and `passive` more (0: the active cells'
 * time integral), the front at speed x the continuum's. */
enum { NONE, T_END, SIZE, CELLS };
static int march(const col_scene *sc, double *t, double *lam, double n_scale, double passive, double speed,
                 double *cell_time)
{
    const int channel = sc->geometry == COL_GEOM_CHANNEL;
    const double stop_lam = channel ? sc->stop_L_chi : sc->stop_R_chi;
    int which = NONE;
    const double du = 1e-3;
    *cell_time = 0;
    const int bounded = sc->t_end > 0 || stop_lam > 0 || sc->max_cells > 0;
    for (long k = 0; bounded && which == NONE && k < 100000000; k++) {
        const double n = n_scale * cells_of(sc, *lam);
        if (sc->t_end > 0 && *t >= sc->t_end) which = T_END;
        else if (stop_lam > 0 && *lam >= stop_lam) which = SIZE;
        else if (sc->max_cells > 0 && n >= (double)sc->max_cells) which = CELLS;
        if (which != NONE) break;
        const double rate = speed * col_estimate_front_rate(sc, *lam);
        if (!(rate > 0)) { /* a slab that stops the front: only t_end is reached, at this size */
            if (!(sc->t_end > 0)) break;
            *cell_time += (sc->t_end - *t) * (n + passive);
            *t = sc->t_end;
            which = T_END;
            break;
        }
        double h = du * *lam / rate, next = *lam * exp(du);
        if (sc->t_end > 0 && *t + h > sc->t_end) { /* land on t_end */
            h = sc->t_end - *t;
            next = *lam + h * rate;
        }
        *cell_time += h * (0.5 * (n + n_scale * cells_of(sc, next)) + passive);
        *t += h;
        *lam = next;
    }
    return which;
}

int col_estimate_remaining(const col_scene *sc, double t, double size_chi, double cells, double passive, double speed,
                           double *particle_time, double *t_left)
{
    const double n_model = cells_of(sc, size_chi);
    double tt = t, lam = size_chi > 0 ? size_chi : 1 / col_chi(sc->theta1);
    const int which = march(sc, &tt, &lam, cells > 0 && n_model > 0 ? cells / n_model : 1, passive,
                            speed > 0 ? speed : 1, particle_time);
    *t_left = tt - t;
    return which != NONE;
}

/* The estimate of the scene last asked for, by every value a run's estimate depends on (the scene with its seed,
 * path and texts left out: a sweep's runs that differ in their seed alone, and a scene's load then its run, ask
 * the same): computed once (the front's march is most of a sweep's planning). Thread-local: sweeps plan in
 * one thread, but the library may be called from several. */
static _Thread_local col_scene memo_key;
static _Thread_local col_estimate memo_est;
static _Thread_local int memo_valid;

static void key_of(const col_scene *sc, col_scene *k)
{
    *k = *sc;
    k->text = k->source = k->overrides = NULL;
    k->seed = 0;
    k->path = NULL;
}

static int estimate(const col_scene *sc, col_estimate *est, col_err *e);

int col_scene_estimate(const col_scene *sc, col_estimate *est, col_err *e)
{
    col_scene k;
    key_of(sc, &k);
    if (memo_valid && !memcmp(&k, &memo_key, sizeof k)) {
        *est = memo_est;
        return 0;
    }
    COL_TRY(e, estimate(sc, est, e));
    memo_key = k, memo_est = *est, memo_valid = 1;
    return 0;
}

static int estimate(const col_scene *sc, col_estimate *est, col_err *e)
{
    memset(est, 0, sizeof *est);
    char why[512];
    const col_integrator *in = col_scene_integrator(sc, why, sizeof why);
    if (!in) return COL_FAIL(e, "%s: [run] integrator: unknown '%s'", sc->path, sc->integrator);
    const double chi = col_chi(sc->theta1);
    const int channel = sc->geometry == COL_GEOM_CHANNEL;
    const double medium = sc->has_medium ? col_scene_initial_particles(sc) - col_scene_initial_cells(sc) : 0;
    /* the initial colony's size: one cell (radius a), a row (height a), a block, or a disc of founders (its radius
     * plus a cell's) */
    double lam = channel && sc->init_cells == COL_INIT_BLOCK ? sc->init_depth : 1 / chi;
    if (!channel && sc->init_cells == COL_INIT_DISC) lam = (col_scene_disc_radius(sc) + 1) / chi;
    const col_cost_query q = {sc->theta1, sc->theta2, col_scene_beta_min(sc), sc->dt_auto ? 0 : sc->dt};
    const double evals_per_t = in->cost ? in->cost(&q) : NAN;
    est->integrator = in->name;
    est->dt = scene_dt(sc, in);
    double t = 0, cell_time = 0;
    const int which = march(sc, &t, &lam, 1, 0, 1, &cell_time);
    static const char *const names[] = {"wall_time", "t_end", "stop_R_chi", "max_cells"};
    est->stop = which == SIZE && channel ? "stop_L_chi" : names[which];
    if (which == NONE) {
        est->t = INFINITY;
        return 0;
    }
    est->t = t;
    est->size_chi = lam;
    est->cells = cells_of(sc, lam);
    est->particles = est->cells + medium;
    est->steps = ceil(t / est->dt);
    /* an evaluation costs per particle as many contacts as it has: the density over that of the packing the
     * cost is measured on (col_measure_eval_seconds: 0.95 / (pi 0.73) per a^2) */
    const double contacts = col_colony_density(sc->theta2) / (0.95 / (M_PI * 0.73));
    est->particle_time = cell_time * contacts + medium * t;
    est->work = evals_per_t * est->particle_time;
    return 0;
}

int col_sim_pack_disks(col_sim *g, long n, col_err *e)
{
    COL_TRY(e, col_sim_init(g, 1.0, 1.0, 1.0, COL_GEOM_FREE, 0, 1, e));
    COL_TRY(e, col_sim_reserve(g, (size_t)n, e));
    const double side = sqrt((double)n * M_PI * 0.73 / 0.95);
    for (long k = 0; k < n; k++) {
        const double a = 0.7 + 0.3 * col_rng_uniform(4928459, (uint64_t)k, 0);
        const double x = side * col_rng_uniform(4928459, (uint64_t)k, 1), y = side * col_rng_uniform(4928459, (uint64_t)k, 2);
        if (col_sim_add(g, x, y, a, COL_ACTIVE, -1, e) < 0) return col_err_push(e, __func__, __LINE__);
    }
    g->mechanics_only = 1;
    g->dt = 0.02;
    for (int k = 0; k < 100; k++) COL_TRY(e, col_step(g, e));
    g->mechanics_only = 0;
    return 0;
}

int col_measure_eval_seconds(double *seconds, col_err *e)
{
    col_sim g;
    const long n = 4000;
    const int reps = 40;
    if (col_sim_pack_disks(&g, n, e)) {
        col_sim_free(&g);
        return col_err_push(e, __func__, __LINE__);
    }
    int rc = col_forces(&g, e); /* the list is built: the timed evaluations run through it */
    const double t0 = omp_get_wtime();
    for (int k = 0; k < reps && !rc; k++) rc = col_forces(&g, e);
    *seconds = (omp_get_wtime() - t0) / ((double)reps * (double)g.n);
    col_sim_free(&g);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

int col_measure_step_seconds(const col_scene *sc, double *seconds, col_err *e)
{
    char why[512];
    const col_integrator *in = col_scene_integrator(sc, why, sizeof why);
    if (!in) return COL_FAIL(e, "%s: [run] integrator: unknown '%s'", sc->path, sc->integrator);
    col_sim g;
    const long n = 4000;
    int rc = col_sim_pack_disks(&g, n, e);
    if (!rc) {
        /* the scene's model on the packing, its stiffest mobility (a passive medium's Theta1 beta) for all */
        g.theta1 = sc->theta1 * col_scene_beta_min(sc), g.theta2 = sc->theta2;
        rc = col_sim_set_integrator(&g, in, e);
    }
    if (!rc) {
        col_integrator_prepare(&g);
        if (sc->dt_auto) col_sim_set_dt_auto(&g, 0);
        else col_sim_set_dt(&g, sc->dt);
        for (int k = 0; k < 2 && !rc; k++) rc = col_step(&g, e); /* the list, the first stiffness estimate */
    }
    double pt = 0, t0 = omp_get_wtime(), wall = 0;
    /* COL_MEASURE_STEPS steps at least (a stiffness estimate is due every 100: its share is in), 0.05 s at least */
    for (int k = 0; !rc && (k < COL_MEASURE_STEPS || wall < 0.05); k++) {
        pt += (double)g.n * g.dt;
        rc = col_step(&g, e);
        wall = omp_get_wtime() - t0;
    }
    *seconds = pt > 0 ? wall / pt : NAN;
    col_sim_free(&g);
    return rc ? col_err_push(e, __func__, __LINE__) : 0;
}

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
