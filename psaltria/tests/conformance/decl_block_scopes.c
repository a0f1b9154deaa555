// decl_block_scopes: shadowing in nested blocks and for-scopes, declarations after statements (expected values verified against gcc, LP64)
// expect: 1234321
int x = 1;
int main() {
    int r = x;
    int x = 2;
    r = r * 10 + x;
    {
        int x = 3;
        r = r * 10 + x;
        for (int x = 4; x < 5; x++) r = r * 10 + x;
        r = r * 10 + x;
    }
    r = r * 10 + x;
    int y = r % 7;
    r = r * 10 + y;
    return r;
}
