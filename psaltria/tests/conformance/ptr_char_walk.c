// ptr_char_walk: counting characters by pointer, pointer to const string (expected values verified against gcc, LP64)
// expect: 4411
int count(const char *s, char c) { int n = 0; for (; *s; s++) if (*s == c) n++; return n; }
int slen(const char *s) { const char *e = s; while (*e) e++; return (int)(e - s); }
int main() {
    const char *t = "mississippi";
    return count(t, 's') * 1000 + count(t, 'i') * 100 + slen(t) + slen("") * 5;
}
