/*
 * Visitor: the avatar of an ultranaut who joined the served world with an avatar of their own
 * (`ultraport watch --join --avatar`, seed N-1, E1). The Site makes one per visitor in its
 * `_visitor_`, placed there, with the visitor's number and place as parameters; the Nucleus sends
 * that visitor's keys here and nowhere else. Each has a body of its own colour, 4 cm square and
 * 10 cm tall, that the others see, and a camera at its top that its visitor sees through. W and S step 5 cm towards and away from
 * the brick, A and D 5 cm to the side, as the Ultranaut does.
 */
#include <math.h>
#include "ali.h"
#include "orrery.h"

#define KEY_A 65
#define KEY_D 68
#define KEY_S 83
#define KEY_W 87
#define STEP 0.05
#define EYE 0.12

int nFace[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
f32 fNormal[6][3] = { { 0, 0, -1 }, { 0, 0, 1 }, { 0, -1, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 1, 0, 0 } };
f32 fColour[4][3] = { { 0.10, 0.75, 0.20 }, { 0.15, 0.30, 0.90 }, { 0.90, 0.80, 0.10 }, { 0.80, 0.15, 0.80 } };

f64 x;
f64 y;
u32 camera;
u32 moved;

/* The body: a box below the eye, in the cellula's frame (the eye at its origin). */
void body(u32 visitor)
{
    u32 mesh, material, prims;
    f32 c[8][3];
    f32 *rgb;
    int i, f, k, base;

    for (i = 0; i < 8; i++)
    {
        c[i][0] = (i & 1) ? 0.02 : -0.02;
        c[i][1] = (i & 2) ? 0.02 : -0.02;
        c[i][2] = (i & 4) ? -0.02 : -EYE;
    }
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    base = 0;
    for (f = 0; f < 6; f++)
    {
        for (k = 0; k < 4; k++)
        {
            i = nFace[f][k];
            ALI_SgAddVertex(prims, c[i][0], c[i][1], c[i][2], fNormal[f][0], fNormal[f][1], fNormal[f][2], 0.0, 0.0);
        }
        ALI_SgAddTriangle(prims, base, base + 1, base + 2);
        ALI_SgAddTriangle(prims, base, base + 2, base + 3);
        base += 4;
    }
    ALI_SgInitialize(prims);

    rgb = fColour[(visitor - 1) % 4];
    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, rgb[0], rgb[1], rgb[2], 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, rgb[0], rgb[1], rgb[2], 1.0);
    ALI_SgInitialize(material);

    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
}

/* Aim at a point 6 cm above the brick: the brick below the middle, a visitor beyond it in view. */
void look()
{
    ALI_SgCamera(camera, 0.0, 0.0, 0.0, -x, -y, 0.06 - EYE, 12.0);
    ALI_SgInitialize(camera);
}

void _new_()
{
    u32 visitor;

    visitor = (u32)ALI_GetTabulaParamInt(UM_VB_MESS_TEST_0);
    if (visitor == 0)
    {
        visitor = 1;
    }
    x = ALI_GetTabulaParamFloat(UM_VB_MESS_X_DIMENSION);
    y = ALI_GetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION);
    body(visitor);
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
    ALI_CellulaMoveTo(x, y, EYE);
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
