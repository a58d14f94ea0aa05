// Joint posterior samples of the object's surface: what the shape belief hands to the scorer.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "tactex/estimation/direction_grid.hpp"

namespace tactex::estimation {

struct SurfaceSamples {
  std::shared_ptr<const DirectionGrid> grid;
  // radius(i, s): distance from the belief's centre to the surface along grid direction i in
  // sample s (m). Columns are joint draws: neighbouring directions are correlated.
  Eigen::MatrixXd radius;

  [[nodiscard]] int sampleCount() const { return static_cast<int>(radius.cols()); }
};

}  // namespace tactex::estimation
