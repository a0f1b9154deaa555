/*
 * Solid: a box of X by Y by Z metres (UM_VB_MESS_*_DIMENSION) standing on its cellula's origin, of
 * diffuse colour UM_VB_MESS_COLOR_R/G/B: the one brick the city's other tabulae reference for their
 * parts (the ground, streets, pillars, poles, car bodies), instanced with their parameters, never
 * copied. One detail level of 12 triangles.
 */
#include <math.h>
#include "ali.h"

/* One axis-aligned box centred at (cx, cy, cz) with half sizes (hx, hy, hz): 6 faces of 4 vertices. */
void add_box(u32 prims, f64 cx, f64 cy, f64 cz, f64 hx, f64 hy, f64 hz)
{
    int face, corner, k;
    f64 n[3], u[3], v[3], p[3];
    f64 cu[4] = { -1, 1, 1, -1 };
    f64 cv[4] = { -1, -1, 1, 1 };
    f64 c[3], h[3];
    u32 base, index;

    c[0] = cx; c[1] = cy; c[2] = cz;
    h[0] = hx; h[1] = hy; h[2] = hz;
    for (face = 0; face < 6; face++)
    {
        for (k = 0; k < 3; k++)
        {
            n[k] = 0; u[k] = 0; v[k] = 0;
        }
        k = face / 2;
        n[k] = (face % 2 == 0) ? 1 : -1;
        /* u, v: the other two axes, ordered so that u x v = n. */
        u[(k + 1) % 3] = 1;
        v[(k + 2) % 3] = n[k];
        base = 0;
        for (corner = 0; corner < 4; corner++)
        {
            for (k = 0; k < 3; k++)
                p[k] = c[k] + (n[k] + cu[corner] * u[k] + cv[corner] * v[k]) * h[k];
            index = ALI_SgAddVertex(prims, p[0], p[1], p[2], n[0], n[1], n[2],
                                    (cu[corner] + 1) / 2, (1 - cv[corner]) / 2);
            if (corner == 0)
                base = index;
        }
        ALI_SgAddTriangle(prims, base, base + 1, base + 2);
        ALI_SgAddTriangle(prims, base, base + 2, base + 3);
    }
}

/* A mesh of `prims` under this cellula, diffuse (r, g, b); returns the mesh. */
u32 solid_mesh(u32 prims, f32 r, f32 g, f32 b)
{
    u32 mesh, material;

    ALI_SgInitialize(prims);
    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, r, g, b, 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, r, g, b, 1.0);
    ALI_SgInitialize(material);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
    return mesh;
}

void _new_()
{
    f64 x, y, z;
    u32 prims;

    x = ALI_GetTabulaParamFloat(UM_VB_MESS_X_DIMENSION) / 2;
    y = ALI_GetTabulaParamFloat(UM_VB_MESS_Y_DIMENSION) / 2;
    z = ALI_GetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION) / 2;
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    add_box(prims, 0, 0, z, x, y, z);
    solid_mesh(prims, ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_R),
               ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_G),
               ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_B));
    ALI_CellulaContent(sqrt(x * x + y * y + z * z), 1.0, 0.0);
    ALI_CellulaLevel(0.0, 12, 0, 0);
}
