/* Continuum scales of the theory (main text, after Eq. (2); SPEC section 5). */
#include "colony.h"

#include <math.h>

double col_chi(double theta1) { return 0.5 / sqrt(theta1); } /* chi = a Theta1^(-1/2) / 2 */
double col_u0(double theta1) { return 1.0 / sqrt(theta1); }  /* u0 = nu Theta1^(-1/2) = 2 chi / t* */
