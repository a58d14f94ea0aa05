// Meshing an object spec with VTK: signed distance on a grid -> flying edges -> quadric
// decimation -> checked closed genus-0 manifold, scaled and recentred.
#include "tactex/sim/object_generator.hpp"

#include <vtkCleanPolyData.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "vtk_mesh_convert.hpp"

namespace tactex::sim {

namespace {

// The grid never gets more samples than this per axis, so a large spec costs no more than
// about 2 million distance evaluations (the mesh is scaled down afterwards anyway).
constexpr int kMaxSamplesPerAxis = 128;

vtkSmartPointer<vtkImageData> sampleDistance(const ObjectSpec& spec, double spacing) {
  Eigen::AlignedBox3d box = spec.bounds();
  const double longest = box.sizes().maxCoeff();
  spacing = std::max(spacing, longest / (kMaxSamplesPerAxis - 6));
  // Two empty cells of margin on every side keep the zero set away from the grid border, so
  // the contour closes.
  const Eigen::Vector3d origin = box.min().array() - 2.5 * spacing;
  const Eigen::Vector3i dims =
      ((box.sizes().array() + 5.0 * spacing) / spacing).ceil().cast<int>() + 1;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims.x(), dims.y(), dims.z());
  image->SetSpacing(spacing, spacing, spacing);
  image->SetOrigin(origin.x(), origin.y(), origin.z());
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(dims.x()) * dims.y() * dims.z());
  float* out = values->GetPointer(0);
  for (int k = 0; k < dims.z(); ++k) {
    for (int j = 0; j < dims.y(); ++j) {
      for (int i = 0; i < dims.x(); ++i) {
        const Eigen::Vector3d p = origin + spacing * Eigen::Vector3d(i, j, k);
        *out++ = static_cast<float>(spec.signedDistance(p));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkPolyData> cleanTriangles(vtkAlgorithmOutput* input) {
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(input);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->ConvertPolysToLinesOff();
  clean->Update();
  return clean->GetOutput();
}

int connectedComponents(const geometry::TriangleMesh& mesh) {
  std::vector<int> parent(static_cast<std::size_t>(mesh.vertexCount()));
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int v) {
    while (parent[v] != v)
      v = parent[v] = parent[parent[v]];
    return v;
  };
  for (int f = 0; f < mesh.faceCount(); ++f) {
    for (int k = 1; k < 3; ++k)
      parent[root(mesh.faces(k, f))] = root(mesh.faces(0, f));
  }
  int components = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    components += root(v) == v ? 1 : 0;
  return components;
}

// Closed, oriented, one component, genus 0; returns why not, or an empty string.
std::string genusZeroDefect(const geometry::TriangleMesh& mesh) {
  const geometry::MeshTopology topology = geometry::analyzeTopology(mesh);
  if (!topology.closedOrientedManifold()) return "not a closed oriented manifold";
  if (connectedComponents(mesh) != 1) return "more than one connected component";
  if (topology.euler_characteristic != 2) {
    return "Euler characteristic " + std::to_string(topology.euler_characteristic) + ", expected 2";
  }
  return "";
}

geometry::TriangleMesh orientOutwards(geometry::TriangleMesh mesh) {
  if (mesh.volume() < 0.0) mesh.faces.row(1).swap(mesh.faces.row(2));
  return mesh;
}

// Quadric decimation keeps the shape best but does not promise to keep the topology: near a
// pinch of the dense surface it can fold an edge onto three faces. The caller tries another
// target (or grid) then.
geometry::TriangleMesh decimate(vtkPolyData& dense, int target_faces) {
  const double reduction =
      std::clamp(1.0 - static_cast<double>(target_faces) / dense.GetNumberOfPolys(), 0.0, 0.99);
  vtkNew<vtkQuadricDecimation> quadric;
  quadric->SetInputData(&dense);
  quadric->SetTargetReduction(reduction);
  quadric->VolumePreservationOn();
  return orientOutwards(fromVtkPolyData(*cleanTriangles(quadric->GetOutputPort())));
}

vtkSmartPointer<vtkPolyData> denseSurface(const ObjectSpec& spec, double spacing) {
  vtkSmartPointer<vtkImageData> image = sampleDistance(spec, spacing);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  return cleanTriangles(contour->GetOutputPort());
}

}  // namespace

geometry::TriangleMesh meshObjectSpec(const ObjectSpec& spec,
                                      const ObjectGeneratorOptions& options) {
  if (spec.primitives.empty()) throw std::invalid_argument("meshObjectSpec: no primitives");
  if (!(options.grid_spacing > 0.0) || options.target_faces < 100) {
    throw std::invalid_argument("meshObjectSpec: grid spacing " +
                                std::to_string(options.grid_spacing) + " m and target " +
                                std::to_string(options.target_faces) +
                                " faces, expected spacing > 0 and at least 100 faces");
  }
  // A few deterministic variants of grid and target; the first genus-0 result wins.
  std::string defect;
  for (const double grid_factor : {1.0, 1.13}) {
    vtkSmartPointer<vtkPolyData> dense = denseSurface(spec, grid_factor * options.grid_spacing);
    if (dense->GetNumberOfPolys() == 0) {
      throw std::runtime_error("meshObjectSpec: the signed distance has no zero set on the grid");
    }
    for (const double target_factor : {1.0, 1.12, 0.89}) {
      const geometry::TriangleMesh mesh =
          decimate(*dense, static_cast<int>(target_factor * options.target_faces));
      defect = genusZeroDefect(mesh);
      if (defect.empty()) return mesh;
    }
  }
  throw std::runtime_error("meshObjectSpec: the meshed union is " + defect);
}

double widestExtent(const geometry::TriangleMesh& mesh) {
  double widest_squared = 0.0;
  const Eigen::Index n = mesh.vertices.cols();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d p = mesh.vertices.col(i);
    for (Eigen::Index j = i + 1; j < n; ++j) {
      widest_squared = std::max(widest_squared, (mesh.vertices.col(j) - p).squaredNorm());
    }
  }
  return std::sqrt(widest_squared);
}

GeneratedObject drawObject(std::mt19937_64& rng, const ObjectGeneratorOptions& options) {
  std::string last_defect;
  for (int draw = 0; draw < options.max_draws; ++draw) {
    GeneratedObject object;
    object.spec = drawObjectSpec(rng, options);
    try {
      object.mesh = meshObjectSpec(object.spec, options);
    } catch (const std::runtime_error& error) {
      last_defect = error.what();
      continue;  // e.g. three primitives closing a loop (genus 1): draw again
    }
    const double widest = widestExtent(object.mesh);
    object.scale = std::min(1.0, options.max_extent / widest);
    const Eigen::Vector3d centroid = object.mesh.volumeCentroid();
    object.mesh.vertices = (object.mesh.vertices.colwise() - centroid) * object.scale;
    return object;
  }
  throw std::runtime_error("drawObject: no valid object in " + std::to_string(options.max_draws) +
                           " draws; last: " + last_defect);
}

geometry::TriangleMesh generateObject(std::uint64_t seed, const ObjectGeneratorOptions& options) {
  std::mt19937_64 rng(seed);
  return drawObject(rng, options).mesh;
}

}  // namespace tactex::sim
