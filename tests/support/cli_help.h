#pragma once

// Reading the `--help` that CLI11 generates for `plucker` and its subcommands, as a script would:
//   Subcommands:
//     demo        the main job ...
//   Options:
//     -h,--help                       print this help and exit
//     --input DIR REQUIRED            the input directory ...
//     --format FORMAT:{txt,bin}=txt   ...
//     --threads N:POSITIVE=2          ...
//     --quiet                         ...
// An option line starts (after spaces) with its names; a value-taking option's names are followed by
// one space and its value spec, which starts with an upper-case letter (plucker's value names are
// upper case: DIR, N, FORMAT, ...); `:{a,b}` lists the allowed values, `=x` the default.
#include <algorithm>
#include <cctype>
#include <sstream>
#include <string>
#include <vector>

namespace plucker::testing {

struct HelpOption {
  std::string name;  // the long name, "--input"
  bool takes_value = false;
  bool required = false;
  std::string default_value;         // "" when none is shown
  std::vector<std::string> allowed;  // from ":{a,b,c}", empty when not a set
};

inline std::vector<std::string> HelpLines(const std::string& help) {
  std::vector<std::string> lines;
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The names listed under "Subcommands:".
inline std::vector<std::string> HelpSubcommands(const std::string& help) {
  std::vector<std::string> names;
  bool in_list = false;
  for (const std::string& line : HelpLines(help)) {
    if (line == "Subcommands:") {
      in_list = true;
    } else if (in_list) {
      if (line.empty() || line[0] != ' ') break;
      std::istringstream words(line);
      std::string name;
      words >> name;
      names.push_back(name);
    }
  }
  return names;
}

inline std::vector<HelpOption> HelpOptions(const std::string& help) {
  std::vector<HelpOption> options;
  for (const std::string& line : HelpLines(help)) {
    const size_t start = line.find_first_not_of(' ');
    if (start == 0 || start == std::string::npos || line[start] != '-') continue;
    const size_t names_end = std::min(line.find(' ', start), line.size());
    const std::string names = line.substr(start, names_end - start);
    HelpOption option;
    for (size_t at = 0; at <= names.size();) {
      const size_t comma = std::min(names.find(',', at), names.size());
      const std::string name = names.substr(at, comma - at);
      if (name.rfind("--", 0) == 0) option.name = name;
      at = comma + 1;
    }
    if (option.name.empty()) continue;
    const size_t spec_start = names_end + 1;
    // CLI11 lists an option's conflicts after its name ("--a Excludes: --b"): not a value's type.
    const bool constraint = spec_start < line.size() && (line.compare(spec_start, 9, "Excludes:") == 0 ||
                                                         line.compare(spec_start, 6, "Needs:") == 0);
    if (spec_start < line.size() && !constraint && std::isupper(static_cast<unsigned char>(line[spec_start]))) {
      option.takes_value = true;
      const size_t spec_end = std::min(line.find(' ', spec_start), line.size());
      const std::string spec = line.substr(spec_start, spec_end - spec_start);
      option.required = line.compare(spec_end, 9, " REQUIRED") == 0;
      const size_t equals = spec.rfind('=');
      if (equals != std::string::npos) option.default_value = spec.substr(equals + 1);
      // A list default is shown as [a,b,c]; the option reads a,b,c.
      if (option.default_value.size() > 1 && option.default_value.front() == '[' &&
          option.default_value.back() == ']') {
        option.default_value = option.default_value.substr(1, option.default_value.size() - 2);
      }
      const size_t open = spec.find(":{"), close = spec.find('}');
      if (open != std::string::npos && close != std::string::npos && close > open) {
        const std::string set = spec.substr(open + 2, close - open - 2);
        for (size_t at = 0; at <= set.size();) {
          const size_t comma = std::min(set.find(',', at), set.size());
          option.allowed.push_back(set.substr(at, comma - at));
          at = comma + 1;
        }
      }
    }
    options.push_back(option);
  }
  return options;
}

inline const HelpOption* FindHelpOption(const std::vector<HelpOption>& options, const std::string& name) {
  for (const HelpOption& option : options) {
    if (option.name == name) return &option;
  }
  return nullptr;
}

}  // namespace plucker::testing
