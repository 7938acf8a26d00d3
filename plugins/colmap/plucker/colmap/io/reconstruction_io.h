#pragma once

// A plucker model directory: a COLMAP sparse model (cameras, images, points3D as .txt or .bin) plus
// lines2D.txt and lines3D.txt beside it (see line_io_text.h), and lines2D_samples.txt when segments have
// edge samples (segment_samples_text.h).
//
// Reading prefers the binary files when all three are present (as COLMAP does), else the text files;
// the line files are optional. rigs.* / frames.* (COLMAP 4.x) are not read: COLMAP 4.x writes in
// images.* the same cam_from_world poses that its frames imply, and plucker takes the poses from there.
// Reading never writes anything.
//
// Writing checks the model first (CheckWritable), then writes the whole directory as one unit
// (atomic_directory.h): the three model files in the chosen format, both line files and any extra files
// of the caller (image_maps.txt, evaluation.json, ...) go into a temporary sibling directory that
// replaces the directory atomically, so a reader sees the old model or the complete new one, never a
// mix. Files that would contradict the new ones do not survive: the model files of the other format
// (COLMAP would read stale .bin over new .txt), COLMAP 4.x's rigs.{txt,bin} and frames.{txt,bin}
// (COLMAP 4.x takes image poses from frames.*), and plucker's own companions the caller does not write
// again (kSupersededFiles). Other entries of the directory are kept.
// plucker writes no rig or frame files: without them COLMAP 4.x builds one trivial rig per camera and
// one frame per image from images.*, which is exactly the model plucker wrote.
// With `descriptors`, lines2D_descriptors.bin (line_descriptors_io.h) is part of the unit; without, a
// lines2D_descriptors.bin of the old directory does not survive (it describes the segments of a
// lines2D.txt that is being replaced). The same holds for line_matches.txt (line_matches_text.h), which
// callers pass as an extra file.

#include <string>
#include <vector>

#include "plucker/base/status.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"

namespace plucker {
namespace colmap {

enum class ModelFormat { kText, kBinary };

// "txt" or "bin" (the --format values). False for anything else.
bool ParseModelFormat(const std::string& name, ModelFormat* format);
const char* ModelFormatName(ModelFormat format);  // "txt" or "bin", also the file extension

struct ModelReadInfo {
  ModelFormat format = ModelFormat::kText;
  bool has_line_files = false;
  bool has_rig_or_frame_files = false;  // COLMAP 4.x rigs.* / frames.* were present (and ignored)
};

// Replaces `*reconstruction` on success; leaves it untouched on failure.
Status ReadModel(const std::string& directory, Reconstruction* reconstruction, ModelReadInfo* info = nullptr);

// What WriteModel checks before it writes anything: ValidateReconstruction, and what the format can hold
// — COLMAP's text layout separates fields by whitespace, so an image name with a space (readable from
// images.bin) can be written as binary only; the message names the image and says so.
Status CheckWritable(const Reconstruction& reconstruction, ModelFormat format);

// Companion files of a model directory that a rewrite replaces or drops (never keeps from the old one).
extern const std::vector<std::string> kSupersededFiles;

// Writes the model directory as one unit (see above), with lines2D_descriptors.bin when `descriptors`
// are given (refused, with nothing written, unless they describe exactly the model's segments) and
// `extra_files` (names relative to the directory) beside the model. Creates `directory` and its
// parents if needed.
Status WriteModel(const std::string& directory, const Reconstruction& reconstruction, ModelFormat format,
                  const LineDescriptors* descriptors = nullptr, const std::vector<FileContents>& extra_files = {});

}  // namespace colmap
}  // namespace plucker
