/*
 * Leaves: the texture of a tree's crown, a procedural image (seed G5's canvas): clusters of leaf
 * shapes in greens on a transparent ground, so that an alpha-masked material cuts the crown's
 * quads to the leaves' outline.
 */
#include <math.h>
#include "ali.h"

/* A leaf: a pointed oval from (x, y) along angle a, `len` pixels long. */
void leaf(u32 c, f64 x, f64 y, f64 a, f64 len, f64 g)
{
    f64 dx, dy, nx, ny, w;

    dx = cos(a) * len;
    dy = sin(a) * len;
    nx = -dy * 0.45;
    ny = dx * 0.45;
    w = 0.5;
    ALI_CanvasMoveTo(c, x, y);
    ALI_CanvasCubicTo(c, x + dx * 0.3 + nx * w, y + dy * 0.3 + ny * w, x + dx * 0.7 + nx * w,
                      y + dy * 0.7 + ny * w, x + dx, y + dy);
    ALI_CanvasCubicTo(c, x + dx * 0.7 - nx * w, y + dy * 0.7 - ny * w, x + dx * 0.3 - nx * w,
                      y + dy * 0.3 - ny * w, x, y);
    ALI_CanvasClose(c);
    ALI_CanvasFillPath(c, 0.12 + 0.1 * g, 0.35 + 0.25 * g, 0.1 + 0.08 * g, 1.0);
}

u32 _texture_()
{
    u32 c;
    int i;
    f64 a, r, x, y, s;

    /* 64 x 64: every tree's texture node holds its own copy of the picture. */
    c = ALI_CanvasCreate(64, 64);
    ALI_CanvasFill(c, 0.2, 0.4, 0.15, 0.0);
    /* Leaves scattered in a disc, denser towards the centre (a deterministic spiral). */
    for (i = 0; i < 110; i++)
    {
        a = i * 2.39996;
        r = 29 * sqrt((i + 0.5) / 110.0);
        x = 32 + r * cos(a);
        y = 32 + r * sin(a);
        s = fmod(i * 0.618034, 1.0);
        leaf(c, x, y, a * 1.7 + s, 4.5 + 3 * s, s);
    }
    return c;
}
