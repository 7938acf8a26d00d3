#pragma once

// A plucker model directory: a COLMAP sparse model (cameras, images, points3D as .txt or .bin) plus
// lines2D.txt and lines3D.txt beside it (see line_io_text.h).
//
// Reading prefers the binary files when all three are present (as COLMAP does), else the text files;
// the line files are optional. rigs.* / frames.* (COLMAP 4.x) are not read: COLMAP 4.x writes in
// images.* the same cam_from_world poses that its frames imply, and plucker takes the poses from there.
// Reading never writes anything.
//
// Writing validates the model first (ValidateReconstruction), then writes the three model files in the
// chosen format plus both line files, each to a temporary file in the directory that is renamed into
// place only when all are complete. It also deletes, before the renames, files that would contradict
// the new ones: the model files of the other format (COLMAP would read stale .bin over new .txt) and
// COLMAP 4.x's rigs.{txt,bin} and frames.{txt,bin} (COLMAP 4.x takes image poses from frames.*).
// plucker writes no rig or frame files: without them COLMAP 4.x builds one trivial rig per camera and
// one frame per image from images.*, which is exactly the model plucker wrote.
// With `descriptors`, lines2D_descriptors.bin (line_descriptors_io.h) is written in the same batch;
// without, a lines2D_descriptors.bin in the directory is deleted as stale (it describes the segments of
// a lines2D.txt that is being replaced).

#include <string>

#include "plucker/colmap/scene/line_descriptor.h"
#include "plucker/colmap/scene/reconstruction.h"
#include "plucker/colmap/status.h"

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
// Creates `directory` if needed.
Status WriteModel(const std::string& directory, const Reconstruction& reconstruction, ModelFormat format,
                  const LineDescriptors* descriptors = nullptr);

}  // namespace colmap
}  // namespace plucker
