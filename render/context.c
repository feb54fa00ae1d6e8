/* The off-screen OpenGL context, OSMesa backend: one small module, so that another backend (EGL
 * surfaceless, since Mesa 25.1 dropped OSMesa) replaces this file alone. Mesa's llvmpipe gives a GL 3.3+
 * core context here; GL_GLEXT_PROTOTYPES with -lOSMesa needs no loader. */
#include "internal.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int colr_ctx_create(colr_ctx **out, int w, int h, col_err *e)
{
    *out = NULL;
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384) return COL_FAIL(e, "render size %dx%d out of range", w, h);
    colr_ctx *c = calloc(1, sizeof *c);
    if (!c) return COL_FAIL(e, "out of memory");
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    OSMesaContext osm = OSMesaCreateContextAttribs(attribs, NULL);
    if (!osm) {
        free(c);
        return COL_FAIL(e, "OSMesaCreateContextAttribs failed: no OpenGL 3.3 core context (is libosmesa6 installed?)");
    }
    c->backend = osm;
    c->w = w, c->h = h;
    c->buf = malloc((size_t)w * h * 4);
    if (!c->buf) {
        colr_ctx_free(c);
        return COL_FAIL(e, "out of memory for a %dx%d colour buffer", w, h);
    }
    if (!OSMesaMakeCurrent(osm, c->buf, GL_UNSIGNED_BYTE, w, h)) {
        colr_ctx_free(c);
        return COL_FAIL(e, "OSMesaMakeCurrent failed for %dx%d", w, h);
    }
    snprintf(c->desc, sizeof c->desc, "OSMesa, %s, GL %s", (const char *)glGetString(GL_RENDERER),
             (const char *)glGetString(GL_VERSION));
    if (colr_discs_init(c, e)) {
        colr_ctx_free(c);
        return col_err_push(e, __func__, __LINE__);
    }
    *out = c;
    return 0;
}

const char *colr_ctx_describe(const colr_ctx *c) { return c->desc; }

void colr_ctx_free(colr_ctx *c)
{
    if (!c) return;
    if (c->backend) {
        colr_discs_free(c);
        OSMesaDestroyContext((OSMesaContext)c->backend);
    }
    free(c->buf);
    free(c);
}
