#include "vtk_mesh_convert.hpp"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <stdexcept>
#include <vector>

namespace tactex::geometry {

TriangleMesh fromVtkPolyData(vtkPolyData& poly) {
  TriangleMesh mesh;
  const vtkIdType point_count = poly.GetNumberOfPoints();
  mesh.vertices.resize(3, point_count);
  for (vtkIdType i = 0; i < point_count; ++i) {
    double p[3];
    poly.GetPoint(i, p);
    mesh.vertices.col(i) << p[0], p[1], p[2];
  }
  std::vector<int> corners;
  corners.reserve(static_cast<std::size_t>(poly.GetNumberOfPolys()) * 3);
  vtkCellArray* polys = poly.GetPolys();
  vtkNew<vtkIdList> cell;
  for (polys->InitTraversal(); polys->GetNextCell(cell) != 0;) {
    if (cell->GetNumberOfIds() != 3) continue;
    for (int k = 0; k < 3; ++k) {
      const vtkIdType id = cell->GetId(k);
      if (id < 0 || id >= point_count) {
        throw std::invalid_argument("a polygon refers to point " + std::to_string(id) + " of " +
                                    std::to_string(point_count));
      }
      corners.push_back(static_cast<int>(id));
    }
  }
  mesh.faces = Eigen::Map<const Eigen::Matrix3Xi>(corners.data(), 3,
                                                  static_cast<Eigen::Index>(corners.size() / 3));
  return mesh;
}

vtkSmartPointer<vtkPolyData> toVtkPolyData(const TriangleMesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.vertexCount());
  for (int i = 0; i < mesh.vertexCount(); ++i) {
    points->SetPoint(i, mesh.vertices(0, i), mesh.vertices(1, i), mesh.vertices(2, i));
  }
  vtkNew<vtkCellArray> triangles;
  triangles->AllocateExact(mesh.faceCount(), 3 * mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const vtkIdType ids[3] = {mesh.faces(0, f), mesh.faces(1, f), mesh.faces(2, f)};
    triangles->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(triangles);
  return poly;
}

}  // namespace tactex::geometry
