/* A leaf-like cut-out: an opaque green shape on a fully transparent background (the seed's alpha
 * test texture), drawn with the ALI canvas. */
#include "ali.h"

#define S 128.0

u32 _texture_() {
    u32 c = ALI_CanvasCreate(128, 128);
    ALI_CanvasMoveTo(c, S * 0.5, S * 0.06);
    ALI_CanvasCubicTo(c, S * 0.95, S * 0.3, S * 0.9, S * 0.75, S * 0.5, S * 0.94);
    ALI_CanvasCubicTo(c, S * 0.1, S * 0.75, S * 0.05, S * 0.3, S * 0.5, S * 0.06);
    ALI_CanvasClose(c);
    ALI_CanvasFillPath(c, 40 / 255.0, 150 / 255.0, 60 / 255.0, 1.0);
    ALI_CanvasRect(c, S * 0.48, S * 0.2, S * 0.04, S * 0.7, 20 / 255.0, 90 / 255.0, 30 / 255.0, 1.0);
    return c;
}
