/* Renderer tests: a disc's pixel area and position, colours through the map, periodic seams, PNG text. */
#include "check.h"
#include "render/render.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static col_err e;

int main(void)
{
    colr_ctx *c;
    if (colr_ctx_create(&c, 400, 400, &e)) {
        printf("not ok - context: %s\n", e.msg);
        return 1;
    }
    printf("# %s\n", colr_ctx_describe(c));
    colr_image im;
    colr_image_alloc(&im, 400, 400, &e);

    /* one white disc of radius 2 at (5.3, 4.6) in a 10 x 10 view: 40 px per unit, r = 80 px */
    const float x = 5.3f, y = 4.6f, r = 2.0f;
    const unsigned char white[3] = {255, 255, 255};
    colr_discs d = {1, &x, &y, &r, NULL, white};
    colr_view v = {0, 0, 10, 10, 0};
    colr_style st = {colr_cmap_find("viridis"), 0, 1, {0, 0, 0}, {0, 0, 0}, 0, 0};
    for (int quads = 0; quads < 2; quads++) { /* the point-sprite path, then instanced quads */
        st.quads_only = quads;
        const char *path = quads ? "quads" : "point sprite";
    int rc = colr_draw_discs(c, &d, &v, &st, &im, &e);
        CHECK(rc == 0, "%s: draw one disc %s", path, rc ? e.msg : "");
        double area = 0, cx = 0, cy = 0;
        for (int j = 0; j < im.h; j++)
            for (int i = 0; i < im.w; i++) {
                const double f = im.rgb[3 * (j * im.w + i)] / 255.0;
                area += f, cx += f * (i + 0.5), cy += f * (j + 0.5);
            }
        cx /= area, cy /= area;
        const double rpx = 80, exact = M_PI * rpx * rpx;
        /* the antialiasing band is one pixel wide; coverage there is linear in distance, so the area error is
         * a small fraction of the perimeter: allow 0.1 px of perimeter, plus 8-bit rounding of every pixel */
        const double tol = 0.1 * 2 * M_PI * rpx + 0.5 / 255 * exact;
        CHECK(fabs(area - exact) < tol, "%s: disc area %.1f px^2, exact pi r^2 = %.1f (tolerance %.1f)", path, area, exact, tol);
        CHECK(fabs(cx - 5.3 * 40) < 0.05 && fabs(cy - (400 - 4.6 * 40)) < 0.05, "%s: disc centroid (%.3f, %.3f) px, expected (212, 216)", path, cx, cy);

    }
    st.quads_only = 0;
    /* colour through the map: the centre pixel is the map's colour of the value */
    const float val = 0.37f;
    d.value = &val;
    d.rgb = NULL;
    st.vmin = 0.0, st.vmax = 1.0;
    colr_draw_discs(c, &d, &v, &st, &im, &e);
    unsigned char want[3];
    colr_cmap_rgb(st.cmap, 0.37, want);
    const unsigned char *got = im.rgb + 3 * (216 * im.w + 212);
    CHECK(abs(got[0] - want[0]) <= 1 && abs(got[1] - want[1]) <= 1 && abs(got[2] - want[2]) <= 1,
          "centre colour (%d, %d, %d) = viridis(0.37) (%d, %d, %d) within 1", got[0], got[1], got[2], want[0], want[1], want[2]);
    st.vmin = 10, st.vmax = 20; /* value below the range: clamped to the map's first entry */
    colr_draw_discs(c, &d, &v, &st, &im, &e);
    CHECK(abs(got[0] - st.cmap->rgb[0][0]) <= 1 && abs(got[2] - st.cmap->rgb[0][2]) <= 1, "values below the range clamp to the first colour");

    /* periodic: a disc at x = 0.5 with r = 1 in a period-10 view shows on both sides of the seam */
    const float xs = 0.5f, ys = 5.0f, rs = 1.0f;
    colr_discs d2 = {1, &xs, &ys, &rs, NULL, white};
    v.period = 10;
    colr_draw_discs(c, &d2, &v, &st, &im, &e);
    const unsigned char *left = im.rgb + 3 * (200 * im.w + 2), *right = im.rgb + 3 * (200 * im.w + 395);
    CHECK(left[0] == 255 && right[0] == 255, "periodic: the disc crossing x = 0 is drawn at both edges (%d, %d)", left[0], right[0]);
    v.period = 0;
    colr_draw_discs(c, &d2, &v, &st, &im, &e);
    CHECK(right[0] == 0, "non-periodic: no copy at the far edge");

    /* PNG with text chunks, read back */
    const char *keys[] = {"colony:time", "colony:field"}, *vals[] = {"1.25", "radius"};
    int rc = colr_png_write("test_render.png", &im, keys, vals, 2, &e);
    colr_image back;
    int rr = rc == 0 ? colr_png_read("test_render.png", &back, &e) : -1;
    CHECK(rc == 0 && rr == 0 && back.w == 400 && !memcmp(back.rgb, im.rgb, (size_t)400 * 400 * 3), "PNG round trip is exact");
    if (rr == 0) colr_image_free(&back);
    FILE *f = fopen("test_render.png", "rb");
    char buf[65536];
    size_t nb = f ? fread(buf, 1, sizeof buf, f) : 0;
    if (f) fclose(f);
    int found = 0;
    for (size_t k = 0; k + 16 < nb; k++) found |= !memcmp(buf + k, "tEXtcolony:time", 15) && !memcmp(buf + k + 16, "1.25", 4);
    CHECK(found, "PNG carries the tEXt chunk colony:time = 1.25");
    colr_image_free(&im);
    colr_ctx_free(c);
    return check_done();
}
