// libFuzzer harness: the Oxford VGG files. The first byte picks one file of a small valid set
// (tests/support/vgg_test_set.h), the rest replaces its contents; the set is read (ReadVggDataset) and,
// if that succeeds, imported (ImportVgg), whose models must then be valid.
#include <algorithm>
#include <fstream>

#include "fuzz_support.h"
#include "plucker/colmap/scene/model_checks.h"
#include "plucker/vgg/vgg_import.h"
#include "support/vgg_test_set.h"

namespace {

namespace fs = std::filesystem;

// The set's files, in a fixed order (sorted relative paths), with their original contents.
struct VggSet {
  std::string dir;
  std::vector<std::pair<std::string, std::string>> files;
};

const VggSet& Set() {
  static const VggSet set = [] {
    VggSet made;
    made.dir = plucker::fuzz::ScratchDirectory() + "/vgg";
    std::string error;
    if (!plucker::vgg::WriteVggDataset(made.dir, plucker::vgg::testing::MakeSyntheticVggSet(), &error)) std::abort();
    // A PGM header, so that image sizes are parsed too.
    fs::create_directories(made.dir + "/images");
    std::ofstream(made.dir + "/images/toy.000.pgm") << "P5\n320 240\n255\n";
    for (const auto& entry : fs::recursive_directory_iterator(made.dir)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path(), std::ios::binary);
      std::string contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      made.files.emplace_back(entry.path().lexically_relative(made.dir).string(), contents);
    }
    std::sort(made.files.begin(), made.files.end());
    return made;
  }();
  return set;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plucker;
  if (size == 0) return 0;
  const VggSet& set = Set();
  const auto& [name, original] = set.files[data[0] % set.files.size()];
  const std::string path = set.dir + "/" + name;
  const std::string directory = fs::path(path).parent_path().string();
  fuzz::WriteFile(fs::path(name).filename().string(), data + 1, size - 1, directory);
  std::string error;
  const auto dataset = vgg::ReadVggDataset(set.dir, &error);
  if (dataset) {
    vgg::VggImport imported;
    if (vgg::ImportVgg(*dataset, &imported, &error)) {
      // An import that succeeds gives models that can be written (no NaN reaches a file).
      fuzz::Require(colmap::ValidateReconstruction(imported.input).ok(), "imported input model is valid");
      fuzz::Require(colmap::ValidateReconstruction(imported.reference).ok(), "imported reference model is valid");
      (void)colmap::CheckModelForComputation(imported.input);
    }
  }
  fuzz::WriteFile(fs::path(name).filename().string(), original, directory);  // restore
  return 0;
}
