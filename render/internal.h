/* Renderer internals shared by context.c (the GL backend) and discs.c (the drawing). */
#ifndef COLR_INTERNAL_H
#define COLR_INTERNAL_H

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include "colony_render.h"

struct colr_ctx {
    int w, h;                 /* largest image it can draw */
    void *backend;            /* OSMesa context (context.c) */
    unsigned char *buf;       /* the backend's colour buffer */
    char desc[256];
    /* drawing state (discs.c) */
    GLuint prog, prog_pt, vao, quad, inst, icol, cmap_tex;
    float max_point;          /* largest point sprite (pixels) */
    const colr_cmap *cmap_loaded;
    size_t inst_cap;
    float *inst_data;         /* x, y, r, value per instance (periodic copies included) */
    unsigned char *col_data;  /* rgb per instance */
};

/* Compile and link the disc program and buffers once the context is current. */
int colr_discs_init(colr_ctx *c, col_err *e);
void colr_discs_free(colr_ctx *c);

#endif
