// Box plots of one quantity per group (say, exploration steps per policy), for campaign
// reports.
#pragma once

#include <string>
#include <vector>

#include "tactex/figures/figure_size.hpp"

namespace tactex::figures {

struct BoxGroup {
  std::string name;
  std::vector<double> values;
};

// The five numbers a box shows and the outliers beyond its whiskers. Quartiles interpolate
// linearly between order statistics (the p-quantile of n sorted values sits at position
// p (n - 1)); each whisker ends at the most extreme value within 1.5 interquartile ranges of
// its quartile; values beyond the whiskers are outliers (ascending).
struct BoxStatistics {
  int count = 0;
  double lower_whisker = 0.0;
  double lower_quartile = 0.0;
  double median = 0.0;
  double upper_quartile = 0.0;
  double upper_whisker = 0.0;
  std::vector<double> outliers;
};

// Throws std::invalid_argument, naming `what`, for no values or a non-finite one.
[[nodiscard]] BoxStatistics boxStatistics(const std::vector<double>& values,
                                          const std::string& what = "boxStatistics");

struct BoxPlotFigure {
  std::string title;
  std::string group_label;  // under the group names, e.g. "policy"
  std::string value_label;  // the quantity with its unit, e.g. "exploration steps"
  std::vector<BoxGroup> groups;
};

// Writes `figure` as a PNG of `size`: one box per group, the group names and their sample
// counts under the axis. Throws std::invalid_argument naming the field for no groups, a group
// without values or with a non-finite one, or an unusable size or path.
void writeBoxPlot(const BoxPlotFigure& figure, const std::string& png_path,
                  const FigureSize& size = {900, 620});

}  // namespace tactex::figures
