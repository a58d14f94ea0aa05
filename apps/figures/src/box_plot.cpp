#include "tactex/figures/box_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plot_stream.hpp"
#include "plot_style.hpp"

namespace tactex::figures {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr const char* kFigure = "writeBoxPlot";
constexpr double kWhiskerReach = 1.5;  // interquartile ranges
constexpr double kBoxHalfWidth = 0.25;

double quantile(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

void drawBox(const BoxStatistics& box, double x, PLINT colour) {
  const double left = x - kBoxHalfWidth;
  const double right = x + kBoxHalfWidth;
  PLFLT outline_x[] = {left, right, right, left, left};
  PLFLT outline_y[] = {box.lower_quartile, box.lower_quartile, box.upper_quartile,
                       box.upper_quartile, box.lower_quartile};
  detail::useTranslucent(colour, 0.45);
  plfill(4, outline_x, outline_y);
  plcol0(colour);
  plwidth(2.0);
  plline(5, outline_x, outline_y);
  pljoin(x, box.upper_quartile, x, box.upper_whisker);
  pljoin(x, box.lower_quartile, x, box.lower_whisker);
  const double cap = 0.5 * kBoxHalfWidth;
  pljoin(x - cap, box.upper_whisker, x + cap, box.upper_whisker);
  pljoin(x - cap, box.lower_whisker, x + cap, box.lower_whisker);
  plcol0(detail::kInk);
  plwidth(3.0);
  pljoin(left, box.median, right, box.median);
  plwidth(1.0);
  for (double outlier : box.outliers) {
    PLFLT px[] = {x};
    PLFLT py[] = {outlier};
    plstring(1, px, py, detail::kCircleGlyph);
  }
}

// What the parts of a box mean, for the page's footer.
std::vector<detail::LegendEntry> boxKey() {
  detail::LegendEntry median;
  median.text = "median";
  median.line_width = 3.0;
  detail::LegendEntry quartiles;
  quartiles.kind = detail::LegendEntry::Kind::kBox;
  quartiles.text = "quartiles";
  quartiles.colour = detail::kSilhouette;
  detail::LegendEntry whiskers;
  whiskers.text = "whiskers: data within 1.5 IQR";
  whiskers.colour = detail::kSilhouette;
  detail::LegendEntry outliers;
  outliers.kind = detail::LegendEntry::Kind::kSymbol;
  outliers.text = "outliers";
  outliers.symbol = detail::kCircleGlyph;
  return {median, quartiles, whiskers, outliers};
}

}  // namespace

BoxStatistics boxStatistics(const std::vector<double>& values, const std::string& what) {
  if (values.empty()) throw std::invalid_argument(what + ": no values");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(what + "[" + std::to_string(i) + "] is " +
                                  std::to_string(values[i]) + ", expected a finite value");
    }
  }
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  BoxStatistics box;
  box.count = static_cast<int>(sorted.size());
  box.lower_quartile = quantile(sorted, 0.25);
  box.median = quantile(sorted, 0.5);
  box.upper_quartile = quantile(sorted, 0.75);
  const double reach = kWhiskerReach * (box.upper_quartile - box.lower_quartile);
  box.lower_whisker = box.lower_quartile;
  box.upper_whisker = box.upper_quartile;
  for (double v : sorted) {
    if (v < box.lower_quartile - reach || v > box.upper_quartile + reach) {
      box.outliers.push_back(v);
    } else {
      box.lower_whisker = std::min(box.lower_whisker, v);
      box.upper_whisker = std::max(box.upper_whisker, v);
    }
  }
  return box;
}

void writeBoxPlot(const BoxPlotFigure& figure, const std::string& png_path,
                  const FigureSize& size) {
  if (figure.groups.empty()) throw std::invalid_argument(std::string(kFigure) + ": no groups");
  std::vector<BoxStatistics> boxes;
  double low = kInfinity;
  double high = -kInfinity;
  for (std::size_t g = 0; g < figure.groups.size(); ++g) {
    boxes.push_back(boxStatistics(figure.groups[g].values,
                                  std::string(kFigure) + ": groups[" + std::to_string(g) + "] ('" +
                                      figure.groups[g].name + "').values"));
    const auto [min, max] =
        std::minmax_element(figure.groups[g].values.begin(), figure.groups[g].values.end());
    low = std::min(low, *min);
    high = std::max(high, *max);
  }
  const double pad = high > low ? 0.06 * (high - low) : std::max(1.0, 0.1 * std::abs(high));
  const auto count = static_cast<double>(figure.groups.size());

  detail::PlotStream stream(kFigure, png_path, size);
  detail::useTextScale(size.width_px, size.height_px);
  detail::drawPageTitle(figure.title);
  detail::PanelMargins margins;
  margins.bottom = 6.5;  // group names, sample counts and the group label
  detail::PanelGrid grid;
  const std::vector<detail::LegendEntry> key = boxKey();
  grid.footer_lines = detail::footerLines(key);
  detail::usePanelViewport(0, grid, margins, 0.0);
  plwind(0.4, count + 0.6, low - pad, high + pad);
  plcol0(detail::kGrid);
  plbox("", 0.0, 0, "g", 0.0, 0);
  for (std::size_t g = 0; g < boxes.size(); ++g) {
    drawBox(boxes[g], static_cast<double>(g + 1), detail::seriesColour(static_cast<int>(g)));
    const double position = (static_cast<double>(g) + 0.6) / (count + 0.2);
    plcol0(detail::kInk);
    plmtex("b", 1.5, position, 0.5, figure.groups[g].name.c_str());
    plmtex("b", 2.9, position, 0.5, ("n = " + std::to_string(boxes[g].count)).c_str());
  }
  plcol0(detail::kInk);
  plbox("bc", 0.0, 0, "bcnstv", 0.0, 0);
  plmtex("b", 4.8, 0.5, 0.5, figure.group_label.c_str());
  plmtex("l", 4.2, 0.5, 0.5, figure.value_label.c_str());
  detail::drawFooterLegend(key);
  stream.finish();
}

}  // namespace tactex::figures
