#pragma once

// The simulated scene's options, shared by `simulate` and `demo`: --scene, --views, --lines, --points,
// --noise, --pose-noise, --pose-shift, --point-noise, --camera, --cameras, --width, --height, --focal,
// --max-track-length, --seed, bound to simulation::SimulationOptions (whose defaults are
// the ones shown). This is the one place they are declared: a new simulation option goes here.
// Ranges beyond the type (e.g. 2...1000 views) are checked by simulation::SimulateModels, whose message
// names the option.
#include "plucker/simulation/model_simulation.h"

namespace CLI {
class App;
}

namespace plucker::cli {

void AddSimulationOptions(CLI::App* app, simulation::SimulationOptions* options);

}  // namespace plucker::cli
