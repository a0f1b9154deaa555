/* The reference image: four quadrants in distinct colours, a white mark in the (u, v) = (0, 0)
 * corner and a dark border, so orientation and UV mapping can be read off a render. */
#include "ali.h"

#define S 128.0
#define H 64.0

void rect8(u32 c, f64 x, f64 y, f64 w, f64 h, int r, int g, int b) {
    ALI_CanvasRect(c, x, y, w, h, r / 255.0, g / 255.0, b / 255.0, 1.0);
}

u32 _texture_() {
    u32 c = ALI_CanvasCreate(128, 128);
    rect8(c, 0, 0, H, H, 220, 60, 50);
    rect8(c, H, 0, H, H, 60, 170, 70);
    rect8(c, 0, H, H, H, 60, 90, 210);
    rect8(c, H, H, H, H, 235, 200, 60);
    rect8(c, 6, 6, 22, 22, 255, 255, 255);
    rect8(c, 0, 0, S, 3, 20, 20, 20);
    rect8(c, 0, S - 3, S, 3, 20, 20, 20);
    rect8(c, 0, 0, 3, S, 20, 20, 20);
    rect8(c, S - 3, 0, 3, S, 20, 20, 20);
    return c;
}
