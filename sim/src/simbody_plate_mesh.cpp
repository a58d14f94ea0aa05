// Hole plate mesh: both faces are annuli between the hole contour and the plate rim, sampled
// at the same polar angles so each annulus is made of rings of quads; walls join top and
// bottom.
#include "simbody_plate_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tactex::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr std::array<double, 6> kTopRingFractions{0.02, 0.05, 0.1, 0.2, 0.4, 1.0};

// Distance from the plate centre to the rectangle's rim along angle theta.
double rimRadius(const Eigen::Vector2d& half_size, double theta) {
  const double c = std::abs(std::cos(theta));
  const double s = std::abs(std::sin(theta));
  const double along_x = c > 1e-12 ? half_size.x() / c : INFINITY;
  const double along_y = s > 1e-12 ? half_size.y() / s : INFINITY;
  return std::min(along_x, along_y);
}

}  // namespace

geometry::TriangleMesh makeHolePlateMesh(const robot::WorkCellLayout& cell,
                                         const robot::HoleContour& hole, int samples) {
  if (samples < robot::HoleContour::kMinSamples) {
    throw std::invalid_argument("makeHolePlateMesh: samples = " + std::to_string(samples) +
                                ", expected at least 16");
  }
  if (!(cell.plate_thickness > 0.0) || !(cell.plate_size.minCoeff() > 0.0)) {
    throw std::invalid_argument("makeHolePlateMesh: plate size and thickness must be > 0");
  }
  const Eigen::Vector2d half_size = 0.5 * cell.plate_size;
  const double top_z = cell.plate_height;
  const double bottom_z = cell.plate_height - cell.plate_thickness;
  const int n = samples;

  // Top face: rings from the hole out to the rim at geometrically growing fractions of the
  // span, so the triangles the object can touch (near the hole) are small and compact; long
  // slivers there would make the mesh-mesh contact test many far-away faces. The bottom face
  // is a single ring of quads (only an object coming from below would touch it).
  const int rings = static_cast<int>(kTopRingFractions.size());  // including the rim
  const int top_count = (rings + 1) * n;
  auto top = [n](int ring, int k) { return ring * n + k % n; };
  auto bottom_inner = [n, top_count](int k) { return top_count + k % n; };
  auto bottom_outer = [n, top_count](int k) { return top_count + n + k % n; };
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, top_count + 2 * n);
  for (int k = 0; k < n; ++k) {
    const double theta = kTwoPi * k / n;
    const double inner = hole.radiusAt(theta);
    const double outer = rimRadius(half_size, theta);
    if (!(inner < outer - 1e-4)) {
      throw std::invalid_argument("makeHolePlateMesh: hole radius " + std::to_string(inner) +
                                  " m at angle " + std::to_string(theta) +
                                  " rad reaches the plate rim (" + std::to_string(outer) + " m)");
    }
    const Eigen::Vector2d dir(std::cos(theta), std::sin(theta));
    auto at = [&](double radius) -> Eigen::Vector2d { return cell.plate_centre + radius * dir; };
    mesh.vertices.col(top(0, k)) << at(inner), top_z;
    for (int j = 0; j < rings; ++j) {
      mesh.vertices.col(top(j + 1, k)) << at(inner + kTopRingFractions[j] * (outer - inner)), top_z;
    }
    mesh.vertices.col(bottom_inner(k)) << at(inner), bottom_z;
    mesh.vertices.col(bottom_outer(k)) << at(outer), bottom_z;
  }

  mesh.faces.resize(3, 2 * n * (rings + 3));
  int f = 0;
  auto quad = [&](int a, int b, int c, int d) {  // a-b-c-d counter-clockwise from outside
    mesh.faces.col(f++) << a, b, c;
    mesh.faces.col(f++) << a, c, d;
  };
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < rings; ++j)
      quad(top(j, k), top(j + 1, k), top(j + 1, k + 1), top(j, k + 1));
    quad(bottom_inner(k), bottom_inner(k + 1), bottom_outer(k + 1), bottom_outer(k));  // -z
    quad(top(rings, k), bottom_outer(k), bottom_outer(k + 1), top(rings, k + 1));      // rim
    quad(top(0, k), top(0, k + 1), bottom_inner(k + 1), bottom_inner(k));              // hole wall
  }
  return mesh;
}

}  // namespace tactex::sim
