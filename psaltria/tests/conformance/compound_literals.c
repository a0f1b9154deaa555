// compound_literals: C99 (T){...} — struct and array literals as arguments, lvalues (address taken, members assigned), unsized arrays, designators inside, re-evaluated in a loop, nested in another literal, and at file scope (static storage, pointing at a global); checked against gcc
// expect: 935145
struct P { int x, y; };
struct Box { struct P lo, hi; double w; };

static struct P gpt = {9, 9};
static struct P *gp = &(struct P){5, 6};
static int *garr = (int[]){7, 8, 9};
static struct Box *gb = &(struct Box){.hi = {3, 3}, .w = 1.5};
static struct P **gpp = (struct P *[]){&gpt, 0};

static int area(struct Box b) { return (b.hi.x - b.lo.x) * (b.hi.y - b.lo.y); }
static int sum(const int *v, int n) { int s = 0; while (n-- > 0) s += v[n]; return s; }
static int len2(struct P *p) { return p->x * p->x + p->y * p->y; }

int main(void)
{
    int r, i;
    struct P *pp;
    int *list;
    r = area((struct Box){{1, 2}, {4, 6}, 0.5});
    r = r * 100 + sum((int[]){1, 2, 3, 4, 5}, 5);
    r = r * 10 + len2(&(struct P){.y = 2, .x = 1});
    pp = &(struct P){3, 4};
    pp->x += 10;
    r += pp->x * 1000 + (struct P){7, 8}.y;
    list = (int[4]){[3] = 9};
    r += list[0] + list[3] * 100000;
    for (i = 0; i < 3; i++)
    {
        struct P *q = &(struct P){i, i * 2};
        r += q->y;
        q->y = 100;
    }
    r += area((struct Box){.hi = (struct P){2, 3}});
    r += gp->x * 10 + gp->y + garr[2] * 100 + area(*gb) * 1000 + (int)(gb->w * 2) + gpp[0]->y;
    gp->x = 1;
    r += gp->x + (gpp[1] == 0);
    return r;
}
