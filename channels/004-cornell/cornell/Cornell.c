/*
 * Cornell: the root tabula of channel 4. A Cornell box 5.5 m wide (white floor, ceiling and back,
 * red left and green right walls) open towards the viewer, with a short and a tall white block,
 * lit by spherical harmonics (seed H6): a lighter on this cellula gives every vertex a shadowed
 * transfer vector of 16 coefficients from 1024 jittered directions, and the sun and the sky shade
 * it through them, with two bounces of light between the walls (H5). Walls are subdivided so that
 * per-vertex shading resolves the shadows (H9). Each tick the sun swings across the opening; nothing is precomputed again.
 */
#include <math.h>
#include "ali.h"
#include "cornell.h"

#define SIZE 5.5
#define WALL_CELLS 16
#define BLOCK_CELLS 6

u32 sun;

/* A k x k grid of quads from corner o along edges u and v (normal n = u x v / |u x v|). */
void panel(u32 prims, f32 o[3], f32 u[3], f32 v[3], f32 n[3], int k)
{
    int i, j;
    u32 base, index;
    f32 s, t;

    base = 0;
    for (j = 0; j <= k; j++)
    {
        for (i = 0; i <= k; i++)
        {
            s = (f32)i / k;
            t = (f32)j / k;
            index = ALI_SgAddVertex(prims, o[0] + s * u[0] + t * v[0], o[1] + s * u[1] + t * v[1],
                                    o[2] + s * u[2] + t * v[2], n[0], n[1], n[2], s, t);
            if (i == 0 && j == 0)
                base = index;
        }
    }
    for (j = 0; j < k; j++)
    {
        for (i = 0; i < k; i++)
        {
            index = base + j * (k + 1) + i;
            ALI_SgAddTriangle(prims, index, index + 1, index + k + 2);
            ALI_SgAddTriangle(prims, index, index + k + 2, index + k + 1);
        }
    }
}

/* A mesh of diffuse colour (r, g, b) holding `prims`, under this cellula. */
void mesh_of(u32 prims, f32 r, f32 g, f32 b)
{
    u32 mesh, material;

    ALI_SgInitialize(prims);
    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, r, g, b, 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, r, g, b, 1.0);
    ALI_SgInitialize(material);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
}

/* One wall: a panel of its own mesh. */
void wall(f32 ox, f32 oy, f32 oz, f32 ux, f32 uy, f32 uz, f32 vx, f32 vy, f32 vz, f32 r, f32 g, f32 b)
{
    f32 o[3], u[3], v[3], n[3], len;
    u32 prims;

    o[0] = ox; o[1] = oy; o[2] = oz;
    u[0] = ux; u[1] = uy; u[2] = uz;
    v[0] = vx; v[1] = vy; v[2] = vz;
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    n[0] /= len; n[1] /= len; n[2] /= len;
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    panel(prims, o, u, v, n, WALL_CELLS);
    mesh_of(prims, r, g, b);
}

/* A block: an axis-aligned box of w x d x h metres on the floor at (x, y), turned by nothing, its
 * five visible faces subdivided. */
void block(f32 x, f32 y, f32 w, f32 d, f32 h)
{
    f32 o[3], u[3], v[3], n[3];
    u32 prims;
    int f, k;
    /* Per face: corner, edge u, edge v (u x v outward). */
    f32 face[5][3][3] = {
        { { 0, 0, 1 }, { 1, 0, 0 }, { 0, 1, 0 } },   /* top */
        { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 } },   /* front (-y) */
        { { 1, 1, 0 }, { -1, 0, 0 }, { 0, 0, 1 } },  /* back (+y) */
        { { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 } },  /* left (-x) */
        { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }    /* right (+x) */
    };
    f32 normal[5][3] = { { 0, 0, 1 }, { 0, -1, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 1, 0, 0 } };

    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    for (f = 0; f < 5; f++)
    {
        for (k = 0; k < 3; k++)
        {
            n[k] = normal[f][k];
        }
        o[0] = x + face[f][0][0] * w; o[1] = y + face[f][0][1] * d; o[2] = face[f][0][2] * h;
        u[0] = face[f][1][0] * w; u[1] = face[f][1][1] * d; u[2] = face[f][1][2] * h;
        v[0] = face[f][2][0] * w; v[1] = face[f][2][1] * d; v[2] = face[f][2][2] * h;
        panel(prims, o, u, v, n, BLOCK_CELLS);
    }
    mesh_of(prims, 0.78, 0.78, 0.76);
}

/* The sun at simulation time t: low in front of the box, swinging from left to right. */
void place_sun(f64 t)
{
    f64 a = 0.5 + 0.6 * sin(0.25 * t);
    ALI_SgLightDirectional(sun, sin(a) * 0.8, 0.8, -0.42, 1.0, 0.93, 0.82);
    ALI_SgInitialize(sun);
}

void _new_()
{
    u32 lighter, camera;

    sun = ALI_SgCreateNode(UM_SG_LIGHT);
    place_sun(0.0);
    ALI_SgAttach(sun, UM_SG_ROOT);

    /* The lighter: this cellula's subtree is lit by SH (order 4, 1024 jittered samples, shadowed,
     * two bounces of interreflection) under a sky graded from a blue zenith to a pale horizon
     * over a dark ground. */
    lighter = ALI_SgCreateNode(UM_SG_LIGHTER);
    ALI_SgLighter(lighter, 4, 1024, UM_SG_SH_JITTERED, UM_SG_SH_SHADOWED);
    ALI_SgLighterEnvironment(lighter, 0.32, 0.42, 0.62, 0.62, 0.62, 0.6, 0.12, 0.1, 0.08);
    ALI_SgLighterBounces(lighter, 2);
    ALI_SgInitialize(lighter);
    ALI_SgAttach(lighter, UM_SG_CELLULA);

    camera = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(camera, SIZE / 2, -7.5, SIZE / 2, SIZE / 2, SIZE / 2, SIZE / 2 - 0.3, 50.0);
    ALI_SgInitialize(camera);
    ALI_SgAttach(camera, UM_SG_ROOT);

    /* Floor, ceiling, back (white), left (red), right (green); the front (y = 0) is open. */
    wall(0, 0, 0, SIZE, 0, 0, 0, SIZE, 0, 0.78, 0.78, 0.76);
    wall(0, SIZE, SIZE, SIZE, 0, 0, 0, -SIZE, 0, 0.78, 0.78, 0.76);
    wall(0, SIZE, 0, SIZE, 0, 0, 0, 0, SIZE, 0.78, 0.78, 0.76);
    wall(0, 0, 0, 0, SIZE, 0, 0, 0, SIZE, 0.63, 0.06, 0.05);
    wall(SIZE, SIZE, 0, 0, -SIZE, 0, 0, 0, SIZE, 0.12, 0.45, 0.09);
    block(3.0, 0.9, 1.6, 1.6, 1.6);
    block(1.0, 2.6, 1.6, 1.6, 3.3);
}

void _tick_(f64 t)
{
    place_sun(t);
}
