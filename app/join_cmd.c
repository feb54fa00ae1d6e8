/* colony join: one file from a run and its continuations, which colony run --restart writes each into a
 * file of its own. The work is col_h5_join (h5/join.c). */
#include "app.h"

#include <stdio.h>
#include <stdlib.h>

static void usage_join(FILE *f)
{
    fprintf(f,
            "usage: colony join RUN.h5 RESTART.h5... -o OUT.h5 [--force] [--no-xdmf]\n"
            "\n"
            "Make one file of a run and its continuations (colony run --restart), given in the order they ran.\n"
            "Each part takes over from its restart point: the earlier part's frames, series and divisions up to\n"
            "there, then the later part's; the checkpoint, status and scene are the last part's. A run killed\n"
            "and continued from its last frame joins into the file the uninterrupted run would have written.\n"
            "\n"
            "  -o, --output FILE     the joined file (required; must not be one of the parts). It is written\n"
            "                        as FILE.part and renamed when complete: a failure leaves FILE as it was\n"
            "  --force               replace an existing FILE, and XDMF sidecars that are not colony's (without\n"
            "                        it either is refused before anything is written: exit 2)\n"
            "  --no-xdmf             no OUT.xmf: by default OUT.xmf and OUT.xmf.hdf5 describe the joined\n"
            "                        file's frames for ParaView, VisIt and meshio, as colony run writes them\n"
            "  -h, --help            this text\n"
            "\n"
            "Exit status 0 on success, 1 when the parts cannot be read or are not one chain (or the XDMF cannot be\n"
            "written: the joined file stays), 2 on bad usage.\n");
}

/* The XDMF sidecars of out, checked before anything is written */
static int xdmf_in_way(const char *out, int force, const char *const *parts, int np)
{
    char *xmf = colony_xmf_name(out);
    const int bad = !xmf || colony_xdmf_check("colony join", xmf, force, parts, np);
    free(xmf);
    return bad;
}

int colony_cmd_join(int argc, char **argv)
{
    const char *out = NULL;
    const char **parts = calloc((size_t)argc + 1, sizeof *parts);
    if (!parts) return 1;
    int np = 0, no_xdmf = 0, force = 0;
    colony_opts o;
    colony_opts_init(&o, "colony join", argc, argv);
    while (colony_opts_next(&o)) {
        if (colony_opt(&o, "--help", "-h")) {
            usage_join(stdout);
            free(parts);
            return 0;
        } else if (colony_opt(&o, "--output", "-o")) out = colony_opt_str(&o);
        else if (colony_opt(&o, "--no-xdmf", NULL)) no_xdmf = 1;
        else if (colony_opt(&o, "--force", NULL)) force = 1;
        else if (colony_opt_is_operand(&o)) parts[np++] = o.arg;
        else colony_opt_unknown(&o);
    }
    int rc = 2;
    if (o.err) {
        /* reported */
    } else if (np < 1 || !out) {
        usage_join(stderr);
    } else if (colony_check_in("colony join", parts, np) ||
               colony_check_out("colony join", out, force, COLONY_OUT_DATA, parts, np)) {
        /* reported */
    } else if (!no_xdmf && xdmf_in_way(out, force, parts, np)) {
        /* reported */
    } else {
        colony_remove_parts_on_signal();
        col_err e = {0};
        col_h5_join_info info;
        if (col_h5_join(parts, np, out, &info, &e)) {
            col_err_print(&e, "colony");
            rc = e.status ? e.status : 1; /* 2: OUT.part in the way */
        } else {
            fprintf(stderr, "colony join: %d part%s -> %s: %zu frames, t = 0 .. %.6g\n", np, np == 1 ? "" : "s", out,
                    info.frames, info.t_end);
            rc = 0;
            char *xmf = NULL;
            const int xr = no_xdmf ? 0 : colony_xdmf_beside(out, force, &xmf, &e);
            if (xr > 0) {
                fprintf(stderr, "colony join: warning: %s\n", e.msg);
            } else if (xr < 0) {
                col_err_print(&e, "colony");
                rc = 1;
            } else if (!no_xdmf) {
                fprintf(stderr, "colony join: %s and %s.hdf5 describe its frames for ParaView and meshio\n", xmf, xmf);
            }
            free(xmf);
        }
    }
    free(parts);
    return rc;
}
