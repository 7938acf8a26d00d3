#pragma once

// Steps shared by the model subcommands (simulate, triangulate, evaluate, convert, run, demo): the
// output-directory policy, reading and writing models with messages, the triangulation and evaluation
// steps, and their printing. The numerical work lives in lib/ and plugins/; this is glue. Their
// options are declared in options_*.h.
#include <string>

#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/pipeline/model_evaluation.h"
#include "plucker/pipeline/model_simulation.h"
#include "plucker/colmap/io/reconstruction_io.h"

namespace plucker::cli {

// Output policy: `output` must not be `input` (inputs are never written) and must be empty or absent
// unless `overwrite`. Returns false with a message otherwise.
bool CheckOutputDirectory(const std::string& output, const std::string& input, bool overwrite, std::string* error);

// Output policy for a single file (export, render): not a directory, not one of the model files of
// the input directory `input` (inputs are never written), and absent unless `overwrite`.
bool CheckOutputFile(const std::string& output, const std::string& input, bool overwrite, std::string* error);

// Creates a directory (and parents). Returns false with a message naming it on failure.
bool MakeDirectories(const std::string& path, std::string* error);

bool ReadModelOrSay(const std::string& dir, colmap::Reconstruction* model, const char* command);
bool WriteModelOrSay(const std::string& dir, const colmap::Reconstruction& model, colmap::ModelFormat format,
                     const char* command);
// Copies image_maps.txt (see plucker/colmap/io/image_maps.h) from one model directory to another, if any.
bool CarryImageMaps(const std::string& from, const std::string& to, const char* command);
// lines2D_descriptors.bin beside a model (read after the model, against its lines2D): `*found` says
// whether the file is there; false (message printed, naming the file) when it is there but does not read
// or does not describe exactly the model's segments.
bool ReadLineDescriptorsOrSay(const std::string& dir, const colmap::Reconstruction& model,
                              colmap::LineDescriptors* descriptors, bool* found, const char* command);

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
  bool lines = true;  // false: leave the model's lines as they are (run, after building a line map)
  bool quiet = false;
};
// Triangulates the model's line tracks and points in place; prints a summary and each skipped track to
// stderr. False (with the message printed) for an unknown method.
bool TriangulateStep(const TriangulateOptions& options, colmap::Reconstruction* model, const char* command);

// Runs the bundle adjuster on the model in place with a one-line progress display; prints the summary
// and the unobservable points and lines. False (message printed) if it refused or failed.
bool RefineStep(const BundleAdjustmentOptions& options, bool quiet, colmap::Reconstruction* model, const char* command);

// Simulates into DIR/input and DIR/reference under the output policy; returns the exit code.
int SimulateInto(const std::string& dir, const pipeline::SimulationOptions& options, colmap::ModelFormat format,
                 bool overwrite, const char* command);

void PrintEvaluation(const pipeline::ModelEvaluation& evaluation);

// The reference model beside an input model directory: <input>/../reference, if it exists.
std::string ReferenceBeside(const std::string& input);

}  // namespace plucker::cli
