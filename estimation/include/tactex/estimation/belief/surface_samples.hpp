// Joint posterior samples of the object's surface: what the shape belief hands to the scorer.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "tactex/estimation/belief/direction_grid.hpp"

namespace tactex::estimation {

struct SurfaceSamples {
  std::shared_ptr<const DirectionGrid> grid;
  // radius(i, s): distance from the belief's centre to the surface along grid direction i in
  // sample s (m). Columns are joint draws: neighbouring directions are correlated.
  Eigen::MatrixXd radius;

  [[nodiscard]] int sampleCount() const { return static_cast<int>(radius.cols()); }

  // Far from the touched sections a Gaussian sample may dip below zero radius; there is no
  // surface there, so radii are held at `smallest` (material right at the centre), which also
  // makes them acceptable to the scorer.
  void holdRadiiAtLeast(double smallest = 1e-4) { radius = radius.cwiseMax(smallest); }
};

}  // namespace tactex::estimation
