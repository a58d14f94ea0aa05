#include "tactex/estimation/scoring/fit_scorer_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "../options_check.hpp"
#include "fit_scorer_tables.hpp"
#include "tactex/robot/polar_region.hpp"

namespace tactex::estimation {
namespace {

bool sameGrid(const DirectionGrid& a, const DirectionGrid& b) {
  if (&a == &b) return true;
  return a.size() == b.size() && a.triangles().cols() == b.triangles().cols() &&
         (a.directions() - b.directions()).cwiseAbs().maxCoeff() <= 1e-12 &&
         a.triangles() == b.triangles();
}

// Mean and sample standard deviation, accumulated about the first value so that identical
// values give exactly zero spread (the acquisition's tie-breaks rely on it).
template <typename Row>
std::pair<double, double> meanAndStddev(const Row& values) {
  const Eigen::Index n = values.size();
  const double origin = static_cast<double>(values[0]);
  double sum = 0.0;
  double squares = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = static_cast<double>(values[i]) - origin;
    sum += d;
    squares += d * d;
  }
  const double offset = sum / static_cast<double>(n);
  if (n < 2) return {origin, 0.0};
  const double variance = std::max(0.0, (squares - offset * sum) / static_cast<double>(n - 1));
  return {origin + offset, std::sqrt(variance)};
}

std::unique_ptr<const detail::FitScorerTables> buildTables(
    const robot::HoleContour& hole, const std::shared_ptr<const DirectionGrid>& grid,
    OrientationGrid orientations, const ScoringOptions& options) {
  if (!grid) throw std::invalid_argument("FitScorerModel: no direction grid");
  detail::requireValidOptions("FitScorerModel", options);
  auto tables = std::make_unique<detail::FitScorerTables>(grid, std::move(orientations), options);
  const OrientationGrid& grid_of_orientations = tables->orientations;
  if (options.theta_bins % grid_of_orientations.axialCount() != 0) {
    throw std::invalid_argument("FitScorerModel: " + std::to_string(options.theta_bins) +
                                " theta bins are not a whole number per axial rotation (" +
                                std::to_string(grid_of_orientations.axialCount()) + " rotations)");
  }
  tables->hole_radii = hole.resampleUniform(options.theta_bins);
  // The grown region is computed from the hole at twice the bins' resolution, so that its
  // corners are not those of the coarser polygon through the bin centres.
  tables->acceptance_radii = robot::dilatePolarRegion(hole.resampleUniform(2 * options.theta_bins),
                                                      options.success_error, options.theta_bins);
  tables->geometry =
      detail::makeOutlineGeometry(uniqueEdges(grid->triangles()), options.theta_bins);
  tables->hole_table =
      detail::makeHoleShiftTable(tables->acceptance_radii, grid_of_orientations.axialCount());
  // One outline per pair of upside-down twins: the twin's is its mirror image.
  for (int t = 0; t < grid_of_orientations.tiltCount(); ++t) {
    const int twin = grid_of_orientations.mirrorTilt(t);
    if (twin >= 0 && twin < t) continue;
    tables->built_tilts.push_back(t);
    tables->projections.push_back(
        detail::projectTilt(grid_of_orientations.tilt(t), grid->directions(), tables->geometry));
  }
  return tables;
}

}  // namespace

void requireUsableSamples(const SurfaceSamples& samples, const DirectionGrid& grid) {
  if (!samples.grid) throw std::invalid_argument("surface samples: no direction grid attached");
  if (samples.sampleCount() == 0) {
    throw std::invalid_argument("surface samples: the belief is empty (0 samples)");
  }
  if (!sameGrid(*samples.grid, grid)) {
    throw std::invalid_argument(
        "surface samples: drawn on a grid of " + std::to_string(samples.grid->size()) +
        " directions that is not the scorer's grid of " + std::to_string(grid.size()));
  }
  if (samples.radius.rows() != grid.size()) {
    throw std::invalid_argument("surface samples: " + std::to_string(samples.radius.rows()) +
                                " radii per sample, expected one per grid direction (" +
                                std::to_string(grid.size()) + ")");
  }
  for (Eigen::Index s = 0; s < samples.radius.cols(); ++s) {
    for (Eigen::Index i = 0; i < samples.radius.rows(); ++i) {
      const double r = samples.radius(i, s);
      if (!std::isfinite(r) || !(r > 0.0)) {
        throw std::invalid_argument("surface samples: radius " + std::to_string(r) +
                                    " at direction " + std::to_string(i) + " of sample " +
                                    std::to_string(s) + ", expected a finite value > 0 (m)");
      }
    }
  }
}

FitScorerModel::FitScorerModel(const robot::HoleContour& hole,
                               std::shared_ptr<const DirectionGrid> grid,
                               OrientationGrid orientations, ScoringOptions options)
    : tables_(buildTables(hole, grid, std::move(orientations), options)) {}

FitScorerModel::~FitScorerModel() = default;

const OrientationGrid& FitScorerModel::orientations() const {
  return tables_->orientations;
}
const ScoringOptions& FitScorerModel::options() const {
  return tables_->options;
}
const DirectionGrid& FitScorerModel::grid() const {
  return *tables_->grid;
}
const std::shared_ptr<const DirectionGrid>& FitScorerModel::sharedGrid() const {
  return tables_->grid;
}
const Eigen::VectorXd& FitScorerModel::holeRadii() const {
  return tables_->hole_radii;
}
const Eigen::VectorXd& FitScorerModel::acceptanceRadii() const {
  return tables_->acceptance_radii;
}

SectionScores FitScorerModel::scoreSections(const SurfaceSamples& samples, int orientation) const {
  const detail::FitScorerTables& m = *tables_;
  requireUsableSamples(samples, *m.grid);
  const Eigen::Matrix3d rotation = m.orientations.rotation(orientation);
  const int sample_count = samples.sampleCount();
  // Vertex i of sample s is radius(i, s) times the turned direction i: z from the same product.
  const Eigen::Matrix3Xd turned = rotation * m.grid->directions();
  double z_low = std::numeric_limits<double>::infinity();
  double z_high = -z_low;
  for (int s = 0; s < sample_count; ++s) {
    for (int i = 0; i < m.grid->size(); ++i) {
      const double z = samples.radius(i, s) * turned(2, i);
      z_low = std::min(z_low, z);
      z_high = std::max(z_high, z);
    }
  }
  const double width = m.options.slab_width;
  const int slabs = std::max(1, static_cast<int>(std::ceil((z_high - z_low) / width - 1e-12)));
  SectionScores out;
  out.orientation = orientation;
  out.slab_width = width;
  out.first_slab_bottom = z_low;
  out.height =
      Eigen::VectorXd::LinSpaced(slabs, z_low + 0.5 * width, z_low + (slabs - 0.5) * width);
  out.per_sample.resize(slabs, sample_count);
  m.contourer.sectionScores(turned, samples.radius, z_low, width, slabs, m.acceptance_radii,
                            out.per_sample);
  out.mean.resize(slabs);
  out.stddev.resize(slabs);
  for (int k = 0; k < slabs; ++k) {
    const auto [mean, stddev] = meanAndStddev(out.per_sample.row(k));
    out.mean[k] = mean;
    out.stddev[k] = stddev;
  }
  return out;
}

}  // namespace tactex::estimation
