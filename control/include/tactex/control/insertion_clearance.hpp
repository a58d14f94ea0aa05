// Before inserting: does the predicted object, in the chosen orientation, pass through the
// hole? The object (its frame origin on the hole axis) is swept along the insertion axis
// through the plate and FCL measures its distance to the plate mesh at each step. When it
// passes, the report gives the smallest clearance met; when it does not, the interference
// depth: the least distance the hole must grow by in every direction (its Minkowski sum with a
// disc) to let it pass, found by bisection on FCL collision checks. That is the distance by
// which the object's outline reaches outside the hole: the insertion error's own measure
// (sim/insertion_error.hpp), and what the scorer's orientation score predicts.
#pragma once

#include <Eigen/Geometry>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/work_cell.hpp"

namespace tactex::control {

struct ClearanceOptions {
  double sweep_step = 0.5e-3;      // m between sampled heights along the axis
  double depth_resolution = 1e-5;  // m, bisection stops here
  // m, deeper interference is reported as this, or as the room between the hole and the
  // plate's rim where that is less
  double max_depth = 0.05;
  Eigen::Vector2d lateral_offset{0.0, 0.0};  // m, object origin off the hole axis (plate x, y)

  // The scalar fields (lateral_offset is a vector and checked by validate() alone).
  static const robot::ParameterList<ClearanceOptions>& parameters();
  // Throws robot::InvalidParameter naming the field; max_depth must exceed depth_resolution.
  void validate() const;
};

struct ClearanceReport {
  bool passes = false;
  double min_clearance = 0.0;       // m, smallest distance to the plate during the sweep
  double interference_depth = 0.0;  // m, 0 when it passes
  double critical_height = 0.0;     // m, plate-frame z of the object origin at the minimum
};

// `object` in its own frame; `object_in_plate` the plate <- object rotation of the chosen
// orientation. Everything happens in the plate frame (the plate's pose does not enter). Throws
// std::invalid_argument on an empty mesh or bad options.
[[nodiscard]] ClearanceReport checkInsertionClearance(const geometry::TriangleMesh& object,
                                                      const Eigen::Quaterniond& object_in_plate,
                                                      const robot::HolePlate& plate,
                                                      const ClearanceOptions& options = {});

}  // namespace tactex::control
