/*
 * City: the root tabula of channel 5. A district of `blocks` x `blocks` blocks (City.interface; 3
 * as channel 5's root, 50 under District) between streets: each
 * block holds four buildings of varying height, colour and style (one in three with a portico along
 * its front), the centre block a tower; trees with alpha-masked leaves line the kerbs; hills round
 * the district (Terrain); street lamps
 * at the crossings light at night; cars of one
 * archetype in different colours and wear drive the streets; the sun crosses the day (a day is DAY
 * seconds), casting shadows over the district, with fog at dusk. The camera tours it (seed 1.3):
 * down from above the district to the streets, then round the central block.
 * Every building, portico, arch, lamp and car is a cellula of its tabula, instanced with its
 * parameters; two-pass generation decides which windows exist.
 */
#include <math.h>
#include "ali.h"
#include "city.h"

#define BLOCK 44.0
#define STREET 14.0
#define DAY 120.0
#define MORNING 12.0 /* the play starts this many seconds after sunrise */
#define TOUR_IN 12.0 /* seconds of the tour's descent to the streets */
#define TOUR_SPEED 6.0 /* metres per second along the streets */
#define PI 3.14159265358979

u32 camera, sun, sky, fog;
f64 half_city;
int nBlocks; /* blocks per side */

/* A deterministic hash of two integers to [0, 1). */
f64 hash2(int a, int b)
{
    u32 h;

    h = (u32)(a * 73856093) ^ (u32)(b * 19349663);
    h = h ^ (h >> 13);
    h = h * 1274126177;
    h = h ^ (h >> 16);
    return (h % 10000) / 10000.0;
}

/* The sun, the sky and the fog at time t: the sun rises in the east (+x) MORNING seconds before the
 * play starts, is highest DAY / 4 after sunrise and sets at DAY / 2; dimmer and redder near the
 * horizon, gone at night, when a faint blue sky remains; fog thickens at dusk and dawn. */
void place_sun(f64 t)
{
    f64 a, h, k, warm;

    a = 2 * PI * (t + MORNING) / DAY;
    h = sin(a);
    k = h * 3;
    if (k < 0)
        k = 0;
    if (k > 1)
        k = 1;
    warm = 1 - k;
    ALI_SgLightDirectional(sun, -cos(a), 0.35, -h, 0.95 * k, (0.9 - 0.3 * warm) * k,
                           (0.8 - 0.5 * warm) * k);
    ALI_SgInitialize(sun);
    ALI_SgLightAmbient(sky, 0.06 + 0.22 * k, 0.07 + 0.24 * k, 0.12 + 0.26 * k);
    ALI_SgInitialize(sky);
    ALI_SgFog(fog, UM_SG_FOG_EXP, 0, 0, 0.0008 + 0.003 * (1 - k) * (h > -0.3 ? 1 : 0.3),
              0.12 + 0.5 * k, 0.12 + 0.48 * k, 0.16 + 0.5 * k);
    ALI_SgInitialize(fog);
}

/* The street tour's point at distance s along the loop of streets round the central block (a
 * square of side `side` centred on the origin, driven anticlockwise), at height z. */
void tour_point(f64 s, f64 side, f64 z, f64 p[3])
{
    f64 u;
    int leg;

    s = fmod(s, 4 * side);
    if (s < 0)
        s = s + 4 * side;
    leg = (int)(s / side);
    u = s - leg * side - side / 2;
    if (leg == 0) { p[0] = u; p[1] = -side / 2; }
    else if (leg == 1) { p[0] = side / 2; p[1] = u; }
    else if (leg == 2) { p[0] = -u; p[1] = side / 2; }
    else { p[0] = -side / 2; p[1] = -u; }
    p[2] = z;
}

/* The scripted tour (seed 1.3): TOUR_IN seconds of descent from a view over the whole district to
 * the streets, then round the central block at 20 m, looking 40 m ahead along the streets. */
void place_camera(f64 t)
{
    f64 a, r, k, s, side, eye[3], look[3], over[3];

    side = BLOCK + STREET;
    a = 0.6 + 0.05 * t;
    r = half_city * 1.9;
    if (r > 320)
        r = 320;
    over[0] = r * cos(a);
    over[1] = r * sin(a);
    over[2] = 85 + 15 * sin(0.07 * t);
    s = TOUR_SPEED * (t - TOUR_IN);
    tour_point(s, side, 20, eye);
    tour_point(s + 40, side, 10, look);
    k = 1;
    if (t < TOUR_IN)
        k = t / TOUR_IN;
    k = k * k * (3 - 2 * k);
    ALI_SgCamera(camera, over[0] + (eye[0] - over[0]) * k, over[1] + (eye[1] - over[1]) * k,
                 over[2] + (eye[2] - over[2]) * k, look[0] * k, look[1] * k, 10, 55.0);
    ALI_SgCameraClip(camera, 0.5, 4 * half_city + 600);
}

void slab(f64 x, f64 y, f64 w, f64 d, f64 h, f64 r, f64 g, f64 b)
{
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, w);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, d);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, h);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, r);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, g);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, b);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Solid, true, x, y, -h);
}

void building(int bx, int by, int lot, f64 cx, f64 cy, f64 w)
{
    f64 hgt, tone;
    int style;

    hgt = 10 + 28 * hash2(bx * 4 + lot, by);
    tone = hash2(by * 4 + lot, bx + 7);
    style = hash2(bx + 11 * lot, by + 3) < 0.34 ? 1 : 0;
    if (bx == nBlocks / 2 && by == nBlocks / 2 && lot == 0)
        hgt = 90; /* the tower */
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, w);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, w);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, hgt);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, 0.55 + 0.35 * tone);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, 0.5 + 0.25 * tone);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, 0.42 + 0.1 * (1 - tone));
    ALI_SetTabulaParamInt(UM_VB_MESS_TEST_0, style);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Building, true, cx, cy, 0);
}

/* A car on the street along `axis` at `lane` metres from the city's axis, heading + or - that way. */
void car(int axis, f64 lane, f64 speed, f64 start, f64 r, f64 g, f64 b, int wear)
{
    f64 qz, qw, a;

    a = (axis == 0 ? 0 : PI / 2) + (speed < 0 ? PI : 0);
    qz = sin(a / 2);
    qw = cos(a / 2);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_speed, speed);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_loop, 2 * half_city);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_start, start);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_red, r);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_green, g);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_blue, b);
    ALI_SetTabulaParamInt(UM_PARAM_city_Car_wear, wear);
    ALI_SetTabulaParamInt(UM_PARAM_city_Car_axis, axis);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Car_lane, lane);
    if (axis == 0)
        ALI_InstanceCellula(UM_TAB_city_Car, false, start, lane, 0, 0, 0, qz, qw, 1, 1, 1);
    else
        ALI_InstanceCellula(UM_TAB_city_Car, false, lane, start, 0, 0, 0, qz, qw, 1, 1, 1);
}

void _new_()
{
    int bx, by, i, lot;
    f64 pitch, x0, cx, cy, w, street;
    u32 shadow;

    nBlocks = ALI_GetTabulaParamInt(UM_PARAM_city_City_blocks);
    pitch = BLOCK + STREET;
    half_city = nBlocks * pitch / 2 + STREET / 2;
    x0 = -nBlocks * pitch / 2 + pitch / 2;

    sky = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightAmbient(sky, 0.2, 0.2, 0.24);
    ALI_SgInitialize(sky);
    ALI_SgAttach(sky, UM_SG_ROOT);
    sun = ALI_SgCreateNode(UM_SG_LIGHT);
    fog = ALI_SgCreateNode(UM_SG_FOG);
    place_sun(0.0);
    ALI_SgAttach(sun, UM_SG_ROOT);
    ALI_SgAttach(fog, UM_SG_ROOT);
    shadow = ALI_SgCreateNode(UM_SG_SHADOWER);
    ALI_SgShadower(shadow, sun, 2048, UM_SG_SHADOW_PCF, 1);
    ALI_SgShadowerBias(shadow, 0.0, 1.0, 0.0);
    ALI_SgInitialize(shadow);
    ALI_SgAttach(shadow, UM_SG_ROOT);
    camera = ALI_SgCreateNode(UM_SG_CAMERA);
    place_camera(0.0);
    ALI_SgInitialize(camera);
    ALI_SgAttach(camera, UM_SG_ROOT);

    /* The land round the district, flat under it; the streets' asphalt; a pavement slab under
     * each block. */
    ALI_SetTabulaParamFloat(UM_PARAM_city_Terrain_flat, half_city + 20);
    ALI_SetTabulaParamFloat(UM_PARAM_city_Terrain_extent, half_city * 3 + 400);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Terrain, true, 0, 0, 0);
    slab(0, 0, 2 * half_city + 20, 2 * half_city + 20, 0.2, 0.2, 0.2, 0.22);
    for (bx = 0; bx < nBlocks; bx++)
    {
        for (by = 0; by < nBlocks; by++)
        {
            cx = x0 + bx * pitch;
            cy = x0 + by * pitch;
            ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, BLOCK);
            ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, BLOCK);
            ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, 0.15);
            ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, 0.55);
            ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, 0.54);
            ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, 0.5);
            ALI_InstanceTranslatedCellula(UM_TAB_city_Solid, true, cx, cy, 0);
            /* Four lots of w x w metres, with 4 m between them and to the kerb. */
            w = (BLOCK - 12) / 2;
            for (lot = 0; lot < 4; lot++)
            {
                building(bx, by, lot, cx + (lot % 2 == 0 ? -1 : 1) * (w / 2 + 2),
                         cy + (lot < 2 ? -1 : 1) * (w / 2 + 2), w);
            }
            /* Trees along the block's south and north kerbs, one per 11 m (one a block in a large
             * district: each tree holds its own copy of the leaves' picture). */
            for (lot = 0; lot < (nBlocks > 10 ? 1 : 8); lot++)
            {
                ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, 5 + 2 * hash2(bx * 8 + lot, by));
                ALI_InstanceTranslatedCellula(UM_TAB_city_Tree, true,
                                              cx - BLOCK / 2 + 5.5 + (lot % 4) * 11,
                                              cy + (lot < 4 ? -1 : 1) * (BLOCK / 2 - 1.2), 0.15);
            }
        }
    }
    /* Lamps at the inner crossings (the renderer lights with eight lights at most: sun, sky and six). */
    street = STREET / 2 - 1;
    for (i = 0; i < 4 && i < (nBlocks - 1) * (nBlocks - 1) + 2; i++)
    {
        ALI_InstanceTranslatedCellula(UM_TAB_city_Lamp, true,
                                      x0 + pitch / 2 + (i % 2) * pitch * (nBlocks > 2 ? 1 : 0) - street,
                                      x0 + pitch / 2 + (i / 2) * pitch * (nBlocks > 2 ? 1 : 0) - street, 0);
    }
    /* Cars: one archetype, different colours and wear, both ways along two streets. */
    car(0, x0 + pitch / 2 - 3, 9.0, -40, 0.8, 0.1, 0.1, 0);
    car(0, x0 + pitch / 2 + 3, -8.0, 30, 0.1, 0.25, 0.8, 3);
    car(1, x0 + pitch / 2 + 3, 10.0, 0, 0.95, 0.8, 0.1, 6);
    car(1, x0 + pitch / 2 - 3, -7.0, -60, 0.9, 0.9, 0.92, 1);
    car(0, -x0 - pitch / 2 + 3, 11.0, 10, 0.1, 0.55, 0.2, 9);
}

void _tick_(f64 t)
{
    place_sun(t);
    place_camera(t);
    ALI_SgInitialize(camera);
}
