/*
 * Terrain: the land round the district, a 96 x 96 grid of quads `extent` metres from the centre
 * each way (Terrain.interface), flat (just under the streets) within `flat` metres of the centre
 * and rising beyond into hills: a sum of three sine waves of 180 to 420 m, faded in over 80 m past
 * the flat square. Normals from the height's exact derivatives.
 */
#include <math.h>
#include "ali.h"
#include "city.h"

#define N 96

f64 flat, extent;

/* How much of the hills' height a point at (x, y) gets: 0 in the flat square, 1 from 80 m past it. */
f64 fade(f64 x, f64 y)
{
    f64 d, t;

    d = fabs(x) > fabs(y) ? fabs(x) : fabs(y);
    t = (d - flat) / 80.0;
    if (t <= 0)
        return 0;
    if (t >= 1)
        return 1;
    return t * t * (3 - 2 * t);
}

f64 hills(f64 x, f64 y)
{
    return 14 * sin(x / 67.0) * cos(y / 53.0) + 9 * sin((x + y) / 41.0 + 1.3)
           + 5 * cos((x - 2 * y) / 29.0);
}

f64 height(f64 x, f64 y)
{
    return -0.25 + fade(x, y) * (hills(x, y) + 12);
}

void _new_()
{
    int i, j;
    f64 x, y, e, hx, hy, nx, ny, nz, len;
    u32 prims, material, mesh, base, v;

    flat = ALI_GetTabulaParamFloat(UM_PARAM_city_Terrain_flat);
    extent = ALI_GetTabulaParamFloat(UM_PARAM_city_Terrain_extent);
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    e = 0.5;
    base = 0;
    for (j = 0; j <= N; j++)
    {
        for (i = 0; i <= N; i++)
        {
            x = -extent + 2 * extent * i / N;
            y = -extent + 2 * extent * j / N;
            /* The slope by central differences of the height (the fade included). */
            hx = (height(x + e, y) - height(x - e, y)) / (2 * e);
            hy = (height(x, y + e) - height(x, y - e)) / (2 * e);
            len = sqrt(hx * hx + hy * hy + 1);
            nx = -hx / len;
            ny = -hy / len;
            nz = 1 / len;
            v = ALI_SgAddVertex(prims, x, y, height(x, y), nx, ny, nz, (f32)i / N, (f32)j / N);
            if (i == 0 && j == 0)
                base = v;
        }
    }
    for (j = 0; j < N; j++)
    {
        for (i = 0; i < N; i++)
        {
            v = base + j * (N + 1) + i;
            ALI_SgAddTriangle(prims, v, v + 1, v + N + 2);
            ALI_SgAddTriangle(prims, v, v + N + 2, v + N + 1);
        }
    }
    ALI_SgInitialize(prims);
    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, 0.32, 0.42, 0.22, 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, 0.32, 0.42, 0.22, 1.0);
    ALI_SgInitialize(material);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
    ALI_CellulaContent(extent * 1.5, 1.0, 0.0);
    ALI_CellulaLevel(0.0, 2 * N * N, 0, 0);
}
