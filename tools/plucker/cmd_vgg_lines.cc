#include <iostream>
#include "commands.h"
namespace plucker::cli {
int RunVggLines(int, char**) { std::cerr << "not yet\n"; return 1; }
}
