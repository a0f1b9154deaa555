/*
 * Arch: one bay of a portico, X metres of span and Z metres high (UM_VB_MESS_X/Z_DIMENSION), colour
 * UM_VB_MESS_COLOR_*: a pillar at its left end (the next bay's, or the portico's end, closes it),
 * and a round arch under a flat top, one mesh of twelve blocks: the arch's curve is five blocks a side
 * stepping down from the crown.
 */
#include <math.h>
#include "ali.h"
#include "city.h"

#define PILLAR 0.6
#define DEPTH 0.8

/* One axis-aligned box centred at (cx, cy, cz) with half sizes (hx, hy, hz): 6 faces of 4 vertices
 * (as Solid.c builds its box). */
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

u32 prims;

/* A block w wide and h high standing at (x, z) in the arch's plane. */
void part(f64 x, f64 z, f64 w, f64 h)
{
    add_box(prims, x, 0, z + h / 2, w / 2, DEPTH / 2, h / 2);
}

void _new_()
{
    f64 span, height, r, g, b, radius, spring, a, x0, x1, z;
    u32 mesh, material;
    int k;

    span = ALI_GetTabulaParamFloat(UM_VB_MESS_X_DIMENSION);
    height = ALI_GetTabulaParamFloat(UM_VB_MESS_Z_DIMENSION);
    r = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_R);
    g = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_G);
    b = ALI_GetTabulaParamFloat(UM_VB_MESS_COLOR_B);
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    /* The pillar at the left end, and the top beam. */
    part(-span / 2 + PILLAR / 2, 0, PILLAR, height);
    part(0, height - 0.5, span, 0.5);
    /* The arch: between the pillars, a half circle springing at `spring`, drawn as blocks from the
     * side down, each as wide as the gap between the circle and the pillar at its height. */
    radius = (span - PILLAR) / 2;
    spring = height - 0.5 - radius;
    for (k = 0; k < 5; k++)
    {
        a = (k + 0.5) / 5 * 1.5707963;
        z = spring + radius * sin(a);
        x0 = radius * cos(a);
        x1 = radius;
        part(PILLAR / 2 - (x1 + x0) / 2, z, x1 - x0, height - 0.5 - z);
        part(PILLAR / 2 + (x1 + x0) / 2, z, x1 - x0, height - 0.5 - z);
    }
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
    ALI_CellulaContent(span, 1.0, 0.0);
    ALI_CellulaLevel(0.0, 12 * 12, 0, 0);
}
