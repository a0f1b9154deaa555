// fnptr_in_struct: function pointers as struct members (vtable) (expected values verified against gcc, LP64)
// expect: 124250
struct Shape;
struct Ops { int (*area)(struct Shape *); int (*perim)(struct Shape *); };
struct Shape { struct Ops *ops; int w, h; };
int rect_area(struct Shape *s) { return s->w * s->h; }
int rect_perim(struct Shape *s) { return 2 * (s->w + s->h); }
int sq_area(struct Shape *s) { return s->w * s->w; }
int sq_perim(struct Shape *s) { return 4 * s->w; }
struct Ops rect_ops = {rect_area, rect_perim};
struct Ops sq_ops = {sq_area, sq_perim};
int main() {
    struct Shape sh[2] = {{&rect_ops, 3, 4}, {&sq_ops, 5, 0}};
    int i, r = 0;
    for (i = 0; i < 2; i++) r = r * 1000 + sh[i].ops->area(&sh[i]) * 10 + (*sh[i].ops->perim)(&sh[i]) % 10;
    return r;
}
