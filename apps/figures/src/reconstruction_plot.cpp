#include "tactex/figures/reconstruction_plot.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "plot_stream.hpp"
#include "plot_style.hpp"
#include "tactex/figures/truth_distance.hpp"

namespace tactex::figures {

namespace {

constexpr const char* kFigure = "writeReconstructionFigure";
constexpr double kMmPerM = 1000.0;

[[noreturn]] void reject(const std::string& problem) {
  throw std::invalid_argument(std::string(kFigure) + ": " + problem);
}

void requireFinite(const Eigen::Matrix3Xd& points, const std::string& field) {
  for (Eigen::Index c = 0; c < points.cols(); ++c) {
    if (!points.col(c).allFinite())
      reject(field + " column " + std::to_string(c) + " is not finite");
  }
}

void requireValid(const ReconstructionFigure& figure) {
  if (figure.reconstructed_m.cols() == 0) reject("reconstructed_m is empty");
  if (figure.truth_vertices_m.cols() == 0) reject("truth_vertices_m is empty");
  requireFinite(figure.reconstructed_m, "reconstructed_m");
  requireFinite(figure.truth_vertices_m, "truth_vertices_m");
  if (figure.truth_faces.cols() > 0 &&
      (figure.truth_faces.minCoeff() < 0 ||
       figure.truth_faces.maxCoeff() >= figure.truth_vertices_m.cols())) {
    reject("truth_faces holds an index outside 0.." +
           std::to_string(figure.truth_vertices_m.cols() - 1));
  }
  if (figure.projections.empty()) reject("projections is empty");
  std::vector<Projection> sorted = figure.projections;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    reject("projections names a plane twice");
  }
}

struct Axes {
  int across;
  int up;
  const char* across_label;
  const char* up_label;
  const char* title;
};

Axes axesOf(Projection projection) {
  switch (projection) {
    case Projection::kXY:
      return {0, 1, "x (mm)", "y (mm)", "top view (x-y)"};
    case Projection::kXZ:
      return {0, 2, "x (mm)", "z (mm)", "front view (x-z)"};
    case Projection::kYZ:
      return {1, 2, "y (mm)", "z (mm)", "side view (y-z)"};
  }
  return {0, 1, "x (mm)", "y (mm)", "top view (x-y)"};
}

// One half-width (mm) for every panel, so that the panels share a scale.
double commonHalfWidth(const Eigen::Matrix3Xd& points_mm, const Eigen::Matrix3Xd& truth_mm,
                       const Eigen::Vector3d& centre) {
  const double points = (points_mm.colwise() - centre).cwiseAbs().maxCoeff();
  const double truth = (truth_mm.colwise() - centre).cwiseAbs().maxCoeff();
  return 1.08 * std::max({points, truth, 1e-3});
}

void drawTruth(const Eigen::Matrix3Xd& truth_mm, const Eigen::Matrix3Xi& faces, const Axes& axes) {
  plcol0(detail::kGrid);
  if (faces.cols() == 0) {
    for (Eigen::Index i = 0; i < truth_mm.cols(); ++i) {
      PLFLT x[] = {truth_mm(axes.across, i)};
      PLFLT y[] = {truth_mm(axes.up, i)};
      plstring(1, x, y, detail::kDotGlyph);
    }
    return;
  }
  plwidth(1.0);
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    PLFLT x[4];
    PLFLT y[4];
    for (int k = 0; k < 4; ++k) {
      x[k] = truth_mm(axes.across, faces(k % 3, f));
      y[k] = truth_mm(axes.up, faces(k % 3, f));
    }
    plfill(3, x, y);
    plline(4, x, y);  // closes the antialiasing seams between neighbouring triangles
  }
}

// Points in order of growing distance, so that the worst ones are drawn on top.
void drawPoints(const Eigen::Matrix3Xd& points_mm, const Eigen::VectorXd& distance_mm,
                const std::vector<Eigen::Index>& order, double top_mm, const Axes& axes) {
  for (Eigen::Index i : order) {
    plcol1(std::clamp(distance_mm[i] / top_mm, 0.0, 1.0));
    PLFLT x[] = {points_mm(axes.across, i)};
    PLFLT y[] = {points_mm(axes.up, i)};
    plstring(1, x, y, detail::kDotGlyph);
  }
}

std::vector<detail::LegendEntry> reconstructionLegend(const ReconstructionFigure& figure) {
  detail::LegendEntry truth;
  truth.text = figure.truth_faces.cols() > 0 ? "true surface" : "true points";
  truth.kind = figure.truth_faces.cols() > 0 ? detail::LegendEntry::Kind::kBox
                                             : detail::LegendEntry::Kind::kSymbol;
  truth.colour = detail::kGrid;
  detail::LegendEntry points;
  points.kind = detail::LegendEntry::Kind::kSymbol;
  points.text = "reconstructed points (" + std::to_string(figure.reconstructed_m.cols()) +
                "), coloured by distance";
  points.colour = detail::seriesColour(0);
  return {truth, points};
}

}  // namespace

void writeReconstructionFigure(const ReconstructionFigure& figure, const std::string& png_path,
                               const FigureSize& size) {
  requireValid(figure);
  const Eigen::VectorXd distance_mm =
      kMmPerM *
      (figure.truth_faces.cols() > 0
           ? distanceToMesh(figure.reconstructed_m, figure.truth_vertices_m, figure.truth_faces)
           : distanceToPoints(figure.reconstructed_m, figure.truth_vertices_m));
  const Eigen::Matrix3Xd points_mm = kMmPerM * figure.reconstructed_m;
  const Eigen::Matrix3Xd truth_mm = kMmPerM * figure.truth_vertices_m;
  const Eigen::Vector3d centre =
      0.5 * (truth_mm.rowwise().minCoeff() + truth_mm.rowwise().maxCoeff());
  const double half = commonHalfWidth(points_mm, truth_mm, centre);
  const double top_mm = std::max(distance_mm.maxCoeff(), 1e-3);
  std::vector<Eigen::Index> order(static_cast<std::size_t>(distance_mm.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return distance_mm[a] < distance_mm[b]; });

  detail::PlotStream stream(kFigure, png_path, size);
  detail::useTextScale(size.width_px, size.height_px);
  detail::drawPageTitle(figure.title);
  const std::vector<detail::LegendEntry> legend = reconstructionLegend(figure);
  detail::PanelGrid grid;
  grid.columns = static_cast<int>(figure.projections.size());
  grid.footer_lines = detail::footerLines(legend);
  grid.right_lines = detail::kColourBarLines;
  for (std::size_t p = 0; p < figure.projections.size(); ++p) {
    const Axes axes = axesOf(figure.projections[p]);
    detail::usePanelViewport(static_cast<int>(p), grid, detail::PanelMargins{}, 1.0);
    plwind(centre[axes.across] - half, centre[axes.across] + half, centre[axes.up] - half,
           centre[axes.up] + half);
    detail::drawFrame(axes.across_label, axes.up_label, axes.title);
    drawTruth(truth_mm, figure.truth_faces, axes);
    drawPoints(points_mm, distance_mm, order, top_mm, axes);
    plcol0(detail::kInk);
    plbox("bc", 0.0, 0, "bc", 0.0, 0);
    if (p + 1 == figure.projections.size()) {
      detail::drawColourBar(0.0, top_mm, "distance to the truth (mm)");
    }
  }
  detail::drawFooterLegend(legend);
  stream.finish();
}

}  // namespace tactex::figures
