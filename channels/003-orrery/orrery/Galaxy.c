/*
 * Galaxy: the root tabula of channel 3, a frame 1e21 m across. Its only content is a sun-like star
 * placed, as the Sun is in the Milky Way, 8 kiloparsecs (2.47e20 m) from the centre. In the root's
 * coordinates an f64 step there is about 3e4 m, so nothing small may be composed through them.
 */
#include "ali.h"
#include "orrery.h"

void _new_()
{
    u32 sky;

    sky = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightAmbient(sky, 0.18, 0.18, 0.22);
    ALI_SgInitialize(sky);
    ALI_SgAttach(sky, UM_SG_ROOT);

    ALI_InstanceTranslatedCellula(UM_TAB_orrery_Star, true, 2.47e20, 1.3e19, 6.0e17);
}
