#include "options_triangulation.h"

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "model_pipeline.h"
#include "option_checks.h"
#include "plucker/ceres/line_ml.h"
#include "plucker/triangulation/point_triangulators.h"

namespace plucker::cli {

void AddTriangulationOptions(CLI::App* app, TriangulateOptions* options) {
  const char* group = "Triangulation";
  app->add_option("--lines", options->line_method,
                  "line method: ml = maximum likelihood from the optimal algebraic line OPTa")
      ->type_name("METHOD")
      ->check(MethodName("line triangulation method", LineTriangulatorNamesWithCeres()))
      ->group(group);
  std::vector<std::string> point_methods = {"none"};
  for (const std::string& name : PointTriangulatorNames()) point_methods.push_back(name);
  app->add_option("--points", options->point_method,
                  "point method: trifocal = the optimal correction of Kanatani et al.; none keeps the input points")
      ->type_name("METHOD")
      ->check(MethodName("point triangulation method", point_methods))
      ->group(group);
  AddLineDegeneracyOption(app, &options->line_options);
}

void AddLineDegeneracyOption(CLI::App* app, LineTriangulationOptions* options) {
  app->add_option("--min-line-plane-angle", options->min_plane_angle_deg,
                  "a line track is degenerate (named and skipped) unless two of its views' back-projected planes "
                  "are at least this far apart (e.g. a line coplanar with a straight camera path)")
      ->type_name("DEG")
      ->check(FiniteAtLeast(0.0))
      ->capture_default_str()
      ->group("Triangulation");
}

}  // namespace plucker::cli
