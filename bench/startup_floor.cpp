// The floor of quatcalc's start-up: a C++ main() that does nothing, linked (with --no-as-needed)
// to the same shared libraries the quatcalc binary needs, so that running it costs what the
// dynamic loader spends mapping and relocating them, and no more. bench/startup compares the two.
int main() { return 0; }
