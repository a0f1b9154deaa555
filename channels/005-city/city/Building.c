/*
 * Building: a block of flats X by Y metres and Z metres tall (UM_VB_MESS_*_DIMENSION), its walls of
 * colour UM_VB_MESS_COLOR_R/G/B, with rows of windows on its four facades, one per 3.2 m of wall and
 * 3.5 m of height; style UM_VB_MESS_TEST_0 = 1 gives it a portico along its front (-y) facade, a
 * Portico cellula as long as the facade.
 *
 * Two-pass generation (seed 4.1.7): level 0 is the plain body (12 triangles), level 1 adds the
 * windows (2 triangles each), worth it only when the building looks large; `_detail_` shows the
 * level the budget affords.
 */
#include <math.h>
#include "ali.h"
#include "city.h"

#define FLOOR 3.5
#define BAY 3.2

u32 unMesh[2];
s32 nShown = -1;

/* A quad of half width hw and half height hh centred at c on the plane of normal n (horizontal),
 * pushed 5 cm out of the wall. */
void window_quad(u32 prims, f64 c[3], f64 n[2], f64 hw, f64 hh)
{
    u32 base;
    f64 tx, ty, x, y;

    tx = -n[1];
    ty = n[0];
    x = c[0] + 0.05 * n[0];
    y = c[1] + 0.05 * n[1];
    base = ALI_SgAddVertex(prims, x - tx * hw, y - ty * hw, c[2] - hh, n[0], n[1], 0, 0, 1);
    ALI_SgAddVertex(prims, x + tx * hw, y + ty * hw, c[2] - hh, n[0], n[1], 0, 1, 1);
    ALI_SgAddVertex(prims, x + tx * hw, y + ty * hw, c[2] + hh, n[0], n[1], 0, 1, 0);
    ALI_SgAddVertex(prims, x - tx * hw, y - ty * hw, c[2] + hh, n[0], n[1], 0, 0, 0);
    ALI_SgAddTriangle(prims, base, base + 1, base + 2);
    ALI_SgAddTriangle(prims, base, base + 2, base + 3);
}

/* The windows of the four facades of a body of half sizes h, from the first floor up (the ground
 * floor of a building with a portico has none on its front); returns how many. */
u32 windows(u32 prims, f64 h[3], int portico)
{
    int face, i, j, bays, floors;
    f64 n[2], c[3], len, along;
    u32 count;

    count = 0;
    floors = (int)(2 * h[2] / FLOOR);
    for (face = 0; face < 4; face++)
    {
        n[0] = 0;
        n[1] = 0;
        if (face < 2)
        {
            n[0] = face == 0 ? 1 : -1;
            len = 2 * h[1];
        }
        else
        {
            n[1] = face == 2 ? 1 : -1;
            len = 2 * h[0];
        }
        bays = (int)(len / BAY);
        for (j = 1; j < floors; j++)
        {
            if (j == 1 && portico && face == 3)
                continue;
            for (i = 0; i < bays; i++)
            {
                along = -len / 2 + (i + 0.5) * len / bays;
                c[0] = n[0] * h[0] + (face < 2 ? 0 : along);
                c[1] = n[1] * h[1] + (face < 2 ? along : 0);
                c[2] = (j + 0.5) * FLOOR;
                window_quad(prims, c, n, 0.6, 0.8);
                count++;
            }
        }
    }
    return count;
}

/* A hidden mesh of `prims` of diffuse (r, g, b) and a little specular, under this cellula. */
u32 mesh_of(u32 prims, f32 r, f32 g, f32 b, f32 shine)
{
    u32 mesh, material;

    ALI_SgInitialize(prims);
    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, r, g, b, 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, r, g, b, 1.0);
    ALI_SgMaterialColor(material, UM_SG_SPECULAR, shine, shine, shine, 1.0);
    ALI_SgMaterialShininess(material, 40.0);
    ALI_SgInitialize(material);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
    ALI_SgSetVisible(mesh, false);
    return mesh;
}

void _new_()
{
    f64 h[3];
    f32 r, g, b;
    int portico;
    u32 n;

    h[0] = ALI_GetTabulaParamFloat(UM_VB_MESS_X_DIMENSION) / 2;
    h[1] = ALI_GetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION) / 2;
    h[2] = ALI_GetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION) / 2;
    r = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_R);
    g = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_G);
    b = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_B);
    portico = ALI_GetTabulaParamInt(UM_VB_MESS_TEST_0) == 1;

    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, 2 * h[0]);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, 2 * h[1]);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, 2 * h[2]);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, r);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, g);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, b);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Solid, true, 0, 0, 0);
    if (portico)
    {
        /* The portico stands 2.5 m in front of the facade, as long as it. */
        ALI_SetTabulaParamFloat(UM_PARAM_city_Portico_length, 2 * h[0]);
        ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, r * 0.9);
        ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, g * 0.9);
        ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, b * 0.9);
        ALI_InstanceTranslatedCellula(UM_TAB_city_Portico, true, 0, -h[1] - 2.5, 0);
    }

    unMesh[0] = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    n = windows(unMesh[0], h, portico);
    unMesh[0] = mesh_of(unMesh[0], 0.16, 0.2, 0.26, 0.6);
    ALI_CellulaContent(sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]), 1.0, 0.001);
    ALI_CellulaLevel(0.001, 0, 0, 0);
    ALI_CellulaLevel(0.02, 2 * n, 0, 0);
}

/* Level 1 shows the windows; level 0 (and nothing) hides them (the body is its own cellula). */
void _detail_(s32 level)
{
    ALI_SgSetVisible(unMesh[0], level >= 1);
    nShown = level;
}
