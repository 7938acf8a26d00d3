#include <iostream>
int main() { std::cout << "plucker\n"; return 0; }
