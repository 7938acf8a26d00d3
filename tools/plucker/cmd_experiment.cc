// `plucker experiment`: the simulated experiment of Wu et al. (2015), Section 6.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "model_pipeline.h"
#include "option_checks.h"
#include "options_quiet.h"
#include "plucker/colmap/io/atomic_file.h"
#include "plucker/sim/line_experiment.h"
#include "svg_plot.h"

namespace plucker::cli {

namespace {

struct ExperimentArgs {
  std::string output = "plucker_experiment";
  LineExperimentOptions options;
  bool quiet = false;
};

struct Figure {
  std::string name;
  std::vector<int> views;
  std::vector<double> sigmas;
  bool by_views;  // x axis: views (true) or sigma (false)
};

std::string Scientific(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.4e", value);
  return buffer;
}

// One SVG per error measure, one series per method.
bool WriteFigurePlots(const std::string& dir, const Figure& figure, const LineExperimentResult& result,
                      const std::vector<std::string>& methods, std::string* error) {
  struct Measure {
    const char* file;
    const char* label;
    double LineExperimentRow::*field;
  };
  const Measure measures[] = {{"3d_error", "RMS 3D error d_QR (rad)", &LineExperimentRow::rms_qr},
                              {"algebraic_error", "RMS algebraic error", &LineExperimentRow::rms_algebraic},
                              {"orthogonal_error", "RMS orthogonal error d_o (rad)", &LineExperimentRow::rms_orth}};
  for (const Measure& measure : measures) {
    std::vector<PlotSeries> series;
    for (const std::string& method : methods) {
      PlotSeries s;
      s.name = method;
      for (const LineExperimentRow& row : result.rows) {
        if (row.method != method) continue;
        s.x.push_back(figure.by_views ? row.views : row.sigma);
        s.y.push_back(row.*measure.field);
      }
      series.push_back(s);
    }
    const std::string svg =
        RenderLinePlot(figure.name + ": " + measure.label, figure.by_views ? "number of views" : "noise sigma (px)",
                       measure.label, series);
    const Status status = colmap::WriteFilesAtomically({{dir + "/" + figure.name + "_" + measure.file + ".svg", svg}});
    if (!status.ok()) return *error = status.message(), false;
  }
  return true;
}

int Experiment(const ExperimentArgs& args) {
  const char* command = "experiment";
  const std::string& dir = args.output;
  const LineExperimentOptions& options = args.options;
  std::string error;
  if (!MakeDirectories(dir, &error)) {
    std::cerr << "plucker " << command << ": " << error << "\n";
    return 1;
  }
  const std::vector<Figure> figures = {{"fig6", {6}, {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}, false},
                                       {"fig7", {4, 6, 8, 10, 12}, {1.5}, true}};
  std::ostringstream csv;
  csv << "figure,views,sigma_px,method,lines,failures,rms_qr,rms_algebraic,rms_orth\n";
  std::cout << "figure views sigma method   lines  rms_d_QR     rms_alg      rms_d_o\n";
  bool expectations_hold = true;
  for (const Figure& figure : figures) {
    if (!args.quiet) std::cerr << "experiment: " << figure.name << " ...\n";
    const LineExperimentResult result = RunLineExperiment(figure.views, figure.sigmas, options);
    for (const LineExperimentRow& row : result.rows) {
      csv << figure.name << "," << row.views << "," << row.sigma << "," << row.method << "," << row.lines << ","
          << row.failures << "," << Scientific(row.rms_qr) << "," << Scientific(row.rms_algebraic) << ","
          << Scientific(row.rms_orth) << "\n";
      std::printf("%-6s %5d %5.1f %-6s %6d  %.4e  %.4e  %.4e\n", figure.name.c_str(), row.views, row.sigma,
                  row.method.c_str(), row.lines, row.rms_qr, row.rms_algebraic, row.rms_orth);
    }
    for (const LineExperimentComparison& c : result.comparisons) {
      std::printf(
          "%-6s %5d %5.1f  OPTa cost <= LINa cost: %d/%d   OPTa d_QR < LINa d_QR: %d/%d   "
          "max d_QR(LIN, LINa): %.1e\n",
          figure.name.c_str(), c.views, c.sigma, c.opta_cost_not_above_lina, c.lines, c.opta_qr_below_lina, c.lines,
          c.max_lin_lina_qr);
      expectations_hold = expectations_hold && c.opta_cost_not_above_lina == c.lines;
    }
    if (!WriteFigurePlots(dir, figure, result, options.methods, &error)) {
      std::cerr << "plucker " << command << ": " << error << "\n";
      return 1;
    }
  }
  const Status status = colmap::WriteFilesAtomically({{dir + "/experiment.csv", csv.str()}});
  if (!status.ok()) {
    std::cerr << "plucker " << command << ": " << status.message() << "\n";
    return 1;
  }
  std::cout << "wrote " << dir << "/experiment.csv and " << dir << "/fig{6,7}_*.svg\n";
  if (!expectations_hold) std::cout << "WARNING: OPTa cost exceeded LINa's in some trial\n";
  return 0;
}

}  // namespace

Command AddExperiment(CLI::App* plucker) {
  CLI::App* sub = plucker->add_subcommand("experiment",
                                          "Wu et al. (2015) Section 6: LIN / LINa / OPTa against noise and view count");
  sub->footer(
      "Reproduces Wu et al. (2015), Section 6: 8 lines on two orthogonal planes, 1024x1024 images,\n"
      "20 noisy points per segment. Fig. 6: 6 views, sigma = 0 ... 3 px in steps of 0.5.\n"
      "Fig. 7: 4 ... 12 views in steps of 2 at sigma = 1.5 px. Methods LIN, LINa, OPTa.\n"
      "Writes DIR/experiment.csv and DIR/fig6_*.svg, DIR/fig7_*.svg and prints the table.");
  auto args = std::make_shared<ExperimentArgs>();
  sub->add_option("--output", args->output, "the directory for the CSV and the plots (created if absent)")
      ->type_name("DIR");
  sub->add_option("--trials", args->options.trials, "independent trials per configuration")
      ->type_name("N")
      ->check(IntegerInRange(1, 1000000));
  sub->add_option("--seed", args->options.seed, "random seed")->type_name("S")->check(UnsignedInteger());
  AddQuietFlag(sub, &args->quiet, "(prints only the table)");
  return {sub, [args] { return Experiment(*args); }};
}

}  // namespace plucker::cli
