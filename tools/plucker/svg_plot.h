#pragma once

#include <string>
#include <vector>

namespace plucker::cli {

// A minimal SVG line chart: one polyline with markers per series, linear axes with ticks.
struct PlotSeries {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
};

std::string RenderLinePlot(const std::string& title, const std::string& x_label, const std::string& y_label,
                           const std::vector<PlotSeries>& series);

}  // namespace plucker::cli
