// typedef_struct_ptr: typedef of struct pointer, self-referential struct (expected values verified against gcc, LP64)
// expect: 12615
typedef struct Node Node;
typedef struct Node *NodePtr;
struct Node { int v; NodePtr left, right; };
typedef int Int, *IntPtr, Arr3[3];
int sum(NodePtr n) { return n ? n->v + sum(n->left) + sum(n->right) : 0; }
int main() {
    Node a = {1, 0, 0}, b = {2, 0, 0}, c = {3, 0, 0};
    Arr3 t = {4, 5, 6};
    Int x = 9;
    IntPtr px = &x;
    a.left = &b; a.right = &c; b.left = 0;
    *px += t[2];
    return sum(&a) * 100 + x + (int)sizeof(Arr3) * 1000;
}
