/* The off-screen OpenGL context. Two backends: EGL on Mesa's surfaceless platform (a GL 3.3 core context
 * with no window, drawing into a framebuffer object) and OSMesa (drawing into a client buffer; gone from
 * Mesa 25.1 on). COLONY_GL=egl or osmesa picks one; by default the first that works, EGL first. Both are
 * optional at build time (CMake builds those it finds). GL calls go through the table of gl.h, filled with
 * the chosen backend's GetProcAddress. */
#define COLR_GL_NO_MACROS
#include "internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef COLR_HAVE_OSMESA
#include <GL/osmesa.h>
#endif
#ifdef COLR_HAVE_EGL
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

enum { COLR_GL_OSMESA = 1, COLR_GL_EGL = 2 };

colr_gl_table colr_gl;

const char *colr_gl_load(void *(*get)(const char *name))
{
#define COLR_GL_GET(name)                                                                          \
    if (!(colr_gl.name = (__typeof__(colr_gl.name))get(#name))) return #name;
    COLR_GL_FUNCTIONS(COLR_GL_GET)
#undef COLR_GL_GET
    return NULL;
}

#ifdef COLR_HAVE_OSMESA
static void *osmesa_get(const char *name) { return (void *)OSMesaGetProcAddress(name); }

static int osmesa_create(colr_ctx *c, col_err *e)
{
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    OSMesaContext osm = OSMesaCreateContextAttribs(attribs, NULL);
    if (!osm) return COL_FAIL(e, "OSMesaCreateContextAttribs failed: no OpenGL 3.3 core context (is libosmesa6 installed?)");
    c->kind = COLR_GL_OSMESA, c->backend = osm;
    if (!(c->buf = malloc((size_t)c->w * c->h * 4))) return COL_FAIL(e, "out of memory for a %dx%d colour buffer", c->w, c->h);
    if (!OSMesaMakeCurrent(osm, c->buf, GL_UNSIGNED_BYTE, c->w, c->h)) return COL_FAIL(e, "OSMesaMakeCurrent failed for %dx%d", c->w, c->h);
    const char *missing = colr_gl_load(osmesa_get);
    if (missing) return COL_FAIL(e, "OSMesa has no %s", missing);
    snprintf(c->desc, sizeof c->desc, "OSMesa, %s, GL %s", (const char *)colr_gl.glGetString(GL_RENDERER),
             (const char *)colr_gl.glGetString(GL_VERSION));
    return 0;
}
#endif

#ifdef COLR_HAVE_EGL
static void *egl_get(const char *name) { return (void *)eglGetProcAddress(name); }

static int egl_create(colr_ctx *c, col_err *e)
{
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    if (!get_display) return COL_FAIL(e, "EGL: no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
    EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    EGLint major, minor;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor))
        return COL_FAIL(e, "EGL: no surfaceless display (error 0x%x; is libegl-mesa0 installed?)", eglGetError());
    c->kind = COLR_GL_EGL, c->display = d;
    if (!eglBindAPI(EGL_OPENGL_API)) return COL_FAIL(e, "EGL: eglBindAPI(OpenGL) failed (0x%x)", eglGetError());
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext ctx = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (ctx == EGL_NO_CONTEXT) return COL_FAIL(e, "EGL: no OpenGL 3.3 core context (0x%x)", eglGetError());
    c->backend = ctx;
    if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
        return COL_FAIL(e, "EGL: eglMakeCurrent without a surface failed (0x%x)", eglGetError());
    const char *missing = colr_gl_load(egl_get);
    if (missing) return COL_FAIL(e, "EGL: the GL has no %s", missing);
    colr_gl.glGenFramebuffers(1, &c->fbo);
    colr_gl.glGenRenderbuffers(1, &c->rbo);
    colr_gl.glBindRenderbuffer(GL_RENDERBUFFER, c->rbo);
    colr_gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, c->w, c->h);
    colr_gl.glBindFramebuffer(GL_FRAMEBUFFER, c->fbo);
    colr_gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, c->rbo);
    const GLenum st = colr_gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE) return COL_FAIL(e, "EGL: a %dx%d framebuffer is incomplete (0x%x)", c->w, c->h, st);
    snprintf(c->desc, sizeof c->desc, "EGL %d.%d surfaceless, %s, GL %s", major, minor,
             (const char *)colr_gl.glGetString(GL_RENDERER), (const char *)colr_gl.glGetString(GL_VERSION));
    return 0;
}
#endif

/* free what a backend made (a context half made included) */
static void release(colr_ctx *c)
{
#ifdef COLR_HAVE_EGL
    if (c->kind == COLR_GL_EGL) {
        if (c->backend && eglGetCurrentContext() == c->backend) {
            if (c->rbo) colr_gl.glDeleteRenderbuffers(1, &c->rbo);
            if (c->fbo) colr_gl.glDeleteFramebuffers(1, &c->fbo);
        }
        if (c->display) eglMakeCurrent(c->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (c->backend) eglDestroyContext(c->display, c->backend);
        /* the display stays initialised: it is the process's, and another context may use it */
    }
#endif
#ifdef COLR_HAVE_OSMESA
    if (c->kind == COLR_GL_OSMESA && c->backend) OSMesaDestroyContext((OSMesaContext)c->backend);
#endif
    free(c->buf);
    c->buf = NULL, c->backend = NULL, c->display = NULL, c->kind = 0, c->fbo = c->rbo = 0;
}

int colr_ctx_create(colr_ctx **out, int w, int h, col_err *e)
{
    *out = NULL;
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384) return COL_FAIL(e, "render size %dx%d out of range", w, h);
    const char *want = getenv("COLONY_GL");
    if (want && *want && strcmp(want, "egl") && strcmp(want, "osmesa"))
        return COL_FAIL(e, "COLONY_GL=%s: expected egl or osmesa (or unset: the first that works)", want);
    colr_ctx *c = calloc(1, sizeof *c);
    if (!c) return COL_FAIL(e, "out of memory");
    c->w = w, c->h = h;
    int rc = -1;
    char why[2 * sizeof e->msg / 3] = "";
#ifdef COLR_HAVE_EGL
    if (!want || !*want || !strcmp(want, "egl")) {
        rc = egl_create(c, e);
        if (rc) {
            snprintf(why, sizeof why, "%.1000s", e->msg);
            release(c);
        }
    }
#endif
#ifdef COLR_HAVE_OSMESA
    if (rc && (!want || !*want || !strcmp(want, "osmesa"))) {
        rc = osmesa_create(c, e);
        if (rc) release(c);
    }
#endif
    if (rc) {
        if (rc == -1 && !why[0] && !e->msg[0])
            COL_FAIL(e, "COLONY_GL=%s: this build has no such backend", want ? want : "");
        else if (why[0] && strcmp(why, e->msg)) {
            char m[sizeof e->msg];
            snprintf(m, sizeof m, "%.1000s; and %.1000s", why, e->msg);
            COL_FAIL(e, "%s", m);
        }
        free(c);
        return col_err_push(e, __func__, __LINE__);
    }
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
    if (c->backend) colr_discs_free(c);
    release(c);
    free(c);
}
