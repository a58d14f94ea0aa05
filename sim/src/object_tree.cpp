#include "object_tree.hpp"

#include <cstdint>
#include <cstring>
#include <list>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tactex::sim::detail {
namespace {

using TriMesh = SimTK::ContactGeometry::TriangleMesh;

// A worker holds one object at a time; tests switch between a few.
constexpr std::size_t kKeptMeshes = 4;

std::shared_ptr<const ObjectTree> build(const geometry::TriangleMesh& mesh, const char* what) {
  std::vector<SimTK::Vec3> vertices(mesh.vertexCount());
  for (int i = 0; i < mesh.vertexCount(); ++i) {
    vertices[i] = SimTK::Vec3(mesh.vertices(0, i), mesh.vertices(1, i), mesh.vertices(2, i));
  }
  const std::vector<int> faces(mesh.faces.data(), mesh.faces.data() + 3 * mesh.faceCount());
  for (int index : faces) {
    if (index < 0 || index >= mesh.vertexCount()) {
      throw std::invalid_argument(std::string(what) + ": face vertex index " +
                                  std::to_string(index) + " outside [0, " +
                                  std::to_string(mesh.vertexCount()) + ")");
    }
  }
  auto tree = std::make_shared<ObjectTree>();
  try {
    tree->mesh = std::make_unique<TriMesh>(vertices, faces);
  } catch (const std::exception& error) {
    throw std::invalid_argument(std::string(what) +
                                ": the object mesh is not a closed triangle mesh: " + error.what());
  }
  const TriMesh& simbody = *tree->mesh;
  tree->vertices.resize(3, simbody.getNumVertices());
  for (int i = 0; i < simbody.getNumVertices(); ++i) {
    const SimTK::Vec3& v = simbody.getVertexPosition(i);
    tree->vertices.col(i) = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  tree->faces.resize(3, simbody.getNumFaces());
  for (int f = 0; f < simbody.getNumFaces(); ++f) {
    for (int k = 0; k < 3; ++k)
      tree->faces(k, f) = simbody.getFaceVertex(f, k);
  }
  tree->flat = flattenObbTree(simbody);
  return tree;
}

bool sameMesh(const geometry::TriangleMesh& a, const geometry::TriangleMesh& b) {
  return a.vertices.cols() == b.vertices.cols() && a.faces.cols() == b.faces.cols() &&
         std::memcmp(a.vertices.data(), b.vertices.data(),
                     sizeof(double) * static_cast<std::size_t>(a.vertices.size())) == 0 &&
         std::memcmp(a.faces.data(), b.faces.data(),
                     sizeof(int) * static_cast<std::size_t>(a.faces.size())) == 0;
}

}  // namespace

std::shared_ptr<const ObjectTree> sharedObjectTree(const geometry::TriangleMesh& mesh,
                                                   const char* what) {
  static std::mutex mutex;
  // Most recently used first: the mesh the tree was built from, and the tree.
  static std::list<std::pair<geometry::TriangleMesh, std::shared_ptr<const ObjectTree>>> kept;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (auto it = kept.begin(); it != kept.end(); ++it) {
      if (sameMesh(it->first, mesh)) {
        kept.splice(kept.begin(), kept, it);
        return kept.front().second;
      }
    }
  }
  std::shared_ptr<const ObjectTree> tree = build(mesh, what);
  const std::lock_guard<std::mutex> lock(mutex);
  kept.emplace_front(mesh, tree);
  if (kept.size() > kKeptMeshes) kept.pop_back();
  return tree;
}

}  // namespace tactex::sim::detail
