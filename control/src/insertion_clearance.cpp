#include "tactex/control/insertion_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "fcl_mesh.hpp"
#include "tactex/robot/hole_plate_mesh.hpp"
#include "tactex/robot/polar_region.hpp"

namespace tactex::control {
namespace {

// The plate with its hole grown by `distance` in every direction (the Minkowski sum with a
// disc), sampled at the hole's own count of uniform angles.
robot::HolePlate grownPlate(const robot::HolePlate& plate, const robot::PolarRegion& hole,
                            double distance) {
  robot::HolePlate grown = plate;
  grown.hole = robot::HoleContour::fromUniformRadii(
      hole.grown(distance, static_cast<int>(hole.radii().size())), plate.hole.clearance());
  return grown;
}

// How far (up to `limit`) the hole can grow before the plate would reach its edge
// (HolePlate::holeSampleAtTheEdge), found by bisection to `resolution`.
double growthRoom(const robot::HolePlate& plate, const robot::PolarRegion& hole, double limit,
                  double resolution) {
  if (grownPlate(plate, hole, limit).holeSampleAtTheEdge() < 0) return limit;
  double inside = 0.0;
  double outside = limit;
  while (outside - inside > resolution) {
    const double mid = 0.5 * (inside + outside);
    (grownPlate(plate, hole, mid).holeSampleAtTheEdge() < 0 ? inside : outside) = mid;
  }
  return inside;
}

const Eigen::IOFormat kVectorFormat(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", ", ");

// m above the smallest distance so far where a height's distance query starts (see sweep):
// far above the rounding of FCL's bounding-volume distances, far below any clearance.
constexpr double kDistanceSlack = 1e-9;
// m beyond the object's reach about the hole axis where plate faces are still checked: far
// above rounding, so a face FCL could find touching the object is never dropped.
constexpr double kReachSlack = 1e-6;

struct SweepResult {
  bool collided = false;
  double min_distance = std::numeric_limits<double>::infinity();
  double height = 0.0;
};

// Distance at each height where the object overlaps the plate's slab -thickness..0.
// `first_height`, when finite, is checked before the others: during bisection the height that
// collided last time is the likeliest to collide again. `known_free`: a sweep over the same
// heights, object and plate found no collision, so only the distances remain to measure.
// `Model` is detail::FclMesh, or detail::FclObbMesh for collision checks alone.
template <typename Model>
SweepResult sweep(const std::shared_ptr<Model>& object_model, const Eigen::Quaterniond& rotation,
                  const Eigen::AlignedBox3d& rotated_bounds,
                  const std::shared_ptr<Model>& plate_model, double thickness,
                  const ClearanceOptions& options, bool measure_distance, bool known_free = false,
                  double first_height = std::numeric_limits<double>::quiet_NaN()) {
  fcl::CollisionObjectd plate_object(plate_model, fcl::Transform3d::Identity());
  // Heights of the object origin that bring some of it into the slab, plus one step of margin.
  const double top = -rotated_bounds.min().z() + options.sweep_step;
  const double bottom = -thickness - rotated_bounds.max().z() - options.sweep_step;
  const int steps = std::max(2, static_cast<int>(std::ceil((top - bottom) / options.sweep_step)));
  SweepResult result;
  const int first = std::isfinite(first_height) ? -1 : 0;
  // One FCL object moved from height to height: building one per height would recompute the
  // mesh's local bounding box each time; its world box is recomputed as the constructor does.
  fcl::CollisionObjectd moving(object_model);
  for (int i = first; i <= steps; ++i) {
    const double z = i < 0 ? first_height : top - (top - bottom) * i / steps;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation.toRotationMatrix();
    pose.translation() << options.lateral_offset, z;
    moving.setTransform(detail::toFcl(pose));
    moving.computeAABB();
    if (!known_free) {
      fcl::CollisionRequestd collision_request;
      fcl::CollisionResultd collision_result;
      fcl::collide(&moving, &plate_object, collision_request, collision_result);
      if (collision_result.isCollision()) {
        result.collided = true;
        result.min_distance = 0.0;
        result.height = z;
        return result;
      }
    }
    if constexpr (std::is_same_v<Model, detail::FclMesh>) {
      if (!measure_distance) continue;
      fcl::DistanceRequestd distance_request;
      distance_request.enable_nearest_points = false;
      // Only a distance below the smallest so far changes the result: FCL starts from just above
      // it and skips what lies farther. Nearer pairs are found as by the full distance (their
      // bounding volumes lie well inside that start), so minimum and height stay the same.
      fcl::DistanceResultd distance_result(result.min_distance + kDistanceSlack);
      fcl::distance(&moving, &plate_object, distance_request, distance_result);
      if (distance_result.min_distance < result.min_distance) {
        result.min_distance = distance_result.min_distance;
        result.height = z;
      }
    } else if (measure_distance) {
      throw std::logic_error("insertion clearance: distances need the OBBRSS models");
    }
  }
  return result;
}

// The largest distance of the object's points from the hole axis (plate z through the origin)
// with its origin at `offset`: in plate x, y every point of the object, at any height, lies
// within it (its triangles are the convex hulls of its vertices).
double footprintRadius(const geometry::TriangleMesh& object, const Eigen::Quaterniond& rotation,
                       const Eigen::Vector2d& offset) {
  const Eigen::Matrix3Xd turned = rotation.toRotationMatrix() * object.vertices;
  return ((turned.topRows<2>().colwise() + offset).colwise().norm()).maxCoeff();
}

// Distance in x, y from the axis to a triangle's projection: 0 when it covers the axis, else
// the nearest of its edges.
double axisDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.x() * v.y() - u.y() * v.x();
  };
  const double ab = cross(b - a, -a), bc = cross(c - b, -b), ca = cross(a - c, -c);
  if ((ab >= 0.0 && bc >= 0.0 && ca >= 0.0) || (ab <= 0.0 && bc <= 0.0 && ca <= 0.0)) return 0.0;
  const auto segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    const Eigen::Vector2d d = q - p;
    const double length2 = d.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp(-p.dot(d) / length2, 0.0, 1.0) : 0.0;
    return (p + t * d).norm();
  };
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

// The faces of `mesh` whose x, y projection comes within `radius` of the axis. The others
// cannot touch anything inside that radius, at any height: dropping them changes no collision
// check against such an object.
geometry::TriangleMesh facesWithin(const geometry::TriangleMesh& mesh, double radius) {
  geometry::TriangleMesh near;
  near.vertices = mesh.vertices;
  near.faces.resize(3, mesh.faceCount());
  int kept = 0;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector2d a = mesh.vertices.col(mesh.faces(0, f)).head<2>();
    const Eigen::Vector2d b = mesh.vertices.col(mesh.faces(1, f)).head<2>();
    const Eigen::Vector2d c = mesh.vertices.col(mesh.faces(2, f)).head<2>();
    if (axisDistance(a, b, c) <= radius) near.faces.col(kept++) = mesh.faces.col(f);
  }
  near.faces.conservativeResize(3, kept);
  return near;
}

}  // namespace

const robot::ParameterList<ClearanceOptions>& ClearanceOptions::parameters() {
  using robot::ValueRange;
  using O = ClearanceOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("ClearanceOptions");
    built
        .real("sweep_step", &O::sweep_step, "m", ValueRange::positive(),
              "spacing of the sampled heights along the insertion axis")
        .real("depth_resolution", &O::depth_resolution, "m", ValueRange::positive(),
              "interference depth resolution of the bisection")
        .real("max_depth", &O::max_depth, "m", ValueRange::positive(),
              "deepest interference measured; deeper is reported as this");
    return built;
  }();
  return list;
}

void ClearanceOptions::validate() const {
  parameters().validate(*this);
  if (!(max_depth > depth_resolution)) {
    std::ostringstream message;
    message << "ClearanceOptions.max_depth = " << max_depth
            << " m, expected above depth_resolution = " << depth_resolution << " m";
    throw robot::InvalidParameter(message.str());
  }
  if (!lateral_offset.allFinite()) {
    std::ostringstream message;
    message << "ClearanceOptions.lateral_offset = (" << lateral_offset.format(kVectorFormat)
            << ") m, expected finite";
    throw robot::InvalidParameter(message.str());
  }
}

ClearanceReport checkInsertionClearance(const geometry::TriangleMesh& object,
                                        const Eigen::Quaterniond& object_in_plate,
                                        const robot::HolePlate& plate,
                                        const ClearanceOptions& options) {
  options.validate();
  if (!object_in_plate.coeffs().allFinite()) {
    throw std::invalid_argument("checkInsertionClearance: orientation is not finite");
  }
  plate.validate();
  const Eigen::Quaterniond rotation = object_in_plate.normalized();
  const auto object_model = detail::toFclMesh(object, "predicted object");
  Eigen::Isometry3d rotate = Eigen::Isometry3d::Identity();
  rotate.linear() = rotation.toRotationMatrix();
  const Eigen::AlignedBox3d bounds = object.transformed(rotate).bounds();

  ClearanceReport report;
  const auto plate_model = detail::toFclMesh(robot::holePlateMesh(plate), "hole plate");
  // Collision checks are far cheaper than distances: find out first whether it passes at all.
  const SweepResult through =
      sweep(object_model, rotation, bounds, plate_model, plate.thickness, options, false);
  report.critical_height = through.height;
  if (!through.collided) {
    const SweepResult measured =
        sweep(object_model, rotation, bounds, plate_model, plate.thickness, options, true, true);
    report.passes = true;
    report.min_clearance = measured.min_distance;
    report.critical_height = measured.height;
    return report;
  }
  // Bisection on the distance the hole grows by in every direction, the insertion error's own
  // measure (robot/polar_region.hpp): passes(high) holds, passes(low) does not. The hole grows
  // only until it meets the plate's rim (a large hole on a small plate leaves less room than
  // max_depth); an object that jams even then reports that room as its depth.
  const robot::PolarRegion hole(plate.hole.resampleUniform(plate.hole.size()));
  double low = 0.0;
  double high = growthRoom(plate, hole, options.max_depth, options.depth_resolution);
  double last_collision = through.height;
  // Collision checks alone from here: box trees answer them the same and build faster, and
  // only the plate's faces within the object's reach about the hole axis can be hit.
  const auto object_boxes = detail::toFclObbMesh(object, "predicted object");
  const double reach = footprintRadius(object, rotation, options.lateral_offset);
  auto passes = [&](double distance) {
    const geometry::TriangleMesh near =
        facesWithin(robot::holePlateMesh(grownPlate(plate, hole, distance)), reach + kReachSlack);
    if (near.faceCount() == 0) return true;  // the hole has grown past the object's outline
    const SweepResult result =
        sweep(object_boxes, rotation, bounds, detail::toFclObbMesh(near, "grown hole plate"),
              plate.thickness, options, false, false, last_collision);
    if (result.collided) last_collision = result.height;
    return !result.collided;
  };
  if (!(high > 0.0) || !passes(high)) {
    report.interference_depth = std::max(high, 0.0);
    return report;
  }
  while (high - low > options.depth_resolution) {
    const double mid = 0.5 * (low + high);
    (passes(mid) ? high : low) = mid;
  }
  report.interference_depth = high;
  return report;
}

}  // namespace tactex::control
