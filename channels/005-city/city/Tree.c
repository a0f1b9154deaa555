/*
 * Tree: a street tree, a trunk (a Solid cellula) and a crown of three crossed upright quads, Z
 * metres tall overall (UM_VB_MESS_Z_DIMENSION, 6 m when not given), textured with the Leaves tabula's
 * image under an alpha mask (seed G5, G8: fragments below alpha 0.5 are cut out, so the crown
 * shows the leaves' outline and casts their shadow).
 */
#include <math.h>
#include "ali.h"
#include "city.h"

void _new_()
{
    f64 h, crown, base, a, c, s;
    u32 prims, material, texture, mesh, i0;
    int k;

    h = ALI_GetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION);
    if (h <= 0)
        h = 6.0;
    crown = h * 0.6;
    base = h - crown;
    ALI_SetTabulaParamFloat(UM_VB_MESS_X_DIMENSION, 0.3);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION, 0.3);
    ALI_SetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION, base + crown * 0.3);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_R, 0.3);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_G, 0.2);
    ALI_SetTabulaParamFloat(UM_VB_MESS_COLOR_B, 0.12);
    ALI_InstanceTranslatedCellula(UM_TAB_city_Solid, true, 0, 0, 0);

    /* Three quads about the trunk's axis, 60 degrees apart, crown wide and crown tall. */
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    for (k = 0; k < 3; k++)
    {
        a = k * 1.0471976;
        c = cos(a) * crown / 2;
        s = sin(a) * crown / 2;
        i0 = ALI_SgAddVertex(prims, -c, -s, base, -s, c, 0, 0, 1);
        ALI_SgAddVertex(prims, c, s, base, -s, c, 0, 1, 1);
        ALI_SgAddVertex(prims, c, s, h, -s, c, 0, 1, 0);
        ALI_SgAddVertex(prims, -c, -s, h, -s, c, 0, 0, 0);
        ALI_SgAddTriangle(prims, i0, i0 + 1, i0 + 2);
        ALI_SgAddTriangle(prims, i0, i0 + 2, i0 + 3);
    }
    ALI_SgInitialize(prims);
    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, 1.0, 1.0, 1.0, 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, 1.0, 1.0, 1.0, 1.0);
    ALI_SgMaterialApplyMode(material, UM_TEXT_F_AM_MODULATE);
    ALI_SgMaterialAlpha(material, UM_SG_ALPHA_MASK, 0.5);
    ALI_SgInitialize(material);
    texture = ALI_SgCreateNode(UM_SG_TEXTURE);
    ALI_SgTextureFromTabula(texture, UM_TAB_city_Leaves);
    ALI_SgInitialize(texture);
    ALI_SgAttach(texture, material);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
    ALI_CellulaContent(h, 1.0, 0.002);
    ALI_CellulaLevel(0.002, 6, 16384, 0);
}
