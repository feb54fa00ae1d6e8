/* colony: the continuum theory (SPEC section 5; main text Eqs. (8)-(15), Supplement S2.4-S4.2).
 * Units: lengths in chi, velocities in u0, times in t* = a/nu, growth rates in nu/a; u0 / chi = 2 / t*.
 * Pressures in p_c (q_c), overlaps in d_c (the linear closure d/d_c = p/p_c, Eq. (7)). */
#ifndef COLONY_THEORY_H
#define COLONY_THEORY_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include <stddef.h>

#include "colony_err.h"

/* Free colony: dR/dt / u0 = I1(R/chi) / I0(R/chi) (Eq. (10)). */
double col_th_front_speed(double R);
/* Integrate Eq. (10) from R(0) = R0 with GSL (rk8pd, relative tolerance 1e-12): R at the n increasing times t[k],
 * which may start before 0 (integrated backward from R0 there). */
int col_th_front(double R0, const double *t, size_t n, double *R, col_err *e);
/* Channel: L(t) = chi asinh(exp(u0 t / chi) sinh(L0 / chi)) (Eq. (11), Supplement S2.5), dL/dt / u0 = tanh(L/chi). */
double col_th_channel_L(double L0, double t);
double col_th_channel_speed(double L);
/* Channel pushing a passive slab (viscosity ratio beta, thickness Lambda chi) with the wall at y = 0: the
 * pressure at the interface is q_I = tanh(L)/(tanh(L) + kappa/Lambda), kappa = 1/beta (flux continuity), and
 * dL/dt / u0 = (1 - q_I) tanh(L/chi), tending to 1/(1 + beta Lambda). */
double col_th_channel_speed_medium(double L, double beta, double Lambda);
/* L at the n increasing times t[k] for that law, from L(0) = L0 (GSL rk8pd; backward where t[k] < 0). */
int col_th_channel_medium(double L0, double beta, double Lambda, const double *t, size_t n, double *L, col_err *e);
/* Profiles at colony size R or L: p/p_c = 1 - I0(r)/I0(R), u/u0 = I1(r)/I0(R) (free, S2.4: I1 in u, SPEC);
 * p/p_c = 1 - cosh(y)/cosh(L), u/u0 = sinh(y)/cosh(L) (channel). */
void col_th_profile_free(double r, double R, double *p, double *u);
void col_th_profile_channel(double y, double L, double *p, double *u);
/* Dispersion relation, main text Eq. (12): sigma(lambda') for viscosity ratio beta and passive width Lambda. */
double col_th_sigma(double lam, double beta, double Lambda);
/* Unified dispersion, main text Eq. (15) with the fields of Supplement S4.2: eta = 0 mechanical (kappa = 1/beta),
 * eta = 1 nutrient (kappa = D). */
double col_th_sigma_eta(double lam, double kappa, double Lambda, int eta);

/* Main text Fig. 5 (bottom), the fields across a flat interface at y_I of a deep colony (y_I >> chi) in a channel
 * whose passive region (mechanical) or nutrient reservoir extends Lambda chi beyond it, from the Supplement's S4.2
 * stationary solution of Eq. (13), in units of chi and q_c: the field q_eta, the same for both models; the pressure
 * p_mech = q_0 = p of the mechanical model (eta = 0, both regions); the effective pressure p_nutrient of the nutrient
 * model (eta = 1, Eq. 14), q - q_I, vanishing at the interface and NaN outside the colony (the reservoir supports
 * no stress); the nutrient n / n0 = 1 - q / q_c; and q_I, the field at the interface, 1/(1 + kappa/Lambda). */
typedef struct col_th_fields {
    double q, p_mech, p_nutrient, n, q_interface;
} col_th_fields;
void col_th_interface_fields(double y, double yI, double Lambda, double kappa, col_th_fields *f);

enum { COL_TH_STABLE = 0, COL_TH_ONE_FINGER = 1, COL_TH_FINGERS = 2 };
typedef struct col_th_band {
    double lam_min, lam_max;   /* accessible band in chi: a/chi and w/chi */
    double lam_star, sigma_max;/* most unstable accessible mode and its rate */
    int regime;                /* COL_TH_* */
} col_th_band;
/* The maximum of sigma over the accessible band (grid scan, then Brent refinement with GSL), and the regime
 * it implies (Fig. 4a): stable if sigma_max <= 0; one system-size finger if the maximum is at lam_max;
 * fingers at the selected wavelength otherwise. eta/kappa select Eq. (15); eta < 0 means Eq. (12) with beta. */
int col_th_band_max(double beta, double Lambda, double lam_min, double lam_max, col_th_band *b, col_err *e);
const char *col_th_regime_name(int regime);
/* Flat-front intensive growth rate g = (1/(w chi)) dA/dt in nu/a (Supplement "Growth rate acceleration")
 * in the channel with its wall: 2 (1 - q_I) tanh(L/chi), q_I = 0 without a medium and as for
 * col_th_channel_speed_medium with one. */
double col_th_g_flat(double L, double beta, double Lambda, int medium);

#ifdef __cplusplus
}
#endif

#endif
