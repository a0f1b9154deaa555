// recursion_hanoi: towers of Hanoi: move count and checksum (expected values verified against gcc, LP64)
// expect: 1023520
int moves = 0;
long check = 0;
void hanoi(int n, int from, int to, int via) {
    if (n == 0) return;
    hanoi(n - 1, from, via, to);
    moves++;
    check = (check * 7 + from * 3 + to) % 1000003;
    hanoi(n - 1, via, to, from);
}
int main() { hanoi(10, 1, 3, 2); return moves * 1000 + (int)(check % 1000); }
