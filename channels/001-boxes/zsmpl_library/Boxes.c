/*
 * Boxes: the root tabula of channel 1.
 *
 * The seed's test Spatium in miniature (thesis Figure 4.6, case 3, lit as in Figure 4.7a): a row of
 * boxes for each of the four test textures, one box per texture apply mode, on a grey ground, lit by an
 * ambient sky and a directional sun. The camera tours the rows along a scripted path driven by ticks.
 */
#include <math.h>
#include "ali.h"
#include "zsmpl_library.h"

#define ROW_SPACING 3.5
#define MODE_SPACING 3.0
#define TOUR_SPEED 0.35 /* radians of the tour per second */

u32 unTextures[] =
{
    UM_TAB_zsmpl_library_TextureAlpha,
    UM_TAB_zsmpl_library_TextureRefImage,
    UM_TAB_zsmpl_library_TextureRefGrid,
    UM_TAB_zsmpl_library_TextureYellowSpot
};

u32 unApplyMode[] =
{
    0,                          // Default: REPLACE
    UM_TEXT_F_AM_MODULATE,
    UM_TEXT_F_AM_ADD,
    UM_TEXT_F_AM_BLEND,
    UM_TEXT_F_AM_DECAL
};

u32 camera; /* state kept between messages: the camera node */

/* The tour: circles the rows for ever, swinging in and out and up and down as it goes. */
void place_camera(f64 t)
{
    f64 a = 0.9 + TOUR_SPEED * t;
    f64 r = 20.0 - 4.0 * sin(0.5 * t);
    f64 h = 9.0 + 3.0 * sin(0.3 * t);
    ALI_SgCamera(camera, r * cos(a), -r * sin(a), h, 0.0, 0.0, 0.5, 50.0);
}

void _new_()
{
    u16 i, j;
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

    // The ground: an untextured box.
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, UM_UNIT_M(18));
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, UM_UNIT_M(20));
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, UM_UNIT_CM(20));
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, 0.30);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, 0.36);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, 0.26);
    ALI_InstanceTranslatedCellula(UM_TAB_zsmpl_library_Box, true, 0, 0, -0.1);

    // Loop on 4 textures (rows along x)
    for (i = 0; i < 4; i++)
    {
        // Loop on 5 apply modes (along y)
        for (j = 0; j < 5; j++)
        {
            ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, UM_UNIT_M(2));
            ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, UM_UNIT_M(2));
            ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, UM_UNIT_M(1) + 0.25 * j);
            ALI_SetTabulaParamInt(UM_VB_MESS_TEXTURE, unTextures[i]);
            ALI_SetTabulaParamInt(UM_VB_MESS_TEST_0, unApplyMode[j]);
            ALI_InstanceTranslatedCellula(UM_TAB_zsmpl_library_Box,
                                          false,                          // Fixed flag
                                          (i - 1.5) * ROW_SPACING,        // X translation
                                          (j - 2) * MODE_SPACING,         // Y translation
                                          0.0);                           // Z translation
        }
    }
}

/* Every tick of the time base moves the camera along the tour. */
void _tick_(f64 t)
{
    place_camera(t);
    ALI_SgInitialize(camera);
}
