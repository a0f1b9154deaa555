// decl_static_extern_linkage: static functions and globals, extern declarations, tentative definitions (expected values verified against gcc, LP64)
// expect: 4056
static int hidden = 3;
int tentative;
int tentative;
extern int later;
static int twice(int x) { return 2 * x; }
int use_later(void) { return later; }
int later = 40;
int main() {
    extern int hidden;
    tentative += 5;
    return twice(hidden) + tentative * 10 + use_later() * 100;
}
