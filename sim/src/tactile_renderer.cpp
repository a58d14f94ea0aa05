// Tactile height maps by culling the object mesh with Simbody's OBB tree against the gel shell
// and ray-testing only the pixels under each surviving triangle's footprint.
//
// Per pixel the ray is followed outward from the rigid core (radius r - t) to the undeformed
// gel surface (radius r). The first mesh crossing on that segment decides the depth: an entry
// at radius s means the object surface is at s, depth r - s; an exit means the core point is
// already inside the object, so the gel is fully compressed (depth t). A segment with no
// crossing lies wholly inside or wholly outside the object; such pixels form connected regions
// (a surface separating two of them would have to cross the shell between them), and one
// Simbody ray cast per region tells which.
#include "tactex/sim/tactile_renderer.hpp"

#include <SimTKcommon.h>
#include <simmath/internal/ContactGeometry.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "flat_obb_tree.hpp"
#include "object_tree.hpp"
#include "tactile_regions.hpp"

namespace tactex::sim {
namespace {

using TriMesh = SimTK::ContactGeometry::TriangleMesh;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kBarycentricSlack = 1e-12;  // accept rays through shared edges on both sides
constexpr double kBoxPadding = 1e-6;         // m, keeps the cull conservative under rounding

// Uniform pixel spacing along one sensor coordinate: value(i) = first + i * step.
struct UniformAxis {
  double first = 0.0;
  double step = 0.0;
  int count = 0;

  // Pixel indices whose centre lies in [lo, hi], clamped to the grid (empty if lo_i > hi_i).
  void indexRange(double lo, double hi, int& lo_i, int& hi_i) const {
    double a = (lo - first) / step;
    double b = (hi - first) / step;
    if (a > b) std::swap(a, b);
    lo_i = std::max(0, static_cast<int>(std::ceil(a - 1e-9)));
    hi_i = std::min(count - 1, static_cast<int>(std::floor(b + 1e-9)));
  }
};

template <typename Value>
UniformAxis uniformAxis(int count, Value value, const char* what) {
  if (count < 1) {
    throw std::invalid_argument(std::string("TactileRenderer: sensor ") + what +
                                " count must be >= 1, got " + std::to_string(count));
  }
  UniformAxis axis{value(0), count > 1 ? (value(count - 1) - value(0)) / (count - 1) : 1.0, count};
  for (int i = 0; i < count; ++i) {
    const double expected = axis.first + i * axis.step;
    if (std::abs(value(i) - expected) > 1e-9 * (1.0 + std::abs(expected))) {
      throw std::invalid_argument(std::string("TactileRenderer: sensor ") + what +
                                  " positions are not uniformly spaced at pixel " +
                                  std::to_string(i));
    }
  }
  if (count > 1 && !(axis.step != 0.0)) {
    throw std::invalid_argument(std::string("TactileRenderer: sensor ") + what +
                                " positions do not advance");
  }
  return axis;
}

// Separating-axis test of an oriented box (centre, axes, half extents, all in the roller
// frame) against an axis-aligned one, on the six face normals: conservative (the nine edge
// cross products are skipped), which only lets a few extra nodes through.
bool mayOverlap(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
                const Eigen::Vector3d& half, const Eigen::AlignedBox3d& box) {
  const Eigen::Vector3d box_half = 0.5 * box.sizes();
  const Eigen::Vector3d offset = centre - box.center();
  const Eigen::Matrix3d reach = axes.cwiseAbs();
  if (((offset.cwiseAbs() - reach * half).array() > box_half.array()).any()) return false;
  const Eigen::Vector3d along = axes.transpose() * offset;
  return !((along.cwiseAbs() - reach.transpose() * box_half).array() > half.array()).any();
}

}  // namespace

struct TactileRenderer::Impl {
  robot::GripperModel model;
  std::shared_ptr<const detail::ObjectTree> object;  // shared with the support finder
  const TriMesh& tree;                               // OBB tree and the exact ray cast
  const Eigen::Matrix3Xd& vertices;  // object frame, in the tree's own face numbering
  const Eigen::Matrix3Xi& faces;
  const detail::FlatObbTree& flat_tree;
  UniformAxis axial;                  // col -> y
  UniformAxis angular;                // row -> phi
  std::vector<Eigen::Vector3d> rays;  // per row, roller frame
  // The gel shell sector the pixel rays cross, bounded by one box per band of rows: a single
  // box would take in flat surfaces well outside the curved shell.
  static constexpr int kBands = 4;
  std::array<Eigen::AlignedBox3d, kBands> shell_boxes;
  Eigen::AlignedBox3d shell_union;
  double core_radius = 0.0;  // r - t
  double gel_radius = 0.0;   // r
  double gel_thickness = 0.0;

  // Scratch reused by every render call (a renderer serves one thread at a time).
  mutable std::vector<int> candidates;
  mutable std::vector<int> stack;
  // Per pixel, the nearest crossing above the core found so far and the depth it implies
  // (NaN while none lies within the gel): kept side by side so both fill as plain arrays.
  mutable std::vector<double> hit_radius;
  mutable std::vector<double> depth;
  mutable detail::RegionFiller regions;

  Impl(const robot::GripperModel& gripper, const geometry::TriangleMesh& mesh);

  bool sphereNearShell(const Eigen::Vector3d& centre, double radius) const;
  bool nearShell(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
                 const Eigen::Vector3d& half) const;
  void cull(const Eigen::Isometry3d& roller_from_object) const;
  void rasterize(const Eigen::Isometry3d& roller_from_object) const;
  void rasterizeTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c) const;
  void resolveUntouchedRegions(const Eigen::Isometry3d& object_from_roller) const;
  bool coreInside(int row, int col, const Eigen::Isometry3d& object_from_roller) const;
  void writeMap(double sigma, std::mt19937_64& rng, robot::TactileMap& out) const;
};

TactileRenderer::Impl::Impl(const robot::GripperModel& gripper, const geometry::TriangleMesh& mesh)
    : model(gripper),
      object(detail::sharedObjectTree(mesh, "TactileRenderer")),
      tree(*object->mesh),
      vertices(object->vertices),
      faces(object->faces),
      flat_tree(object->flat),
      regions(gripper.sensor.rows, gripper.sensor.cols) {
  const robot::TactileSensorGeometry& sensor = model.sensor;
  gel_radius = model.roller_radius;
  gel_thickness = sensor.gel_thickness;
  core_radius = gel_radius - gel_thickness;
  if (!(gel_thickness > 0.0) || !(core_radius > 0.0)) {
    throw std::invalid_argument(
        "TactileRenderer: gel_thickness must be in (0, roller_radius), "
        "got " +
        std::to_string(gel_thickness));
  }
  axial = uniformAxis(
      sensor.cols, [&](int col) { return sensor.axialPosition(col); }, "axial");
  angular = uniformAxis(
      sensor.rows, [&](int row) { return sensor.arcAngle(row); }, "angular");

  const int face_count = tree.getNumFaces();

  rays.resize(sensor.rows);
  for (auto& box : shell_boxes)
    box.setEmpty();
  for (int row = 0; row < sensor.rows; ++row) {
    rays[row] = model.pixelRay(row);
    // The footprint test measures phi as atan2(z, x); the ray must follow that convention.
    const double phi = sensor.arcAngle(row);
    if ((rays[row] - Eigen::Vector3d(std::cos(phi), 0.0, std::sin(phi))).norm() > 1e-9) {
      throw std::invalid_argument("TactileRenderer: pixelRay(" + std::to_string(row) +
                                  ") is not (cos phi, 0, sin phi) of arcAngle(row)");
    }
    Eigen::AlignedBox3d& box = shell_boxes[row * kBands / sensor.rows];
    for (double radius : {core_radius, gel_radius}) {
      for (int col : {0, sensor.cols - 1}) {
        box.extend(Eigen::Vector3d(0.0, sensor.axialPosition(col), 0.0) + radius * rays[row]);
      }
    }
  }
  shell_union.setEmpty();
  for (auto& box : shell_boxes) {
    box.min().array() -= kBoxPadding;
    box.max().array() += kBoxPadding;
    shell_union.extend(box);
  }

  candidates.reserve(face_count);
  stack.reserve(flat_tree.nodes.size());
  hit_radius.resize(sensor.pixelCount());
  depth.resize(sensor.pixelCount());
}

// The shell is a thin curved sector: most nodes lie wholly inside the core or beyond the gel
// surface, which the node's bounding sphere shows for a fraction of the box tests' cost.
bool TactileRenderer::Impl::sphereNearShell(const Eigen::Vector3d& centre, double radius) const {
  const double axis_distance = std::sqrt(centre.x() * centre.x() + centre.z() * centre.z());
  return axis_distance + radius >= core_radius - kBoxPadding &&
         axis_distance - radius <= gel_radius + kBoxPadding;
}

bool TactileRenderer::Impl::nearShell(const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
                                      const Eigen::Vector3d& half) const {
  // Most nodes miss the whole shell: one test against the bands' union rejects them.
  if (!mayOverlap(centre, axes, half, shell_union)) return false;
  for (const Eigen::AlignedBox3d& box : shell_boxes) {
    if (mayOverlap(centre, axes, half, box)) return true;
  }
  return false;
}

// Collects the faces of tree leaves whose boxes may overlap the shell (roller frame tests).
void TactileRenderer::Impl::cull(const Eigen::Isometry3d& roller_from_object) const {
  const Eigen::Matrix3d rotation = roller_from_object.linear();
  candidates.clear();
  stack.clear();
  stack.push_back(0);
  while (!stack.empty()) {
    const detail::FlatObbNode& node = flat_tree.nodes[stack.back()];
    stack.pop_back();
    const Eigen::Vector3d centre = roller_from_object * node.centre;
    if (!sphereNearShell(centre, node.bounding_radius)) continue;
    if (!nearShell(centre, rotation * node.axes, node.half)) continue;
    if (node.isLeaf()) {
      candidates.insert(candidates.end(), flat_tree.triangles.begin() + node.begin,
                        flat_tree.triangles.begin() + node.end);
    } else {
      stack.push_back(node.first);
      stack.push_back(node.second);
    }
  }
}

void TactileRenderer::Impl::rasterize(const Eigen::Isometry3d& roller_from_object) const {
  std::fill(hit_radius.begin(), hit_radius.end(), kInfinity);
  std::fill(depth.begin(), depth.end(), std::numeric_limits<double>::quiet_NaN());
  for (int face : candidates) {
    const Eigen::Vector3d a = roller_from_object * vertices.col(faces(0, face));
    const Eigen::Vector3d b = roller_from_object * vertices.col(faces(1, face));
    const Eigen::Vector3d c = roller_from_object * vertices.col(faces(2, face));
    Eigen::AlignedBox3d bounds(a);
    bounds.extend(b);
    bounds.extend(c);
    for (const Eigen::AlignedBox3d& box : shell_boxes) {
      if (bounds.intersects(box)) {
        rasterizeTriangle(a, b, c);
        break;
      }
    }
  }
}

// Ray-tests the triangle (roller frame, counter-clockwise from outside) against the pixels
// whose (axial, angle) centre lies in its footprint, keeping each pixel's nearest crossing
// above the core. The footprint is exact in y; in phi it is the vertices' angle range, which
// bounds the triangle when it lies in the half space x > 0 (it does not reach the axis then).
void TactileRenderer::Impl::rasterizeTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                              const Eigen::Vector3d& c) const {
  int col_lo = 0, col_hi = 0;
  axial.indexRange(std::min({a.y(), b.y(), c.y()}), std::max({a.y(), b.y(), c.y()}), col_lo,
                   col_hi);
  int row_lo = 0, row_hi = angular.count - 1;
  if (a.x() > 0.0 && b.x() > 0.0 && c.x() > 0.0) {
    // phi = atan(z / x) is monotonic in z / x here: two arctangents per triangle suffice.
    const double ta = a.z() / a.x(), tb = b.z() / b.x(), tc = c.z() / c.x();
    angular.indexRange(std::atan(std::min({ta, tb, tc})), std::atan(std::max({ta, tb, tc})), row_lo,
                       row_hi);
  }
  if (col_lo > col_hi || row_lo > row_hi) return;

  // Moller-Trumbore with the ray origin (0, y, 0): only tvec's y varies along a row.
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const int cols = axial.count;
  for (int row = row_lo; row <= row_hi; ++row) {
    const Eigen::Vector3d& ray = rays[row];
    const Eigen::Vector3d pvec = ray.cross(e2);
    const double det = e1.dot(pvec);
    if (std::abs(det) < 1e-30) continue;  // ray parallel to the triangle's plane
    const double inv_det = 1.0 / det;
    const bool entry = det > 0.0;  // det = -ray . (e1 x e2): the ray meets the outer side
    for (int col = col_lo; col <= col_hi; ++col) {
      const Eigen::Vector3d tvec(-a.x(), axial.first + col * axial.step - a.y(), -a.z());
      const double u = tvec.dot(pvec) * inv_det;
      if (u < -kBarycentricSlack || u > 1.0 + kBarycentricSlack) continue;
      const Eigen::Vector3d qvec = tvec.cross(e1);
      const double v = ray.dot(qvec) * inv_det;
      if (v < -kBarycentricSlack || u + v > 1.0 + kBarycentricSlack) continue;
      const double radius = e2.dot(qvec) * inv_det;
      const int pixel = row * cols + col;
      if (radius >= core_radius && radius < hit_radius[pixel]) {
        // An entry at radius s puts the surface at s; an exit means the core is inside.
        hit_radius[pixel] = radius;
        depth[pixel] = radius > gel_radius ? std::numeric_limits<double>::quiet_NaN()
                                           : (entry ? gel_radius - radius : gel_thickness);
      }
    }
  }
}

bool TactileRenderer::Impl::coreInside(int row, int col,
                                       const Eigen::Isometry3d& object_from_roller) const {
  const Eigen::Vector3d start =
      object_from_roller *
      (Eigen::Vector3d(0.0, axial.first + col * axial.step, 0.0) + core_radius * rays[row]);
  const Eigen::Vector3d direction = object_from_roller.linear() * rays[row];
  SimTK::Real distance = 0.0;
  SimTK::UnitVec3 normal;
  const bool hit = tree.intersectsRay(SimTK::Vec3(start.x(), start.y(), start.z()),
                                      SimTK::UnitVec3(direction.x(), direction.y(), direction.z()),
                                      distance, normal);
  // Leaving through the first surface met means the start point was inside.
  return hit &&
         (normal[0] * direction.x() + normal[1] * direction.y() + normal[2] * direction.z()) > 0.0;
}

// Each 4-connected region of crossing-free pixels is wholly inside or wholly outside: one ray
// cast per region settles it.
void TactileRenderer::Impl::resolveUntouchedRegions(
    const Eigen::Isometry3d& object_from_roller) const {
  regions.fill(depth, [&](int row, int col) {
    return coreInside(row, col, object_from_roller) ? gel_thickness : 0.0;
  });
}

void TactileRenderer::Impl::writeMap(double sigma, std::mt19937_64& rng,
                                     robot::TactileMap& out) const {
  const int rows = angular.count;
  const int cols = axial.count;
  if (out.depth.rows() != rows || out.depth.cols() != cols) out.depth.resize(rows, cols);
  if (out.valid.rows() != rows || out.valid.cols() != cols) out.valid.resize(rows, cols);
  std::normal_distribution<double> noise(0.0, sigma > 0.0 ? sigma : 1.0);
  // Most pixels are out of contact: clear everything, then visit the contact pixels.
  out.depth.setZero();
  out.valid.setZero();
  float* depth_out = out.depth.data();
  std::uint8_t* valid_out = out.valid.data();
  const int count = rows * cols;
  for (int p = 0; p < count; ++p) {
    double d = depth[p];
    if (!(d > 0.0)) continue;
    if (sigma > 0.0) d = std::clamp(d + noise(rng), 0.0, gel_thickness);
    depth_out[p] = static_cast<float>(d);
    valid_out[p] = 1;
  }
}

TactileRenderer::TactileRenderer(const robot::GripperModel& model,
                                 const geometry::TriangleMesh& object_mesh)
    : impl_(std::make_unique<Impl>(model, object_mesh)) {}

TactileRenderer::~TactileRenderer() = default;
TactileRenderer::TactileRenderer(TactileRenderer&&) noexcept = default;
TactileRenderer& TactileRenderer::operator=(TactileRenderer&&) noexcept = default;

void TactileRenderer::render(const Eigen::Isometry3d& roller_from_object, double depth_noise_sigma,
                             std::mt19937_64& rng, robot::TactileMap& out) const {
  if (!std::isfinite(depth_noise_sigma) || depth_noise_sigma < 0.0) {
    throw std::invalid_argument(
        "TactileRenderer::render: depth_noise_sigma must be finite and "
        ">= 0, got " +
        std::to_string(depth_noise_sigma));
  }
  if (!roller_from_object.matrix().allFinite()) {
    throw std::invalid_argument("TactileRenderer::render: roller_from_object is not finite");
  }
  const Eigen::Isometry3d object_from_roller = roller_from_object.inverse();
  impl_->cull(roller_from_object);
  impl_->rasterize(roller_from_object);
  impl_->resolveUntouchedRegions(object_from_roller);
  impl_->writeMap(depth_noise_sigma, rng, out);
}

}  // namespace tactex::sim
