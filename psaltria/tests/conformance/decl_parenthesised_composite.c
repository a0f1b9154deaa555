// decl_parenthesised_composite: parenthesised declarators everywhere (a definition int (f)(int x), int (*(*fp)(int))[4], abstract int ([4]) in a parameter list), and arrays declared without a size and defined later (composite types), checked against gcc
// expect: 552781
int table[];
extern int later[];
char name[];
int counts[];

int (twice)(int x) { return 2 * x; }

int rows[2][4] = {{1, 2, 3, 4}, {5, 6, 7, 8}};

int (*row(int k))[4] { return &rows[k]; }

int (*(*pick)(int))[4];

int first_plus_last(int ([4]));
int first_plus_last(int v[4]) { return v[0] + v[3]; }

typedef int T;
int apply(int (T), T);
int apply(int f(T), T v) { return f(v); }

int table[5] = {10, 20, 30, 40, 50};
int later[] = {7, 8, 9};
char name[] = "psaltria";

int main(void)
{
    int r;
    pick = row;
    r = twice(21);
    r = r * 10 + (*pick(1))[2];
    r = r * 100 + first_plus_last(rows[1]);
    r += apply(twice, 5) * 1000;
    r += (int)(sizeof table / sizeof table[0]) * 100000 + table[4];
    r += (int)sizeof name + later[2] + counts[0];
    return r;
}
