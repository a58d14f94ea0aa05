// The tables a FitScorerModel holds (private header): built once per hole, grid and
// orientation grid, then only read.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

#include "silhouette_kernel.hpp"
#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/scoring/orientation_grid.hpp"
#include "tactex/estimation/scoring/scoring_options.hpp"
#include "tactex/estimation/scoring/section_contour.hpp"

namespace tactex::estimation::detail {

struct FitScorerTables {
  FitScorerTables(std::shared_ptr<const DirectionGrid> direction_grid,
                  OrientationGrid orientation_grid, const ScoringOptions& scoring_options)
      : grid(std::move(direction_grid)),
        orientations(std::move(orientation_grid)),
        options(scoring_options),
        contourer(grid, options.theta_bins) {}

  std::shared_ptr<const DirectionGrid> grid;
  OrientationGrid orientations;
  ScoringOptions options;
  SectionContourer contourer;
  Eigen::VectorXd hole_radii;
  Eigen::VectorXd acceptance_radii;  // the hole grown by the success error: what is scored
  OutlineGeometry geometry;
  HoleShiftTable hole_table;
  // The tilts whose outlines are built; the others are the mirror images of their twins.
  std::vector<int> built_tilts;
  std::vector<TiltProjection> projections;  // one per built tilt
};

}  // namespace tactex::estimation::detail
