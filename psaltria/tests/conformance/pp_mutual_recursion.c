// pp_mutual_recursion: indirectly recursive macros stop expanding (x → y → x) (expected values verified against gcc, LP64)
// expect: 809
int x = 3, y = 4;
#define x (2 * y)
#define y (x + 1)
int main() {
    return x * 100 + y;
}
