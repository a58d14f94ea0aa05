#include "tactex/estimation/scoring/fit_scorer.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <new>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fit_scorer_tables.hpp"
#include "silhouette_kernel.hpp"

namespace tactex::estimation {
namespace {

using detail::kGroupLanes;
using detail::kLanes;

// Per orientation over the samples: mean and sample standard deviation accumulated about the
// first value (so identical values give exactly zero spread, which the acquisition's
// tie-breaks rely on), sample by sample down contiguous columns (the per-sample matrix is
// column-major).
void orientationStatistics(OrientationScores& out) {
  const Eigen::MatrixXf& values = out.per_sample;
  const Eigen::Index rows = values.rows();
  const Eigen::Index n = values.cols();
  out.mean = values.col(0).cast<double>();  // the origin until the end
  out.stddev.setZero(rows);                 // the sum of squares until the end
  out.fit_probability.setZero(rows);        // the count of fits until the end
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(rows);
  constexpr float fit_above = 0.0F;  // the scores are taken against the grown hole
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

// Storage starting on a cache line, so that whole-vector loads of a lane row never straddle
// two lines.
template <typename T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};
  CacheLineAllocator() = default;
  template <typename U>
  explicit CacheLineAllocator(const CacheLineAllocator<U>& /*other*/) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t /*n*/) { ::operator delete(p, kAlignment); }
  friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
  friend bool operator!=(const CacheLineAllocator&, const CacheLineAllocator&) { return false; }
};
using LaneBuffer = std::vector<float, CacheLineAllocator<float>>;

// Vectors in the group of samples starting at `first` (the last group may be partial).
int groupVectors(int samples, int first) {
  const int lanes = std::min(kGroupLanes, samples - first);
  return lanes <= 0 ? 0 : (lanes + kLanes - 1) / kLanes;
}

}  // namespace

// The buffers of one scoring pass, sized for one model.
struct FitScorer::Workspace {
  explicit Workspace(const detail::FitScorerTables& tables) {
    const auto bins = static_cast<std::size_t>(tables.options.theta_bins);
    const int axial_count = tables.orientations.axialCount();
    inv_contour.resize(bins * kGroupLanes);
    contour.resize(bins * kGroupLanes);
    mirrored.resize(bins * kGroupLanes);
    shift_scratch.resize(axial_count);
    shift_scores.resize(static_cast<std::size_t>(axial_count) * kGroupLanes);
  }

  // Inverse radii, group by group of kGroupLanes samples, each group as [direction][lane]
  // with its lanes rounded up to whole vectors; and each direction's radius range over all
  // samples (for pruning).
  void loadSamples(const Eigen::MatrixXd& radius) {
    const int samples = static_cast<int>(radius.cols());
    const auto n = static_cast<int>(radius.rows());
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

  // Sample by sample: the axial rotations of a tilt are consecutive rows, so each column is
  // written contiguously (the per-sample matrix is column-major).
  void storeShifts(const OrientationGrid& orientations, int tilt, int first_sample, int lanes,
                   int row, Eigen::MatrixXf& per_sample) const {
    const int axial_count = orientations.axialCount();
    const int first_row = orientations.index(tilt, 0);
    for (int l = 0; l < lanes; ++l) {
      float* column = per_sample.col(first_sample + l).data() + first_row;
      for (int j = 0; j < axial_count; ++j)
        column[j] = shift_scores[static_cast<std::size_t>(j) * row + l];
    }
  }

  LaneBuffer inv_radius, inv_contour, contour, mirrored, shift_scores;
  detail::ShiftScratch shift_scratch;
  detail::RadiusBounds bounds;
  detail::PruneScratch prune;
  detail::OutlineTerms terms;
};

FitScorer::FitScorer(std::shared_ptr<const FitScorerModel> model) : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("FitScorer: no model");
  workspace_ = std::make_unique<Workspace>(model_->tables());
}

FitScorer::FitScorer(const robot::HoleContour& hole, std::shared_ptr<const DirectionGrid> grid,
                     OrientationGrid orientations, ScoringOptions options)
    : FitScorer(std::make_shared<const FitScorerModel>(hole, std::move(grid),
                                                       std::move(orientations), options)) {}

FitScorer::~FitScorer() = default;
FitScorer::FitScorer(FitScorer&&) noexcept = default;
FitScorer& FitScorer::operator=(FitScorer&&) noexcept = default;

OrientationScores FitScorer::scoreOrientations(const SurfaceSamples& samples) {
  OrientationScores out;
  scoreOrientations(samples, out);
  return out;
}

void FitScorer::scoreOrientations(const SurfaceSamples& samples, OrientationScores& out) {
  const detail::FitScorerTables& m = model_->tables();
  Workspace& w = *workspace_;
  requireUsableSamples(samples, *m.grid);
  const int sample_count = samples.sampleCount();
  out.per_sample.resize(m.orientations.size(), sample_count);
  w.loadSamples(samples.radius);
  const int bins = m.options.theta_bins;
  for (std::size_t p = 0; p < m.built_tilts.size(); ++p) {
    const int tilt = m.built_tilts[p];
    const int twin = m.orientations.mirrorTilt(tilt);
    detail::collectTerms(m.geometry, m.projections[p], w.bounds, w.prune, w.terms);
    for (int first = 0; first < sample_count; first += kGroupLanes) {
      const int lanes = std::min(kGroupLanes, sample_count - first);
      const int vectors = groupVectors(sample_count, first);
      const int row = vectors * kLanes;
      const float* inv_radius =
          w.inv_radius.data() + static_cast<std::size_t>(first) * m.grid->size();
      detail::evaluateTerms(m.geometry, m.projections[p], w.terms, vectors, inv_radius,
                            w.inv_contour.data(), w.contour.data());
      detail::compareShifts(m.hole_table, w.contour.data(), vectors, w.shift_scratch,
                            w.shift_scores.data());
      w.storeShifts(m.orientations, tilt, first, lanes, row, out.per_sample);
      if (twin < 0 || twin == tilt) continue;
      detail::mirrorOutline(w.contour.data(), bins, vectors, w.mirrored.data());
      detail::compareShifts(m.hole_table, w.mirrored.data(), vectors, w.shift_scratch,
                            w.shift_scores.data());
      w.storeShifts(m.orientations, twin, first, lanes, row, out.per_sample);
    }
  }
  orientationStatistics(out);
}

SectionScores FitScorer::scoreSections(const SurfaceSamples& samples, int orientation) const {
  return model_->scoreSections(samples, orientation);
}

}  // namespace tactex::estimation
