#pragma once

// What the model subcommands (simulate, triangulate, evaluate, convert, run, demo) print around the
// library's steps (plugins/steps: the input/output rules of model_io.h, Triangulate, Refine, Run): each
// "...OrSay" calls one and prints its message as "plucker COMMAND: message". Their options are declared
// in options_*.h.
#include <optional>
#include <string>

#include <vector>

#include "plucker/ceres/bundle_adjuster.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/directory_lock.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/evaluation/model_evaluation.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/steps/model_io.h"
#include "plucker/steps/refine.h"
#include "plucker/steps/triangulate.h"

namespace plucker::cli {

// Output policy (steps::CheckOutputDirectory): `output` is not one of `inputs`, inside one or aliasing one
// (inputs are never written), and is empty or absent unless `overwrite`. False with a message otherwise.
bool CheckOutputDirectory(const std::string& output, const std::vector<std::string>& inputs, bool overwrite,
                          std::string* error);

// The lock on an output directory (colmap::DirectoryLock): taken before the output policy is checked and
// held until the subcommand returns, so that a second plucker writing the same --output is refused with
// a message instead of replacing (or mixing with) the first one's result. False with the message printed.
bool LockOutputOrSay(const std::string& output, colmap::DirectoryLock* lock, const char* command);

// Output policy for a single file given by `option` (export, render, evaluate --json;
// steps::CheckOutputFile): not an input, inside one or aliasing one, not a directory, and absent unless
// `overwrite`.
bool CheckOutputFile(const std::string& option, const std::string& output, const std::vector<std::string>& inputs,
                     bool overwrite, std::string* error);

// Creates a directory (and parents). Returns false with a message naming it on failure.
bool MakeDirectories(const std::string& path, std::string* error);

bool ReadModelOrSay(const std::string& dir, colmap::Reconstruction* model, const char* command);

// An images folder (--images) that is there and a directory, checked before any work. False with the
// message printed. (Each image is read later; one that is missing or broken is named and skipped.)
bool CheckImagesDirectoryOrSay(const std::string& dir, const char* command);

// A model directory read for a subcommand that writes a model: the model and its image_maps.txt, all
// checked before any work starts, so that nothing is computed (or written) from an input that cannot
// be used: the image maps name images of the model and have exactly their fields; the output format can
// hold the model (colmap::CheckWritable: e.g. image names with spaces need --format bin); and, for
// kComputation, the values can be computed with (colmap::CheckModelForComputation: usable intrinsics,
// coordinates in range). False with the message, naming the file or element, printed.
using steps::InputChecks;
using steps::ModelInput;
bool ReadInputOrSay(const std::string& dir, InputChecks checks, colmap::ModelFormat output_format, ModelInput* input,
                    const char* command);

// Writes the model directory as one unit (colmap::WriteModel): the model, its image maps (when any),
// lines2D_descriptors.bin (with `descriptors`) and `extra_files` (e.g. evaluation.json,
// line_matches.txt) appear together or not at all.
bool WriteModelOrSay(const std::string& dir, const colmap::Reconstruction& model, colmap::ModelFormat format,
                     const char* command, const colmap::ImageMaps& maps = {},
                     const std::vector<colmap::FileContents>& extra_files = {},
                     const colmap::LineDescriptors* descriptors = nullptr);
// The segments' companions beside a model (steps::ReadSegmentCompanions: lines2D_descriptors.bin,
// line_matches.txt), read for a subcommand that keeps the segments and carries them into its output.
// False with the message, naming the file, printed.
bool ReadSegmentCompanionsOrSay(const std::string& dir, const colmap::Reconstruction& model,
                                steps::SegmentCompanions* companions, const char* command);
// lines2D_descriptors.bin beside a model (read after the model, against its lines2D): `*found` says
// whether the file is there; false (message printed, naming the file) when it is there but does not read
// or does not describe exactly the model's segments.
bool ReadLineDescriptorsOrSay(const std::string& dir, const colmap::Reconstruction& model,
                              colmap::LineDescriptors* descriptors, bool* found, const char* command);

// Progress of a step on stderr, "stage done/total elapsed", one line per stage (AsStageProgress starts a
// new line for each new stage): redrawn in place on a terminal; in a log file (not a terminal) a line
// when each stage ends and every 10 s while it runs, never a carriage return. Silent when quiet.
class Progress {
 public:
  explicit Progress(bool quiet);
  void Update(const std::string& stage, int done, int total);
  void Done();
  steps::StageProgress AsStageProgress();

 private:
  bool quiet_;
  bool terminal_;  // stderr is a terminal: one line redrawn with \r; else whole lines (a log file)
  double start_;
  double last_line_;  // when the last whole line was written (or the stage began)
  bool shown_ = false;
  std::string stage_;
};

struct TriangulateOptions : steps::TriangulateOptions {
  bool quiet = false;
};
// steps::Triangulate with a progress line; prints each skipped track and what was done differently
// (degenerate tracks, solutions through camera centres, repeated images, two-view pairs), then the
// summary. False (with the message printed) for an unknown method.
bool TriangulateStep(const TriangulateOptions& options, colmap::Reconstruction* model, const char* command);
// What TriangulateStep prints after the step.
void PrintTriangulation(const steps::TriangulateReport& report, bool quiet, const char* command);

// steps::Refine with a progress line; prints the unobservable points and lines and the summary. False
// (message printed) if it refused or failed.
bool RefineStep(const BundleAdjustmentOptions& options, const std::optional<model::ObservationFilterOptions>& filter,
                bool quiet, colmap::Reconstruction* model, const char* command);
void PrintRefinement(const steps::RefineReport& report, bool quiet, const char* command);

// Simulates into DIR/input and DIR/reference under the output policy; returns the exit code. Takes the
// lock on DIR for the time it writes, unless the caller holds it already (`held`, e.g. demo, which
// writes DIR/output next).
int SimulateInto(const std::string& dir, const simulation::SimulationOptions& options, colmap::ModelFormat format,
                 bool overwrite, const char* command, const colmap::DirectoryLock* held = nullptr);

void PrintEvaluation(const evaluation::ModelEvaluation& evaluation);
// The evaluation's camera line alone ("  cameras N of M matched by name: centre RMS ...").
void PrintCameraErrors(const evaluation::ModelEvaluation& evaluation);

using steps::ReferenceBeside;

}  // namespace plucker::cli
