// anonymous_members: C11 anonymous struct and union members — members found through them at any depth, by `.` and `->`, sharing storage in a union, laid out as gcc does, initialised positionally with brace elision
// expect: 25
// expect-output: 1 3 4 T 7
// expect-output: 2.5 40
// expect-output: 1 2 2 3 12
#include <stdio.h>
struct pair { int x, y; };
struct shape {
    int kind;
    union {
        struct { int w, h; };
        struct { double r; };
        int raw[4];
    };
    struct { union { struct { char tag; }; }; };
    struct pair at;
};
struct flags { int a; union { int b; unsigned c; }; int d; };
int main(void)
{
    struct shape s;
    struct shape *p = &s;
    struct flags f = {1, 2, 3};
    s.kind = 1;
    s.w = 3;
    p->h = 4;
    s.tag = 'T';
    s.at.x = 7;
    printf("%d %d %d %c %d\n", s.kind, s.w, s.raw[1], p->tag, s.at.x);
    s.r = 2.5;
    printf("%.1f %d\n", p->r, (int)sizeof(struct shape));
    printf("%d %d %u %d %d\n", f.a, f.b, f.c, f.d, (int)sizeof f);
    return (int)((char *)&s.tag - (char *)&s) + s.kind;
}
