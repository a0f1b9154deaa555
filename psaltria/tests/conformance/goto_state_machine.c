// goto_state_machine: backward and forward gotos as a state machine (expected values verified against gcc, LP64)
// expect: 322
int main() {
    const char *s = "aab#ba#";
    int i = 0, as = 0, bs = 0, words = 0;
start:
    if (s[i] == 0) goto end;
    if (s[i] == 'a') goto in_a;
    if (s[i] == 'b') goto in_b;
    words++;
    i++;
    goto start;
in_a:
    as++; i++; goto start;
in_b:
    bs++; i++; goto start;
end:
    return as * 100 + bs * 10 + words;
}
