/*
 * Planet: an Earth-like orbit about its star (semi-major axis 1 au, eccentricity 0.0167, a sidereal
 * year), tilted 0.4 rad out of the star's x-y plane; a site on its surface holds the brick and the
 * ultranaut.
 */
#include <math.h>
#include "ali.h"
#include "orrery.h"

void _new_()
{
    ALI_CellulaOrbit(1.495978707e11, 0.0167, 3.15581e7, 1.2, sin(0.2), 0.0, 0.0, cos(0.2));
    ALI_InstanceTranslatedCellula(UM_TAB_orrery_Site, true, 0.0, 0.0, 6.371e6);
}
