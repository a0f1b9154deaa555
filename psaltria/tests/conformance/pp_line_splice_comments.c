// pp_line_splice_comments: conformance test (expected values verified against gcc, LP64)
// expect: 42
#define LONG_MACRO(a, b) \
    ((a) * \
     (b))
/* block
   comment */ int main() { // line comment \
   still comment
  return LONG_MACRO(6, /* inline */ 7); }
