#include <cstdio>
int main() { std::puts("mpslab"); return 0; }
