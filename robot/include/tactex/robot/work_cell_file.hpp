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
//   mesh NAME FILE POSE [scale S]                a fixture mesh (STL, OBJ or PLY); FILE is relative
//                                                to the cell file's folder
//   plate POSE THICKNESS SIZE_X SIZE_Y hole FILE the hole plate: POSE of the hole's centre on
//                                                the top face (z is the plate normal, insertion
//                                                along -z); FILE a tactex-hole contour file
//
// Names must be unique. Every error names the file and line.
#pragma once

#include <string>

#include "tactex/robot/work_cell.hpp"

namespace tactex::robot {

// Reads a cell file; mesh and hole files are resolved relative to its folder. Mesh files are
// read with geometry::readMesh (STL, OBJ or PLY).
[[nodiscard]] WorkCell readWorkCellFile(const std::string& path);

// Parses cell text. `source_name` appears in error messages; `base_folder` resolves files.
[[nodiscard]] WorkCell parseWorkCell(const std::string& text, const std::string& source_name,
                                     const std::string& base_folder);

}  // namespace tactex::robot
