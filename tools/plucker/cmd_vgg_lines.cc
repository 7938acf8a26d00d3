// `plucker vgg-lines`: LIN / LINa / OPTa on an Oxford VGG multiview set.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "option_checks.h"
#include "options_quiet.h"
#include "plucker/triangulation/line_triangulators.h"
#include "plucker/vgg/vgg_line_report.h"

namespace plucker::cli {

namespace {

struct VggLinesArgs {
  std::string input;
  std::vector<std::string> methods = {"lin", "lina", "opta"};
  bool quiet = false;
};

int VggLines(const VggLinesArgs& args) {
  std::string error;
  const auto data = vgg::ReadVggDataset(args.input, &error);
  if (!data) {
    std::cerr << "plucker vgg-lines: " << error << "\n";
    return 1;
  }
  std::printf("%s: %zu views, %zu line tracks\nmethod      tracks failed  rms_px\n", data->prefix.c_str(),
              data->views.size(), data->line_tracks.size());
  for (const vgg::LineReportRow& row : vgg::ReportLineReprojection(*data, args.methods)) {
    std::printf("%-10s %7d %6d  %.4f\n", row.method.c_str(), row.tracks, row.failed, row.rms_px);
  }
  return 0;
}

}  // namespace

Command AddVggLines(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand(
      "vgg-lines", "LIN / LINa / OPTa on an Oxford VGG multiview set (reprojection error per method)");
  sub->footer(
      "Triangulates every line track of the VGG set in --input (which holds 2D/ and 3D/) seen in at least\n"
      "two views, and prints the RMS distance (pixels) from the observed segment endpoints to the\n"
      "reprojected lines per method, with VGG's own reference lines for comparison.");
  auto args = std::make_shared<VggLinesArgs>();
  sub->add_option("--input", args->input, "the VGG set (a directory holding 2D/ and 3D/)")
      ->required()
      ->type_name("DIR");
  sub->add_option("--methods", args->methods, "the line methods to compare, comma-separated")
      ->type_name("METHOD,...")
      ->delimiter(',')
      ->check(MethodName("line triangulation method", LineTriangulatorNames()));
  AddQuietFlag(sub, &args->quiet, "(vgg-lines prints none)");
  return {sub, [args] { return VggLines(*args); }};
}

}  // namespace plucker::cli
