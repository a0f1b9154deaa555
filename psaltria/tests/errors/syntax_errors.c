// Syntax errors: the parser recovers and reports each one.
// expect-error: 6:14: expected `;`
// expect-error: 7:17: expected expression
// expect-error: 9:15: expected `)`
int main() {
    int a = 1
    int b = a + ;
    int c = 2;
    if (c > 1 { c = 3; }
    return a;
}
