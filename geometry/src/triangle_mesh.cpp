#include "tactex/geometry/triangle_mesh.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace tactex::geometry {

namespace {

// Edge key for sorting: the unordered vertex pair plus the direction the face walks it.
struct DirectedEdge {
  int low;
  int high;
  bool forward;  // the face walks low -> high
  int face;
};

bool sameEdge(const DirectedEdge& a, const DirectedEdge& b) {
  return a.low == b.low && a.high == b.high;
}

std::vector<DirectedEdge> collectEdges(const TriangleMesh& mesh) {
  std::vector<DirectedEdge> edges;
  edges.reserve(static_cast<std::size_t>(mesh.faceCount()) * 3);
  for (int f = 0; f < mesh.faceCount(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int from = mesh.faces(k, f);
      const int to = mesh.faces((k + 1) % 3, f);
      if (from == to) continue;  // a degenerate face has no edge there
      edges.push_back({std::min(from, to), std::max(from, to), from < to, f});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const DirectedEdge& a, const DirectedEdge& b) {
    return a.low != b.low ? a.low < b.low : a.high < b.high;
  });
  return edges;
}

bool isDegenerate(const TriangleMesh& mesh, int f) {
  const int a = mesh.faces(0, f);
  const int b = mesh.faces(1, f);
  const int c = mesh.faces(2, f);
  if (a == b || b == c || c == a) return true;
  const Eigen::Vector3d ab = mesh.vertices.col(b) - mesh.vertices.col(a);
  const Eigen::Vector3d ac = mesh.vertices.col(c) - mesh.vertices.col(a);
  // Zero area relative to the edge lengths, so the test does not depend on the unit.
  const double scale = ab.squaredNorm() * ac.squaredNorm();
  return ab.cross(ac).squaredNorm() <= 1e-24 * scale || scale == 0.0;
}

}  // namespace

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (int v = 0; v < vertexCount(); ++v)
    box.extend(vertices.col(v));
  return box;
}

double TriangleMesh::volume() const {
  // Divergence theorem: the sum of signed tetrahedra (origin, a, b, c).
  double total = 0.0;
  for (int f = 0; f < faceCount(); ++f) {
    const Eigen::Vector3d a = vertices.col(faces(0, f));
    total += a.dot(Eigen::Vector3d(vertices.col(faces(1, f))).cross(vertices.col(faces(2, f))));
  }
  return total / 6.0;
}

Eigen::Vector3d TriangleMesh::volumeCentroid() const {
  // Each tetrahedron's centroid is (0 + a + b + c) / 4; weight it by its signed volume. The
  // result does not depend on the reference point because the mesh is closed.
  const Eigen::Vector3d reference =
      vertexCount() > 0 ? Eigen::Vector3d(vertices.col(0)) : Eigen::Vector3d::Zero();
  double total = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int f = 0; f < faceCount(); ++f) {
    const Eigen::Vector3d a = vertices.col(faces(0, f)) - reference;
    const Eigen::Vector3d b = vertices.col(faces(1, f)) - reference;
    const Eigen::Vector3d c = vertices.col(faces(2, f)) - reference;
    const double v = a.dot(b.cross(c)) / 6.0;
    total += v;
    moment += v * (a + b + c) / 4.0;
  }
  if (total == 0.0) {
    throw std::invalid_argument("volumeCentroid: the mesh encloses zero volume");
  }
  return reference + moment / total;
}

TriangleMesh TriangleMesh::transformed(const Eigen::Isometry3d& pose) const {
  TriangleMesh out;
  out.vertices = (pose.linear() * vertices).colwise() + pose.translation();
  out.faces = faces;
  return out;
}

void requireValidIndices(const TriangleMesh& mesh, const std::string& what) {
  for (int f = 0; f < mesh.faceCount(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces(k, f);
      if (v < 0 || v >= mesh.vertexCount()) {
        std::ostringstream message;
        message << what << ": face " << f << " refers to vertex " << v << ", expected 0.."
                << mesh.vertexCount() - 1;
        throw std::invalid_argument(message.str());
      }
    }
  }
}

MeshTopology analyzeTopology(const TriangleMesh& mesh) {
  requireValidIndices(mesh, "analyzeTopology");
  MeshTopology topology;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    if (isDegenerate(mesh, f)) ++topology.degenerate_faces;
  }
  const std::vector<DirectedEdge> edges = collectEdges(mesh);
  int unique_edges = 0;
  for (std::size_t first = 0; first < edges.size();) {
    std::size_t last = first + 1;
    while (last < edges.size() && sameEdge(edges[first], edges[last]))
      ++last;
    const std::size_t uses = last - first;
    ++unique_edges;
    if (uses == 1) ++topology.boundary_edges;
    if (uses >= 3) ++topology.non_manifold_edges;
    if (uses == 2 && edges[first].forward == edges[first + 1].forward) {
      ++topology.inconsistent_edges;
    }
    first = last;
  }
  // Only vertices some face uses count, so stray unused points do not shift chi.
  std::vector<char> used(static_cast<std::size_t>(mesh.vertexCount()), 0);
  for (int f = 0; f < mesh.faceCount(); ++f) {
    for (int k = 0; k < 3; ++k)
      used[static_cast<std::size_t>(mesh.faces(k, f))] = 1;
  }
  const int used_vertices = static_cast<int>(std::count(used.begin(), used.end(), 1));
  topology.euler_characteristic = used_vertices - unique_edges + mesh.faceCount();
  return topology;
}

void requireClosedManifold(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.faceCount() == 0) {
    throw std::invalid_argument(what + ": the mesh has no faces");
  }
  if (!mesh.vertices.allFinite()) {
    throw std::invalid_argument(what + ": the mesh has non-finite vertex coordinates");
  }
  const MeshTopology topology = analyzeTopology(mesh);
  std::vector<std::string> defects;
  auto note = [&](int count, const std::string& what_is_wrong) {
    if (count > 0) defects.push_back(std::to_string(count) + " " + what_is_wrong);
  };
  note(topology.boundary_edges, "boundary edge(s) used by one face (open mesh)");
  note(topology.non_manifold_edges, "non-manifold edge(s) used by 3 or more faces");
  note(topology.inconsistent_edges,
       "edge(s) walked the same way by both faces (inconsistent orientation)");
  note(topology.degenerate_faces, "degenerate face(s) with zero area");
  std::ostringstream message;
  message << what << ": not a closed, consistently oriented 2-manifold: ";
  if (defects.empty()) {
    const double volume = mesh.volume();
    if (volume > 0.0) return;
    message << "signed volume " << volume << ", expected > 0 (faces point inwards?)";
  }
  for (std::size_t i = 0; i < defects.size(); ++i)
    message << (i > 0 ? "; " : "") << defects[i];
  throw std::invalid_argument(message.str());
}

TriangleMesh centredSolid(TriangleMesh mesh, const std::string& what) {
  requireClosedManifold(mesh, what);
  const Eigen::Vector3d centroid = mesh.volumeCentroid();
  mesh.vertices.colwise() -= centroid;
  return mesh;
}

}  // namespace tactex::geometry
