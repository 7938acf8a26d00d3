#pragma once

// The input and output rules every step that reads a model and writes one follows (CLI, Python, the
// cluster runner): inputs are never written; an output is empty or absent unless overwrite is asked
// for; every input is read and checked before any work; the output directory appears as one unit.
// Each returns a Status whose message names the file, directory or element at fault.

#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace steps {

// An output directory: not one of `inputs`, inside one or aliasing one (output_rule.h), and empty or
// absent unless `overwrite`. The messages name the option (--output) as the user gave it.
Status CheckOutputDirectory(const std::string& output, const std::vector<std::string>& inputs, bool overwrite);

// A single output file (export, render, evaluate --json), given by `option`: not an input, inside one or
// aliasing one (output_rule.h), not a directory, and absent unless `overwrite`.
Status CheckOutputFile(const std::string& option, const std::string& output, const std::vector<std::string>& inputs,
                       bool overwrite);

// Creates a directory and its parents.
Status MakeDirectories(const std::string& path);

// An images folder that is there and is a directory (each image is read later; one that is missing or
// broken is named and skipped then).
Status CheckImagesDirectory(const std::string& dir);

// A model directory read for a step that writes a model: the model and its image_maps.txt, checked so
// that nothing is computed from an input that cannot be used: the image maps name images of the model;
// the output format can hold the model (colmap::CheckWritable); for kComputation, the values can be
// computed with (colmap::CheckModelForComputation). Messages of the model checks are prefixed by `dir`.
struct ModelInput {
  colmap::Reconstruction model;
  colmap::ImageMaps maps;
};
enum class InputChecks { kFormat, kComputation };
Status ReadInput(const std::string& dir, InputChecks checks, colmap::ModelFormat output_format, ModelInput* input);

// lines2D_descriptors.bin beside a model, read against its lines2D: `*found` says whether the file is
// there; an error when it is there but does not read or does not describe exactly the model's segments.
Status ReadLineDescriptors(const std::string& dir, const colmap::Reconstruction& model,
                           colmap::LineDescriptors* descriptors, bool* found);

// The files beside a model that describe its 2D segments and stay true while the segments do:
// lines2D_descriptors.bin (each segment's appearance) and line_matches.txt (the pairwise matches the
// tracks were built from). A step that keeps the segments (convert, triangulate, refine, run on a model
// with line tracks) reads them with the model and writes them into its output unchanged, so that its
// output can be matched or mapped again; a step that replaces the segments or the matches writes its
// own. Absent files are no error; a file that is there but does not read, or names segments the model
// does not have, is refused (naming it) before any work.
struct SegmentCompanions {
  bool has_descriptors = false;
  colmap::LineDescriptors descriptors;
  std::vector<colmap::FileContents> files;  // line_matches.txt, byte for byte

  const colmap::LineDescriptors* Descriptors() const { return has_descriptors ? &descriptors : nullptr; }
};
Status ReadSegmentCompanions(const std::string& dir, const colmap::Reconstruction& model,
                             SegmentCompanions* companions);

// The model directory as one unit (colmap::WriteModel): the model, its image maps (when any),
// lines2D_descriptors.bin (with `descriptors`) and `extra_files` appear together or not at all.
Status WriteModel(const std::string& dir, const colmap::Reconstruction& model, colmap::ModelFormat format,
                  const colmap::ImageMaps& maps = {}, const std::vector<colmap::FileContents>& extra_files = {},
                  const colmap::LineDescriptors* descriptors = nullptr);

// The reference model beside an input model directory: <input>/../reference, if it is a directory; "".
std::string ReferenceBeside(const std::string& input);

}  // namespace steps
}  // namespace plucker
