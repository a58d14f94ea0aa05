// Hole plate mesh: both faces are annuli between the hole contour and the plate rim, sampled
// at the same polar angles so each annulus is a ring of quads; walls join top and bottom.
#include "simbody_plate_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tactex::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Distance from the plate centre to the rectangle's rim along angle theta.
double rimRadius(const Eigen::Vector2d& half_size, double theta) {
  const double c = std::abs(std::cos(theta));
  const double s = std::abs(std::sin(theta));
  const double along_x = c > 1e-12 ? half_size.x() / c : INFINITY;
  const double along_y = s > 1e-12 ? half_size.y() / s : INFINITY;
  return std::min(along_x, along_y);
}

}  // namespace

robot::TriangleMesh makeHolePlateMesh(const robot::WorkCellLayout& cell,
                                      const robot::HoleContour& hole, int samples) {
  if (samples < robot::HoleContour::kMinSamples) {
    throw std::invalid_argument("makeHolePlateMesh: samples = " + std::to_string(samples) +
                                ", expected at least 16");
  }
  if (!(cell.plate_thickness > 0.0) || !(cell.plate_size.minCoeff() > 0.0)) {
    throw std::invalid_argument("makeHolePlateMesh: plate size and thickness must be > 0");
  }
  const Eigen::Vector2d half_size = 0.5 * cell.plate_size;
  const double top = cell.plate_height;
  const double bottom = cell.plate_height - cell.plate_thickness;
  const int n = samples;

  // Vertex rings: 0 inner top, 1 outer top, 2 inner bottom, 3 outer bottom.
  robot::TriangleMesh mesh;
  mesh.vertices.resize(3, 4 * n);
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
    const Eigen::Vector2d p_in = cell.plate_centre + inner * dir;
    const Eigen::Vector2d p_out = cell.plate_centre + outer * dir;
    mesh.vertices.col(k) << p_in, top;
    mesh.vertices.col(n + k) << p_out, top;
    mesh.vertices.col(2 * n + k) << p_in, bottom;
    mesh.vertices.col(3 * n + k) << p_out, bottom;
  }

  mesh.faces.resize(3, 8 * n);
  int f = 0;
  auto quad = [&](int a, int b, int c, int d) {  // a-b-c-d counter-clockwise from outside
    mesh.faces.col(f++) << a, b, c;
    mesh.faces.col(f++) << a, c, d;
  };
  for (int k = 0; k < n; ++k) {
    const int j = (k + 1) % n;
    const int it = k, ot = n + k, ib = 2 * n + k, ob = 3 * n + k;
    const int it2 = j, ot2 = n + j, ib2 = 2 * n + j, ob2 = 3 * n + j;
    quad(it, ot, ot2, it2);  // top, normal +z
    quad(ib, ib2, ob2, ob);  // bottom, normal -z
    quad(ot, ob, ob2, ot2);  // rim, normal away from the centre
    quad(it, it2, ib2, ib);  // hole wall, normal toward the hole's axis
  }
  return mesh;
}

}  // namespace tactex::sim
