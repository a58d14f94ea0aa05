// Monte-Carlo fit scores of a shape belief against a hole (paper eq. 3 and 4).
//
// For orientation R (world <- object, object centre on the hole axis, insertion along world
// z) and one joint sample of the surface (the closed star-shaped mesh over the direction
// grid, see section_contour.hpp for the exact contour definition):
//   S_section(R, s) = min_k (r_hole(theta_k) - r_contour_s(theta_k))   for slab s
//   S_ori(R)        = min_s S_section(R, s) = min_k (r_hole(theta_k) - r_outline(theta_k))
//   insertion error = max(0, -S_ori)
// Slabs of the given width start at the lowest point any sample reaches in that tilt (the
// leading end), so slab s means the same piece of the object in every sample.
// Over the samples: mean and standard deviation of S_ori per orientation and of S_section per
// (orientation, slab); the fit probability is the fraction of samples whose insertion error is
// below `success_error`.
//
// Speed: a rotation about the insertion axis only turns every contour, so outlines are built
// once per tilt (and once per pair of upside-down twins, whose contours are mirror images) and
// compared against the hole for every axial rotation by cyclic shifts of whole bins.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/belief/surface_samples.hpp"
#include "tactex/estimation/scoring/orientation_grid.hpp"
#include "tactex/estimation/scoring/section_contour.hpp"
#include "tactex/robot/hole_contour.hpp"

namespace tactex::estimation {

struct ScoringOptions {
  int theta_bins = 360;          // polar-angle bins; a multiple of the axial rotation count
  double slab_width = 0.005;     // section width along the insertion axis (m)
  double success_error = 0.003;  // insertion error that counts as a fit (m)
};

struct OrientationScores {
  Eigen::VectorXd mean;             // mu(S_ori) per orientation (m)
  Eigen::VectorXd stddev;           // sigma(S_ori) per orientation (m), 0 for one sample
  Eigen::VectorXd fit_probability;  // P(insertion error < success_error) per orientation
  Eigen::MatrixXf per_sample;       // S_ori, orientations x samples (m)

  [[nodiscard]] int size() const { return static_cast<int>(mean.size()); }
};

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

class FitScorer {
 public:
  // Precomputes, per tilt, where every grid direction projects. Throws std::invalid_argument
  // when the grid is missing, theta_bins < 16 or not a multiple of the axial count, or the
  // slab width or success error is not finite and positive.
  FitScorer(const robot::HoleContour& hole, std::shared_ptr<const DirectionGrid> grid,
            OrientationGrid orientations, ScoringOptions options = {});
  ~FitScorer();
  FitScorer(FitScorer&&) noexcept;
  FitScorer& operator=(FitScorer&&) noexcept;

  // One scoring pass over every orientation. Throws std::invalid_argument when the samples are
  // empty, on a grid of another size, or hold a non-finite or non-positive radius; `out` is
  // left untouched then. Reuses `out`'s and the scorer's buffers: not thread-safe.
  void scoreOrientations(const SurfaceSamples& samples, OrientationScores& out);
  [[nodiscard]] OrientationScores scoreOrientations(const SurfaceSamples& samples);

  // Section scores of one orientation, from the exact clipped contours of every sample.
  [[nodiscard]] SectionScores scoreSections(const SurfaceSamples& samples, int orientation) const;

  [[nodiscard]] const OrientationGrid& orientations() const;
  [[nodiscard]] const ScoringOptions& options() const;
  [[nodiscard]] const DirectionGrid& grid() const;
  // r_hole at the bin centres theta_k = 2 pi k / theta_bins.
  [[nodiscard]] const Eigen::VectorXd& holeRadii() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Throws std::invalid_argument naming the problem unless the samples are usable with `grid`.
void requireUsableSamples(const SurfaceSamples& samples, const DirectionGrid& grid);

}  // namespace tactex::estimation
