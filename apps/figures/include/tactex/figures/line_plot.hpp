// Line plots of several series against one variable (say, success rate against noise level,
// one series per policy), for campaign reports.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tactex/figures/figure_size.hpp"

namespace tactex::figures {

struct LineSeries {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
};

struct LinePlotFigure {
  std::string title;
  std::string x_label;  // with the unit, e.g. "depth noise σ (mm)"
  std::string y_label;
  std::vector<LineSeries> series;
  // The value axis range; unset: the data's range with a margin.
  std::optional<std::array<double, 2>> y_range;
};

// Writes `figure` as a PNG of `size`: each series a coloured line with its own marker at
// every point (in the order given), and a legend naming the series right of the plot. Throws
// std::invalid_argument naming the field for no series, a series without points, x and y of
// different lengths, a non-finite value, an empty or inverted y_range, or an unusable size or
// path.
void writeLinePlot(const LinePlotFigure& figure, const std::string& png_path,
                   const FigureSize& size = {1000, 620});

}  // namespace tactex::figures
