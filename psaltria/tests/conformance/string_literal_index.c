// string_literal_index: indexing and dereferencing string literals (expected values verified against gcc, LP64)
// expect: 611111
int main() {
    int r = "abc"[1] - 'a';
    r += (*"xyz" == 'x') * 10;
    r += *("hello" + 4) * 100;
    r += (int)sizeof("hello") * 100000;
    return r;
}
