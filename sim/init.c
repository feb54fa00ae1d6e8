/* The process-wide settings the library needs, owned here: HDF5 must not print its error stack (every
 * failing call is reported through col_err, with HDF5's own reason), and GSL must not abort the process
 * on an error (every GSL status is checked where it is returned). */
#include "sim.h"

#include <gsl/gsl_errno.h>
#include <hdf5.h>
#include <pthread.h>

static pthread_once_t once = PTHREAD_ONCE_INIT;
static const char *failed; /* the call that failed, NULL when all went well */

static void init_once(void)
{
    gsl_set_error_handler_off(); /* returns the previous handler: nothing to check */
    /* no HDF5 clean-up at exit: colony closes every file it opens, and a file whose close failed (a full disk)
     * stays an open ID in a broken state, which HDF5's exit handler closed again and crashed on (a segfault after
     * the error, measured: colony join and export --format xdmf onto a full tmpfs) */
    (void)H5dont_atexit(); /* fails only when already asked (by another user of HDF5 in the process): as wanted */
    if (H5open() < 0) failed = "H5open";
    else if (H5Eset_auto2(H5E_DEFAULT, NULL, NULL) < 0) failed = "H5Eset_auto2";
}

int col_init(col_err *e)
{
    pthread_once(&once, init_once);
    if (failed) return COL_FAIL(e, "HDF5: %s failed: the HDF5 library cannot be initialised", failed);
    return 0;
}
