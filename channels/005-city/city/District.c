/*
 * District: the city at scale, a City cellula of 50 x 50 blocks (10 000 buildings), for playing from
 * the store (`ultraport legion build channels/005-city`, then `ultraport play --tabula city/District`).
 */
#include "ali.h"
#include "city.h"

void _new_()
{
    ALI_SetTabulaParamInt(UM_PARAM_city_City_blocks, 50);
    ALI_InstanceTranslatedCellula(UM_TAB_city_City, true, 0, 0, 0);
}
