/*
 * Site: a 3 m grey plate on the planet's surface, a 1 cm red brick on it, and the ultranaut 1 m from
 * the brick in a cellula of its own (Ultranaut.c), whose camera Specus composes everything from.
 * Visitors of a served world (`ultraport watch --join --avatar`) get avatars of their own on the
 * site (Visitor.c).
 */
#include <math.h>
#include "ali.h"
#include "orrery.h"

#define BRICK 0.01
/* A visitor's eye above the site (Visitor.c). */
#define VISITOR_EYE 0.12

/* Box faces as corner indices (outward, counter-clockwise; corner bit 0: x, 1: y, 2: z) and normals. */
int nFace[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
f32 fNormal[6][3] = { { 0, 0, -1 }, { 0, 0, 1 }, { 0, -1, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 1, 0, 0 } };

/* An axis-aligned box from (x0, y0, z0) to (x1, y1, z1) of diffuse colour (r, g, b). */
void box(f32 x0, f32 y0, f32 z0, f32 x1, f32 y1, f32 z1, f32 r, f32 g, f32 b)
{
    u32 mesh, material, prims;
    f32 c[8][3];
    int i, f, k, base;

    for (i = 0; i < 8; i++)
    {
        c[i][0] = (i & 1) ? x1 : x0;
        c[i][1] = (i & 2) ? y1 : y0;
        c[i][2] = (i & 4) ? z1 : z0;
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

    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, r, g, b, 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, r, g, b, 1.0);
    ALI_SgInitialize(material);

    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
}

void _new_()
{
    box(-1.5, -1.5, -0.02, 1.5, 1.5, 0.0, 0.45, 0.46, 0.48);
    box(-BRICK / 2, -BRICK / 2, 0.0, BRICK / 2, BRICK / 2, BRICK, 0.85, 0.12, 0.10);

    /* The ultranaut: its own cellula on the site, holding the camera. */
    ALI_InstanceTranslatedCellula(UM_TAB_orrery_Ultranaut, true, 0.0, 0.0, 0.0);
}

/*
 * A visitor arrived: its avatar (Visitor.c) stands 1 m from the brick, a quarter turn from the
 * Ultranaut (at -36.87 degrees), the first two visitors on opposite sides (each sees the other
 * beyond the brick), the next ones 30 degrees on; its number and place are its parameters.
 */
void _visitor_(u32 visitor)
{
    f64 a, x, y;

    a = -0.643501108793 + 1.570796326795 + 3.14159265359 * ((visitor - 1) % 2) + 0.523598775598 * ((visitor - 1) / 2);
    x = cos(a);
    y = sin(a);
    ALI_SetTabulaParamInt(UM_VB_MESS_TEST_0, visitor);
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, x);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, y);
    ALI_InstanceTranslatedCellula(UM_TAB_orrery_Visitor, true, x, y, VISITOR_EYE);
}
