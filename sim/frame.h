/* colony: a frame of a run as data (what the file format reads into, the analyses and the pictures take; sim/cells.c frees it). */
#ifndef COL_FRAME_H
#define COL_FRAME_H

#ifdef __cplusplus
extern "C" { /* C linkage for C++ programs that embed the library */
#endif

#include <stddef.h>
#include <stdint.h>

/* One stored frame with the run's parameters (what renderers and analyses need). */
typedef struct col_frame {
    size_t index, nframes;  /* this frame, and how many complete frames the file has */
    double t;
    size_t n;
    double *pos;            /* n x 2 */
    double *radius;
    uint8_t *type;
    int64_t *id, *clone;    /* NULL if absent */
    double *velocity;       /* n x 2, NULL unless the run stored it */
    double *overlap;        /* NULL unless stored */
    int32_t *generation;    /* NULL unless stored */
    double *growth;         /* da_i/dt, NULL unless stored */
    double theta1, theta2, width;
    double beta;            /* NaN without a medium */
    int channel;
    char *scene;            /* the scene text */
} col_frame;
void col_frame_free(col_frame *fr);

#ifdef __cplusplus
}
#endif

#endif
