// init_designated: C99 designated initialisers — members and elements, nested designators, positional items after a designator, overriding, unsized arrays sized by the highest index, unions, globals and locals, brace elision ended by a designator; checked against gcc
// expect: 564793
struct P { int x, y, z; };
struct Line { struct P a, b; int tag[3]; };
union U { int i; float f; char c[4]; };

int sparse[] = {[4] = 40, [1] = 10, 11};
struct P g = {.z = 3, .x = 1};
struct Line gl = {.b.y = 7, .a = {1, 2}, .tag[2] = 9};
char letters[8] = {[0] = 'a', [3] = 'd', 'e'};
union U gu = {.f = 1.5f};
struct P grid[3] = {[2].y = 5, [0] = {.z = 1}, {8, 9}};

int main(void)
{
    struct P p = {.y = 2, .x = 1};
    struct P q = {.z = 5, .x = 4, 6};
    int a[6] = {[2] = 7, [4] = 1, 2, [0] = 3};
    int m[2][3] = {[1] = {4, 5}, [0][2] = 6};
    struct P over = {.x = 1, .y = 2, .x = 3};
    struct Line l = {.tag = {1, 2, 3}, .a.z = 4, .b = {5}};
    union U u = {.c = {1, 2, 3, 4}};
    int r = 0, i;
    r += p.x * 1 + p.y * 10 + p.z * 100;
    r += (q.x + q.y * 10 + q.z * 100) * 1000;
    for (i = 0; i < 6; i++)
        r += a[i] * (i + 1);
    r += m[0][2] * 7 + m[1][0] + m[1][1] * 2 + m[1][2] * 3;
    r += over.x * 11 + over.y;
    r += l.tag[0] + l.tag[1] + l.tag[2] + l.a.z + l.b.x + l.b.y + l.a.x;
    r += u.c[0] + u.c[3];
    r += (int)(sizeof sparse / sizeof sparse[0]) * 100 + sparse[1] + sparse[2] + sparse[4];
    r += g.x + g.y + g.z * 2;
    r += gl.a.x + gl.a.y + gl.b.y + gl.tag[2] + gl.tag[0];
    r += letters[3] - letters[0] + letters[4] - 'a' + letters[7];
    r += (int)(gu.f * 2);
    r += grid[0].z + grid[1].x + grid[1].y + grid[2].y + grid[2].x;
    return r;
}
