/*
 * Portico: a row of arches `length` metres long (Portico.interface), of colour UM_VB_MESS_COLOR_*,
 * along its cellula's x axis, that adapts to its length (seed 4.1.1): as many arches as fit at
 * about 4 m each, all the same span, each an Arch cellula (one tabula referenced, not copied).
 */
#include <math.h>
#include "ali.h"
#include "city.h"

#define ARCH 4.0
#define HEIGHT 4.5

void _new_()
{
    f64 len, span, r, g, b;
    int n, i;

    len = ALI_GetTabulaParamFloat(UM_PARAM_city_Portico_length);
    r = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_R);
    g = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_G);
    b = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_B);
    n = (int)(len / ARCH + 0.5);
    if (n < 1)
        n = 1;
    span = len / n;
    for (i = 0; i < n; i++)
    {
        ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, span);
        ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, HEIGHT);
        ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, r);
        ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, g);
        ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, b);
        ALI_InstanceTranslatedCellula(UM_TAB_city_Arch, true, -len / 2 + (i + 0.5) * span, 0, 0);
    }
    ALI_CellulaContent(len / 2, 1.0, 0.0);
}
