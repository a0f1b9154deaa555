/*
 * Car: an archetype (seed 1.2) instanced with its Interface parameters (Car.interface): its paint
 * (red, green, blue) and wear (0..9: each step dulls the paint by a tenth towards grey) — a body
 * and a cabin, Solid cellulae. It drives along its lane, the line `lane` metres from the city's
 * axis `axis` (0: a street along x, 1: along y), at `speed` metres per second (negative: the other
 * way; its parent turns it to face its way), round a loop of `loop` metres centred on the city's
 * origin, from `start`.
 */
#include <math.h>
#include "ali.h"
#include "city.h"

f64 speed, loop, start, lane;
int axis;

void part(f64 x, f64 z, f64 w, f64 d, f64 h, f64 r, f64 g, f64 b)
{
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, w);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, d);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, h);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, r);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, g);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, b);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Solid, true, x, 0, z);
}

/* Where the car is along its loop at time t (from -loop/2 to loop/2). */
f64 along(f64 t)
{
    f64 s;

    s = fmod(start + speed * t + loop / 2, loop);
    if (s < 0)
        s = s + loop;
    return s - loop / 2;
}

void _new_()
{
    f64 r, g, b, wear;

    r = ALI_GetTabulaParamFloat(UM_PARAM_city_Car_red);
    g = ALI_GetTabulaParamFloat(UM_PARAM_city_Car_green);
    b = ALI_GetTabulaParamFloat(UM_PARAM_city_Car_blue);
    wear = ALI_GetTabulaParamInt(UM_PARAM_city_Car_wear) / 10.0;
    r = r + (0.45 - r) * wear;
    g = g + (0.45 - g) * wear;
    b = b + (0.45 - b) * wear;
    speed = ALI_GetTabulaParamFloat(UM_PARAM_city_Car_speed);
    loop = ALI_GetTabulaParamFloat(UM_PARAM_city_Car_loop);
    start = ALI_GetTabulaParamFloat(UM_PARAM_city_Car_start);
    lane = ALI_GetTabulaParamFloat(UM_PARAM_city_Car_lane);
    axis = ALI_GetTabulaParamInt(UM_PARAM_city_Car_axis);
    part(0, 0.3, 4.2, 1.8, 0.8, r, g, b);
    part(-0.3, 1.1, 2.2, 1.6, 0.6, 0.15, 0.18, 0.22);
    ALI_CellulaContent(2.5, 1.0, 0.002);
}

void _tick_(f64 t)
{
    if (axis == 0)
        ALI_CellulaMoveTo(along(t), lane, 0);
    else
        ALI_CellulaMoveTo(lane, along(t), 0);
}
