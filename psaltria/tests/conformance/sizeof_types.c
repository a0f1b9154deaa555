// sizeof_types: conformance test (expected values verified against gcc, LP64)
// expect: 88442
int main() { return sizeof(char) + sizeof(short) * 10 + sizeof(int) * 100 + sizeof(long) * 1000 + sizeof(long long) * 10000 + sizeof(float) + sizeof(double) + sizeof(int*) + sizeof(bool); }
