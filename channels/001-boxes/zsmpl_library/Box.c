/*
 * Box: a box standing on its cellula's origin, X by Y by Z metres (parameters UM_VB_MESS_*_DIMENSION),
 * textured with the image tabula UM_VB_MESS_TEXTURE (none when 0) under apply mode UM_VB_MESS_TEST_0.
 * Its diffuse colour is UM_VB_MESS_COLOR_R/G/B when any is set, else a light grey.
 * The geometry is computed here: 6 faces of 4 vertices, each face with its own normal and UVs.
 *
 * For two-pass generation (seed 4.1.7) it declares its content (its half-diagonal, importance 1) and
 * its detail levels: 0, the plain box (12 triangles); 1, the textured box (12 triangles and its
 * texture's bytes), when it has a texture. `_detail_` shows the mesh of the level the budget affords
 * (none at -1); it runs only when that level changes.
 */
#include <math.h>
#include "ali.h"

/* Per face: the outward normal and the two in-face axes u, v (u x v = normal, so corners run CCW). */
f32 fNormal[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
f32 fAxisU[6][3]  = { { 0, 1, 0 }, { 0, -1, 0 }, { -1, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 } };
f32 fAxisV[6][3]  = { { 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 1 }, { 0, 1, 0 }, { 0, -1, 0 } };

/* Corners of a face in (u, v), and their texture coordinates (v = 0 is the image's top row). */
f32 fCornerU[4] = { -1, 1, 1, -1 };
f32 fCornerV[4] = { -1, -1, 1, 1 };
f32 fTexU[4] = { 0, 1, 1, 0 };
f32 fTexV[4] = { 1, 1, 0, 0 };

/* The texture's bytes as generation counts them (256 x 256 RGBA). */
#define TEXTURE_COST 262144

u32 unMesh[2];  /* the mesh of each level */
u32 unLevels;   /* how many levels */
s32 nShown = -1;

/* The box's primitives, X by Y by Z metres, standing on the cellula's origin. */
u32 box_prims(f64 half[3])
{
    f32 p[3];
    u32 prims, base, index;
    int face, corner, k;

    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    for (face = 0; face < 6; face++)
    {
        base = 0;
        for (corner = 0; corner < 4; corner++)
        {
            for (k = 0; k < 3; k++)
            {
                p[k] = (fNormal[face][k] + fCornerU[corner] * fAxisU[face][k]
                        + fCornerV[corner] * fAxisV[face][k]) * half[k];
            }
            index = ALI_SgAddVertex(prims, p[0], p[1], p[2] + half[2],
                                    fNormal[face][0], fNormal[face][1], fNormal[face][2],
                                    fTexU[corner], fTexV[corner]);
            if (corner == 0)
                base = index;
        }
        ALI_SgAddTriangle(prims, base, base + 1, base + 2);
        ALI_SgAddTriangle(prims, base, base + 2, base + 3);
    }
    ALI_SgInitialize(prims);
    return prims;
}

/* A hidden mesh of the box under this cellula, with the tabula texture `serial` (none when 0). */
u32 box_mesh(f64 half[3], f32 r, f32 g, f32 b, u32 serial)
{
    u32 mesh, material, prims, texture;

    prims = box_prims(half);
    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, r, g, b, 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, r, g, b, 1.0);
    ALI_SgMaterialColor(material, UM_SG_SPECULAR, 0.25, 0.25, 0.25, 1.0);
    ALI_SgMaterialShininess(material, 24.0);
    ALI_SgMaterialApplyMode(material, ALI_GetTabulaParamInt(UM_VB_MESS_TEST_0));
    ALI_SgInitialize(material);
    if (serial != 0)
    {
        texture = ALI_SgCreateNode(UM_SG_TEXTURE);
        ALI_SgTextureFromTabula(texture, serial);
        ALI_SgInitialize(texture);
        ALI_SgAttach(texture, material);
    }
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
    f64 half[3];
    f32 r, g, b;
    u32 serial;

    half[0] = ALI_GetTabulaParamFloat(UM_VB_MESS_X_DIMENSION) / 2;
    half[1] = ALI_GetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION) / 2;
    half[2] = ALI_GetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION) / 2;
    r = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_R);
    g = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_G);
    b = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_B);
    if (r + g + b <= 0.0)
        r = g = b = 0.85f;
    serial = ALI_GetTabulaParamInt(UM_VB_MESS_TEXTURE);

    ALI_CellulaContent(sqrt(half[0] * half[0] + half[1] * half[1] + 4 * half[2] * half[2]), 1.0, 0.0002);
    ALI_CellulaLevel(0.0002, 12, 0, 0);
    unMesh[0] = box_mesh(half, r, g, b, 0);
    unLevels = 1;
    if (serial != 0)
    {
        ALI_CellulaLevel(0.002, 12, TEXTURE_COST, 0);
        unMesh[1] = box_mesh(half, r, g, b, serial);
        unLevels = 2;
    }
}

/* The budget affords `level` (-1: nothing): show that level's mesh only. */
void _detail_(s32 level)
{
    if (nShown >= 0)
        ALI_SgSetVisible(unMesh[nShown], false);
    if (level >= 0 && level < unLevels)
        ALI_SgSetVisible(unMesh[level], true);
    nShown = level;
}
