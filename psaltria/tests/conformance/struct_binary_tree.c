// struct_binary_tree: binary search tree on the heap, recursive insert and traversal (expected values verified against gcc, LP64)
// expect: 301345789
#include <stdlib.h>
struct T { int k; struct T *l, *r; };
struct T *ins(struct T *t, int k) {
    if (!t) { t = (struct T *)calloc(1, sizeof *t); t->k = k; return t; }
    if (k < t->k) t->l = ins(t->l, k); else t->r = ins(t->r, k);
    return t;
}
int height(struct T *t) { int a, b; if (!t) return 0; a = height(t->l); b = height(t->r); return 1 + (a > b ? a : b); }
int inorder(struct T *t, int acc) { if (!t) return acc; acc = inorder(t->l, acc); acc = acc * 10 % 1000000007 + t->k; return inorder(t->r, acc); }
int main() {
    int keys[7] = {5, 3, 8, 1, 4, 7, 9};
    struct T *root = 0;
    int i;
    for (i = 0; i < 7; i++) root = ins(root, keys[i]);
    return inorder(root, 0) + height(root) * 100000000;
}
