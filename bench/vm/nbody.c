/* nbody: the classic five-body simulation in doubles, N steps. N = 100000. */
#ifndef N
#define N 100000
#endif

#define PI 3.141592653589793
#define SOLAR_MASS (4.0 * PI * PI)
#define DAYS 365.24

struct body {
    double x, y, z, vx, vy, vz, mass;
};

struct body bodies[5];

void set(int i, double x, double y, double z, double vx, double vy, double vz, double m)
{
    bodies[i].x = x;
    bodies[i].y = y;
    bodies[i].z = z;
    bodies[i].vx = vx * DAYS;
    bodies[i].vy = vy * DAYS;
    bodies[i].vz = vz * DAYS;
    bodies[i].mass = m * SOLAR_MASS;
}

void init(void)
{
    double px = 0.0, py = 0.0, pz = 0.0;
    int i;
    set(0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    set(1, 4.84143144246472090e+00, -1.16032004402742839e+00, -1.03622044471123109e-01,
        1.66007664274403694e-03, 7.69901118419740425e-03, -6.90460016972063023e-05,
        9.54791938424326609e-04);
    set(2, 8.34336671824457987e+00, 4.12479856412430479e+00, -4.03523417114321381e-01,
        -2.76742510726862411e-03, 4.99852801234917238e-03, 2.30417297573763929e-05,
        2.85885980666130812e-04);
    set(3, 1.28943695621391310e+01, -1.51111514016986312e+01, -2.23307578892655734e-01,
        2.96460137564761618e-03, 2.37847173959480950e-03, -2.96589568540237556e-05,
        4.36624404335156298e-05);
    set(4, 1.53796971148509165e+01, -2.59193146099879641e+01, 1.79258772950371181e-01,
        2.68067772490389322e-03, 1.62824170038242295e-03, -9.51592254519715870e-05,
        5.15138902046611451e-05);
    for (i = 0; i < 5; i++) {
        px = px + bodies[i].vx * bodies[i].mass;
        py = py + bodies[i].vy * bodies[i].mass;
        pz = pz + bodies[i].vz * bodies[i].mass;
    }
    bodies[0].vx = -px / SOLAR_MASS;
    bodies[0].vy = -py / SOLAR_MASS;
    bodies[0].vz = -pz / SOLAR_MASS;
}

double energy(void)
{
    double e = 0.0;
    int i, j;
    for (i = 0; i < 5; i++) {
        struct body *b = &bodies[i];
        e = e + 0.5 * b->mass * (b->vx * b->vx + b->vy * b->vy + b->vz * b->vz);
        for (j = i + 1; j < 5; j++) {
            struct body *c = &bodies[j];
            double dx = b->x - c->x, dy = b->y - c->y, dz = b->z - c->z;
            e = e - b->mass * c->mass / sqrt(dx * dx + dy * dy + dz * dz);
        }
    }
    return e;
}

void advance(double dt)
{
    int i, j;
    for (i = 0; i < 5; i++) {
        struct body *b = &bodies[i];
        for (j = i + 1; j < 5; j++) {
            struct body *c = &bodies[j];
            double dx = b->x - c->x, dy = b->y - c->y, dz = b->z - c->z;
            double d2 = dx * dx + dy * dy + dz * dz;
            double mag = dt / (d2 * sqrt(d2));
            double bm = b->mass * mag, cm = c->mass * mag;
            b->vx = b->vx - dx * cm;
            b->vy = b->vy - dy * cm;
            b->vz = b->vz - dz * cm;
            c->vx = c->vx + dx * bm;
            c->vy = c->vy + dy * bm;
            c->vz = c->vz + dz * bm;
        }
    }
    for (i = 0; i < 5; i++) {
        struct body *b = &bodies[i];
        b->x = b->x + dt * b->vx;
        b->y = b->y + dt * b->vy;
        b->z = b->z + dt * b->vz;
    }
}

int main(void)
{
    int s;
    double e0;
    init();
    e0 = energy();
    for (s = 0; s < N; s++)
        advance(0.01);
    printf("%.9f %.9f\n", e0, energy());
    return 0;
}
