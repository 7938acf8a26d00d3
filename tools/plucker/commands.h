#pragma once

// The subcommands, in the order `plucker --help` lists them (see main.cc). Each adds itself as a
// subcommand of `plucker` with its one-line summary, its long help (the footer of `--help`) and its
// options (the shared groups from options_*.h), and returns what runs it.
#include "command.h"

namespace plucker::cli {

Command AddDemo(CLI::App* plucker);
Command AddSimulate(CLI::App* plucker);
Command AddTriangulate(CLI::App* plucker);
Command AddRefine(CLI::App* plucker);
Command AddRun(CLI::App* plucker);
Command AddEvaluate(CLI::App* plucker);
Command AddExport(CLI::App* plucker);
Command AddImportLines(CLI::App* plucker);
Command AddRender(CLI::App* plucker);
Command AddImportVgg(CLI::App* plucker);
Command AddDetectLines(CLI::App* plucker);
Command AddMatchLines(CLI::App* plucker);
Command AddMapLines(CLI::App* plucker);
Command AddOverlay(CLI::App* plucker);
Command AddConvert(CLI::App* plucker);
Command AddExperiment(CLI::App* plucker);
Command AddVggLines(CLI::App* plucker);
Command AddVggPoints(CLI::App* plucker);

}  // namespace plucker::cli
