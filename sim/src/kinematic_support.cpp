// Cylinder support by branch and bound over Simbody's OBB tree.
//
// The cylinder (radius rho, axis y) slides along x toward the object; it first touches where
// g = x - sqrt(rho^2 - z^2) is smallest. g is convex along any segment (a linear term minus a
// concave root of an affine argument) and grows with x at fixed z, so over a planar polygon
// its minimum lies on the polygon's edges, and along an edge it has a closed-form stationary
// point. A box's projection bounds g from below, which prunes the tree.
#include "kinematic_support.hpp"

#include <SimTKcommon.h>
#include <simmath/internal/ContactGeometry.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "flat_obb_tree.hpp"
#include "object_tree.hpp"

namespace tactex::sim::kinematic {
namespace {

struct Best {
  double value = std::numeric_limits<double>::infinity();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  bool found = false;
};

// m added to a hint's value before it bounds the search: far above the rounding of a point
// taken from one frame to another, far below any difference the search resolves.
constexpr double kHintSlack = 1e-9;

double supportValue(const Eigen::Vector3d& p, double radius) {
  return p.x() - std::sqrt(std::max(0.0, radius * radius - p.z() * p.z()));
}

void consider(const Eigen::Vector3d& p, double radius, Best& best) {
  const double value = supportValue(p, radius);
  if (value < best.value) best = Best{value, p, true};
}

// Minimum of g along p0 -> p1, restricted to |z| <= radius.
void edgeMinimum(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double radius, Best& best) {
  const Eigen::Vector3d step = p1 - p0;
  double lo = 0.0, hi = 1.0;
  if (step.z() == 0.0) {
    if (std::abs(p0.z()) > radius) return;
  } else {
    double a = (-radius - p0.z()) / step.z();
    double b = (radius - p0.z()) / step.z();
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
    if (lo > hi) return;
  }
  consider(p0 + lo * step, radius, best);
  consider(p0 + hi * step, radius, best);
  if (step.z() != 0.0) {
    // g'(s) = dx + dz z / sqrt(rho^2 - z^2) = 0  <=>  z = k rho / sqrt(1 + k^2), k = -dx/dz.
    const double k = -step.x() / step.z();
    const double z_star = k * radius / std::sqrt(1.0 + k * k);
    const double s = (z_star - p0.z()) / step.z();
    if (s > lo && s < hi) consider(p0 + s * step, radius, best);
  }
}

// Keeps the part of a convex polygon with sign * y <= half_length (Sutherland-Hodgman).
int clipAxial(const std::array<Eigen::Vector3d, 5>& in, int count, double sign, double half_length,
              std::array<Eigen::Vector3d, 5>& out) {
  int n = 0;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % count];
    const double da = sign * a.y() - half_length;
    const double db = sign * b.y() - half_length;
    if (da <= 0.0) out[n++] = a;
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      out[n++] = a + (da / (da - db)) * (b - a);
    }
  }
  return n;
}

void triangleMinimum(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     double radius, double half_length, Best& best) {
  std::array<Eigen::Vector3d, 5> polygon{a, b, c, a, a};
  std::array<Eigen::Vector3d, 5> clipped;
  int count = clipAxial(polygon, 3, 1.0, half_length, clipped);
  count = clipAxial(clipped, count, -1.0, half_length, polygon);
  for (int i = 0; i < count; ++i) {
    edgeMinimum(polygon[i], polygon[(i + 1) % count], radius, best);
  }
}

}  // namespace

struct SupportFinder::Impl {
  std::shared_ptr<const detail::ObjectTree> object;  // shared with the renderer
  const detail::FlatObbTree& flat_tree;
  const Eigen::Matrix3Xd& vertices;
  const Eigen::Matrix3Xi& faces;

  explicit Impl(std::shared_ptr<const detail::ObjectTree> tree)
      : object(std::move(tree)),
        flat_tree(object->flat),
        vertices(object->vertices),
        faces(object->faces) {}

  struct Pending {
    int node;
    double bound;
  };
  mutable std::vector<Pending> stack;

  bool search(const Eigen::Isometry3d& frame_from_object, double radius, double half_length,
              double above, CylinderSupport& out) const;

  // Lower bound of g over a tree node's box, or +inf when the box misses the cylinder's reach.
  static double lowerBound(const detail::FlatObbNode& box,
                           const Eigen::Isometry3d& frame_from_object, double radius,
                           double half_length) {
    const Eigen::Vector3d centre = frame_from_object * box.centre;
    const Eigen::Vector3d reach = (frame_from_object.linear() * box.axes).cwiseAbs() * box.half;
    if (centre.y() - reach.y() > half_length || centre.y() + reach.y() < -half_length) {
      return std::numeric_limits<double>::infinity();
    }
    const double z_near = std::max(0.0, std::abs(centre.z()) - reach.z());
    if (z_near > radius) return std::numeric_limits<double>::infinity();
    return centre.x() - reach.x() - std::sqrt(radius * radius - z_near * z_near);
  }
};

SupportFinder::SupportFinder(const geometry::TriangleMesh& mesh)
    : impl_(std::make_unique<Impl>(detail::sharedObjectTree(mesh, "SupportFinder"))) {
  impl_->stack.reserve(impl_->flat_tree.nodes.size() + 2);
}

SupportFinder::~SupportFinder() = default;
SupportFinder::SupportFinder(SupportFinder&&) noexcept = default;
SupportFinder& SupportFinder::operator=(SupportFinder&&) noexcept = default;

bool SupportFinder::find(const Eigen::Isometry3d& frame_from_object, double radius,
                         double half_length, CylinderSupport& out,
                         const Eigen::Vector3d* hint) const {
  if (hint != nullptr) {
    const Eigen::Vector3d p = frame_from_object * *hint;
    if (std::abs(p.y()) <= half_length && std::abs(p.z()) <= radius &&
        impl_->search(frame_from_object, radius, half_length, supportValue(p, radius) + kHintSlack,
                      out)) {
      return true;
    }
  }
  return impl_->search(frame_from_object, radius, half_length,
                       std::numeric_limits<double>::infinity(), out);
}

// Branch and bound from `above`: only points whose value lies below it are taken. Nodes are
// visited in the same order whatever `above` is (by their own bounds), so while the minimum
// lies below it the first point found with the minimum value is the same.
bool SupportFinder::Impl::search(const Eigen::Isometry3d& frame_from_object, double radius,
                                 double half_length, double above, CylinderSupport& out) const {
  const Impl& impl = *this;
  const std::vector<detail::FlatObbNode>& nodes = impl.flat_tree.nodes;
  Best best;
  best.value = above;
  impl.stack.clear();
  impl.stack.push_back({0, Impl::lowerBound(nodes[0], frame_from_object, radius, half_length)});
  while (!impl.stack.empty()) {
    const Impl::Pending pending = impl.stack.back();
    impl.stack.pop_back();
    if (!(pending.bound < best.value)) continue;
    const detail::FlatObbNode& node = nodes[pending.node];
    if (node.isLeaf()) {
      for (int i = node.begin; i < node.end; ++i) {
        const int face = impl.flat_tree.triangles[i];
        triangleMinimum(frame_from_object * impl.vertices.col(impl.faces(0, face)),
                        frame_from_object * impl.vertices.col(impl.faces(1, face)),
                        frame_from_object * impl.vertices.col(impl.faces(2, face)), radius,
                        half_length, best);
      }
      continue;
    }
    const double first_bound =
        Impl::lowerBound(nodes[node.first], frame_from_object, radius, half_length);
    const double second_bound =
        Impl::lowerBound(nodes[node.second], frame_from_object, radius, half_length);
    // Depth first, the more promising child on top so it tightens the bound early.
    if (first_bound < second_bound) {
      impl.stack.push_back({node.second, second_bound});
      impl.stack.push_back({node.first, first_bound});
    } else {
      impl.stack.push_back({node.first, first_bound});
      impl.stack.push_back({node.second, second_bound});
    }
  }
  if (!best.found) return false;
  out.offset = best.value;
  out.contact = best.point;
  return true;
}

}  // namespace tactex::sim::kinematic
