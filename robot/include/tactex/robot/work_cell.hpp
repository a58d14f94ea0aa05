// Where the fixed parts of the work cell are: the support surface used for surface presses
// and the hole plate. The robot knows them (they are bolted down and measured); it does not
// know the object.
#pragma once

#include <Eigen/Core>

namespace tactex::robot {

struct WorkCellLayout {
  double surface_height = 0.0;               // m, world z of the support table's top (normal +z)
  Eigen::Vector2d surface_centre{0.0, 0.0};  // m, world xy
  Eigen::Vector2d surface_size{0.4, 0.4};    // m

  // The hole plate: horizontal, its top at plate_height, the hole's centre at plate_centre;
  // the object goes through along world -z.
  Eigen::Vector2d plate_centre{0.3, 0.0};  // m, world xy
  double plate_height = 0.05;              // m, world z of the top face
  double plate_thickness = 0.01;           // m
  Eigen::Vector2d plate_size{0.16, 0.16};  // m
};

}  // namespace tactex::robot
