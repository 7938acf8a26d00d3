#include "usage_error.h"

#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace plucker::cli {

namespace {

bool IsOption(const std::string& arg) { return arg.size() > 1 && arg[0] == '-'; }

// Leftover arguments: the unknown options if any (a word after one is most likely its value), else
// the stray words.
std::string ExtrasMessage(const std::vector<std::string>& extras, bool at_top_level) {
  std::string options, words;
  for (const std::string& arg : extras) {
    std::string& list = IsOption(arg) ? options : words;
    list += (list.empty() ? "" : ", ") + (IsOption(arg) ? arg : "'" + arg + "'");
  }
  if (!options.empty()) return "unknown option " + options;
  return (at_top_level ? "unknown subcommand " : "unexpected argument ") + words;
}

// CLI11 says "<option>: <message>" for a failed check; our checks' messages continue the option's
// name or name it themselves (option_checks.h).
std::string ValidationMessage(const std::string& what) {
  const size_t colon = what.find(": ");
  if (colon == std::string::npos || what.rfind("-", 0) != 0) return what;
  const std::string option = what.substr(0, colon), rest = what.substr(colon + 2);
  if (rest.find(option) != std::string::npos) return rest;
  if (rest.rfind("must ", 0) == 0 || rest.rfind("expects ", 0) == 0) return option + " " + rest;
  return what;
}

}  // namespace

int ReportParseError(const CLI::App& plucker, const CLI::ParseError& error) {
  if (error.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return plucker.exit(error);
  const std::vector<CLI::App*> selected = plucker.get_subcommands();
  const CLI::App& app = selected.empty() ? plucker : *selected.front();
  const std::string command = selected.empty() ? "plucker" : "plucker " + app.get_name();
  std::string message = error.what();
  // Leftovers first, whatever CLI11 stopped at: "--inptu a" explains "--input is required".
  const std::vector<std::string> extras = app.remaining();
  if (!extras.empty()) {
    message = ExtrasMessage(extras, selected.empty());
  } else if (dynamic_cast<const CLI::ValidationError*>(&error) != nullptr) {
    message = ValidationMessage(message);
  }
  std::cerr << command << ": " << message << "\nRun '" << command << " --help' for "
            << (selected.empty() ? "the subcommands" : "its options") << ".\n";
  return 2;
}

}  // namespace plucker::cli
