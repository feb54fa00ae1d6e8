/* PNG files through libpng: 8-bit RGB, with the scene, time and colour field in tEXt chunks. */
#include "render.h"

#include <errno.h>
#include <png.h>
#include <setjmp.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

/* libpng's errors: kept for our message instead of printed (its default prints "libpng error: ..."). */
static void png_fail(png_structp p, png_const_charp msg)
{
    char *why = png_get_error_ptr(p);
    if (why) snprintf(why, 256, "%s", msg);
    png_longjmp(p, 1);
}

static void png_warn(png_structp p, png_const_charp msg)
{
    (void)p, (void)msg;
}

/* The PNG into the open file f (named path in messages). */
static int write_png(FILE *f, const char *path, const colr_image *im, const char *const *keys,
                     const char *const *values, int n, col_err *e)
{
    char why[256] = "";
    png_structp p = png_create_write_struct(PNG_LIBPNG_VER_STRING, why, png_fail, png_warn);
    png_infop info = p ? png_create_info_struct(p) : NULL;
    png_textp text = calloc(n > 0 ? (size_t)n : 1, sizeof *text);
    if (!p || !info || !text) {
        png_destroy_write_struct(&p, &info);
        free(text);
        return COL_FAIL(e, "%s: libpng could not start", path);
    }
    if (setjmp(png_jmpbuf(p))) {
        png_destroy_write_struct(&p, &info);
        free(text);
        return COL_FAIL(e, "%s: libpng failed while writing: %s%s%s", path, why, errno ? ": " : "",
                        errno ? strerror(errno) : "");
    }
    png_init_io(p, f);
    png_set_IHDR(p, info, (png_uint_32)im->w, (png_uint_32)im->h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    for (int k = 0; k < n; k++) {
        /* long values (the scene) are compressed: zTXt */
        text[k].compression = strlen(values[k]) > 1024 ? PNG_TEXT_COMPRESSION_zTXt : PNG_TEXT_COMPRESSION_NONE;
        text[k].key = (char *)keys[k];
        text[k].text = (char *)values[k];
    }
    if (n > 0) png_set_text(p, info, text, n);
    png_set_compression_level(p, 6);
    png_write_info(p, info);
    for (int y = 0; y < im->h; y++) png_write_row(p, im->rgb + (size_t)y * im->w * 3);
    png_write_end(p, info);
    png_destroy_write_struct(&p, &info);
    free(text);
    return 0;
}

int colr_png_write(const char *path, const colr_image *im, const char *const *keys, const char *const *values,
                   int n, col_err *e)
{
    FILE *f = fopen(path, "wb");
    if (!f) return COL_FAIL(e, "%s: cannot create: %s", path, strerror(errno));
    errno = 0;
    int rc = write_png(f, path, im, keys, values, n, e);
    if (fflush(f) != 0 && !rc) rc = COL_FAIL(e, "%s: write failed: %s", path, strerror(errno));
    if (fclose(f) != 0 && !rc) rc = COL_FAIL(e, "%s: write failed: %s", path, strerror(errno));
    if (rc) remove(path);
    return rc;
}

int colr_png_read(const char *path, colr_image *im, col_err *e)
{
    memset(im, 0, sizeof *im);
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pi, path)) return COL_FAIL(e, "%s: cannot read PNG: %s", path, pi.message);
    pi.format = PNG_FORMAT_RGB;
    if (colr_image_alloc(im, (int)pi.width, (int)pi.height, e)) {
        png_image_free(&pi);
        return col_err_push(e, __func__, __LINE__);
    }
    if (!png_image_finish_read(&pi, NULL, im->rgb, 0, NULL)) {
        colr_image_free(im);
        return COL_FAIL(e, "%s: cannot decode PNG: %s", path, pi.message);
    }
    return 0;
}
