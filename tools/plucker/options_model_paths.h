#pragma once

// The model-directory options shared by the subcommands that read and write models: --input DIR,
// --output DIR, --format txt|bin, --overwrite. The output policy (model_pipeline.h,
// CheckOutputDirectory) is applied after parsing, by ApplyOutputPolicy.
#include <string>
#include <vector>

#include "plucker/colmap/io/directory_lock.h"
#include "plucker/colmap/io/reconstruction_io.h"

namespace CLI {
class App;
}

namespace plucker::cli {

struct ModelPathOptions {
  std::string input;  // empty for the subcommands that read no model (simulate, demo)
  std::string output;
  std::string format = "txt";  // checked at parse time: txt or bin
  bool overwrite = false;

  colmap::ModelFormat Format() const;
};

enum class FormatOption { kOptional, kRequired };

// --input (required) and AddModelOutputOptions with a required --output.
void AddModelPathOptions(CLI::App* app, ModelPathOptions* paths, FormatOption format = FormatOption::kOptional,
                         const std::string& output_description = "the output model directory");
// --output, --format and --overwrite. `output_description` says what is written there.
void AddModelOutputOptions(CLI::App* app, ModelPathOptions* paths, bool output_required,
                           const std::string& output_description, FormatOption format = FormatOption::kOptional);

// Locks paths.output (held by `lock` until it goes out of scope: a second writer is refused) and
// applies the output policy for it against paths.input and `other_inputs` (e.g. --images); 0, or 1 with
// the message printed.
int ApplyOutputPolicy(const ModelPathOptions& paths, const char* command, colmap::DirectoryLock* lock,
                      const std::vector<std::string>& other_inputs = {});

}  // namespace plucker::cli
