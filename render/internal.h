/* Renderer internals shared by context.c (the GL backend) and discs.c (the drawing). */
#ifndef COLR_INTERNAL_H
#define COLR_INTERNAL_H

#include "gl.h"

#include "render.h"

struct colr_ctx {
    int w, h;                 /* largest image it can draw */
    int kind;                 /* the backend: COLR_GL_OSMESA or COLR_GL_EGL (context.c) */
    void *backend;            /* OSMesa context, or EGL context */
    void *display;            /* EGL display */
    unsigned char *buf;       /* OSMesa's colour buffer */
    GLuint fbo, rbo;          /* EGL: the framebuffer it draws into (no window, no default framebuffer) */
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
