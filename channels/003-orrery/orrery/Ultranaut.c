/*
 * Ultranaut: the avatar (seed N-1, E2), a tabula with its own cellula on the site. The camera is
 * attached to that cellula, so it follows wherever the ultranaut goes; the ultranaut goes where its
 * key handler moves its cellula: W and S step 5 cm towards and away from the brick, A and D 5 cm to
 * the side (the move, and the camera's new aim, take effect at the next tick).
 */
#include <math.h>
#include "ali.h"
#include "orrery.h"

#define KEY_A 65
#define KEY_D 68
#define KEY_S 83
#define KEY_W 87
#define STEP 0.05

/* Where it stands on the site, and the brick's centre, in the site's frame. */
f64 x = 0.8;
f64 y = -0.6;
f64 z = 0.12;
u32 camera;
u32 moved;

void look()
{
    ALI_SgCamera(camera, 0.0, 0.0, 0.0, -x, -y, 0.005 - z, 12.0);
    ALI_SgInitialize(camera);
}

void _new_()
{
    ALI_CellulaMoveTo(x, y, z);
    camera = ALI_SgCreateNode(UM_SG_CAMERA);
    look();
    ALI_SgCameraClip(camera, 0.02, 100.0);
    ALI_SgInitialize(camera);
    ALI_SgAttach(camera, UM_SG_CELLULA);
}

void _key_(u32 code, u32 pressed)
{
    f64 d, fx, fy;

    if (!pressed)
    {
        return;
    }
    d = sqrt(x * x + y * y);
    fx = -x / d;
    fy = -y / d;
    if (code == KEY_W) { x += STEP * fx; y += STEP * fy; }
    if (code == KEY_S) { x -= STEP * fx; y -= STEP * fy; }
    if (code == KEY_A) { x -= STEP * fy; y += STEP * fx; }
    if (code == KEY_D) { x += STEP * fy; y -= STEP * fx; }
    ALI_CellulaMoveTo(x, y, z);
    moved = 1;
}

/* At the tick the cellula has moved: keep the brick in view from the new place. */
void _tick_(f64 t)
{
    if (moved)
    {
        look();
        moved = 0;
    }
}
