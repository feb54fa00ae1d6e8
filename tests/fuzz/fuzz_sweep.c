/* libFuzzer harness: the sweep-file parser (colony_sweep_load, app/sweep/sweep.c) on arbitrary text: the input is
 * the sweep file, beside a small valid scene s.ini that its [sweep] scene may name. A loaded sweep is also planned
 * as colony sweep plans it (the run order, the manifest). An error is fine when it says why; a crash, a sanitizer
 * report, a hang, a leak, or a failure without a message is a bug. Build and run: scripts/fuzz.sh sweep. */
#include "app/sweep/sweep.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[256], path[300];

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    snprintf(dir, sizeof dir, "%s/colony_fuzz_sweep.%ld", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp", (long)getpid());
    snprintf(path, sizeof path, "%s/f.sweep", dir);
    char cmd[400], scene[300];
    snprintf(cmd, sizeof cmd, "mkdir -p '%s'", dir);
    if (system(cmd) != 0) abort();
    snprintf(scene, sizeof scene, "%s/s.ini", dir);
    FILE *f = fopen(scene, "w");
    if (!f) abort();
    fputs("[model]\ntheta1 = 1e-2\ntheta2 = 1\n[geometry]\ntype = free\n[run]\nseed = 1\nt_end = 1\n", f);
    fclose(f);
    col_err e = {0};
    if (col_init(&e)) abort();
    return 0;
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    if (!f) abort();
    if (size && fwrite(data, 1, size, f) != size) abort();
    fclose(f);
    colony_sweep sw;
    col_err e = {0};
    if (colony_sweep_load(&sw, path, &e) == 0) {
        int *idx = malloc(((size_t)sw.njobs + 1) * sizeof *idx);
        if (!idx) abort();
        colony_sweep_order(&sw, idx);
        for (int k = 0; k < sw.njobs; k++)
            if (idx[k] < 0 || idx[k] >= sw.njobs) abort();
        free(idx);
        col_err me = {0};
        (void)colony_sweep_write_manifest(&sw, dir, &me);
    } else if (!e.msg[0]) {
        abort(); /* a refusal must say why */
    }
    colony_sweep_free(&sw);
    return 0;
}
