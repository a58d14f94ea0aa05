// STL and PLY reading through VTK, kept in its own translation unit.
#include <vtkCellArray.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tactex/control/work_cell_file.hpp"

namespace tactex::control {
namespace {

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string extension = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

geometry::TriangleMesh readMeshFile(const std::string& path) {
  if (!std::ifstream(path).good()) {
    throw std::invalid_argument("mesh file " + path + ": cannot be opened");
  }
  const std::string extension = lowerExtension(path);
  vtkSmartPointer<vtkPolyData> polygons;
  if (extension == "stl") {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    polygons = reader->GetOutput();
  } else if (extension == "ply") {
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    polygons = reader->GetOutput();
  } else {
    throw std::invalid_argument("mesh file " + path + ": extension '" + extension +
                                "' is not stl or ply");
  }
  auto triangulate = vtkSmartPointer<vtkTriangleFilter>::New();
  triangulate->SetInputData(polygons);
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();
  if (triangles == nullptr || triangles->GetNumberOfPolys() == 0) {
    throw std::invalid_argument("mesh file " + path + ": no triangles could be read");
  }
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, triangles->GetNumberOfPoints());
  for (vtkIdType i = 0; i < triangles->GetNumberOfPoints(); ++i) {
    double point[3];
    triangles->GetPoint(i, point);
    mesh.vertices.col(static_cast<int>(i)) << point[0], point[1], point[2];
  }
  mesh.faces.resize(3, triangles->GetNumberOfPolys());
  vtkCellArray* polys = triangles->GetPolys();
  polys->InitTraversal();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  int face = 0;
  while (polys->GetNextCell(count, ids) != 0) {
    if (count != 3) continue;
    mesh.faces.col(face++) << static_cast<int>(ids[0]), static_cast<int>(ids[1]),
        static_cast<int>(ids[2]);
  }
  mesh.faces.conservativeResize(3, face);
  return mesh;
}

}  // namespace tactex::control
