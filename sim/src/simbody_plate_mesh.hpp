// The hole plate as a closed triangle mesh (private to the Simbody world).
#pragma once

#include <Eigen/Core>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/hole_contour.hpp"
#include "tactex/robot/work_cell.hpp"

namespace tactex::sim {

// A rectangular plate of the layout's size and thickness with `hole` cut through it, in world
// coordinates: top face at plate_height, the hole's polar angle measured in the world xy plane
// from +x toward +y about plate_centre. Genus one, closed, outward-oriented. `samples` polar
// angles are used for both the hole and the outer rim. Throws std::invalid_argument when the
// hole reaches the plate's edge.
[[nodiscard]] geometry::TriangleMesh makeHolePlateMesh(const robot::WorkCellLayout& cell,
                                                       const robot::HoleContour& hole,
                                                       int samples = 120);

}  // namespace tactex::sim
