// The `plucker` command line: a thin dispatcher over the subcommands in commands.h.
#include <cstring>
#include <iostream>
#include <string>

#include "commands.h"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

constexpr Subcommand kSubcommands[] = {
    {"demo", "the main job on an embedded default: simulate a scene, run the pipeline, evaluate",
     &plucker::cli::RunDemo},
    {"simulate", "write a synthetic scene as DIR/input and DIR/reference model directories",
     &plucker::cli::RunSimulate},
    {"triangulate", "triangulate every point and line track of a model (--points, --lines)",
     &plucker::cli::RunTriangulate},
    {"refine", "bundle adjustment of points, lines (and optionally poses, intrinsics) with Ceres",
     &plucker::cli::RunRefine},
    {"run", "the pipeline: triangulate, refine, then evaluate against a reference beside the input",
     &plucker::cli::RunRun},
    {"evaluate", "compare an estimated model with a reference (line metrics, point errors, reprojection)",
     &plucker::cli::RunEvaluate},
    {"import-vgg", "an Oxford VGG multiview set as DIR/input and DIR/reference model directories",
     &plucker::cli::RunImportVgg},
    {"overlay", "draw observed and reprojected lines and points over the model's images (PNG)",
     &plucker::cli::RunOverlay},
    {"convert", "rewrite a model directory as txt or bin", &plucker::cli::RunConvert},
    {"experiment", "Wu et al. (2015) Section 6: LIN / LINa / OPTa against noise and view count",
     &plucker::cli::RunExperiment},
    {"vgg-lines", "LIN / LINa / OPTa on an Oxford VGG multiview set (reprojection error per method)",
     &plucker::cli::RunVggLines},
    {"vgg-points", "point triangulation of a VGG set (--points trifocal|dlt|two-view|ml|trifocal-dense)",
     &plucker::cli::RunVggPoints},
};

void PrintUsage(std::ostream& out) {
  out << "usage: plucker <subcommand> [options]   (plucker <subcommand> --help for its options)\n\n";
  for (const Subcommand& s : kSubcommands) {
    const std::string name = s.name;
    out << "  " << name << std::string(name.size() < 13 ? 13 - name.size() : 1, ' ') << s.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    PrintUsage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  for (const Subcommand& s : kSubcommands) {
    if (std::strcmp(argv[1], s.name) == 0) return s.run(argc - 2, argv + 2);
  }
  std::cerr << "plucker: unknown subcommand '" << argv[1] << "'\n";
  PrintUsage(std::cerr);
  return 2;
}
