// pp_empty_and_comments: comments become spaces, empty macro bodies, null directive (expected values verified against gcc, LP64)
// expect: 7651
#define EMPTY
#define PLUS +
#
int main() {
    int a = 1 EMPTY;
    int b = 2/**/+/**/3;
    int c = a PLUS/* comment */b;
    int/*x*/d = 7;
    return a + b * 10 + c * 100 + d * 1000;
}
