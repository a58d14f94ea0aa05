// Triangle meshes of implicit surfaces: the zero level set of a scalar field sampled on a
// regular grid, and the decimation that brings such a dense surface to a usable size.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::geometry {

// Samples of a scalar field (a signed distance, say: negative inside) on a regular grid.
struct SampledField {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();      // m, position of sample (0, 0, 0)
  double spacing = 1.0;                                  // m between neighbouring samples
  Eigen::Vector3i dimensions = Eigen::Vector3i::Zero();  // samples along x, y and z
  std::vector<float> values;                             // x varies fastest, then y, then z

  [[nodiscard]] Eigen::Vector3d samplePosition(int i, int j, int k) const {
    return origin + spacing * Eigen::Vector3d(i, j, k);
  }
};

// The surface where the field crosses zero (flying edges), as triangles with coincident
// vertices merged. Closed where the zero set stays inside the grid; orientation as the
// contouring left it (see orientOutwards). Empty when the field does not cross zero. Throws
// std::invalid_argument when the values do not fill the grid.
[[nodiscard]] TriangleMesh contourZeroLevel(const SampledField& field);

// Quadric edge-collapse decimation toward `target_faces` faces (at most a 99 % reduction),
// preserving volume, then triangles with coincident vertices merged. It keeps the shape but
// does not promise to keep the topology: check the result.
[[nodiscard]] TriangleMesh decimate(const TriangleMesh& mesh, int target_faces);

// The mesh with every face reversed when its signed volume is negative.
[[nodiscard]] TriangleMesh orientOutwards(TriangleMesh mesh);

}  // namespace tactex::geometry
