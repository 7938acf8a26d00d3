#pragma once

namespace plucker::cli {

// Each subcommand takes the arguments after its name and returns the process exit code.
int RunExperiment(int argc, char** argv);
int RunDemo(int argc, char** argv);
int RunVggLines(int argc, char** argv);
int RunTriangulate(int argc, char** argv);

}  // namespace plucker::cli
