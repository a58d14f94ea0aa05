// The hole plate as a closed triangle mesh, for contact simulation and collision checks.
#pragma once

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/work_cell.hpp"

namespace tactex::robot {

struct PlateMeshOptions {
  // Polar angles of the hole wall and the rim: 0 uses the contour's own sample angles; n >= 16
  // uses the n angles 2 pi k / n with the radius interpolated (HoleContour::radiusAt).
  int polar_samples = 0;
};

// The plate's surface in the plate frame P (see HolePlate): a rectangle of the plate's size
// and thickness with the hole cut through it; the outer rim joins the rectangle's
// edge points at the same polar angles, so it trims the corners between angles. The top face
// is made of rings that grow geometrically from the hole to the rim, so the faces an inserted
// object touches are small and compact; the bottom face is one ring of quads. Closed,
// outward-oriented, genus one. Throws std::invalid_argument when the plate is not valid
// (HolePlate::validate), polar_samples is between 1 and 15, or the resampled hole reaches the
// plate's edge.
[[nodiscard]] geometry::TriangleMesh holePlateMesh(const HolePlate& plate,
                                                   const PlateMeshOptions& options = {});

}  // namespace tactex::robot
