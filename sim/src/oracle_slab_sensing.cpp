// ORACLE sensing: true surface samples of the slab a revolution explores (evaluation only).
#include "tactex/sim/oracle_slab_sensing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace tactex::sim {
namespace {

struct Triangle {
  Eigen::Vector3d a, b, c;
};

// Keeps the part of a convex polygon with sign * (normal . p) <= limit.
int clipByPlane(const std::array<Eigen::Vector3d, 5>& in, int count, const Eigen::Vector3d& normal,
                double sign, double limit, std::array<Eigen::Vector3d, 5>& out) {
  int n = 0;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d& p = in[i];
    const Eigen::Vector3d& q = in[(i + 1) % count];
    const double dp = sign * normal.dot(p) - limit;
    const double dq = sign * normal.dot(q) - limit;
    if (dp <= 0.0) out[n++] = p;
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0)) out[n++] = p + dp / (dp - dq) * (q - p);
  }
  return n;
}

// The mesh's surface cut to the slab, as triangles.
std::vector<Triangle> slabTriangles(const geometry::TriangleMesh& mesh, const OracleSlab& slab) {
  std::vector<Triangle> pieces;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    std::array<Eigen::Vector3d, 5> polygon{mesh.vertices.col(mesh.faces(0, f)),
                                           mesh.vertices.col(mesh.faces(1, f)),
                                           mesh.vertices.col(mesh.faces(2, f))};
    std::array<Eigen::Vector3d, 5> clipped;
    int count = clipByPlane(polygon, 3, slab.normal, 1.0, slab.centre + slab.half_width, clipped);
    count =
        clipByPlane(clipped, count, slab.normal, -1.0, -(slab.centre - slab.half_width), polygon);
    for (int i = 1; i + 1 < count; ++i)
      pieces.push_back({polygon[0], polygon[i], polygon[i + 1]});
  }
  return pieces;
}

}  // namespace

OracleSlab oracleExploredSlab(const Oracle& oracle, const robot::GripperModel& model,
                              const robot::JointVector& joints) {
  const Eigen::Isometry3d hand_from_object = oracle.objectInHand();
  const Eigen::Vector3d axis = (robot::GripperModel::rollerAxis(joints[robot::kLeftPitch]) +
                                robot::GripperModel::rollerAxis(joints[robot::kRightPitch]))
                                   .normalized();
  if (!axis.allFinite()) {
    throw std::invalid_argument("oracleExploredSlab: the two roller axes are opposite (pitch " +
                                std::to_string(joints[robot::kLeftPitch]) + " vs " +
                                std::to_string(joints[robot::kRightPitch]) + " rad)");
  }
  // Hand points x with |axis . x| <= axial_length / 2 (the rollers' mid-length lies on the
  // grasp axis), written in the object frame.
  OracleSlab slab;
  slab.normal = hand_from_object.linear().transpose() * axis;
  slab.centre = -axis.dot(hand_from_object.translation());
  slab.half_width = 0.5 * model.sensor.axial_length;
  return slab;
}

Eigen::Matrix3Xd oracleSlabSurfacePoints(const Oracle& oracle, const OracleSlab& slab, int count,
                                         std::mt19937_64& rng) {
  if (count < 1) {
    throw std::invalid_argument("oracleSlabSurfacePoints: count = " + std::to_string(count) +
                                ", expected >= 1");
  }
  if (!slab.normal.allFinite() || std::abs(slab.normal.norm() - 1.0) > 1e-9 ||
      !std::isfinite(slab.centre) || !(slab.half_width > 0.0) || !std::isfinite(slab.half_width)) {
    throw std::invalid_argument(
        "oracleSlabSurfacePoints: the slab needs a unit normal, a finite "
        "centre and a finite half width > 0");
  }
  const std::vector<Triangle> pieces = slabTriangles(oracle.objectMesh(), slab);
  std::vector<double> cumulative_area;
  cumulative_area.reserve(pieces.size());
  double total = 0.0;
  for (const Triangle& t : pieces) {
    total += 0.5 * (t.b - t.a).cross(t.c - t.a).norm();
    cumulative_area.push_back(total);
  }
  if (!(total > 0.0)) {
    throw std::invalid_argument("oracleSlabSurfacePoints: the slab (centre " +
                                std::to_string(slab.centre) + " m, half width " +
                                std::to_string(slab.half_width) + " m) misses the object");
  }
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::Matrix3Xd points(3, count);
  for (int i = 0; i < count; ++i) {
    const auto it =
        std::upper_bound(cumulative_area.begin(), cumulative_area.end(), uniform(rng) * total);
    const Triangle& t =
        pieces[std::min<std::size_t>(it - cumulative_area.begin(), pieces.size() - 1)];
    // Uniform in a triangle: fold the unit square's upper half back.
    double u = uniform(rng), v = uniform(rng);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    points.col(i) = t.a + u * (t.b - t.a) + v * (t.c - t.a);
  }
  return points;
}

}  // namespace tactex::sim
