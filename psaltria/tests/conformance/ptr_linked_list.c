// ptr_linked_list: linked list on the heap: build, reverse, sum, free (expected values verified against gcc, LP64)
// expect: 12345
#include <stdlib.h>
struct Node { int v; struct Node *next; };
struct Node *push(struct Node *h, int v) {
    struct Node *n = (struct Node *)malloc(sizeof(struct Node));
    n->v = v; n->next = h; return n;
}
struct Node *reverse(struct Node *h) {
    struct Node *prev = 0;
    while (h) { struct Node *nx = h->next; h->next = prev; prev = h; h = nx; }
    return prev;
}
int main() {
    struct Node *h = 0;
    int i, r = 0;
    for (i = 1; i <= 5; i++) h = push(h, i);
    h = reverse(h);
    while (h) { struct Node *n = h; r = r * 10 + h->v; h = h->next; free(n); }
    return r;
}
