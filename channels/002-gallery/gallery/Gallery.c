/*
 * Gallery: the root tabula of channel 2, the seed's test Spatium (spec section 8).
 *
 * Two blocks of boxes, one row per test texture (alpha cut-out, reference image, colour grid, soft
 * spot, all procedural texture tabulae drawn with the ALI canvas) and one box per apply mode (bottom
 * up: Replace, Modulate, Hard Add, Soft Add, Decal):
 *   - west block: lit by an ambient sky and the sun (thesis Figure 4.7a);
 *   - east block: vertex-coloured, so lighting is off and Ill is the vertex colour (Figure 4.7b).
 * In front of them, a row of cut-outs (the alpha texture masked, then blended) and a row of textured
 * boxes of semi-transparent material before a red wall, which must show through (Figures 4.8, 4.9).
 * Behind the blocks, the multitexture row: the reference image with the cut-out over it in the four
 * ways two textures combine (Modulate, Hard Add, Soft Add, Decal), then three layers (image x grid x
 * spot, all modulating), lit. Nearest the camera, a row of plain boxes under a projector that casts
 * the reference image onto them (projected textures). On the right, a monitor shows live what a second
 * camera above the gallery sees (render to texture, seed G4).
 * The camera tours slowly around the gallery.
 */
#include <math.h>
#include "ali.h"
#include "gallery.h"

#define GALLERY_VERTEX_COLOURS 20
#define GALLERY_OPACITY 21
#define GALLERY_ALPHA_MODE 22
#define GALLERY_TEXTURE_2 23
#define GALLERY_COMBINE 24
#define GALLERY_TEXTURE_3 25

#define ROW_SPACING 3.0
#define MODE_SPACING 2.6
#define BLOCK_GAP 3.0

u32 unTextures[4] = { UM_TAB_gallery_TexAlpha, UM_TAB_gallery_TexRefImage, UM_TAB_gallery_TexGrid,
                      UM_TAB_gallery_TexSpot };
u32 unApplyMode[5] = { UM_TEXT_F_AM_REPLACE, UM_TEXT_F_AM_MODULATE, UM_TEXT_F_AM_ADD, UM_TEXT_F_AM_BLEND,
                       UM_TEXT_F_AM_DECAL };

u32 camera;

void place_camera(f64 t)
{
    f64 a = -1.62 + 0.15 * sin(0.2 * t);
    f64 r = 17.0 + 1.5 * sin(0.13 * t);
    ALI_SgCamera(camera, r * cos(a), 3.0 + r * sin(a), 12.5, 0.0, 4.5, 0.0, 55.0);
}

void box(f64 x, f64 y, f64 z, f64 sx, f64 sy, f64 sz, u32 texture, u32 mode)
{
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, sx);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, sy);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, sz);
    ALI_SetTabulaParamInt(UM_VB_MESS_TEXTURE, texture);
    ALI_SetTabulaParamInt(UM_VB_MESS_TEST_0, mode);
    ALI_InstanceTranslatedCellula(UM_TAB_gallery_Box, true, x, y, z);
}

void _new_()
{
    int i, j, block;
    f64 x0;
    u32 sky, sun, shadow;

    sky = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightAmbient(sky, 0.22, 0.22, 0.26);
    ALI_SgInitialize(sky);
    ALI_SgAttach(sky, UM_SG_ROOT);
    sun = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightDirectional(sun, -0.35, 0.55, -0.76, 0.80, 0.76, 0.68);
    ALI_SgInitialize(sun);
    ALI_SgAttach(sun, UM_SG_ROOT);

    /* The sun casts shadows over the whole scene (seed D8): a 2048^2 map with 3x3-texel PCF. */
    shadow = ALI_SgCreateNode(UM_SG_SHADOWER);
    ALI_SgShadower(shadow, sun, 2048, UM_SG_SHADOW_PCF, 1);
    ALI_SgShadowerBias(shadow, 0.0, 1.0, 0.0);
    ALI_SgInitialize(shadow);
    ALI_SgAttach(shadow, UM_SG_ROOT);
    camera = ALI_SgCreateNode(UM_SG_CAMERA);
    place_camera(0.0);
    ALI_SgInitialize(camera);
    ALI_SgAttach(camera, UM_SG_ROOT);
    ALI_SgCameraClip(camera, 0.5, 200.0);

    /* The ground. */
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, 0.07);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, 0.11);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, 0.05);
    box(0, 5, -0.1, 30, 20, 0.2, 0, 0);

    /* Two blocks: 4 texture rows x 5 apply modes, lit (west) and vertex-coloured (east). */
    for (block = 0; block < 2; block++)
    {
        x0 = block == 0 ? -(BLOCK_GAP / 2 + 4 * MODE_SPACING) : BLOCK_GAP / 2;
        for (i = 0; i < 4; i++)
        {
            for (j = 0; j < 5; j++)
            {
                ALI_SetTabulaParamInt(GALLERY_VERTEX_COLOURS, block);
                box(x0 + j * MODE_SPACING + 0.9, 4.0 + i * ROW_SPACING, 0, 1.8, 1.8, 1.8, unTextures[i],
                    unApplyMode[j]);
            }
        }
    }

    /* Multitexture: T0 the reference image, T1 the cut-out, in the four combinations; then three layers. */
    for (j = 0; j < 5; j++)
    {
        ALI_SetTabulaParamInt(GALLERY_TEXTURE_2, j < 4 ? UM_TAB_gallery_TexAlpha : UM_TAB_gallery_TexGrid);
        if (j < 4)
            ALI_SetTabulaParamInt(GALLERY_COMBINE, unApplyMode[j + 1]);
        else
            ALI_SetTabulaParamInt(GALLERY_TEXTURE_3, UM_TAB_gallery_TexSpot);
        box(-6.0 + j * 3.0, 16.5, 0, 2.2, 2.2, 2.2, UM_TAB_gallery_TexRefImage, UM_TEXT_F_AM_MODULATE);
    }

    monitor();

    /* Projected textures: a projector over a row of plain boxes (ProjectedRow). */
    ALI_InstanceTranslatedCellula(UM_TAB_gallery_ProjectedRow, true, -5.0, -4.5, 0);

    /* Cut-outs: the alpha texture replaced, masked (two boxes) and blended (two boxes). */
    for (j = 0; j < 4; j++)
    {
        ALI_SetTabulaParamInt(GALLERY_ALPHA_MODE, j < 2 ? UM_SG_ALPHA_MASK : UM_SG_ALPHA_BLEND);
        box(-9.0 + j * 2.4, -0.5, 0, 1.8, 0.2, 2.4, UM_TAB_gallery_TexAlpha, UM_TEXT_F_AM_REPLACE);
    }

    /* A red wall behind semi-transparent textured boxes: the wall must show through. */
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, 0.8);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, 0.1);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, 0.1);
    box(5.5, 0.4, 0, 9.0, 0.2, 2.6, 0, 0);
    for (j = 0; j < 4; j++)
    {
        ALI_SetTabulaParamFloat(GALLERY_OPACITY, 0.25 + 0.2 * j);
        ALI_SetTabulaParamInt(GALLERY_ALPHA_MODE, UM_SG_ALPHA_BLEND);
        box(2.0 + j * 2.3, -1.0, 0, 1.8, 1.0, 1.8, unTextures[(j + 1) % 4], UM_TEXT_F_AM_MODULATE);
    }
}

/* A monitor on the east side: a quad showing the live view of a camera high above the gallery. */
void monitor()
{
    u32 overhead, screen, view, mesh, prims;
    overhead = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(overhead, 0.0, -6.0, 30.0, 0.0, 6.0, 0.0, 45.0);
    ALI_SgInitialize(overhead);
    ALI_SgAttach(overhead, UM_SG_ROOT);

    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    ALI_SgAddVertex(prims, 7.0, -3.5, 2.2, 0, -1, 0, 0, 1);
    ALI_SgAddVertex(prims, 12.0, -3.5, 2.2, 0, -1, 0, 1, 1);
    ALI_SgAddVertex(prims, 12.0, -3.5, 5.5, 0, -1, 0, 1, 0);
    ALI_SgAddVertex(prims, 7.0, -3.5, 5.5, 0, -1, 0, 0, 0);
    ALI_SgAddTriangle(prims, 0, 2, 1);
    ALI_SgAddTriangle(prims, 0, 3, 2);
    ALI_SgInitialize(prims);
    screen = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialApplyMode(screen, UM_TEXT_F_AM_REPLACE);
    ALI_SgInitialize(screen);
    view = ALI_SgCreateNode(UM_SG_TEXTURE);
    ALI_SgViewTexture(view, overhead, 320, 212);
    ALI_SgInitialize(view);
    ALI_SgAttach(view, screen);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(screen, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
}

void _tick_(f64 t)
{
    place_camera(t);
    ALI_SgInitialize(camera);
}
