// Private to sim/src: moving triangle meshes between the project's Eigen arrays and VTK.
#pragma once

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::sim {

// Triangles only; other cells (lines, vertices, polygons with more corners) are skipped, so
// triangulate first. Throws std::invalid_argument when a cell refers to a missing point.
geometry::TriangleMesh fromVtkPolyData(vtkPolyData& poly);

vtkSmartPointer<vtkPolyData> toVtkPolyData(const geometry::TriangleMesh& mesh);

}  // namespace tactex::sim
