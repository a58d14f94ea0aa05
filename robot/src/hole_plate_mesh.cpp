// Both faces of the plate are annuli between the hole contour and the rim, sampled at the
// same polar angles so each annulus is made of rings of quads; walls join top and bottom.
#include "tactex/robot/hole_plate_mesh.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace tactex::robot {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Where the top face's rings lie, as fractions of the way from the hole to the rim.
constexpr std::array<double, 6> kTopRingFractions{0.02, 0.05, 0.1, 0.2, 0.4, 1.0};

struct PolarSample {
  double theta;  // rad
  double inner;  // m, the hole radius
  double outer;  // m, the rim
};

std::vector<PolarSample> polarSamples(const HolePlate& plate, const PlateMeshOptions& options) {
  const bool uniform = options.polar_samples > 0;
  if (uniform && options.polar_samples < HoleContour::kMinSamples) {
    throw std::invalid_argument(
        "holePlateMesh: polar_samples = " + std::to_string(options.polar_samples) +
        ", expected 0 or at least " + std::to_string(HoleContour::kMinSamples));
  }
  const int n = uniform ? options.polar_samples : plate.hole.size();
  std::vector<PolarSample> samples(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    PolarSample& sample = samples[static_cast<std::size_t>(k)];
    sample.theta = uniform ? kTwoPi * k / n : plate.hole.theta()[k];
    sample.inner = uniform ? plate.hole.radiusAt(sample.theta) : plate.hole.radius()[k];
    sample.outer = plate.rimRadius(sample.theta);
    if (!(sample.inner < sample.outer)) {
      throw std::invalid_argument(
          "holePlateMesh: the hole has radius " + std::to_string(sample.inner) + " m at angle " +
          std::to_string(sample.theta) + " rad and reaches the plate's edge (" +
          std::to_string(sample.outer) + " m)");
    }
  }
  return samples;
}

}  // namespace

geometry::TriangleMesh holePlateMesh(const HolePlate& plate, const PlateMeshOptions& options) {
  plate.validate();
  const std::vector<PolarSample> samples = polarSamples(plate, options);
  const int n = static_cast<int>(samples.size());
  const double bottom_z = -plate.thickness;

  const int rings = static_cast<int>(kTopRingFractions.size());  // including the rim
  const int top_count = (rings + 1) * n;
  auto top = [n](int ring, int k) { return ring * n + k % n; };
  auto bottom_inner = [n, top_count](int k) { return top_count + k % n; };
  auto bottom_outer = [n, top_count](int k) { return top_count + n + k % n; };
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, top_count + 2 * n);
  for (int k = 0; k < n; ++k) {
    const PolarSample& s = samples[static_cast<std::size_t>(k)];
    const Eigen::Vector2d dir(std::cos(s.theta), std::sin(s.theta));
    mesh.vertices.col(top(0, k)) << s.inner * dir, 0.0;
    for (int j = 0; j < rings; ++j) {
      mesh.vertices.col(top(j + 1, k))
          << (s.inner + kTopRingFractions[j] * (s.outer - s.inner)) * dir,
          0.0;
    }
    mesh.vertices.col(bottom_inner(k)) << s.inner * dir, bottom_z;
    mesh.vertices.col(bottom_outer(k)) << s.outer * dir, bottom_z;
  }

  mesh.faces.resize(3, 2 * static_cast<Eigen::Index>(n) * (rings + 3));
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

}  // namespace tactex::robot
