/* colony bench accuracy: wall time against error for each integrator and step, on a stiff and a mild free
 * colony grown from one cell to R = 4 chi, and on a stiff channel pushing a passive slab (medium: Theta1 =
 * 2.5e-3, chi = 10 a, Theta2 = 10, beta = 0.75, width 40 a, slab 2 chi, Theta2/(Theta1 beta) = 5.3e3) grown
 * from a row to L = 4 chi. For the channel, R below reads L and the radial bins are slabs in y.
 *
 * Error is measured on what the paper plots, averaged over seeds (single trajectories are chaotic: a
 * division a step earlier changes every later contact, so only seed averages converge):
 *   front    rms over the sample times of (<R>(t) - <R>_ref(t)) / chi, for t from the reference's R = chi
 *            to the earliest end of any run (R = 4 chi)
 *   overlap  rms over radial bins (width chi/4, inside R - chi/2) of (<d>(r) - <d>_ref(r)) / d_c at the stop
 * The reference is the finest RKC step of the case, over the same seeds. The noise floor is what two
 * seed averages of the same integrator differ by from seed scatter alone: sqrt(2) x the standard error of
 * the reference mean (the per-seed sd of the same quantities over sqrt(seeds)). An error below the floor
 * is not resolved by this many seeds. A run that reaches R = 4 chi by flying apart (active area below half
 * of pi R^2: an unstable step) is marked stable = 0 and has no error. */
#include "bench.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ACC_SAMPLE_DT 0.02 /* t* between front samples */
#define ACC_MAXS 1024      /* front samples kept per run (t <= 20 t*) */
#define ACC_NBIN 16        /* overlap bins of chi/4 out to 4 chi */

typedef struct {
    double R[ACC_MAXS];    /* R/chi at t = k ACC_SAMPLE_DT */
    int nsamp;
    double prof[ACC_NBIN]; /* d/d_c in bins of chi/4 (NaN: empty) */
    double wall, t_end, pss, stages, dt_mean;
    double redone, relax_per_step; /* RKC: fraction of steps redone; division-relaxation substeps per step */
    double fill;           /* active area / (pi R^2) at the stop: ~1 for a colony, << 1 if it flew apart */
    size_t n_end;
} acc_run;

typedef struct {
    const char *name;
    double theta1, theta2;
    int medium;      /* 1: the channel with a passive slab (a scene), 0: a free colony from one cell */
    const col_integrator *in;
    double dt;       /* 0: auto */
    double safety;   /* Euler auto: fraction of the bound */
    int local;       /* RKC: local relaxation after divisions (col_rkc_state.local_relax) */
} acc_variant;

static const char *variant_name(const acc_variant *v) { return v->local ? (v->in == &col_integrator_rkc1 ? "rkc1+local" : "rkc+local") : v->in->name; }

static int run_one(const acc_variant *v, uint64_t seed, double stop_chi, acc_run *out, col_err *e)
{
    col_sim s;
    memset(out, 0, sizeof *out);
    if (v->medium) {
        char text[512];
        snprintf(text, sizeof text,
                 "[model]\ntheta1 = %.17g\ntheta2 = %.17g\n[geometry]\ntype = channel\nwidth = 40\n[medium]\nbeta = 0.75\n"
                 "thickness = 2\n[run]\nseed = %llu\nmax_cells = 1000000000\n", /* the bench stops the run itself */
                 v->theta1, v->theta2, (unsigned long long)seed);
        col_scene sc;
        COL_TRY(e, col_scene_load_text(&sc, "bench accuracy medium", text, NULL, NULL, 0, e));
        const int src = col_scene_setup(&sc, &s, NULL, NULL, e);
        col_scene_free(&sc);
        if (src) return col_err_push(e, __func__, __LINE__);
    } else {
        COL_TRY(e, col_sim_init(&s, v->theta1, v->theta2, 1.0, COL_GEOM_FREE, 0, seed, e));
        if (col_init_single(&s, e)) goto fail;
    }
    if (col_sim_set_integrator(&s, v->in, e)) goto fail;
    if (v->local && col_rkc_state_of(&s)) col_rkc_state_of(&s)->local_relax = 1;
    col_integrator_prepare(&s);
    const double chi = col_chi(v->theta1);
    if (v->dt > 0) col_sim_set_dt(&s, v->dt);
    else col_sim_set_dt_auto(&s, v->safety);
    s.dt_bound = col_dt_bound_nominal(&s);
    double next = 0, stages = 0;
    int64_t steps = 0;
    const double t0 = omp_get_wtime();
    double (*size)(const col_sim *) = v->medium ? col_length_L : col_radius_R;
    for (;;) {
        while (s.t >= next - 1e-12 && out->nsamp < ACC_MAXS) {
            out->R[out->nsamp++] = size(&s) / chi;
            next += ACC_SAMPLE_DT;
        }
        if (size(&s) >= stop_chi * chi) break;
        if (col_step(&s, e)) goto fail;
        out->pss += (double)s.n;
        const col_rkc_state *rkc = col_rkc_state_of(&s);
        stages += rkc ? rkc->stages : 1;
        steps++;
    }
    out->wall = omp_get_wtime() - t0;
    out->t_end = s.t;
    out->n_end = s.n;
    {
        const double R = size(&s);
        out->fill = col_area(&s) / (v->medium ? s.width * R : M_PI * R * R);
    }
    out->stages = steps ? stages / (double)steps : 0;
    if (col_rkc_state_of(&s) && steps)
        out->redone = (double)col_rkc_state_of(&s)->rejected / (double)steps,
        out->relax_per_step = (double)col_rkc_state_of(&s)->relax_total / (double)steps;
    out->dt_mean = steps ? s.t / (double)steps : 0;
    /* the overlap profile at the stop */
    col_profile p = {0};
    if (col_forces(&s, e) || col_profile_compute(&s, 0.25 * chi, &p, e)) {
        col_profile_free(&p);
        goto fail;
    }
    for (int b = 0; b < ACC_NBIN; b++)
        out->prof[b] = (size_t)b < p.nbins && p.count[b] > 0 ? p.overlap[b] * v->theta2 : NAN;
    col_profile_free(&p);
    col_sim_free(&s);
    return 0;
fail:
    col_sim_free(&s);
    return col_err_push(e, __func__, __LINE__);
}

/* Seed means of the front samples (up to ns) and of the profile. */
static void means(const acc_run *r, int nseeds, int ns, double *R, double *prof)
{
    for (int k = 0; k < ns; k++) {
        R[k] = 0;
        for (int q = 0; q < nseeds; q++) R[k] += r[q].R[k] / nseeds;
    }
    for (int b = 0; b < ACC_NBIN; b++) {
        prof[b] = 0;
        for (int q = 0; q < nseeds; q++) prof[b] += r[q].prof[b] / nseeds; /* NaN if any seed is empty */
    }
}

int colony_bench_accuracy(int argc, char **argv)
{
    static const char *const case_names[] = {"stiff", "mild", "both", "medium", NULL};
    int seeds = 4, euler_seeds = 1, do_stiff = 1, do_mild = 1, do_medium = 0, threads = 2, with_euler = 1, local = 0;
    double stop_chi = 4;
    double dts_stiff[16] = {3e-2, 1e-2, 3e-3, 1e-3, 3e-4}, dts_mild[16] = {3e-2, 1e-2, 3e-3, 1e-3, 3e-4};
    double r1_stiff[16] = {1e-3, 2e-3, 4e-3}, r1_mild[16] = {1e-2, 3e-3};
    double dts_medium[16] = {2.5e-4, 5e-4}, r1_medium[16] = {1e-3, 2e-3, 4e-3};
    int nst = 5, nmi = 5, neu = 2, n1s = 3, n1m = 2, nme = 2, n1e = 3;
    double eu_safety[4] = {COL_DT_SAFETY, 0.8};
    const char *csv = NULL;
    colony_opts o;
    colony_opts_init(&o, "colony bench accuracy", argc, argv);
    while (colony_opts_next(&o)) {
        int n;
        if (colony_opt(&o, "--help", "-h")) {
            printf("usage: colony bench accuracy [--case stiff|mild|both|medium] [--seeds N] [--euler-seeds N] [--no-euler]\n"
                   "                             [--euler-safety LIST]\n"
                   "                             [--dt-stiff LIST] [--dt-mild LIST] [--rkc1-stiff LIST] [--rkc1-mild LIST]\n"
                   "                             [--dt-medium LIST] [--rkc1-medium LIST] [--local-relax]\n"
                   "                             [--stop-chi K] [--threads T] [--csv FILE]\n\n"
                   "Grow free colonies from one cell to R = K chi (default 4): stiff (Theta1 = 1e-4, Theta2 = 10) and\n"
                   "mild (Theta1 = 1e-2, Theta2 = 1), with RKC (order 2) at each dt of the list (default\n"
                   "3e-2,1e-2,3e-3,1e-3,3e-4), first-order RKC (rkc1) at each dt of its list (default 1e-3,2e-3,4e-3\n"
                   "stiff, 1e-2,3e-3 mild; 0 for none)\n"
                   "and explicit Euler at dt = auto with these fractions of its stability bound (default 0.5, what\n"
                   "dt = auto takes, and 0.8, its largest step that does not rattle), over N seeds (default 4; Euler on the stiff case: --euler-seeds,\n"
                   "default 1, since it takes 2-4 x 10^6 steps). For each: mean wall time per run, error of the\n"
                   "seed-averaged front R(t) and overlap profile against the finest RKC step (the reference), and\n"
                   "the noise floor of seed scatter. CSV on stdout (or --csv FILE); plot it with\n"
                   "scripts/plot_accuracy.py FILE PNG.\n"
                   "--case medium: a channel of width 40 a pushing a passive slab of 2 chi (Theta1 = 2.5e-3, chi = 10 a,\n"
                   "Theta2 = 10, beta = 0.75: Theta2/(Theta1 beta) = 5.3e3) from a row to L = K chi, with rkc at each\n"
                   "dt of --dt-medium (default 2.5e-4,5e-4), rkc1 at --rkc1-medium (default 1e-3,2e-3,4e-3) and\n"
                   "Euler as above (all seeds); the front is L(t)/chi and the profile is in slabs of y.\n"
                   "--local-relax: each rkc1 step also as rkc1+local, relaxing only around the divisions (experimental).\n");
            return 0;
        } else if (colony_opt(&o, "--case", NULL)) {
            const int c = colony_opt_choice(&o, case_names);
            if (c >= 0) do_stiff = c == 0 || c == 2, do_mild = c == 1 || c == 2, do_medium = c == 3;
        } else if (colony_opt(&o, "--seeds", NULL)) {
            colony_opt_int(&o, &seeds, 1, 256);
        } else if (colony_opt(&o, "--euler-seeds", NULL)) {
            colony_opt_int(&o, &euler_seeds, 1, 256);
        } else if (colony_opt(&o, "--threads", NULL)) {
            colony_opt_int(&o, &threads, 1, 256);
        } else if (colony_opt(&o, "--local-relax", NULL)) {
            local = 1;
        } else if (colony_opt(&o, "--no-euler", NULL)) {
            with_euler = 0;
        } else if (colony_opt(&o, "--euler-safety", NULL)) {
            if ((n = colony_opt_list(&o, eu_safety, 1, 4, (col_range){0, 1, 0, 1}, 0)) >= 0) neu = n;
        } else if (colony_opt(&o, "--dt-stiff", NULL)) {
            if ((n = colony_opt_list(&o, dts_stiff, 2, 16, COLONY_POSITIVE, 0)) >= 0) nst = n;
        } else if (colony_opt(&o, "--dt-mild", NULL)) {
            if ((n = colony_opt_list(&o, dts_mild, 2, 16, COLONY_POSITIVE, 0)) >= 0) nmi = n;
        } else if (colony_opt(&o, "--rkc1-stiff", NULL)) {
            if ((n = colony_opt_list(&o, r1_stiff, 1, 16, COLONY_POSITIVE, 1)) >= 0) n1s = n;
        } else if (colony_opt(&o, "--rkc1-mild", NULL)) {
            if ((n = colony_opt_list(&o, r1_mild, 1, 16, COLONY_POSITIVE, 1)) >= 0) n1m = n;
        } else if (colony_opt(&o, "--dt-medium", NULL)) {
            if ((n = colony_opt_list(&o, dts_medium, 2, 16, COLONY_POSITIVE, 0)) >= 0) nme = n;
        } else if (colony_opt(&o, "--rkc1-medium", NULL)) {
            if ((n = colony_opt_list(&o, r1_medium, 1, 16, COLONY_POSITIVE, 1)) >= 0) n1e = n;
        } else if (colony_opt(&o, "--stop-chi", NULL)) {
            colony_opt_num(&o, &stop_chi, (col_range){1.5, 10, 1, 1});
        } else if (colony_opt(&o, "--csv", NULL)) {
            csv = colony_opt_str(&o);
        } else {
            colony_opt_unknown(&o);
        }
    }
    if (o.err) return 2;
    FILE *f = csv ? fopen(csv, "w") : stdout;
    if (!f) {
        fprintf(stderr, "colony bench accuracy: cannot write %s\n", csv);
        return 1;
    }
    omp_set_num_threads(threads);
    fprintf(f, "# colony %s bench accuracy, %d threads, to R (free) or L (medium) = %g chi; errors against the finest RKC step\n",
            COL_VERSION, threads, stop_chi);
    fprintf(f, "case,theta1,theta2,integrator,dt_mean,safety,seeds,stages_per_step,wall_s_per_run,particle_steps_per_run,"
               "t_end,cells_end,stable,err_front_chi,noise_front_chi,err_overlap_dc,noise_overlap_dc,is_reference\n");
    fflush(f);
    col_err e;
    int rc = 0;
    for (int c = 0; c < 3 && rc == 0; c++) {
        if (c == 0 ? !do_stiff : c == 1 ? !do_mild : !do_medium) continue;
        const char *cname = c == 0 ? "stiff" : c == 1 ? "mild" : "medium";
        const double th1 = c == 0 ? 1e-4 : c == 1 ? 1e-2 : 2.5e-3, th2 = c == 1 ? 1 : 10;
        const int med = c == 2;
        double *dts = c == 0 ? dts_stiff : c == 1 ? dts_mild : dts_medium;
        const int ndt = c == 0 ? nst : c == 1 ? nmi : nme;
        double *r1 = c == 0 ? r1_stiff : c == 1 ? r1_mild : r1_medium;
        const int n1 = c == 0 ? n1s : c == 1 ? n1m : n1e;
        /* variants: RKC finest first (the reference), then the others, then Euler */
        acc_variant var[40];
        int nv = 0, ref = 0;
        for (int k = 1; k < ndt; k++) if (dts[k] < dts[ref]) ref = k;
        var[nv++] = (acc_variant){cname, th1, th2, med, &col_integrator_rkc, dts[ref], 0, 0};
        for (int k = 0; k < ndt; k++)
            if (k != ref) var[nv++] = (acc_variant){cname, th1, th2, med, &col_integrator_rkc, dts[k], 0, 0};
        for (int k = 0; k < n1; k++) {
            var[nv++] = (acc_variant){cname, th1, th2, med, &col_integrator_rkc1, r1[k], 0, 0};
            if (local) var[nv++] = (acc_variant){cname, th1, th2, med, &col_integrator_rkc1, r1[k], 0, 1};
        }
        for (int k = 0; with_euler && k < neu; k++)
            var[nv++] = (acc_variant){cname, th1, th2, med, &col_integrator_euler, 0, eu_safety[k], 0};
        acc_run *runs = calloc((size_t)nv * seeds, sizeof *runs);
        if (!runs) {
            fprintf(stderr, "colony bench accuracy: out of memory\n");
            return 1;
        }
        double refR[ACC_MAXS], refP[ACC_NBIN], noiseF = 0, noiseP = 0;
        int kstart = 0, kmax = ACC_MAXS;
        for (int v = 0; v < nv && rc == 0; v++) {
            const int ns = var[v].in == &col_integrator_euler && c == 0 ? (euler_seeds < seeds ? euler_seeds : seeds) : seeds;
            acc_run *r = runs + (size_t)v * seeds;
            for (int q = 0; q < ns; q++) {
                if (run_one(&var[v], (uint64_t)(q + 1), stop_chi, &r[q], &e)) {
                    col_err_print(&e, "colony bench accuracy");
                    rc = 1;
                    break;
                }
                fprintf(stderr, "  %s %s dt=%s%.3g seed %d: t_end = %.3f, N = %zu, %.1f stages/step, %.1f s, %.1f %% "
                                "redone, %.1f relaxation substeps/step\n", cname,
                        variant_name(&var[v]), var[v].dt > 0 ? "" : "auto x", var[v].dt > 0 ? var[v].dt : var[v].safety, q + 1,
                        r[q].t_end, r[q].n_end, r[q].stages, r[q].wall, 100 * r[q].redone, r[q].relax_per_step);
            }
            if (rc) break;
            if (v == 0) {
                /* front window: from the reference's R = chi to the earliest end among the reference runs
                 * (the others are cut to their own earliest end below) */
                for (int q = 0; q < ns; q++) if (r[q].nsamp < kmax) kmax = r[q].nsamp;
                means(r, ns, kmax, refR, refP);
                while (kstart < kmax && refR[kstart] < 1) kstart++;
                /* seed scatter of the reference: per-seed sd of the front and of the profile */
                double vf = 0, vp = 0;
                int cf = 0, cp = 0;
                for (int q = 0; q < ns; q++) {
                    for (int k = kstart; k < kmax; k++) vf += pow(r[q].R[k] - refR[k], 2), cf++;
                    for (int b = 0; b < ACC_NBIN; b++)
                        if (isfinite(refP[b]) && (b + 1) * 0.25 < stop_chi - 0.5) vp += pow(r[q].prof[b] - refP[b], 2), cp++;
                }
                const double sdf = cf && ns > 1 ? sqrt(vf / cf * ns / (ns - 1)) : NAN;
                const double sdp = cp && ns > 1 ? sqrt(vp / cp * ns / (ns - 1)) : NAN;
                noiseF = sqrt(2.0) * sdf / sqrt((double)ns);
                noiseP = sqrt(2.0) * sdp / sqrt((double)ns);
            }
            int km = kmax;
            for (int q = 0; q < ns; q++) if (r[q].nsamp < km) km = r[q].nsamp;
            double mR[ACC_MAXS], mP[ACC_NBIN];
            means(r, ns, km, mR, mP);
            double ef = 0, ep = 0;
            int cf = 0, cp = 0;
            for (int k = kstart; k < km; k++) ef += pow(mR[k] - refR[k], 2), cf++;
            for (int b = 0; b < ACC_NBIN; b++)
                if (isfinite(refP[b]) && isfinite(mP[b]) && (b + 1) * 0.25 < stop_chi - 0.5) ep += pow(mP[b] - refP[b], 2), cp++;
            /* a run that reached R by flying apart (cells scattered: the step was unstable) has no error */
            int unstable = 0;
            for (int q = 0; q < ns; q++) unstable |= !(r[q].fill > 0.5);
            if (unstable) ef = ep = NAN, cf = cp = 1;
            double wall = 0, pss = 0, st = 0, te = 0, ne = 0, dtm = 0;
            for (int q = 0; q < ns; q++)
                wall += r[q].wall / ns, pss += r[q].pss / ns, st += r[q].stages / ns, te += r[q].t_end / ns,
                    ne += (double)r[q].n_end / ns, dtm += r[q].dt_mean / ns;
            /* the noise floor of a comparison with fewer seeds than the reference grows as 1/sqrt(seeds) */
            const double scale = sqrt((1.0 / ns + 1.0 / seeds) / (2.0 / seeds));
            fprintf(f, "%s,%g,%g,%s,%.4g,%g,%d,%.2f,%.4g,%.4g,%.4f,%.0f,%d,%.4g,%.4g,%.4g,%.4g,%d\n", cname, th1, th2,
                    variant_name(&var[v]), dtm,
                    var[v].dt > 0 ? 0 : var[v].safety, ns, st, wall, pss, te, ne, !unstable,
                    v == 0 ? 0 : (cf ? sqrt(ef / cf) : NAN), noiseF * scale,
                    v == 0 ? 0 : (cp ? sqrt(ep / cp) : NAN), noiseP * scale, v == 0);
            fflush(f);
        }
        free(runs);
    }
    if (csv) fclose(f);
    return rc;
}
