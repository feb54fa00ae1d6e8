/* The public API (include/colony.h) behind its handles, over the run driver (api/run.c, its thread choice
 * api/threads.c): the simulation (api/simulation.c), stored runs (api/file.c) and the per-cell fields a program
 * reads (api/fields.c, from the one field table COL_CELL_FIELDS). This header is the room's own. */
#ifndef COLONY_API_H
#define COLONY_API_H

#include "colony.h"
#include "sim/sim.h"

typedef struct colony_field_info {
    const char *name;  /* the dataset's name in a run's frames: position, radius, ... */
    int field;         /* COL_CF_* */
    int width;         /* 1, or 2 for a pair (x, y) */
    colony_type type;
    const char *units;
    unsigned frames;   /* COL_FRAMES_ALWAYS, or the [output] fields bit that stores it */
} colony_field_info;

/* The readable field NAME (a stored one of COL_CELL_FIELDS), or NULL with e filled listing the names. */
const colony_field_info *colony_field_find(const char *name, col_err *e);

#include "run.h"

/* The simulation's current state as a col_frame (what the renderer draws, app/picture.c): arrays borrowed from
 * the simulation (valid until it steps or closes), the rates current; not to be freed. */
int colony_frame_of_sim(const colony_sim *sim, col_frame *fr, col_err *e);
/* The col_frame behind a stored frame. */
const col_frame *colony_frame_col(const colony_frame *fr);

#endif
