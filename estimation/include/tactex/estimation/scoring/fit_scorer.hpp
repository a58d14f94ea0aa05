// Monte-Carlo fit scores of a shape belief against a hole (paper eq. 3 and 4).
//
// For orientation R (world <- object, object centre on the hole axis, insertion along world
// z) and one joint sample of the surface (the closed star-shaped mesh over the direction
// grid, see section_contour.hpp for the exact contour definition):
//   S_section(R, s) = min_k (r_accept(theta_k) - r_contour_s(theta_k))   for slab s
//   S_ori(R)        = min_s S_section(R, s) = min_k (r_accept(theta_k) - r_outline(theta_k))
// with r_accept the hole grown by `success_error` in every direction
// (FitScorerModel::acceptanceRadii): the sample inserts, its outline sticking out of the hole
// by less than the success error (sim/insertion_error.hpp), exactly when S_ori > 0. With a
// success error of 0 these are the paper's eq. 3 and 4 against the hole itself; growing the hole
// instead of adding the error to its radius matters at an arm's side, which a small turn moves
// sideways by little but radially by the arm's whole height.
// Slabs of the given width start at the lowest point any sample reaches in that tilt (the
// leading end), so slab s means the same piece of the object in every sample.
// Over the samples: mean and standard deviation of S_ori per orientation and of S_section per
// (orientation, slab); the fit probability is the fraction of samples with S_ori > 0.
//
// Speed: a rotation about the insertion axis only turns every contour, so outlines are built
// once per tilt (and once per pair of upside-down twins, whose contours are mirror images) and
// compared against the hole for every axial rotation by cyclic shifts of whole bins.
//
// What depends on the hole alone lives in an immutable FitScorerModel, which threads share; a
// FitScorer adds the buffers of one scoring pass, so each thread scores through its own.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/belief/surface_samples.hpp"
#include "tactex/estimation/scoring/fit_scorer_model.hpp"
#include "tactex/estimation/scoring/orientation_grid.hpp"
#include "tactex/estimation/scoring/scoring_options.hpp"
#include "tactex/robot/hole_contour.hpp"

namespace tactex::estimation {

struct OrientationScores {
  Eigen::VectorXd mean;             // mu(S_ori) per orientation (m)
  Eigen::VectorXd stddev;           // sigma(S_ori) per orientation (m), 0 for one sample
  Eigen::VectorXd fit_probability;  // P(insertion error < success_error) per orientation
  Eigen::MatrixXf per_sample;       // S_ori, orientations x samples (m)

  [[nodiscard]] int size() const { return static_cast<int>(mean.size()); }
};

class FitScorer {
 public:
  // Scores against a shared model; throws std::invalid_argument for a null model.
  explicit FitScorer(std::shared_ptr<const FitScorerModel> model);
  // Builds its own model (see FitScorerModel for what it throws): the single-threaded path.
  FitScorer(const robot::HoleContour& hole, std::shared_ptr<const DirectionGrid> grid,
            OrientationGrid orientations, ScoringOptions options = {});
  ~FitScorer();
  FitScorer(FitScorer&&) noexcept;
  FitScorer& operator=(FitScorer&&) noexcept;

  // One scoring pass over every orientation. Throws std::invalid_argument when the samples are
  // empty, on a grid of another size, or hold a non-finite or non-positive radius; `out` is
  // left untouched then. Reuses `out`'s and this scorer's buffers: one scorer per thread
  // (several scorers may share one model).
  void scoreOrientations(const SurfaceSamples& samples, OrientationScores& out);
  [[nodiscard]] OrientationScores scoreOrientations(const SurfaceSamples& samples);

  // Section scores of one orientation (FitScorerModel::scoreSections).
  [[nodiscard]] SectionScores scoreSections(const SurfaceSamples& samples, int orientation) const;

  [[nodiscard]] const FitScorerModel& model() const { return *model_; }
  [[nodiscard]] const std::shared_ptr<const FitScorerModel>& sharedModel() const { return model_; }
  [[nodiscard]] const OrientationGrid& orientations() const { return model_->orientations(); }
  [[nodiscard]] const ScoringOptions& options() const { return model_->options(); }
  [[nodiscard]] const DirectionGrid& grid() const { return model_->grid(); }
  // r_hole at the bin centres theta_k = 2 pi k / theta_bins (m).
  [[nodiscard]] const Eigen::VectorXd& holeRadii() const { return model_->holeRadii(); }

 private:
  struct Workspace;
  std::shared_ptr<const FitScorerModel> model_;
  std::unique_ptr<Workspace> workspace_;
};

}  // namespace tactex::estimation
