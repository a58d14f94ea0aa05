#include "tactex/estimation/scoring/fit_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "silhouette_kernel.hpp"

namespace tactex::estimation {
namespace {

using detail::kGroupLanes;
using detail::kLanes;

void requirePositiveFinite(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("FitScorer: ") + what + " " + std::to_string(value) +
                                ", expected a finite value > 0");
  }
}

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

// Per orientation over the samples, the same arithmetic as meanAndStddev, but sample by sample
// down contiguous columns (the per-sample matrix is column-major).
void orientationStatistics(OrientationScores& out, double success_error) {
  const Eigen::MatrixXf& values = out.per_sample;
  const Eigen::Index rows = values.rows();
  const Eigen::Index n = values.cols();
  out.mean = values.col(0).cast<double>();  // the origin until the end
  out.stddev.setZero(rows);                 // the sum of squares until the end
  out.fit_probability.setZero(rows);        // the count of fits until the end
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(rows);
  const float fit_above = static_cast<float>(-success_error);
  double* __restrict sums = sum.data();
  double* __restrict squares = out.stddev.data();
  double* __restrict fits = out.fit_probability.data();
  const double* __restrict origin = out.mean.data();
  for (Eigen::Index s = 0; s < n; ++s) {
    const float* __restrict column = values.col(s).data();
    for (Eigen::Index o = 0; o < rows; ++o) {
      const double d = static_cast<double>(column[o]) - origin[o];
      sums[o] += d;
      squares[o] += d * d;
      fits[o] += column[o] > fit_above ? 1.0 : 0.0;
    }
  }
  for (Eigen::Index o = 0; o < rows; ++o) {
    const double offset = sum[o] / static_cast<double>(n);
    const double variance =
        n < 2 ? 0.0 : std::max(0.0, (out.stddev[o] - offset * sum[o]) / static_cast<double>(n - 1));
    if (n >= 2) out.mean[o] += offset;
    out.stddev[o] = std::sqrt(variance);
    out.fit_probability[o] /= static_cast<double>(n);
  }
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

struct FitScorer::Impl {
  Impl(const robot::HoleContour& hole, std::shared_ptr<const DirectionGrid> direction_grid,
       OrientationGrid orientation_grid, ScoringOptions scoring_options)
      : grid(std::move(direction_grid)),
        orientations(std::move(orientation_grid)),
        options(scoring_options),
        contourer(grid, options.theta_bins) {
    if (options.theta_bins % orientations.axialCount() != 0) {
      throw std::invalid_argument("FitScorer: " + std::to_string(options.theta_bins) +
                                  " theta bins are not a whole number per axial rotation (" +
                                  std::to_string(orientations.axialCount()) + " rotations)");
    }
    requirePositiveFinite(options.slab_width, "slab width (m)");
    requirePositiveFinite(options.success_error, "success error (m)");
    hole_radii = hole.resampleUniform(options.theta_bins);
    geometry = detail::makeOutlineGeometry(uniqueEdges(grid->triangles()), options.theta_bins);
    hole_table = detail::makeHoleShiftTable(hole_radii, orientations.axialCount());
    // One outline per pair of upside-down twins: the twin's is its mirror image.
    for (int t = 0; t < orientations.tiltCount(); ++t) {
      const int twin = orientations.mirrorTilt(t);
      if (twin >= 0 && twin < t) continue;
      built_tilts.push_back(t);
      projections.push_back(
          detail::projectTilt(orientations.tilt(t), grid->directions(), geometry));
    }
    const std::size_t bins = static_cast<std::size_t>(options.theta_bins);
    inv_contour.resize(bins * kGroupLanes);
    contour.resize(bins * kGroupLanes);
    mirrored.resize(bins * kGroupLanes);
    shift_scratch.resize(orientations.axialCount());
    shift_scores.resize(static_cast<std::size_t>(orientations.axialCount()) * kGroupLanes);
  }

  // Inverse radii, group by group of kGroupLanes samples, each group as [direction][lane]
  // with its lanes rounded up to whole vectors; and each direction's radius range over all
  // samples (for pruning).
  void loadSamples(const Eigen::MatrixXd& radius) {
    const int samples = static_cast<int>(radius.cols());
    const int n = grid->size();
    // Every group but the last has kGroupLanes lanes, so group g starts at first * n.
    inv_radius.resize(static_cast<std::size_t>((samples + kLanes - 1) / kLanes * kLanes) * n);
    for (int first = 0; first < samples; first += kGroupLanes) {
      const int row = groupVectors(samples, first) * kLanes;
      float* group = inv_radius.data() + static_cast<std::size_t>(first) * n;
      for (int l = 0; l < row; ++l) {
        // Lanes past the last sample repeat it; their scores are never read.
        const int s = std::min(first + l, samples - 1);
        for (int i = 0; i < n; ++i) {
          group[static_cast<std::size_t>(i) * row + l] = static_cast<float>(1.0 / radius(i, s));
        }
      }
    }
    bounds.set(radius);
  }

  // Vectors in the group of samples starting at `first` (the last group may be partial).
  static int groupVectors(int samples, int first) {
    const int lanes = std::min(kGroupLanes, samples - first);
    return lanes <= 0 ? 0 : (lanes + kLanes - 1) / kLanes;
  }

  void storeShifts(int tilt, int first_sample, int lanes, int row,
                   Eigen::MatrixXf& per_sample) const {
    // Sample by sample: the axial rotations of a tilt are consecutive rows, so each column is
    // written contiguously (the per-sample matrix is column-major).
    const int axial_count = orientations.axialCount();
    const int first_row = orientations.index(tilt, 0);
    for (int l = 0; l < lanes; ++l) {
      float* column = per_sample.col(first_sample + l).data() + first_row;
      for (int j = 0; j < axial_count; ++j)
        column[j] = shift_scores[static_cast<std::size_t>(j) * row + l];
    }
  }

  std::shared_ptr<const DirectionGrid> grid;
  OrientationGrid orientations;
  ScoringOptions options;
  SectionContourer contourer;
  Eigen::VectorXd hole_radii;
  detail::OutlineGeometry geometry;
  detail::HoleShiftTable hole_table;
  std::vector<int> built_tilts;
  std::vector<detail::TiltProjection> projections;
  std::vector<float> inv_radius, inv_contour, contour, mirrored, shift_scores;
  detail::ShiftScratch shift_scratch;
  detail::RadiusBounds bounds;
  detail::PruneScratch prune;
  detail::OutlineTerms terms;
};

FitScorer::FitScorer(const robot::HoleContour& hole, std::shared_ptr<const DirectionGrid> grid,
                     OrientationGrid orientations, ScoringOptions options) {
  if (!grid) throw std::invalid_argument("FitScorer: no direction grid");
  impl_ = std::make_unique<Impl>(hole, std::move(grid), std::move(orientations), options);
}

FitScorer::~FitScorer() = default;
FitScorer::FitScorer(FitScorer&&) noexcept = default;
FitScorer& FitScorer::operator=(FitScorer&&) noexcept = default;

const OrientationGrid& FitScorer::orientations() const {
  return impl_->orientations;
}
const ScoringOptions& FitScorer::options() const {
  return impl_->options;
}
const DirectionGrid& FitScorer::grid() const {
  return *impl_->grid;
}
const Eigen::VectorXd& FitScorer::holeRadii() const {
  return impl_->hole_radii;
}

OrientationScores FitScorer::scoreOrientations(const SurfaceSamples& samples) {
  OrientationScores out;
  scoreOrientations(samples, out);
  return out;
}

void FitScorer::scoreOrientations(const SurfaceSamples& samples, OrientationScores& out) {
  Impl& m = *impl_;
  requireUsableSamples(samples, *m.grid);
  const int sample_count = samples.sampleCount();
  const int orientation_count = m.orientations.size();
  out.per_sample.resize(orientation_count, sample_count);
  m.loadSamples(samples.radius);
  const int bins = m.options.theta_bins;
  for (std::size_t p = 0; p < m.built_tilts.size(); ++p) {
    const int tilt = m.built_tilts[p];
    const int twin = m.orientations.mirrorTilt(tilt);
    detail::collectTerms(m.geometry, m.projections[p], m.bounds, m.prune, m.terms);
    for (int first = 0; first < sample_count; first += kGroupLanes) {
      const int lanes = std::min(kGroupLanes, sample_count - first);
      const int vectors = Impl::groupVectors(sample_count, first);
      const int row = vectors * kLanes;
      const float* inv_radius =
          m.inv_radius.data() + static_cast<std::size_t>(first) * m.grid->size();
      detail::evaluateTerms(m.geometry, m.projections[p], m.terms, vectors, inv_radius,
                            m.inv_contour.data(), m.contour.data());
      detail::compareShifts(m.hole_table, m.contour.data(), vectors, m.shift_scratch,
                            m.shift_scores.data());
      m.storeShifts(tilt, first, lanes, row, out.per_sample);
      if (twin < 0 || twin == tilt) continue;
      detail::mirrorOutline(m.contour.data(), bins, vectors, m.mirrored.data());
      detail::compareShifts(m.hole_table, m.mirrored.data(), vectors, m.shift_scratch,
                            m.shift_scores.data());
      m.storeShifts(twin, first, lanes, row, out.per_sample);
    }
  }
  orientationStatistics(out, m.options.success_error);
}

SectionScores FitScorer::scoreSections(const SurfaceSamples& samples, int orientation) const {
  const Impl& m = *impl_;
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
  m.contourer.sectionScores(turned, samples.radius, z_low, width, slabs, m.hole_radii,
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
