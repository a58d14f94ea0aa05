#include "tactex/figures/line_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plot_stream.hpp"
#include "plot_style.hpp"

namespace tactex::figures {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr const char* kFigure = "writeLinePlot";

// One marker shape per series, so that series stay apart in grey-scale prints too.
constexpr std::array<const char*, 6> kMarkers = {"●", "■", "▲", "◆", "▼", "★"};

[[noreturn]] void reject(const std::string& problem) {
  throw std::invalid_argument(std::string(kFigure) + ": " + problem);
}

void requireFinite(const std::vector<double>& values, const std::string& field) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      reject(field + "[" + std::to_string(i) + "] is " + std::to_string(values[i]) +
             ", expected a finite value");
    }
  }
}

void requireValid(const LinePlotFigure& figure) {
  if (figure.series.empty()) reject("no series");
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    const LineSeries& series = figure.series[s];
    const std::string field = "series[" + std::to_string(s) + "] ('" + series.name + "')";
    if (series.x.empty()) reject(field + " has no points");
    if (series.x.size() != series.y.size()) {
      reject(field + " has " + std::to_string(series.x.size()) + " x values but " +
             std::to_string(series.y.size()) + " y values, expected as many");
    }
    requireFinite(series.x, field + ".x");
    requireFinite(series.y, field + ".y");
  }
  if (figure.y_range) {
    const auto [low, high] = *figure.y_range;
    if (!std::isfinite(low) || !std::isfinite(high) || !(low < high)) {
      reject("y_range is [" + std::to_string(low) + ", " + std::to_string(high) +
             "], expected finite bounds with low < high");
    }
  }
}

std::array<double, 2> paddedRange(double low, double high, double fraction) {
  const double pad = high > low ? fraction * (high - low) : std::max(1.0, 0.1 * std::abs(high));
  return {low - pad, high + pad};
}

std::size_t longestName(const std::vector<LineSeries>& series) {
  std::size_t longest = 0;
  for (const LineSeries& s : series)
    longest = std::max(longest, s.name.size());
  return longest;
}

}  // namespace

void writeLinePlot(const LinePlotFigure& figure, const std::string& png_path,
                   const FigureSize& size) {
  requireValid(figure);
  double x_low = kInfinity;
  double x_high = -kInfinity;
  double y_low = kInfinity;
  double y_high = -kInfinity;
  for (const LineSeries& series : figure.series) {
    x_low = std::min(x_low, *std::min_element(series.x.begin(), series.x.end()));
    x_high = std::max(x_high, *std::max_element(series.x.begin(), series.x.end()));
    y_low = std::min(y_low, *std::min_element(series.y.begin(), series.y.end()));
    y_high = std::max(y_high, *std::max_element(series.y.begin(), series.y.end()));
  }
  const auto x_range = paddedRange(x_low, x_high, 0.04);
  const auto y_range = figure.y_range.value_or(paddedRange(y_low, y_high, 0.06));

  detail::PlotStream stream(kFigure, png_path, size);
  detail::useTextScale(size.width_px, size.height_px);
  detail::drawPageTitle(figure.title);
  detail::PanelMargins margins;
  // Room for the legend right of the plot: marker, line and the longest name.
  margins.right = 8.0 + 0.7 * static_cast<double>(longestName(figure.series));
  detail::usePanelViewport(0, detail::PanelGrid{}, margins, 0.0);
  plwind(x_range[0], x_range[1], y_range[0], y_range[1]);
  detail::drawFrame(figure.x_label, figure.y_label, "");

  std::vector<detail::LegendEntry> legend;
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    const LineSeries& series = figure.series[s];
    const PLINT colour = detail::seriesColour(static_cast<int>(s));
    const char* marker = kMarkers[s % kMarkers.size()];
    plcol0(colour);
    plwidth(2.0);
    plline(static_cast<PLINT>(series.x.size()), series.x.data(), series.y.data());
    plstring(static_cast<PLINT>(series.x.size()), series.x.data(), series.y.data(), marker);
    plwidth(1.0);
    detail::LegendEntry entry;
    entry.kind = detail::LegendEntry::Kind::kLineAndSymbol;
    entry.text = series.name;
    entry.colour = colour;
    entry.symbol = marker;
    legend.push_back(entry);
  }
  plcol0(detail::kInk);
  plbox("bc", 0.0, 0, "bc", 0.0, 0);
  detail::drawLegend(legend, PL_POSITION_RIGHT | PL_POSITION_OUTSIDE);
  stream.finish();
}

}  // namespace tactex::figures
