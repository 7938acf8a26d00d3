#include "options_quiet.h"

#include <string>

#include <CLI/CLI.hpp>

namespace plucker::cli {

void AddQuietFlag(CLI::App* app, bool* quiet, const char* note) {
  std::string description = "silence the progress and status lines on stderr (results and errors still print)";
  if (note != nullptr) description += std::string(" ") + note;
  app->add_flag("--quiet", *quiet, description);
}

}  // namespace plucker::cli
