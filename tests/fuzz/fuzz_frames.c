/* libFuzzer harness: the --frames LIST parser (colony export; colony_parse_frames, app/opts.c) on any text and
 * any frame count. The first two bytes are the run's frame count (0..65535), the rest the list. An error is
 * fine when it says why; a crash, a sanitizer report, a write past the mask, a mask value other than 0 or 1, or a
 * failure without a reason is a bug (abort). Build and run: scripts/fuzz.sh frames. */
#include "app/app.h"

#include <stdlib.h>
#include <string.h>

enum { GUARD = 64 };

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    if (size < 2) return 0;
    const size_t nf = (size_t)data[0] | (size_t)data[1] << 8;
    char *spec = malloc(size - 1);
    unsigned char *mask = malloc(nf + GUARD);
    if (!spec || !mask) abort();
    memcpy(spec, data + 2, size - 2);
    spec[size - 2] = 0;
    memset(mask, 0xa5, nf + GUARD);
    char why[256] = "";
    const int rc = colony_parse_frames(spec, nf, mask, why, sizeof why);
    for (size_t k = nf; k < nf + GUARD; k++)
        if (mask[k] != 0xa5) abort(); /* written past the frames */
    if (rc == 0) {
        for (size_t k = 0; k < nf; k++)
            if (mask[k] > 1) abort();
    } else if (!why[0]) {
        abort(); /* a refusal must say why */
    }
    free(spec), free(mask);
    return 0;
}
