/* Text on images with FreeType and a Debian font (DejaVu Sans, fonts-dejavu-core), alpha-blended into
 * the RGB image after read-back. COLONY_FONT overrides the font file. */
#include "render.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include <stdlib.h>
#include <string.h>

#define COLR_DEFAULT_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"

struct colr_font {
    FT_Library lib;
    FT_Face face;
    int px;
};

int colr_font_open(colr_font **out, int px, col_err *e)
{
    *out = NULL;
    const char *path = getenv("COLONY_FONT");
    if (!path || !*path) path = COLR_DEFAULT_FONT;
    colr_font *f = calloc(1, sizeof *f);
    if (!f) return COL_FAIL(e, "out of memory");
    if (FT_Init_FreeType(&f->lib)) {
        free(f);
        return COL_FAIL(e, "FreeType does not initialise");
    }
    if (FT_New_Face(f->lib, path, 0, &f->face)) {
        FT_Done_FreeType(f->lib);
        free(f);
        return COL_FAIL(e, "%s: cannot load the font (install fonts-dejavu-core or set COLONY_FONT)", path);
    }
    if (FT_Set_Pixel_Sizes(f->face, 0, (FT_UInt)px)) {
        colr_font_free(f);
        return COL_FAIL(e, "%s: no %d px size", path, px);
    }
    f->px = px;
    *out = f;
    return 0;
}

void colr_font_free(colr_font *f)
{
    if (!f) return;
    if (f->face) FT_Done_Face(f->face);
    if (f->lib) FT_Done_FreeType(f->lib);
    free(f);
}

/* UTF-8 decoding of one code point (enough for chi, Theta and the like). */
static unsigned next_cp(const char **s)
{
    const unsigned char *p = (const unsigned char *)*s;
    unsigned c = *p++;
    if (c >= 0xC0 && c < 0xE0 && (*p & 0xC0) == 0x80) c = ((c & 0x1F) << 6) | (*p++ & 0x3F);
    else if (c >= 0xE0 && c < 0xF0 && (p[0] & 0xC0) == 0x80 && (p[1] & 0xC0) == 0x80)
        c = ((c & 0x0F) << 12) | ((p[0] & 0x3F) << 6) | (p[1] & 0x3F), p += 2;
    *s = (const char *)p;
    return c;
}

int colr_text_width(colr_font *f, const char *text)
{
    int w = 0;
    for (const char *s = text; *s;) {
        if (FT_Load_Char(f->face, next_cp(&s), FT_LOAD_DEFAULT)) continue;
        w += (int)(f->face->glyph->advance.x >> 6);
    }
    return w;
}

int colr_text_height(const colr_font *f) { return f->px; }

void colr_text_draw(colr_image *im, colr_font *f, int x, int y, const char *text, const unsigned char rgb[3])
{
    /* y is the baseline */
    for (const char *s = text; *s;) {
        if (FT_Load_Char(f->face, next_cp(&s), FT_LOAD_RENDER)) continue;
        const FT_GlyphSlot g = f->face->glyph;
        const FT_Bitmap *b = &g->bitmap;
        const int x0 = x + g->bitmap_left, y0 = y - g->bitmap_top;
        for (unsigned r = 0; r < b->rows; r++) {
            const int py = y0 + (int)r;
            if (py < 0 || py >= im->h) continue;
            for (unsigned c = 0; c < b->width; c++) {
                const int px = x0 + (int)c;
                if (px < 0 || px >= im->w) continue;
                const unsigned a = b->buffer[r * (unsigned)b->pitch + c];
                unsigned char *d = im->rgb + 3 * ((size_t)py * im->w + px);
                for (int k = 0; k < 3; k++) d[k] = (unsigned char)((d[k] * (255 - a) + rgb[k] * a + 127) / 255);
            }
        }
        x += (int)(g->advance.x >> 6);
    }
}

void colr_fill_rect(colr_image *im, int x0, int y0, int x1, int y1, const unsigned char rgb[3])
{
    if (x0 < 0) x0 = 0;
    if (y0 < 0) y0 = 0;
    if (x1 > im->w) x1 = im->w;
    if (y1 > im->h) y1 = im->h;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++) memcpy(im->rgb + 3 * ((size_t)y * im->w + x), rgb, 3);
}
