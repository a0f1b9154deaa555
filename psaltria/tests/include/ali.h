/* ali.h -- test stand-in for the embedder's ALI header. */
#ifndef ALI_H
#define ALI_H
#include <um_types.h>
#define UM_TAB_a 101
#define UM_TAB_b 102
#define UM_TAB_c 103
#define UM_TAB_d 104
#define UM_TAB_box 200
#define UM_TEXT_F_AM_MODULATE 1
#define UM_TEXT_F_AM_ADD 2
#define UM_TEXT_F_AM_BLEND 3
#define UM_TEXT_F_AM_DECAL 4
#define UM_VB_MESS_X_DIMENSION 10
#define UM_VB_MESS_TEXTURE 11
#define UM_VB_MESS_TEST_0 12
#define UM_UNIT_M(x) ((float)(x))
void ALI_SetTabulaParamFloat(int key, float value);
void ALI_SetTabulaParamInt(int key, int value);
float ALI_GetTabulaParamFloat(int key);
int ALI_InstanceTranslatedCellula(int tabula, bool flag, float x, float y, float z);
#endif
