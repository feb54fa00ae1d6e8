/* libFuzzer harness: the scene parser (col_scene_load_text) on arbitrary text, with the first line of the
 * input, when it starts with "--set ", taken as overrides. A valid scene is also asked what its run would
 * do: the integrator auto picks and the dense-packing time step bound. Build and run: scripts/fuzz.sh scene. */
#include "api/run.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = 0;
    char *sets[1] = {NULL};
    int nsets = 0;
    char *body = text;
    if (!strncmp(text, "--set ", 6)) { /* "--set section.key=value\n" then the scene */
        char *nl = strchr(text, '\n');
        sets[0] = text + 6;
        nsets = 1;
        body = nl ? nl + 1 : text + size;
        if (nl) *nl = 0;
    }
    col_scene sc;
    col_err e = {0};
    if (col_scene_load_text(&sc, "fuzz.ini", body, NULL, sets, nsets, &e) == 0) {
        char why[512];
        (void)col_scene_integrator(&sc, why, sizeof why);
        (void)col_dt_bound_dense(sc.theta1, sc.theta2, col_scene_beta_min(&sc));
        col_scene_free(&sc);
    }
    free(text);
    return 0;
}
