#include "options_model_paths.h"

#include <iostream>

#include <CLI/CLI.hpp>

#include "model_pipeline.h"
#include "option_checks.h"
#include "plucker/steps/output_rule.h"

namespace plucker::cli {

colmap::ModelFormat ModelPathOptions::Format() const {
  colmap::ModelFormat parsed = colmap::ModelFormat::kText;
  colmap::ParseModelFormat(format, &parsed);  // cannot fail: checked by OneOf at parse time
  return parsed;
}

void AddModelPathOptions(CLI::App* app, ModelPathOptions* paths, FormatOption format,
                         const std::string& output_description) {
  app->add_option("--input", paths->input, "the input directory (read, never written)")
      ->required()
      ->type_name("DIR")
      ->group("Model paths");
  AddModelOutputOptions(app, paths, /*output_required=*/true, output_description, format);
}

void AddModelOutputOptions(CLI::App* app, ModelPathOptions* paths, bool output_required,
                           const std::string& output_description, FormatOption format) {
  CLI::Option* output =
      app->add_option("--output", paths->output, output_description + "; must be empty or absent unless --overwrite");
  output->type_name("DIR")->group("Model paths");
  if (output_required) output->required();
  CLI::Option* format_option =
      app->add_option("--format", paths->format, "the COLMAP layout of the written models: text or binary");
  format_option->type_name("FORMAT")->check(OneOf({"txt", "bin"}))->group("Model paths");
  if (format == FormatOption::kRequired) format_option->required()->default_str("");
  app->add_flag("--overwrite", paths->overwrite,
                "replace a non-empty output directory (as a whole, atomically; files plucker did not write are kept)")
      ->group("Model paths");
}

int ApplyOutputPolicy(const ModelPathOptions& paths, const char* command, colmap::DirectoryLock* lock,
                      const std::vector<std::string>& other_inputs) {
  std::vector<std::string> inputs = other_inputs;
  inputs.push_back(paths.input);
  // The rule against writing an input first: the lock file is created beside the output, which must not
  // put it into an input either.
  if (const Status status = steps::CheckOutputIsNotInput("--output", paths.output, inputs); !status.ok()) {
    std::cerr << "plucker " << command << ": " << status.message() << "\n";
    return 1;
  }
  if (!LockOutputOrSay(paths.output, lock, command)) return 1;
  std::string error;
  if (!CheckOutputDirectory(paths.output, inputs, paths.overwrite, &error)) {
    std::cerr << "plucker " << command << ": " << error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace plucker::cli
