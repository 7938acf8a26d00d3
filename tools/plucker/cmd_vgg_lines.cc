// `plucker vgg-lines`: LIN / LINa / OPTa on an Oxford VGG multiview set.
#include <cstdio>
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "plucker/triangulation/line_triangulators.h"
#include "plucker/vgg/vgg_line_report.h"

namespace plucker::cli {

namespace {

const char kHelp[] =
    "usage: plucker vgg-lines --input DIR [--methods lin,lina,opta]\n"
    "\n"
    "Triangulates every line track of the VGG set in DIR (which holds 2D/ and 3D/) seen in at least\n"
    "two views, and prints the RMS distance (pixels) from the observed segment endpoints to the\n"
    "reprojected lines per method, with VGG's own reference lines for comparison.\n";

}  // namespace

int RunVggLines(int argc, char** argv) {
  Arguments args(argc, argv, {"input", "methods"}, {"help"});
  if (args.Has("help")) {
    std::cout << kHelp;
    return 0;
  }
  if (!args.ok() || !args.Has("input")) {
    std::cerr << "plucker vgg-lines: " << (args.ok() ? "--input is required" : args.error()) << "\n" << kHelp;
    return 2;
  }
  std::vector<std::string> methods;
  const std::string list = args.Get("methods", "lin,lina,opta");
  for (size_t start = 0; start <= list.size();) {
    const size_t comma = std::min(list.find(',', start), list.size());
    methods.push_back(list.substr(start, comma - start));
    start = comma + 1;
  }
  for (const std::string& m : methods) {
    if (!FindLineTriangulator(m)) {
      std::cerr << "plucker vgg-lines: unknown method '" << m << "'\n";
      return 2;
    }
  }
  std::string error;
  const auto data = vgg::ReadVggDataset(args.Get("input", ""), &error);
  if (!data) {
    std::cerr << "plucker vgg-lines: " << error << "\n";
    return 1;
  }
  std::printf("%s: %zu views, %zu line tracks\nmethod      tracks failed  rms_px\n", data->prefix.c_str(),
              data->views.size(), data->line_tracks.size());
  for (const vgg::LineReportRow& row : vgg::ReportLineReprojection(*data, methods)) {
    std::printf("%-10s %7d %6d  %.4f\n", row.method.c_str(), row.tracks, row.failed, row.rms_px);
  }
  return 0;
}

}  // namespace plucker::cli
