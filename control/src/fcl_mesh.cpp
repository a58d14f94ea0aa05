#include "fcl_mesh.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace tactex::control::detail {

namespace {

template <typename Model>
std::shared_ptr<Model> buildModel(const geometry::TriangleMesh& mesh, const char* what) {
  if (mesh.vertexCount() == 0 || mesh.faceCount() == 0) {
    std::ostringstream message;
    message << what << ": the mesh has no triangles";
    throw std::invalid_argument(message.str());
  }
  if (!mesh.vertices.allFinite()) {
    std::ostringstream message;
    message << what << ": the mesh has non-finite vertices";
    throw std::invalid_argument(message.str());
  }
  geometry::requireValidIndices(mesh, what);
  std::vector<fcl::Vector3d> points(mesh.vertexCount());
  for (int i = 0; i < mesh.vertexCount(); ++i)
    points[i] = mesh.vertices.col(i);
  std::vector<fcl::Triangle> triangles(mesh.faceCount());
  for (int f = 0; f < mesh.faceCount(); ++f) {
    triangles[f] = fcl::Triangle(mesh.faces(0, f), mesh.faces(1, f), mesh.faces(2, f));
  }
  auto model = std::make_shared<Model>();
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

}  // namespace

std::shared_ptr<FclMesh> toFclMesh(const geometry::TriangleMesh& mesh, const char* what) {
  return buildModel<FclMesh>(mesh, what);
}

std::shared_ptr<FclObbMesh> toFclObbMesh(const geometry::TriangleMesh& mesh, const char* what) {
  return buildModel<FclObbMesh>(mesh, what);
}

}  // namespace tactex::control::detail
