#pragma once

// Steps shared by the model subcommands (simulate, triangulate, evaluate, convert, run, demo): the
// output-directory policy, reading and writing models with messages, the triangulation and evaluation
// steps, and their printing. The numerical work lives in lib/ and plugins/; this is glue.
#include <string>

#include "command_line.h"
#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/pipeline/model_evaluation.h"
#include "plucker/pipeline/model_simulation.h"
#include "plucker/colmap/io/reconstruction_io.h"

namespace plucker::cli {

// Output policy: `output` must not be `input` (inputs are never written) and must be empty or absent
// unless `overwrite`. Returns false with a message otherwise.
bool CheckOutputDirectory(const std::string& output, const std::string& input, bool overwrite, std::string* error);

// The --input / --output / --format / --overwrite part shared by the model subcommands: checks that
// both paths are given, parses the format (default txt unless `format_required`) and applies the
// output policy. Returns 0 when the command may go on, else its exit code with the message (and the
// help, for usage errors) printed: 2 for usage, 1 for the output policy.
struct ModelPaths {
  std::string input;
  std::string output;
  colmap::ModelFormat format = colmap::ModelFormat::kText;
};
int ParseModelPaths(const Arguments& args, const char* command, const char* help, ModelPaths* paths,
                    bool format_required = false);

bool ReadModelOrSay(const std::string& dir, colmap::Reconstruction* model, const char* command);
bool WriteModelOrSay(const std::string& dir, const colmap::Reconstruction& model, colmap::ModelFormat format,
                     const char* command);
// Copies image_maps.txt (see plucker/colmap/io/image_maps.h) from one model directory to another, if any.
bool CarryImageMaps(const std::string& from, const std::string& to, const char* command);

// One progress line on stderr, rewritten in place: "stage done/total elapsed". Silent when quiet.
class Progress {
 public:
  explicit Progress(bool quiet);
  void Update(const std::string& stage, int done, int total);
  void Done();

 private:
  bool quiet_;
  double start_;
  bool shown_ = false;
};

struct TriangulateOptions {
  std::string line_method = "ml";  // the best: maximum likelihood from OPTa (plugins/ceres)
  std::string point_method = "trifocal";  // "none": keep the input points
  bool quiet = false;
};
// Triangulates the model's line tracks and points in place; prints a summary and each skipped track to
// stderr. False (with the message printed) for an unknown method.
bool TriangulateStep(const TriangulateOptions& options, colmap::Reconstruction* model, const char* command);

// --refine-poses, --refine-intrinsics, --loss none|huber[:PX]|cauchy[:PX], --solver sparse_schur|
// iterative_schur, --threads N. Points and lines
// are always refined. False with the message printed on a bad value.
bool ParseRefineOptions(Arguments& args, BundleAdjustmentOptions* options, const char* command);
// Runs the bundle adjuster on the model in place with a one-line progress display; prints the summary
// and the unobservable points and lines. False (message printed) if it refused or failed.
bool RefineStep(const BundleAdjustmentOptions& options, bool quiet, colmap::Reconstruction* model, const char* command);

// simulate's options (--scene --views --lines --points --noise --pose-noise --camera --seed), shared with
// demo; false on a malformed value (args.error() says which).
bool ParseSimulationOptions(Arguments& args, pipeline::SimulationOptions* options);
// Simulates into DIR/input and DIR/reference under the output policy; returns the exit code.
int SimulateInto(const std::string& dir, const pipeline::SimulationOptions& options, colmap::ModelFormat format,
                 bool overwrite, const char* command);

void PrintEvaluation(const pipeline::ModelEvaluation& evaluation);
std::string EvaluationJson(const pipeline::ModelEvaluation& evaluation);

// The reference model beside an input model directory: <input>/../reference, if it exists.
std::string ReferenceBeside(const std::string& input);

}  // namespace plucker::cli
