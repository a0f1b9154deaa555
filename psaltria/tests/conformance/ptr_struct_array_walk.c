// ptr_struct_array_walk: walking an array of structs with a pointer (expected values verified against gcc, LP64)
// expect: 1652000
struct Item { char tag; int qty; double price; };
struct Item items[4] = {{'a', 2, 1.5}, {'b', 1, 10.0}, {'c', 4, 0.25}, {'d', 3, 2.0}};
int main() {
    struct Item *it;
    double total = 0;
    int tags = 0;
    for (it = items; it < items + 4; it++) {
        total += it->qty * it->price;
        tags = tags * 2 + (it->tag == 'b' || it->tag == 'd');
    }
    return (int)(total * 100) + tags * 10000 + (int)sizeof(struct Item) * 100000;
}
