/*
 * Star: a point light at the cellula's centre, and one planet on a Kepler orbit about it.
 */
#include "ali.h"
#include "orrery.h"

void _new_()
{
    u32 light;

    light = ALI_SgCreateNode(UM_SG_LIGHT);
    /* No attenuation: the sunlight at the planet is the light's colour. */
    ALI_SgLightPoint(light, 0.0, 0.0, 0.0, 1.0, 0.96, 0.88, 1.0, 0.0, 0.0);
    ALI_SgInitialize(light);
    ALI_SgAttach(light, UM_SG_CELLULA);

    ALI_InstanceTranslatedCellula(UM_TAB_orrery_Planet, false, 1.496e11, 0.0, 0.0);
}
