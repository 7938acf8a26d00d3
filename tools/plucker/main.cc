// The `plucker` command line: CLI11 over the subcommands in commands.h. Exit codes: 0 done, 1 a
// runtime failure, 2 a usage error (usage_error.h).
#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "build_info.h"
#include "commands.h"
#include "usage_error.h"

int main(int argc, char** argv) {
  using namespace plucker::cli;
  CLI::App plucker("plucker: 3D lines and points for COLMAP models -- triangulate, refine, evaluate", "plucker");
  plucker.footer("Run 'plucker <subcommand> --help' for its options.");
  plucker.set_version_flag("-V,--version", BuildInfo(), "print the version and the libraries it was built against");
  plucker.set_help_flag("-h,--help", "print this help and exit");
  plucker.option_defaults()->always_capture_default();  // every option's --help shows its default
  plucker.get_formatter()->column_width(34);
  plucker.require_subcommand(0, 1);  // a later word is never taken for a second subcommand
  const std::vector<Command> commands = {AddDemo(&plucker),       AddSimulate(&plucker),    AddTriangulate(&plucker),
                                         AddRefine(&plucker),     AddRun(&plucker),         AddEvaluate(&plucker),
                                         AddExport(&plucker),     AddImportLines(&plucker), AddRender(&plucker),
                                         AddImportVgg(&plucker),  AddDetectLines(&plucker), AddMatchLines(&plucker),
                                         AddMapLines(&plucker),   AddOverlay(&plucker),     AddConvert(&plucker),
                                         AddExperiment(&plucker), AddVggLines(&plucker),    AddVggPoints(&plucker)};
  if (argc < 2) {
    std::cerr << plucker.help();
    return 2;
  }
  try {
    plucker.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return ReportParseError(plucker, error);
  }
  for (const Command& command : commands) {
    if (command.app->parsed()) return command.run();
  }
  std::cerr << plucker.help();  // options but no subcommand
  return 2;
}
