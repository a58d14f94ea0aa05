// The fixed parts of the work cell as the robot knows them (bolted down and measured): the
// support surface used for surface presses, the hole plate with its hole, and the fixtures the
// hand must plan around. The robot does not know the object. Lengths in metres, world frame
// z up.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/hole_contour.hpp"

namespace tactex::robot {

// The table top: horizontal, its normal world +z.
struct SupportSurface {
  Eigen::Vector3d top_centre = Eigen::Vector3d::Zero();  // m, world, centre of the top face
  Eigen::Vector2d size{0.4, 0.4};                        // m, extent along world x and y

  [[nodiscard]] double height() const { return top_centre.z(); }  // m, world z of the top
};

// The hole plate. Plate frame P (world <- P is `pose`): origin at the hole's centre on the top
// face, z along the plate normal (up), so insertion moves along -z; the plate occupies
// -thickness <= z <= 0, and the hole's polar angle is measured in P's xy plane from +x toward
// +y.
struct HolePlate {
  Eigen::Isometry3d pose{Eigen::Translation3d(0.3, 0.0, 0.05)};  // world <- plate
  double thickness = 0.01;                                       // m
  Eigen::Vector2d size{0.16, 0.16};                              // m, outer extent in x and y
  HoleContour hole = HoleContour::circle(0.02);

  // Distance (m) from the hole's centre to the plate's outer edge along polar angle theta.
  [[nodiscard]] double rimRadius(double theta) const;
  // The first hole sample that leaves less than a thousandth of its rim radius of material
  // before the edge, or -1 when every sample leaves more.
  [[nodiscard]] int holeSampleAtTheEdge() const;

  // Throws std::invalid_argument when the thickness or size is not positive or the hole
  // reaches the plate's edge (holeSampleAtTheEdge).
  void validate() const;
};

struct CellBox {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();          // m, full extents
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world <- box centre
};

struct CellMesh {
  std::string name;
  std::string path;             // the file it was read from
  geometry::TriangleMesh mesh;  // world frame (pose and scale applied)
};

struct WorkCell {
  std::optional<SupportSurface> support;
  std::vector<CellBox> boxes;
  std::vector<CellMesh> meshes;
  std::optional<HolePlate> plate;

  // The default cell: a SupportSurface{} and a HolePlate{} (their defaults), no fixtures.
  [[nodiscard]] static WorkCell standard();

  // The support surface and the plate, for code that cannot work without them. Throw
  // std::invalid_argument naming `user` when the cell has none.
  [[nodiscard]] const SupportSurface& requireSupport(const std::string& user) const;
  [[nodiscard]] const HolePlate& requirePlate(const std::string& user) const;

  // Every fixture as a world-frame triangle mesh with its name, for collision checking: the
  // support as a slab 2 cm thick under its top face, the boxes, the meshes and the plate
  // around its hole.
  [[nodiscard]] std::vector<std::pair<std::string, geometry::TriangleMesh>> obstacles() const;
};

}  // namespace tactex::robot
