/* A soft bright yellow spot fading to a dark, half-transparent border (a radial gradient). */
#include "ali.h"

u32 _texture_() {
    u32 c = ALI_CanvasCreate(128, 128);
    ALI_CanvasGradientStop(c, 0.0, 1.0, 250 / 255.0, 200 / 255.0, 1.0);
    ALI_CanvasGradientStop(c, 0.35, 1.0, 220 / 255.0, 40 / 255.0, 1.0);
    ALI_CanvasGradientStop(c, 1.0, 60 / 255.0, 40 / 255.0, 0.0, 128 / 255.0);
    ALI_CanvasRadialGradient(c, 64, 64, 64, 0, 0, 128, 128);
    return c;
}
