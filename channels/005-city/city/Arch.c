/*
 * Arch: one bay of a portico, X metres of span and Z metres high (UM_VB_MESS_X/Z_DIMENSION), colour
 * UM_VB_MESS_COLOR_*: a pillar at its left end (the next bay's, or the portico's end, closes it),
 * and a round arch under a flat top, as Solid cellulae: the arch's curve is five blocks stepping down
 * from the crown.
 */
#include <math.h>
#include "ali.h"
#include "city.h"

#define PILLAR 0.6
#define DEPTH 0.8

void part(f64 x, f64 z, f64 w, f64 h, f64 c[3])
{
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, w);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, DEPTH);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, h);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, c[0]);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, c[1]);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, c[2]);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Solid, true, x, 0, z);
}

void _new_()
{
    f64 span, height, c[3], radius, spring, a, x0, x1, z;
    int k;

    span = ALI_GetTabulaParamFloat(UM_VB_MESS_X_DIMENSION);
    height = ALI_GetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION);
    c[0] = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_R);
    c[1] = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_G);
    c[2] = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_B);
    /* The pillar at the left end, and the top beam. */
    part(-span / 2 + PILLAR / 2, 0, PILLAR, height, c);
    part(0, height - 0.5, span, 0.5, c);
    /* The arch: between the pillars, a half circle springing at `spring`, drawn as blocks from the
     * side down, each as wide as the gap between the circle and the pillar at its height. */
    radius = (span - PILLAR) / 2;
    spring = height - 0.5 - radius;
    for (k = 0; k < 5; k++)
    {
        a = (k + 0.5) / 5 * 1.5707963;
        z = spring + radius * sin(a);
        x0 = radius * cos(a);
        x1 = radius;
        part(PILLAR / 2 - (x1 + x0) / 2, z, x1 - x0, height - 0.5 - z, c);
        part(PILLAR / 2 + (x1 + x0) / 2, z, x1 - x0, height - 0.5 - z, c);
    }
    ALI_CellulaContent(span, 1.0, 0.0);
}
