/* The colour grid: 8 x 8 cells of hues (columns) and values (rows) separated by dark lines. */
#include "ali.h"
#include <math.h>

/* Rounds a non-negative value to the nearest integer. */
f32 round8(f32 v) { return floorf(v + 0.5f); }

u32 _texture_() {
    u32 c = ALI_CanvasCreate(128, 128);
    f32 cell = 16.0f;
    int row, col;
    ALI_CanvasFill(c, 25 / 255.0, 25 / 255.0, 25 / 255.0, 1.0);
    for (row = 0; row < 8; row++) {
        for (col = 0; col < 8; col++) {
            f32 hue = (f32)col / 8.0f * 6.0f;
            f32 value = 1.0f - (f32)row * 0.09f;
            f32 x = 1.0f - fabsf(fmodf(hue, 2.0f) - 1.0f);
            f32 r, g, b;
            switch ((int)hue) {
            case 0: r = 1; g = x; b = 0; break;
            case 1: r = x; g = 1; b = 0; break;
            case 2: r = 0; g = 1; b = x; break;
            case 3: r = 0; g = x; b = 1; break;
            case 4: r = x; g = 0; b = 1; break;
            default: r = 1; g = 0; b = x; break;
            }
            ALI_CanvasRect(c, col * cell + 1.0f, row * cell + 1.0f, cell - 2.0f, cell - 2.0f,
                           round8(r * value * 255.0f) / 255.0, round8(g * value * 255.0f) / 255.0,
                           round8(b * value * 255.0f) / 255.0, 1.0);
        }
    }
    return c;
}
