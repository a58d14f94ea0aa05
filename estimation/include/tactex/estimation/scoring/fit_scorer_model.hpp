// Everything the fit scores of one hole need that does not depend on the belief: the hole
// resampled on the contour bins, the direction grid's edges, and per tilt where every grid
// direction projects and which edges cross which bins (paper eq. 3 and 4; the scores are
// defined in fit_scorer.hpp).
//
// A model is immutable once built, so any number of threads may score against one model at
// the same time, each through its own FitScorer (which holds the buffers of a pass):
//
//   auto model = std::make_shared<const FitScorerModel>(hole, grid, OrientationGrid::tiltGrid());
//   // on each worker thread:
//   FitScorer scorer(model);
//   scorer.scoreOrientations(samples, scores);
#pragma once

#include <Eigen/Core>
#include <memory>

#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/belief/surface_samples.hpp"
#include "tactex/estimation/scoring/orientation_grid.hpp"
#include "tactex/estimation/scoring/scoring_options.hpp"
#include "tactex/estimation/scoring/section_contour.hpp"
#include "tactex/robot/hole_contour.hpp"

namespace tactex::estimation {

namespace detail {
struct FitScorerTables;
}

struct SectionScores {
  int orientation = -1;
  double slab_width = 0.0;
  double first_slab_bottom = 0.0;  // world z of slab 0's lower plane (m)
  Eigen::VectorXd height;          // world z of each slab's centre, relative to the centre (m)
  Eigen::VectorXd mean;            // mu(S_section) per slab (m)
  Eigen::VectorXd stddev;          // sigma(S_section) per slab (m)
  Eigen::MatrixXd per_sample;      // S_section, slabs x samples (m)

  [[nodiscard]] int size() const { return static_cast<int>(mean.size()); }
};

class FitScorerModel {
 public:
  // Precomputes, per tilt, where every grid direction projects. Throws std::invalid_argument
  // when the grid is missing or theta_bins is not a multiple of the axial count, and
  // robot::InvalidParameter for options that do not validate (ScoringOptions::validate).
  FitScorerModel(const robot::HoleContour& hole, std::shared_ptr<const DirectionGrid> grid,
                 OrientationGrid orientations, ScoringOptions options = {});
  ~FitScorerModel();
  FitScorerModel(const FitScorerModel&) = delete;
  FitScorerModel& operator=(const FitScorerModel&) = delete;

  // Section scores of one orientation, from the exact clipped contours of every sample.
  // Thread-safe. Throws std::invalid_argument for unusable samples (requireUsableSamples) and
  // std::out_of_range for an orientation outside the grid.
  [[nodiscard]] SectionScores scoreSections(const SurfaceSamples& samples, int orientation) const;

  [[nodiscard]] const OrientationGrid& orientations() const;
  [[nodiscard]] const ScoringOptions& options() const;
  [[nodiscard]] const DirectionGrid& grid() const;
  // The grid the samples must be drawn on (the one the model was built with).
  [[nodiscard]] const std::shared_ptr<const DirectionGrid>& sharedGrid() const;
  // r_hole at the bin centres theta_k = 2 pi k / theta_bins (m).
  [[nodiscard]] const Eigen::VectorXd& holeRadii() const;
  // The radii the scores are taken against: the hole grown by options().success_error in every
  // direction (robot::dilatePolarRegion), at the same bins (m). See fit_scorer.hpp.
  [[nodiscard]] const Eigen::VectorXd& acceptanceRadii() const;

  // The precomputed tables, for the scorers that read them.
  [[nodiscard]] const detail::FitScorerTables& tables() const { return *tables_; }

 private:
  std::unique_ptr<const detail::FitScorerTables> tables_;
};

// Throws std::invalid_argument naming the problem unless the samples are usable with `grid`:
// a grid attached and equal to `grid`, at least one sample, one finite positive radius (m)
// per grid direction.
void requireUsableSamples(const SurfaceSamples& samples, const DirectionGrid& grid);

}  // namespace tactex::estimation
