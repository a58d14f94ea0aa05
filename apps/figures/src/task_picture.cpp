#include "tactex/figures/task_picture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot_stream.hpp"
#include "plot_style.hpp"

namespace tactex::figures {

namespace {

constexpr const char* kFigure = "writeTaskPicture";
constexpr double kMmPerM = 1000.0;

[[noreturn]] void reject(const std::string& problem) {
  throw std::invalid_argument(std::string(kFigure) + ": " + problem);
}

void requireFinite(const Eigen::MatrixXd& points, const std::string& field) {
  for (Eigen::Index c = 0; c < points.cols(); ++c) {
    if (!points.col(c).allFinite()) {
      reject(field + " column " + std::to_string(c) + " is not finite");
    }
  }
}

void requireValid(const TaskPictureFigure& figure) {
  if (figure.vertices_m.cols() == 0) reject("vertices_m is empty");
  if (figure.faces.cols() == 0) reject("faces is empty");
  requireFinite(figure.vertices_m, "vertices_m");
  for (Eigen::Index f = 0; f < figure.faces.cols(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = figure.faces(k, f);
      if (v < 0 || v >= figure.vertices_m.cols()) {
        reject("faces(" + std::to_string(k) + ", " + std::to_string(f) + ") is " +
               std::to_string(v) + ", expected a vertex index 0.." +
               std::to_string(figure.vertices_m.cols() - 1));
      }
    }
  }
  if (figure.hole_outline_m.cols() < 3) {
    reject("hole_outline_m has " + std::to_string(figure.hole_outline_m.cols()) +
           " points, expected at least 3");
  }
  requireFinite(figure.hole_outline_m, "hole_outline_m");
}

// A square window (mm) around the silhouette, the hole and the origin, with a margin.
Eigen::Vector4d squareWindow(const Eigen::Matrix2Xd& silhouette_mm,
                             const Eigen::Matrix2Xd& hole_mm) {
  Eigen::Vector2d low = silhouette_mm.rowwise().minCoeff().cwiseMin(hole_mm.rowwise().minCoeff());
  Eigen::Vector2d high = silhouette_mm.rowwise().maxCoeff().cwiseMax(hole_mm.rowwise().maxCoeff());
  low = low.cwiseMin(Eigen::Vector2d::Zero());
  high = high.cwiseMax(Eigen::Vector2d::Zero());
  const Eigen::Vector2d centre = 0.5 * (low + high);
  const double half = 0.5 * 1.12 * std::max((high - low).maxCoeff(), 1e-3);
  return {centre.x() - half, centre.x() + half, centre.y() - half, centre.y() + half};
}

void drawSilhouette(const Eigen::Matrix2Xd& silhouette_mm, const Eigen::Matrix3Xi& faces) {
  plcol0(detail::kSilhouette);
  plwidth(1.0);
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    PLFLT x[3];
    PLFLT y[3];
    for (int k = 0; k < 3; ++k) {
      x[k] = silhouette_mm(0, faces(k, f));
      y[k] = silhouette_mm(1, faces(k, f));
    }
    plfill(3, x, y);
    // Tracing each edge as well closes the hair-line gaps antialiasing leaves between
    // neighbouring triangles.
    PLFLT edge_x[4] = {x[0], x[1], x[2], x[0]};
    PLFLT edge_y[4] = {y[0], y[1], y[2], y[0]};
    plline(4, edge_x, edge_y);
  }
}

void drawHole(const Eigen::Matrix2Xd& hole_mm) {
  std::vector<PLFLT> x(static_cast<std::size_t>(hole_mm.cols()) + 1);
  std::vector<PLFLT> y(x.size());
  for (Eigen::Index k = 0; k <= hole_mm.cols(); ++k) {
    x[static_cast<std::size_t>(k)] = hole_mm(0, k % hole_mm.cols());
    y[static_cast<std::size_t>(k)] = hole_mm(1, k % hole_mm.cols());
  }
  plcol0(detail::kHole);
  plwidth(2.5);
  plline(static_cast<PLINT>(x.size()), x.data(), y.data());
  plwidth(1.0);
}

void drawAxisCross(double half_length_mm) {
  plcol0(detail::kInk);
  plwidth(1.5);
  pljoin(-half_length_mm, 0.0, half_length_mm, 0.0);
  pljoin(0.0, -half_length_mm, 0.0, half_length_mm);
  plwidth(1.0);
}

std::vector<detail::LegendEntry> taskLegend() {
  detail::LegendEntry object;
  object.kind = detail::LegendEntry::Kind::kBox;
  object.text = "object in its target orientation";
  object.colour = detail::kSilhouette;
  detail::LegendEntry hole;
  hole.text = "hole outline";
  hole.colour = detail::kHole;
  hole.line_width = 2.5;
  detail::LegendEntry axis;
  axis.text = "insertion axis";
  axis.kind = detail::LegendEntry::Kind::kSymbol;
  axis.symbol = "+";
  return {object, hole, axis};
}

}  // namespace

void writeTaskPicture(const TaskPictureFigure& figure, const std::string& png_path,
                      const FigureSize& size) {
  requireValid(figure);
  const Eigen::Matrix2Xd silhouette_mm = kMmPerM * figure.vertices_m.topRows<2>();
  const Eigen::Matrix2Xd hole_mm = kMmPerM * figure.hole_outline_m;
  const Eigen::Vector4d window = squareWindow(silhouette_mm, hole_mm);

  detail::PlotStream stream(kFigure, png_path, size);
  detail::useTextScale(size.width_px, size.height_px);
  detail::drawPageTitle(figure.title);
  const std::vector<detail::LegendEntry> legend = taskLegend();
  detail::PanelGrid grid;
  grid.footer_lines = detail::footerLines(legend);
  detail::PanelMargins margins;
  detail::usePanelViewport(0, grid, margins, 1.0);
  plwind(window[0], window[1], window[2], window[3]);
  detail::drawFrame("x (mm)", "y (mm)", "");
  drawSilhouette(silhouette_mm, figure.faces);
  drawHole(hole_mm);
  drawAxisCross(0.02 * (window[1] - window[0]));
  plcol0(detail::kInk);
  plbox("bc", 0.0, 0, "bc", 0.0, 0);  // the frame again, over the silhouette's edge

  detail::drawFooterLegend(legend);
  stream.finish();
}

}  // namespace tactex::figures
