// The work cell description file: the fixed things the hand must plan around.
//
// Text, one record per line, '#' starts a comment, blank lines are ignored. Lengths in metres,
// angles in radians. A POSE is six numbers "x y z roll pitch yaw": the translation, then the
// rotation Rz(yaw) * Ry(pitch) * Rx(roll).
//
//   tactex-cell 1                                first record: magic and version
//   support X Y Z SIZE_X SIZE_Y                  optional: the table top used for surface
//                                                presses, top face at height Z, normal +z
//   box NAME SIZE_X SIZE_Y SIZE_Z POSE           a fixture box, POSE of its centre
//   mesh NAME FILE POSE [scale S]                a fixture mesh (STL or PLY); FILE is relative
//                                                to the cell file's folder
//   plate POSE THICKNESS SIZE_X SIZE_Y hole FILE the hole plate: POSE of the hole's centre on
//                                                the top face (z is the plate normal, insertion
//                                                along -z); FILE a tactex-hole contour file
//
// Names must be unique. Every error names the file and line.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "tactex/control/hole_plate.hpp"
#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::control {

struct SupportSurface {
  Eigen::Vector3d top_centre = Eigen::Vector3d::Zero();  // m, world
  Eigen::Vector2d size{0.4, 0.4};                        // m
};

struct CellBox {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // world <- box centre
};

struct CellMesh {
  std::string name;
  std::string path;             // resolved file path
  geometry::TriangleMesh mesh;  // in the world frame (pose and scale applied)
};

struct WorkCell {
  std::optional<SupportSurface> support;
  std::vector<CellBox> boxes;
  std::vector<CellMesh> meshes;
  std::optional<HolePlate> plate;

  // Every fixture as a world-frame triangle mesh (support slab 2 cm thick, boxes, meshes and
  // the plate around its hole), with its name, for collision checking.
  [[nodiscard]] std::vector<std::pair<std::string, geometry::TriangleMesh>> obstacles() const;
};

// Reads a cell file; mesh and hole files are resolved relative to its folder.
[[nodiscard]] WorkCell readWorkCellFile(const std::string& path);

// Parses cell text. `source_name` appears in error messages; `base_folder` resolves files.
[[nodiscard]] WorkCell parseWorkCell(const std::string& text, const std::string& source_name,
                                     const std::string& base_folder);

// A closed box mesh of the given size about the pose's origin.
[[nodiscard]] geometry::TriangleMesh boxMesh(const Eigen::Vector3d& size,
                                             const Eigen::Isometry3d& pose);

// Reads an STL or PLY file (by extension) into a triangle mesh; throws std::invalid_argument
// naming the file when it cannot be read or holds no triangles.
[[nodiscard]] geometry::TriangleMesh readMeshFile(const std::string& path);

}  // namespace tactex::control
