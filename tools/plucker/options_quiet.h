#pragma once

// --quiet, which every subcommand accepts (so that scripts can pass it to any of them). It silences
// the progress and status lines on stderr; results (stdout) and errors (stderr) still print.
namespace CLI {
class App;
}

namespace plucker::cli {

// `note`, when given, is appended to the description, e.g. "(evaluate prints no progress)".
void AddQuietFlag(CLI::App* app, bool* quiet, const char* note = nullptr);

}  // namespace plucker::cli
