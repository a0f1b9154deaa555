/*
 * ProjectedRow: a row of plain boxes with the reference image projected onto them from above, as by a
 * slide projector (the seed's "projected textures, projected on solids"). The projector belongs to
 * this tabula's cellula group, so it lands only on the boxes of this row, not on the ground.
 */
#include "ali.h"
#include "gallery.h"

void _new_()
{
    int j;
    u32 projector = ALI_SgCreateNode(UM_SG_PROJECTOR);
    u32 image = ALI_SgCreateNode(UM_SG_TEXTURE);
    ALI_SgProjector(projector, 0, 0, 9, 0, 0, 0, 40.0, 50.0, UM_TEXT_F_AM_MODULATE);
    ALI_SgTextureFromTabula(image, UM_TAB_gallery_TexRefImage);
    ALI_SgInitialize(image);
    ALI_SgInitialize(projector);
    ALI_SgAttach(image, projector);
    ALI_SgAttach(projector, UM_SG_CELLULA);

    for (j = 0; j < 4; j++)
    {
        ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, 1.4);
        ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, 1.4);
        ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, 0.6 + 0.5 * j);
        ALI_InstanceTranslatedCellula(UM_TAB_gallery_Box, true, -2.55 + 1.7 * j, 0, 0);
    }
}
