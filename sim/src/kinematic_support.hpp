// Where a roller cylinder first touches the object when it slides in along its own x axis:
// the exact support of a mesh against a cylinder, by branch and bound over Simbody's OBB tree.
// Private to the kinematic world.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::sim::kinematic {

struct CylinderSupport {
  // In the cylinder frame (x toward the object, y the axis, origin where the axis would be at
  // x = 0): the axis must sit at x = offset for the cylinder to just touch the object.
  double offset = 0.0;
  Eigen::Vector3d contact = Eigen::Vector3d::Zero();  // touching point, same frame
};

class SupportFinder {
 public:
  explicit SupportFinder(const geometry::TriangleMesh& mesh);
  ~SupportFinder();
  SupportFinder(SupportFinder&&) noexcept;
  SupportFinder& operator=(SupportFinder&&) noexcept;

  // frame_from_object maps object points into a frame oriented like the cylinder (x: the
  // direction it moves in, y: its axis). Minimises x - sqrt(radius^2 - z^2) over the surface
  // points with |z| <= radius and |y| <= half_length. Returns false when no point qualifies.
  //
  // `hint`, when given, is a surface point in the object frame, typically the last contact:
  // its value bounds the minimum from above, so the search prunes from the start. The result
  // is the same with or without it (the same point, bit for bit; a hint that is not a surface
  // point or does not qualify only costs a second search).
  bool find(const Eigen::Isometry3d& frame_from_object, double radius, double half_length,
            CylinderSupport& out, const Eigen::Vector3d* hint = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactex::sim::kinematic
