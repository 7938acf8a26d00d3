// The `plucker` command line: a thin dispatcher over the subcommands in commands.h.
#include <cstring>
#include <iostream>
#include <string>

#include "commands.h"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

constexpr Subcommand kSubcommands[] = {
    {"demo", "the main job on the embedded default (currently: the paper's simulated experiment)",
     &plucker::cli::RunDemo},
    {"experiment", "Wu et al. (2015) Section 6: LIN / LINa / OPTa against noise and view count",
     &plucker::cli::RunExperiment},
    {"vgg-lines", "LIN / LINa / OPTa on an Oxford VGG multiview set (reprojection error per method)",
     &plucker::cli::RunVggLines},
    {"triangulate", "point triangulation of a VGG set (--points trifocal|dlt|two-view|ml|trifocal-dense)",
     &plucker::cli::RunTriangulate},
};

void PrintUsage(std::ostream& out) {
  out << "usage: plucker <subcommand> [options]   (plucker <subcommand> --help for its options)\n\n";
  for (const Subcommand& s : kSubcommands) out << "  " << s.name << "\t" << s.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    PrintUsage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  for (const Subcommand& s : kSubcommands) {
    if (std::strcmp(argv[1], s.name) == 0) return s.run(argc - 2, argv + 2);
  }
  std::cerr << "plucker: unknown subcommand '" << argv[1] << "'\n";
  PrintUsage(std::cerr);
  return 2;
}
