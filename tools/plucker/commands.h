#pragma once

namespace plucker::cli {

// Each subcommand takes the arguments after its name and returns the process exit code.
int RunExperiment(int argc, char** argv);
int RunDemo(int argc, char** argv);
int RunVggLines(int argc, char** argv);
int RunSimulate(int argc, char** argv);
int RunTriangulate(int argc, char** argv);
int RunEvaluate(int argc, char** argv);
int RunConvert(int argc, char** argv);
int RunRun(int argc, char** argv);
int RunImportVgg(int argc, char** argv);
int RunVggPoints(int argc, char** argv);
int RunOverlay(int argc, char** argv);
int RunRefine(int argc, char** argv);

}  // namespace plucker::cli
