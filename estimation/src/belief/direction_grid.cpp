// Direction grids on the unit sphere and their triangulations.
//
// latLong layout (indices into directions()):
//   ring j (j = 0..rings-1, polar angle phi_j = pi (j + 1) / (rings + 1), measured from +z),
//   azimuth k (k = 0..azimuths-1, theta = 2 pi (k + s_j) / azimuths, s_j = 1/2 on odd rings)
//   -> index j * azimuths + k;
//   then the north pole (+z) at rings * azimuths and the south pole (-z) at rings * azimuths + 1.
#include "tactex/estimation/belief/direction_grid.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tactex::estimation {
namespace {

using Triangle = Eigen::Vector3i;

// Every vertex lies on the unit sphere, so a triangle faces outward exactly when its normal
// points away from the origin; flipping the ones that do not gives a consistent CCW order
// regardless of how a triangle was enumerated.
void orientOutward(const Eigen::Matrix3Xd& directions, std::vector<Triangle>& triangles) {
  for (Triangle& t : triangles) {
    const Eigen::Vector3d a = directions.col(t[0]);
    const Eigen::Vector3d b = directions.col(t[1]);
    const Eigen::Vector3d c = directions.col(t[2]);
    if ((b - a).cross(c - a).dot(a + b + c) < 0.0) std::swap(t[1], t[2]);
  }
}

Eigen::Matrix3Xi toMatrix(const std::vector<Triangle>& triangles) {
  Eigen::Matrix3Xi out(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t i = 0; i < triangles.size(); ++i)
    out.col(static_cast<Eigen::Index>(i)) = triangles[i];
  return out;
}

// Joins two neighbouring rings by walking both in order of azimuth and always advancing the
// ring whose next vertex comes first: works for any relative offset of the two rings.
void zipRings(int first_upper, int first_lower, int azimuths, double upper_shift,
              double lower_shift, std::vector<Triangle>& triangles) {
  int i = 0;
  int k = 0;
  while (i < azimuths || k < azimuths) {
    const double next_upper = i + 1 + upper_shift;
    const double next_lower = k + 1 + lower_shift;
    const int u = first_upper + i % azimuths;
    const int l = first_lower + k % azimuths;
    const bool advance_upper = k >= azimuths || (i < azimuths && next_upper <= next_lower);
    if (advance_upper) {
      triangles.push_back({u, l, first_upper + (i + 1) % azimuths});
      ++i;
    } else {
      triangles.push_back({u, l, first_lower + (k + 1) % azimuths});
      ++k;
    }
  }
}

}  // namespace

DirectionGrid::DirectionGrid(Eigen::Matrix3Xd directions, Eigen::Matrix3Xi triangles)
    : directions_(std::move(directions)), triangles_(std::move(triangles)) {}

DirectionGrid DirectionGrid::latLong(int azimuths, int rings) {
  if (rings < 2 || azimuths < 4) {
    throw std::invalid_argument(
        "DirectionGrid::latLong: need rings >= 2 and azimuths >= 4, got rings = " +
        std::to_string(rings) + ", azimuths = " + std::to_string(azimuths));
  }
  const int ring_points = rings * azimuths;
  const int north = ring_points;
  const int south = ring_points + 1;
  Eigen::Matrix3Xd directions(3, ring_points + 2);
  for (int j = 0; j < rings; ++j) {
    const double phi = M_PI * (j + 1) / (rings + 1);
    const double shift = (j % 2 == 1) ? 0.5 : 0.0;
    for (int k = 0; k < azimuths; ++k) {
      const double theta = 2.0 * M_PI * (k + shift) / azimuths;
      directions.col(j * azimuths + k) << std::sin(phi) * std::cos(theta),
          std::sin(phi) * std::sin(theta), std::cos(phi);
    }
  }
  directions.col(north) << 0.0, 0.0, 1.0;
  directions.col(south) << 0.0, 0.0, -1.0;

  std::vector<Triangle> triangles;
  triangles.reserve(static_cast<std::size_t>(2 * ring_points));
  for (int k = 0; k < azimuths; ++k) {
    triangles.push_back({north, k, (k + 1) % azimuths});
    const int last = (rings - 1) * azimuths;
    triangles.push_back({south, last + k, last + (k + 1) % azimuths});
  }
  for (int j = 0; j + 1 < rings; ++j) {
    zipRings(j * azimuths, (j + 1) * azimuths, azimuths, (j % 2 == 1) ? 0.5 : 0.0,
             ((j + 1) % 2 == 1) ? 0.5 : 0.0, triangles);
  }
  orientOutward(directions, triangles);
  return DirectionGrid(std::move(directions), toMatrix(triangles));
}

}  // namespace tactex::estimation
