#include "plucker/steps/model_io.h"

#include <filesystem>

#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/colmap/scene/model_checks.h"
#include "plucker/steps/output_rule.h"

namespace plucker {
namespace steps {

namespace fs = std::filesystem;

Status CheckOutputDirectory(const std::string& output, const std::vector<std::string>& inputs, bool overwrite) {
  if (Status status = CheckOutputIsNotInput("--output", output, inputs); !status.ok()) return status;
  std::error_code ec;
  if (fs::exists(output, ec)) {
    if (!fs::is_directory(output, ec)) return Status::Error("--output " + output + " exists and is not a directory");
    if (!fs::is_empty(output, ec) && !overwrite) {
      return Status::Error("--output " + output +
                           " is not empty (pass --overwrite to replace it; files plucker did not write are kept)");
    }
  }
  return Status::Ok();
}

Status CheckOutputFile(const std::string& option, const std::string& output, const std::vector<std::string>& inputs,
                       bool overwrite) {
  if (Status status = CheckOutputIsNotInput(option, output, inputs); !status.ok()) return status;
  std::error_code ec;
  if (fs::is_directory(output, ec)) return Status::Error(option + " " + output + " is a directory; give a file name");
  if (fs::exists(output, ec) && !overwrite)
    return Status::Error(option + " " + output + " exists (pass --overwrite to replace it)");
  return Status::Ok();
}

Status MakeDirectories(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) return Status::Error("cannot create directory " + path + ": " + ec.message());
  return Status::Ok();
}

Status CheckImagesDirectory(const std::string& dir) {
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return Status::Ok();
  return Status::Error(
      dir +
      (fs::exists(dir, ec) ? ": the images directory is not a directory" : ": the images directory does not exist") +
      " (--images)");
}

Status ReadInput(const std::string& dir, InputChecks checks, colmap::ModelFormat output_format, ModelInput* input) {
  Status status = colmap::ReadModel(dir, &input->model);
  if (!status.ok()) return status;
  status = colmap::ReadImageMaps(dir, input->model, &input->maps);
  if (status.ok() && checks == InputChecks::kComputation) status = colmap::CheckModelForComputation(input->model);
  if (status.ok()) status = colmap::CheckWritable(input->model, output_format);
  if (status.ok()) return status;
  // The readers' messages name their file already; the model checks name an element of `dir`.
  const bool names_file = status.message().rfind(dir, 0) == 0;
  return names_file ? status : Status::Error(dir + ": " + status.message());
}

Status ReadLineDescriptors(const std::string& dir, const colmap::Reconstruction& model,
                           colmap::LineDescriptors* descriptors, bool* found) {
  const std::string path = dir + "/" + colmap::kLineDescriptorsFileName;
  std::error_code ec;
  *found = fs::exists(path, ec);
  if (!*found) return Status::Ok();
  return colmap::ReadLineDescriptorsBinary(path, model, descriptors);
}

Status ReadSegmentCompanions(const std::string& dir, const colmap::Reconstruction& model,
                             SegmentCompanions* companions) {
  *companions = SegmentCompanions();
  if (Status status = ReadLineDescriptors(dir, model, &companions->descriptors, &companions->has_descriptors);
      !status.ok())
    return status;
  const std::string path = dir + "/" + colmap::kLineMatchesFileName;
  std::error_code ec;
  if (!fs::exists(path, ec)) return Status::Ok();
  colmap::LineMatches matches;  // read to check it against the model; carried as the bytes it has
  if (Status status = colmap::ReadLineMatches(path, model, &matches); !status.ok()) return status;
  std::string bytes;
  if (Status status = colmap::ReadWholeFile(path, &bytes); !status.ok()) return status;
  companions->files.push_back({colmap::kLineMatchesFileName, std::move(bytes)});
  return Status::Ok();
}

Status WriteModel(const std::string& dir, const colmap::Reconstruction& model, colmap::ModelFormat format,
                  const colmap::ImageMaps& maps, const std::vector<colmap::FileContents>& extra_files,
                  const colmap::LineDescriptors* descriptors) {
  std::vector<colmap::FileContents> files = extra_files;
  if (!maps.empty()) files.push_back({colmap::kImageMapsFileName, colmap::ImageMapsText(maps)});
  return colmap::WriteModel(dir, model, format, descriptors, files);
}

std::string ReferenceBeside(const std::string& input) {
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(input), ec).lexically_normal();
  if (!dir.has_filename()) dir = dir.parent_path();  // "sim/input/" → "sim/input"
  const fs::path sibling = dir.parent_path() / "reference";
  return fs::is_directory(sibling, ec) ? sibling.string() : "";
}

}  // namespace steps
}  // namespace plucker
