/* Discs at their true radius: instanced quads, each covering its disc plus one pixel, antialiased by
 * coverage in the fragment shader (no MSAA: 2-3x slower on llvmpipe), optional outline, colour from a
 * value through a 1D colour-map texture (a NaN value: neutral grey) or given per disc. In a periodic view a disc crossing the seam
 * is drawn on both sides. */
#include "internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *vs_src =
    "#version 330 core\n"
    "layout(location = 0) in vec2 corner;\n"   /* quad corner in [-1, 1]^2 */
    "layout(location = 1) in vec4 inst;\n"     /* x, y, r, value */
    "layout(location = 2) in vec3 icol;\n"
    "uniform vec2 offset, scale;\n"            /* ndc = (p - offset) * scale */
    "uniform float ppw;\n"                     /* pixels per world unit */
    "uniform vec2 vrange;\n"
    "out vec2 local; out float rpx; out vec3 col; out float val;\n"
    "void main() {\n"
    "  rpx = inst.z * ppw;\n"
    "  float ext = rpx + 1.0;\n"               /* one pixel of antialiasing band */
    "  local = corner * ext;\n"
    "  vec2 p = inst.xy + corner * (ext / ppw);\n"
    "  gl_Position = vec4((p - offset) * scale, 0.0, 1.0);\n"
    "  col = icol;\n"
    "  val = (inst.w - vrange.x) / (vrange.y - vrange.x);\n"
    "}\n";

/* The fragment stage of both paths: uniforms, then, once `local` (pixels from the disc's centre) is known,
 * the coverage, the colour (map lookup, NaN grey, or the disc's own) and the outline. */
#define COLR_FS_HEAD                                                                               \
    "#version 330 core\n"                                                                          \
    "uniform sampler1D cmap;\n"                                                                    \
    "uniform int use_value;\n"                                                                     \
    "uniform float outline_px;\n"                                                                  \
    "uniform vec3 outline_col;\n"                                                                  \
    "out vec4 frag;\n"
#define COLR_FS_SHADE                                                                              \
    "  float d = length(local);\n"                                                                 \
    "  float cov = clamp(rpx - d + 0.5, 0.0, 1.0);\n" /* pixel coverage of the disc edge */        \
    "  if (cov <= 0.0) discard;\n"                                                                 \
    "  vec3 c = use_value == 1 ? (isnan(val) ? vec3(0.75) : texture(cmap, (clamp(val, 0.0, 1.0) * 255.0 + 0.5) / 256.0).rgb) : col;\n" \
    "  if (outline_px > 0.0) c = mix(c, outline_col, clamp(d - (rpx - outline_px) + 0.5, 0.0, 1.0));\n" \
    "  frag = vec4(c, cov);\n"

static const char *fs_src = COLR_FS_HEAD
    "in vec2 local; in float rpx; in vec3 col; in float val;\n"
    "void main() {\n" COLR_FS_SHADE "}\n";

/* Point sprites: one vertex per disc, for discs that lie wholly inside the frame and fit the largest point
 * size (llvmpipe: 255 px, and it culls points by their centre): fastest on llvmpipe. */
static const char *vs_pt_src =
    "#version 330 core\n"
    "layout(location = 1) in vec4 inst;\n"
    "layout(location = 2) in vec3 icol;\n"
    "uniform vec2 offset, scale;\n"
    "uniform float ppw;\n"
    "uniform vec2 vrange;\n"
    "out float rpx; out vec3 col; out float val;\n"
    "void main() {\n"
    "  rpx = inst.z * ppw;\n"
    "  gl_PointSize = 2.0 * (rpx + 1.0);\n"
    "  gl_Position = vec4((inst.xy - offset) * scale, 0.0, 1.0);\n"
    "  col = icol;\n"
    "  val = (inst.w - vrange.x) / (vrange.y - vrange.x);\n"
    "}\n";

static const char *fs_pt_src = COLR_FS_HEAD
    "in float rpx; in vec3 col; in float val;\n"
    "void main() {\n"
    "  vec2 local = (gl_PointCoord - 0.5) * 2.0 * (rpx + 1.0);\n" COLR_FS_SHADE "}\n";

static int compile(GLenum type, const char *src, GLuint *out, col_err *e)
{
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = "";
        glGetShaderInfoLog(s, sizeof log, NULL, log);
        glDeleteShader(s);
        return COL_FAIL(e, "%s shader does not compile: %s", type == GL_VERTEX_SHADER ? "vertex" : "fragment", log);
    }
    *out = s;
    return 0;
}

static int link(const char *vsrc, const char *fsrc, GLuint *prog, col_err *e)
{
    GLuint vs, fs;
    COL_TRY(e, compile(GL_VERTEX_SHADER, vsrc, &vs, e));
    if (compile(GL_FRAGMENT_SHADER, fsrc, &fs, e)) {
        glDeleteShader(vs);
        return col_err_push(e, __func__, __LINE__);
    }
    *prog = glCreateProgram();
    glAttachShader(*prog, vs);
    glAttachShader(*prog, fs);
    glLinkProgram(*prog);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(*prog, GL_LINK_STATUS, &ok);
    if (!ok) return COL_FAIL(e, "disc program does not link");
    return 0;
}

int colr_discs_init(colr_ctx *c, col_err *e)
{
    COL_TRY(e, link(vs_src, fs_src, &c->prog, e));
    COL_TRY(e, link(vs_pt_src, fs_pt_src, &c->prog_pt, e));
    glEnable(GL_PROGRAM_POINT_SIZE);
    GLfloat range[2] = {1, 1};
    glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, range);
    c->max_point = range[1];
    static const float quad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    glGenVertexArrays(1, &c->vao);
    glBindVertexArray(c->vao);
    glGenBuffers(1, &c->quad);
    glBindBuffer(GL_ARRAY_BUFFER, c->quad);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, 0);
    glGenBuffers(1, &c->inst);
    glBindBuffer(GL_ARRAY_BUFFER, c->inst);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, 0);
    glVertexAttribDivisor(1, 1);
    glGenBuffers(1, &c->icol);
    glBindBuffer(GL_ARRAY_BUFFER, c->icol);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_UNSIGNED_BYTE, GL_TRUE, 0, 0);
    glVertexAttribDivisor(2, 1);
    glGenTextures(1, &c->cmap_tex);
    glBindTexture(GL_TEXTURE_1D, c->cmap_tex);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    if (glGetError() != GL_NO_ERROR) return COL_FAIL(e, "OpenGL error setting up the disc renderer");
    return 0;
}

void colr_discs_free(colr_ctx *c)
{
    if (c->prog) glDeleteProgram(c->prog);
    if (c->prog_pt) glDeleteProgram(c->prog_pt);
    if (c->quad) glDeleteBuffers(1, &c->quad);
    if (c->inst) glDeleteBuffers(1, &c->inst);
    if (c->icol) glDeleteBuffers(1, &c->icol);
    if (c->cmap_tex) glDeleteTextures(1, &c->cmap_tex);
    if (c->vao) glDeleteVertexArrays(1, &c->vao);
    free(c->inst_data);
    free(c->col_data);
}

static int reserve(colr_ctx *c, size_t n, col_err *e)
{
    if (n <= c->inst_cap) return 0;
    size_t cap = n + n / 4 + 1024;
    float *f = realloc(c->inst_data, cap * 4 * sizeof *f);
    if (f) c->inst_data = f;
    unsigned char *b = f ? realloc(c->col_data, cap * 3) : NULL;
    if (!f || !b) return COL_FAIL(e, "out of memory for %zu discs", n);
    c->col_data = b;
    c->inst_cap = cap;
    return 0;
}

static void put(colr_ctx *c, size_t k, const colr_discs *d, size_t i, float dx)
{
    float *p = c->inst_data + 4 * k;
    p[0] = d->x[i] + dx, p[1] = d->y[i], p[2] = d->r[i], p[3] = d->value ? d->value[i] : 0.0f;
    if (d->rgb) memcpy(c->col_data + 3 * k, d->rgb + 3 * i, 3);
    else memset(c->col_data + 3 * k, 0, 3);
}

/* a disc drawn as a point sprite: wholly inside the frame (points are culled by centre), within the largest
 * point size, and not in a periodic view (whose seam copies and scissor want quads) */
static int fits_point(const colr_ctx *c, const colr_view *v, double ppw, const float *p, int quads_only)
{
    if (quads_only) return 0;
    const double r = p[2], margin = 1.5 / ppw;
    return v->period <= 0 && 2 * (r * ppw + 1) <= c->max_point && p[0] - r - margin > v->x0 && p[0] + r + margin < v->x1 &&
           p[1] - r - margin > v->y0 && p[1] + r + margin < v->y1;
}

int colr_draw_discs(colr_ctx *c, const colr_discs *d, const colr_view *v, const colr_style *s, colr_image *im,
                    col_err *e)
{
    if (im->w > c->w || im->h > c->h)
        return COL_FAIL(e, "image %dx%d larger than the context %dx%d", im->w, im->h, c->w, c->h);
    if (!(v->x1 > v->x0) || !(v->y1 > v->y0)) return COL_FAIL(e, "empty view");
    if (d->value && !s->cmap) return COL_FAIL(e, "a value per disc needs a colour map");
    /* instances, with periodic copies of discs that cross the seam; discs wholly inside the frame that fit a
     * point sprite go to the front of the list (drawn as points), the others after (drawn as quads) */
    const double ppw = im->w / (v->x1 - v->x0);
    size_t m = 0;
    COL_TRY(e, reserve(c, 2 * d->n + 16, e));
    for (size_t i = 0; i < d->n; i++) {
        if (m + 3 > c->inst_cap) COL_TRY(e, reserve(c, m + 3 + d->n / 8, e));
        put(c, m++, d, i, 0);
        if (v->period > 0) {
            if (d->x[i] - d->r[i] < 0) put(c, m++, d, i, (float)v->period);
            if (d->x[i] + d->r[i] > v->period) put(c, m++, d, i, (float)-v->period);
        }
    }
    /* partition, stable within each part so that overlapping discs keep their drawing order */
    size_t np = 0;
    for (size_t k = 0; k < m; k++) np += fits_point(c, v, ppw, c->inst_data + 4 * k, s->quads_only);
    if (np && np < m) {
        float *pd = malloc(m * 4 * sizeof *pd);
        unsigned char *pc = malloc(m * 3 + 1);
        if (!pd || !pc) {
            free(pd), free(pc);
            return COL_FAIL(e, "out of memory for %zu discs", m);
        }
        size_t a = 0, b = np;
        for (size_t k = 0; k < m; k++) {
            const size_t q = fits_point(c, v, ppw, c->inst_data + 4 * k, s->quads_only) ? a++ : b++;
            memcpy(pd + 4 * q, c->inst_data + 4 * k, 4 * sizeof *pd);
            memcpy(pc + 3 * q, c->col_data + 3 * k, 3);
        }
        memcpy(c->inst_data, pd, m * 4 * sizeof *pd);
        memcpy(c->col_data, pc, m * 3);
        free(pd), free(pc);
    }
    glViewport(0, 0, im->w, im->h);
    glClearColor(s->bg[0] / 255.0f, s->bg[1] / 255.0f, s->bg[2] / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(c->vao);
    if (d->value && c->cmap_loaded != s->cmap) {
        glBindTexture(GL_TEXTURE_1D, c->cmap_tex);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB8, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, s->cmap->rgb);
        c->cmap_loaded = s->cmap;
    }
    const GLuint progs[2] = {c->prog, c->prog_pt};
    for (int q = 0; q < 2; q++) {
        const GLuint pr = progs[q];
        glUseProgram(pr);
        glUniform2f(glGetUniformLocation(pr, "offset"), (float)(0.5 * (v->x0 + v->x1)), (float)(0.5 * (v->y0 + v->y1)));
        glUniform2f(glGetUniformLocation(pr, "scale"), (float)(2 / (v->x1 - v->x0)), (float)(2 / (v->y1 - v->y0)));
        glUniform1f(glGetUniformLocation(pr, "ppw"), (float)ppw);
        glUniform2f(glGetUniformLocation(pr, "vrange"), (float)s->vmin, (float)(s->vmax > s->vmin ? s->vmax : s->vmin + 1));
        glUniform1i(glGetUniformLocation(pr, "use_value"), d->value != NULL);
        glUniform1i(glGetUniformLocation(pr, "cmap"), 0);
        glUniform1f(glGetUniformLocation(pr, "outline_px"), s->outline_px);
        glUniform3f(glGetUniformLocation(pr, "outline_col"), s->outline_rgb[0] / 255.0f, s->outline_rgb[1] / 255.0f,
                    s->outline_rgb[2] / 255.0f);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_1D, c->cmap_tex);
    glBindBuffer(GL_ARRAY_BUFFER, c->inst);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(m * 4 * sizeof(float)), c->inst_data, GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, c->icol);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(m * 3), c->col_data, GL_STREAM_DRAW);
    if (v->period > 0) { /* the periodic cell only: copies must not spill into a padded margin */
        const double sx0 = (0 - v->x0) * ppw, sx1 = (v->period - v->x0) * ppw;
        const int p0 = (int)lround(sx0 > 0 ? sx0 : 0), p1 = (int)lround(sx1 < im->w ? sx1 : im->w);
        glEnable(GL_SCISSOR_TEST);
        glScissor(p0, 0, p1 > p0 ? p1 - p0 : 0, im->h);
    }
    /* points: attribute 1 and 2 per vertex (divisor 0); quads: per instance (divisor 1), offset past the points */
    if (np) {
        glUseProgram(c->prog_pt);
        glBindBuffer(GL_ARRAY_BUFFER, c->inst);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, 0);
        glVertexAttribDivisor(1, 0);
        glBindBuffer(GL_ARRAY_BUFFER, c->icol);
        glVertexAttribPointer(2, 3, GL_UNSIGNED_BYTE, GL_TRUE, 0, 0);
        glVertexAttribDivisor(2, 0);
        glDisableVertexAttribArray(0);
        glDrawArrays(GL_POINTS, 0, (GLsizei)np);
        glEnableVertexAttribArray(0);
    }
    if (m > np) {
        glUseProgram(c->prog);
        glBindBuffer(GL_ARRAY_BUFFER, c->inst);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 0, (const void *)(np * 4 * sizeof(float)));
        glVertexAttribDivisor(1, 1);
        glBindBuffer(GL_ARRAY_BUFFER, c->icol);
        glVertexAttribPointer(2, 3, GL_UNSIGNED_BYTE, GL_TRUE, 0, (const void *)(np * 3));
        glVertexAttribDivisor(2, 1);
        glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, (GLsizei)(m - np));
    }
    glDisable(GL_SCISSOR_TEST);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, im->w, im->h, GL_RGB, GL_UNSIGNED_BYTE, im->rgb);
    if (glGetError() != GL_NO_ERROR) return COL_FAIL(e, "OpenGL error drawing %zu discs", m);
    /* GL rows run bottom to top; images top to bottom */
    const size_t row = (size_t)im->w * 3;
    unsigned char *tmp = malloc(row);
    if (!tmp) return COL_FAIL(e, "out of memory");
    for (int y = 0; y < im->h / 2; y++) {
        unsigned char *a = im->rgb + y * row, *b = im->rgb + (size_t)(im->h - 1 - y) * row;
        memcpy(tmp, a, row), memcpy(a, b, row), memcpy(b, tmp, row);
    }
    free(tmp);
    return 0;
}
