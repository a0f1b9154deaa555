// pp_predefined_line_file: __LINE__ changes across lines and inside macros (expected values verified against gcc, LP64)
// expect: 457
#define HERE __LINE__
int a = __LINE__;
int b = HERE;

int c = __LINE__ + 0;
int main() { return a * 100 + b * 10 + c; }
