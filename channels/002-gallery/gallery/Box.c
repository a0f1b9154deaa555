/*
 * Box: a box standing on its cellula's origin, X by Y by Z metres (UM_VB_MESS_*_DIMENSION), textured
 * with the texture tabula UM_VB_MESS_TEXTURE (none when 0) under apply mode UM_VB_MESS_TEST_0.
 * Gallery parameters:
 *   GALLERY_VERTEX_COLOURS  1: each corner gets its own vertex colour, so the box is self-lit (G8);
 *   GALLERY_OPACITY         the material's opacity (0 or unset: opaque);
 *   GALLERY_ALPHA_MODE      UM_SG_ALPHA_OPAQUE, _MASK (cut-out below 0.5) or _BLEND;
 *   GALLERY_TEXTURE_2, _3   second and third texture layers (multitexture, seed G6);
 *   GALLERY_COMBINE         how the second layer combines with the first (UM_TEXT_F_AM_*).
 * For two-pass generation (seed 4.1.7) it declares its content (half-diagonal, importance 1) and one
 * detail level (12 triangles and 256 KiB per texture layer); `_detail_` shows the box while the
 * budget affords it and hides it when it does not.
 * Its diffuse colour is UM_VB_MESS_COLOR_R/G/B when any is set, else a light grey.
 */
#include <math.h>
#include "ali.h"

#define GALLERY_VERTEX_COLOURS 20
#define GALLERY_OPACITY 21
#define GALLERY_ALPHA_MODE 22
#define GALLERY_TEXTURE_2 23
#define GALLERY_COMBINE 24
#define GALLERY_TEXTURE_3 25

/* Attaches texture tabula `serial` (none when 0) to `material` as its next layer. */
void add_layer(u32 material, u32 serial)
{
    u32 texture;
    if (serial == 0)
        return;
    texture = ALI_SgCreateNode(UM_SG_TEXTURE);
    ALI_SgTextureFromTabula(texture, serial);
    ALI_SgInitialize(texture);
    ALI_SgAttach(texture, material);
}

f32 fNormal[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
f32 fAxisU[6][3]  = { { 0, 1, 0 }, { 0, -1, 0 }, { -1, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 }, { 1, 0, 0 } };
f32 fAxisV[6][3]  = { { 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 1 }, { 0, 1, 0 }, { 0, -1, 0 } };
f32 fCornerU[4] = { -1, 1, 1, -1 };
f32 fCornerV[4] = { -1, -1, 1, 1 };
f32 fTexU[4] = { 0, 1, 1, 0 };
f32 fTexV[4] = { 1, 1, 0, 0 };

/* Vertex colours of the four corners of every face: a warm-to-cool ramp. */
f32 fCornerColour[4][3] = { { 0.95, 0.35, 0.2 }, { 0.95, 0.85, 0.25 }, { 0.3, 0.8, 0.45 }, { 0.25, 0.45, 0.95 } };

u32 box;        /* the box's mesh */
u32 layers;     /* its texture layers */

void _new_()
{
    f64 half[3];
    f32 r, g, b, opacity;
    f32 p[3];
    u32 mesh, material, prims, base, index, mode, combine;
    int face, corner, k, coloured;

    half[0] = ALI_GetTabulaParamFloat(UM_VB_MESS_X_DIMENSION) / 2;
    half[1] = ALI_GetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION) / 2;
    half[2] = ALI_GetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION) / 2;
    coloured = ALI_GetTabulaParamInt(GALLERY_VERTEX_COLOURS) != 0;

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
            if (coloured)
                ALI_SgVertexColor(prims, index, fCornerColour[corner][0], fCornerColour[corner][1],
                                  fCornerColour[corner][2], 1.0);
            if (corner == 0)
                base = index;
        }
        ALI_SgAddTriangle(prims, base, base + 1, base + 2);
        ALI_SgAddTriangle(prims, base, base + 2, base + 3);
    }
    ALI_SgInitialize(prims);

    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    r = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_R);
    g = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_G);
    b = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_B);
    if (r + g + b <= 0.0)
        r = g = b = 0.85f;
    opacity = ALI_GetTabulaParamFloat(GALLERY_OPACITY);
    if (opacity <= 0.0)
        opacity = 1.0f;
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, r, g, b, 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, r, g, b, opacity);
    ALI_SgMaterialColor(material, UM_SG_SPECULAR, 0.25, 0.25, 0.25, 1.0);
    ALI_SgMaterialShininess(material, 24.0);
    ALI_SgMaterialApplyMode(material, ALI_GetTabulaParamInt(UM_VB_MESS_TEST_0));
    mode = ALI_GetTabulaParamInt(GALLERY_ALPHA_MODE);
    if (mode != UM_SG_ALPHA_OPAQUE)
        ALI_SgMaterialAlpha(material, mode, 0.5f);
    combine = ALI_GetTabulaParamInt(GALLERY_COMBINE);
    if (combine != 0)
        ALI_SgMaterialCombine(material, combine);
    ALI_SgInitialize(material);

    add_layer(material, ALI_GetTabulaParamInt(UM_VB_MESS_TEXTURE));
    add_layer(material, ALI_GetTabulaParamInt(GALLERY_TEXTURE_2));
    add_layer(material, ALI_GetTabulaParamInt(GALLERY_TEXTURE_3));
    layers = (ALI_GetTabulaParamInt(UM_VB_MESS_TEXTURE) != 0) + (ALI_GetTabulaParamInt(GALLERY_TEXTURE_2) != 0)
             + (ALI_GetTabulaParamInt(GALLERY_TEXTURE_3) != 0);

    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
    ALI_SgSetVisible(mesh, false);
    box = mesh;

    ALI_CellulaContent(sqrt(half[0] * half[0] + half[1] * half[1] + 4 * half[2] * half[2]), 1.0, 0.0002);
    ALI_CellulaLevel(0.0002, 12, 262144 * layers, 0);
}

/* The budget affords the box (level 0) or not (-1). */
void _detail_(s32 level)
{
    ALI_SgSetVisible(box, level >= 0);
}
