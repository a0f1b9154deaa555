#include "ali.h"   /* supplied by the test resolver: prototypes + #defines */
u32 unTextures[] = { UM_TAB_a, UM_TAB_b, UM_TAB_c, UM_TAB_d };
u32 unApplyMode[] = { 0, UM_TEXT_F_AM_MODULATE, UM_TEXT_F_AM_ADD, UM_TEXT_F_AM_BLEND, UM_TEXT_F_AM_DECAL };
void _new_() {
    u16 i, j; u16 u16Test = 3;
    switch (u16Test) {
    case 3:
        for (i = 0; i < 4; i++) {
            for (j = 0; j < 5; j++) {
                ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, UM_UNIT_M(2));
                ALI_SetTabulaParamInt(UM_VB_MESS_TEXTURE, unTextures[i]);
                ALI_SetTabulaParamInt(UM_VB_MESS_TEST_0, unApplyMode[j]);
                ALI_InstanceTranslatedCellula(UM_TAB_box, false, i * 3.0, j * 4.0, 0);
            }
        }
        break;
    }
}
