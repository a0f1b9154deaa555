// struct_assign_value: the value of a struct assignment as an operand (a = (b = c), f((s = t)), return (s = t), chains), each left operand evaluated once, checked against gcc
// expect: 308716
struct S { int v; double w; char tag[3]; };

static int calls;

static int sum(struct S s) { return s.v + (int)s.w + s.tag[0]; }

static struct S *pick(struct S *p) { calls++; return p; }

static struct S keep(struct S *slot, struct S val) { return (*slot = val); }

int main(void)
{
    struct S a, b, c, arr[3];
    int k, r;
    c.v = 9; c.w = 2.5; c.tag[0] = 'x'; c.tag[1] = 'y'; c.tag[2] = 0;
    a = (b = c);
    r = a.v + b.v;
    b.v = 4;
    r = r * 10 + sum((a = b));
    r = r * 10 + a.v;
    a = b = c;
    r = r * 10 + a.v + b.v;
    k = 0;
    arr[0] = arr[1] = arr[2] = c;
    *pick(&arr[k++]) = (*pick(&arr[2]) = b);
    r = r * 10 + arr[0].v + arr[2].v + k * 100 + calls * 1000;
    a = keep(&b, c);
    return r + a.v + b.v;
}
