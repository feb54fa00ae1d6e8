/* The shortest embedding: run a scene to its stop condition, into a run file. usage: run_scene SCENE.ini [OUT.h5] */
#include <colony.h>

int main(int argc, char **argv)
{
    if (argc < 2) return fputs("usage: run_scene SCENE.ini [OUT.h5]\n", stderr), 2;
    colony_sim *sim = NULL;
    col_err e = {0};
    const colony_options o = {.output = argc > 2 ? argv[2] : NULL};
    int rc = colony_open(&sim, argv[1], &o, &e) || colony_run(sim, &e);
    rc = colony_close(sim, rc ? NULL : &e) || rc; /* closed in any case: the file keeps what it had */
    if (rc) col_err_print(&e, "run_scene");
    return rc;
}
