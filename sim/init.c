/* The process-wide settings the library needs, owned here: HDF5 must not print its error stack (every
 * failing call is reported through col_err, with HDF5's own reason), and GSL must not abort the process
 * on an error (every GSL status is checked where it is returned). */
#include "colony.h"

#include <gsl/gsl_errno.h>
#include <hdf5.h>
#include <pthread.h>

static pthread_once_t once = PTHREAD_ONCE_INIT;

static void init_once(void)
{
    (void)H5open();
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    gsl_set_error_handler_off();
}

void col_init(void) { pthread_once(&once, init_once); }
