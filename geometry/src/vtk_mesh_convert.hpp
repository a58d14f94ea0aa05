// Private to geometry/src: moving triangle meshes between the project's Eigen arrays and VTK.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::geometry {

// Triangles only; other cells (lines, vertices, polygons with more corners) are skipped, so
// triangulate first. Throws std::invalid_argument when a cell refers to a missing point.
TriangleMesh fromVtkPolyData(vtkPolyData& poly);

vtkSmartPointer<vtkPolyData> toVtkPolyData(const TriangleMesh& mesh);

}  // namespace tactex::geometry
