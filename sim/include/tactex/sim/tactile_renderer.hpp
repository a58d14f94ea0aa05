// The tactile sensor model: the height map a roller's gel reports for an object mesh in a
// given pose. Geometric (the same for the Simbody and the kinematic world): per pixel, the
// depth by which the object surface lies inside the undeformed gel along the pixel's ray,
// saturated at the gel thickness, with i.i.d. Gaussian depth noise.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <random>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::sim {

class TactileRenderer {
 public:
  // Builds the mesh's acceleration structure once. The mesh is in the object frame.
  TactileRenderer(const robot::GripperModel& model, const geometry::TriangleMesh& object_mesh);
  ~TactileRenderer();
  TactileRenderer(TactileRenderer&&) noexcept;
  TactileRenderer& operator=(TactileRenderer&&) noexcept;

  // Renders one roller's map into `out` (resized if needed, no allocation otherwise).
  // roller_from_object: roller frame <- object frame (see gripper_model.hpp for the frames).
  void render(const Eigen::Isometry3d& roller_from_object, double depth_noise_sigma,
              std::mt19937_64& rng, robot::TactileMap& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactex::sim
