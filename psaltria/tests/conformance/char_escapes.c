// char_escapes: conformance test (expected values verified against gcc, LP64)
// expect: 546
int main() { return '\n' + '\t' * 2 + '\0' + '\x41' * 3 + '\101' + '\\' + '\'' + "\x7f"[0]; }
