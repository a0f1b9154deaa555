// global_state_counter: conformance test (expected values verified against gcc, LP64)
// expect: 33
int counter; int next_id() { return ++counter; } int main() { next_id(); next_id(); return next_id() * 10 + counter; }
