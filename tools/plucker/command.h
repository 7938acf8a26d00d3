#pragma once

// One subcommand of `plucker`: its CLI11 declaration (a subcommand of the top-level app, with options
// bound to state that `run` owns) and what it does once the command line is parsed, returning the
// process exit code: 0 done, 1 a runtime failure (unreadable input, refused output), 2 a usage error
// found after parsing (e.g. a simulation option out of range).
#include <functional>

namespace CLI {
class App;
}

namespace plucker::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

}  // namespace plucker::cli
