// `plucker simulate`: a synthetic scene as DIR/input and DIR/reference model directories.
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "options_model_paths.h"
#include "options_quiet.h"
#include "options_simulation.h"
#include "plucker/simulation/model_simulation.h"

namespace plucker::cli {

int SimulateInto(const std::string& dir, const simulation::SimulationOptions& options, colmap::ModelFormat format,
                 bool overwrite, const char* command, const colmap::DirectoryLock* held) {
  std::string error;
  colmap::DirectoryLock lock;
  if ((held == nullptr || !held->held()) && !LockOutputOrSay(dir, &lock, command)) return 1;
  if (!CheckOutputDirectory(dir, {}, overwrite, &error)) {
    std::cerr << "plucker " << command << ": " << error << "\n";
    return 1;
  }
  colmap::Reconstruction input, reference;
  if (!simulation::SimulateModels(options, &input, &reference, &error)) {
    std::cerr << "plucker " << command << ": " << error << "\n";
    return 2;
  }
  if (!WriteModelOrSay(dir + "/reference", reference, format, command) ||
      !WriteModelOrSay(dir + "/input", input, format, command)) {
    return 1;
  }
  return 0;
}

namespace {

struct SimulateArgs {
  ModelPathOptions paths;
  simulation::SimulationOptions simulation;
  bool quiet = false;
};

int Simulate(const SimulateArgs& args) {
  const int rc =
      SimulateInto(args.paths.output, args.simulation, args.paths.Format(), args.paths.overwrite, "simulate");
  if (rc == 0 && !args.quiet) std::cerr << "wrote " << args.paths.output << "/{input,reference}\n";
  return rc;
}

}  // namespace

Command AddSimulate(CLI::App* plucker) {
  CLI::App* sub =
      plucker->add_subcommand("simulate", "write a synthetic scene as DIR/input and DIR/reference model directories");
  sub->footer(
      "Writes OUTPUT/input (noisy observations, perturbed points; line tracks to triangulate) and\n"
      "OUTPUT/reference (ground truth) as plucker model directories.");
  auto args = std::make_shared<SimulateArgs>();
  AddModelOutputOptions(sub, &args->paths, /*output_required=*/true,
                        "the directory for OUTPUT/input and OUTPUT/reference");
  AddSimulationOptions(sub, &args->simulation);
  AddQuietFlag(sub, &args->quiet);
  return {sub, [args] { return Simulate(*args); }};
}

}  // namespace plucker::cli
