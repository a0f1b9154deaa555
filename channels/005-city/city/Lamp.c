/*
 * Lamp: a street lamp, a 5 m pole (a Solid cellula) with a warm point light at its head that is on
 * only at night: each tick it reads the sun's height from the same day as the city's root (a day of
 * DAY seconds, starting MORNING seconds after sunrise) and shows its light when the sun is below
 * the horizon.
 */
#include <math.h>
#include "ali.h"
#include "city.h"

#define DAY 120.0
#define MORNING 12.0
#define HEIGHT 5.0

u32 light;

/* The sun's height (sine of its elevation) at time t, as City.c places the sun. */
f64 sun_height(f64 t)
{
    return sin(2 * 3.14159265358979 * (t + MORNING) / DAY);
}

void _new_()
{
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, 0.18);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, 0.18);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, HEIGHT);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, 0.12);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, 0.12);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, 0.13);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Solid, true, 0, 0, 0);
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, 0.5);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, 0.5);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, 0.3);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, 1.0);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, 0.9);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, 0.6);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Solid, true, 0, 0, HEIGHT);

    light = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightPoint(light, 0, 0, HEIGHT - 0.3, 1.0, 0.8, 0.5, 1.0, 0.0, 0.02);
    ALI_SgInitialize(light);
    ALI_SgAttach(light, UM_SG_ROOT);
    ALI_SgSetVisible(light, sun_height(0.0) < 0);
    ALI_CellulaContent(HEIGHT, 1.0, 0.0);
}

void _tick_(f64 t)
{
    ALI_SgSetVisible(light, sun_height(t) < 0);
}
