// A name that an anonymous member brings into the struct a second time is a duplicate; a tagged struct without a member name declares nothing.
// expect-error: 4:1: duplicate member `a`
// expect-error: 5:20: expected member name (only an untagged struct or union may be an anonymous member)
struct s { int a; union { int a; int b; }; };
struct t { struct s; int c; };
int main(void) { return 0; }
