// structs: conformance test (expected values verified against gcc, LP64)
// expect: 4557
struct P { int x; int y; }; typedef struct { char tag; double v; struct P p; } Rec; struct P gp = { 3, 4 }; int dist2(struct P *p) { return p->x * p->x + p->y * p->y; } int main() { Rec r; r.tag = 'a'; r.v = 2.5; r.p.x = 1; r.p.y = 2; struct P q = gp; q.x += 1; Rec arr[2] = { { 'b', 1.0, { 5, 6 } } }; return dist2(&gp) + dist2(&r.p) * 100 + q.x * 1000 + arr[0].p.y + sizeof(Rec) + (int)r.v; }
