#include "tactex/figures/score_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "plot_stream.hpp"
#include "plot_style.hpp"

namespace tactex::figures {

namespace {

constexpr const char* kFigure = "writeScoreMap";
constexpr double kDegree = 3.14159265358979323846 / 180.0;
constexpr int kAzimuthCells = 360;  // one cell per degree
constexpr int kPolarCells = 180;

void requireFinite(const Eigen::VectorXd& values, const std::string& field) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::invalid_argument(std::string(kFigure) + ": " + field + "[" + std::to_string(i) +
                                  "] is " + std::to_string(values[i]) +
                                  ", expected a finite value");
    }
  }
}

void requireValid(const ScoreMapFigure& figure) {
  const Eigen::Index tilts = figure.tilt_polar_deg.size();
  if (tilts == 0) throw std::invalid_argument(std::string(kFigure) + ": tilt_polar_deg is empty");
  if (figure.tilt_azimuth_deg.size() != tilts) {
    throw std::invalid_argument(std::string(kFigure) + ": tilt_azimuth_deg has " +
                                std::to_string(figure.tilt_azimuth_deg.size()) +
                                " entries, expected one per tilt (" + std::to_string(tilts) + ")");
  }
  requireFinite(figure.tilt_polar_deg, "tilt_polar_deg");
  requireFinite(figure.tilt_azimuth_deg, "tilt_azimuth_deg");
  for (Eigen::Index t = 0; t < tilts; ++t) {
    const double polar = figure.tilt_polar_deg[t];
    if (polar < 0.0 || polar > 180.0) {
      throw std::invalid_argument(std::string(kFigure) + ": tilt_polar_deg[" + std::to_string(t) +
                                  "] is " + std::to_string(polar) + ", expected 0..180 degrees");
    }
  }
  if (figure.panels.empty()) throw std::invalid_argument(std::string(kFigure) + ": no panels");
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const std::string field = "panels[" + std::to_string(p) + "].values";
    if (figure.panels[p].values.size() != tilts) {
      throw std::invalid_argument(std::string(kFigure) + ": " + field + " has " +
                                  std::to_string(figure.panels[p].values.size()) +
                                  " entries, expected one per tilt (" + std::to_string(tilts) +
                                  ")");
    }
    requireFinite(figure.panels[p].values, field);
  }
  if (figure.marked_tilt < -1 || figure.marked_tilt >= tilts) {
    throw std::invalid_argument(std::string(kFigure) + ": marked_tilt is " +
                                std::to_string(figure.marked_tilt) + ", expected -1 or 0.." +
                                std::to_string(tilts - 1));
  }
}

Eigen::Vector3d direction(double polar_deg, double azimuth_deg) {
  const double polar = polar_deg * kDegree;
  const double azimuth = azimuth_deg * kDegree;
  return {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
          std::cos(polar)};
}

// For every map cell (azimuth-major), the tilt whose direction is nearest on the sphere.
std::vector<int> nearestTiltPerCell(const ScoreMapFigure& figure) {
  const auto tilts = static_cast<int>(figure.tilt_polar_deg.size());
  Eigen::Matrix3Xd directions(3, tilts);
  for (int t = 0; t < tilts; ++t) {
    directions.col(t) = direction(figure.tilt_polar_deg[t], figure.tilt_azimuth_deg[t]);
  }
  std::vector<int> nearest(static_cast<std::size_t>(kAzimuthCells) * kPolarCells);
  for (int a = 0; a < kAzimuthCells; ++a) {
    for (int p = 0; p < kPolarCells; ++p) {
      const Eigen::Vector3d cell = direction(p + 0.5, a + 0.5);
      Eigen::Index best = 0;
      (directions.transpose() * cell).maxCoeff(&best);
      nearest[static_cast<std::size_t>(a) * kPolarCells + p] = static_cast<int>(best);
    }
  }
  return nearest;
}

double wrapAzimuth(double azimuth_deg) {
  const double wrapped = std::fmod(azimuth_deg, 360.0);
  return wrapped < 0.0 ? wrapped + 360.0 : wrapped;
}

std::vector<detail::LegendEntry> markLegend(const ScoreMapFigure& figure) {
  if (figure.marked_tilt < 0 || figure.marked_label.empty()) return {};
  detail::LegendEntry entry;
  entry.kind = detail::LegendEntry::Kind::kSymbol;
  entry.text = figure.marked_label;
  entry.symbol = "◉";
  return {entry};
}

// A ring a reader finds on any colour of the map: black under white.
void drawMark(double azimuth_deg, double polar_deg) {
  PLFLT x[] = {wrapAzimuth(azimuth_deg)};
  PLFLT y[] = {polar_deg};
  PLFLT default_height = 0.0;
  PLFLT text_height = 0.0;
  plgchr(&default_height, &text_height);
  const double text_scale = text_height / default_height;
  for (const auto& [scale, colour] :
       {std::pair{1.9, detail::kInk}, {1.35, detail::kMarkerFill}, {0.6, detail::kInk}}) {
    plschr(0.0, scale * text_scale);
    plcol0(colour);
    plstring(1, x, y, "●");
  }
  plschr(0.0, text_scale);
}

void drawPanel(const ScoreMapFigure& figure, std::size_t index, const std::vector<int>& nearest,
               const detail::PanelGrid& grid) {
  const TiltMapPanel& panel = figure.panels[index];
  const double low = panel.values.minCoeff();
  double high = panel.values.maxCoeff();
  if (high <= low) high = low + std::max(1e-12, std::abs(low) * 1e-6);

  std::vector<PLFLT> cells(nearest.size());
  std::vector<PLFLT*> columns(kAzimuthCells);
  for (std::size_t c = 0; c < nearest.size(); ++c)
    cells[c] = panel.values[nearest[c]];
  for (int a = 0; a < kAzimuthCells; ++a) {
    columns[static_cast<std::size_t>(a)] = &cells[static_cast<std::size_t>(a) * kPolarCells];
  }

  detail::PanelMargins margins;
  margins.right = detail::kColourBarLines;
  detail::usePanelViewport(static_cast<int>(index), grid, margins, 0.5);
  plwind(0.0, 360.0, 180.0, 0.0);  // polar angle grows downward, like latitude on a map
  plimage(columns.data(), kAzimuthCells, kPolarCells, 0.0, 360.0, 0.0, 180.0, low, high, 0.0, 360.0,
          0.0, 180.0);
  plcol0(detail::kInk);
  plbox("bcnst", 90.0, 3, "bcnstv", 45.0, 3);
  plmtex("b", 3.0, 0.5, 0.5, "tilt azimuth (°)");
  plmtex("l", 4.2, 0.5, 0.5, "tilt polar angle (°)");
  if (!panel.title.empty()) plmtex("t", 1.0, 0.5, 0.5, panel.title.c_str());
  if (figure.marked_tilt >= 0) {
    drawMark(figure.tilt_azimuth_deg[figure.marked_tilt],
             figure.tilt_polar_deg[figure.marked_tilt]);
  }
  detail::drawColourBar(low, high, panel.quantity);
}

}  // namespace

void writeScoreMap(const ScoreMapFigure& figure, const std::string& png_path,
                   const FigureSize& size) {
  requireValid(figure);
  const std::vector<int> nearest = nearestTiltPerCell(figure);
  detail::PlotStream stream(kFigure, png_path, size);
  detail::useTextScale(size.width_px, size.height_px);
  detail::drawPageTitle(figure.title);
  // Maps twice as wide as high, one above the other.
  const std::vector<detail::LegendEntry> legend = markLegend(figure);
  detail::PanelGrid grid;
  grid.rows = static_cast<int>(figure.panels.size());
  grid.footer_lines = detail::footerLines(legend);
  for (std::size_t p = 0; p < figure.panels.size(); ++p)
    drawPanel(figure, p, nearest, grid);
  detail::drawFooterLegend(legend);
  stream.finish();
}

}  // namespace tactex::figures
