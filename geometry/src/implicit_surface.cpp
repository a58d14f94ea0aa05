// Contouring and decimation through VTK: flying edges on an image of the samples, quadric
// decimation, and a triangle filter plus point merging after each.
#include "tactex/geometry/implicit_surface.hpp"

#include <vtkAlgorithmOutput.h>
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
#include <stdexcept>
#include <string>

#include "vtk_mesh_convert.hpp"

namespace tactex::geometry {
namespace {

vtkSmartPointer<vtkImageData> toVtkImage(const SampledField& field) {
  const Eigen::Vector3i& n = field.dimensions;
  const std::size_t count = static_cast<std::size_t>(n.x()) * n.y() * n.z();
  if (n.minCoeff() < 2 || field.values.size() != count || !(field.spacing > 0.0)) {
    throw std::invalid_argument(
        "contourZeroLevel: a grid of " + std::to_string(n.x()) + " x " + std::to_string(n.y()) +
        " x " + std::to_string(n.z()) + " samples with " + std::to_string(field.values.size()) +
        " values and spacing " + std::to_string(field.spacing) +
        " m, expected at least 2 samples per axis, one value per sample and spacing > 0");
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n.x(), n.y(), n.z());
  image->SetSpacing(field.spacing, field.spacing, field.spacing);
  image->SetOrigin(field.origin.x(), field.origin.y(), field.origin.z());
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(count));
  std::copy(field.values.begin(), field.values.end(), values->GetPointer(0));
  image->GetPointData()->SetScalars(values);
  return image;
}

// Triangles of a pipeline's output with coincident points merged.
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

}  // namespace

TriangleMesh contourZeroLevel(const SampledField& field) {
  vtkSmartPointer<vtkImageData> image = toVtkImage(field);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  return fromVtkPolyData(*cleanTriangles(contour->GetOutputPort()));
}

TriangleMesh decimate(const TriangleMesh& mesh, int target_faces) {
  if (mesh.faceCount() == 0 || target_faces < 1) {
    throw std::invalid_argument("decimate: " + std::to_string(mesh.faceCount()) + " faces toward " +
                                std::to_string(target_faces) +
                                ", expected a mesh with faces and a positive target");
  }
  const double reduction =
      std::clamp(1.0 - static_cast<double>(target_faces) / mesh.faceCount(), 0.0, 0.99);
  vtkSmartPointer<vtkPolyData> dense = toVtkPolyData(mesh);
  vtkNew<vtkQuadricDecimation> quadric;
  quadric->SetInputData(dense);
  quadric->SetTargetReduction(reduction);
  quadric->VolumePreservationOn();
  return fromVtkPolyData(*cleanTriangles(quadric->GetOutputPort()));
}

TriangleMesh orientOutwards(TriangleMesh mesh) {
  if (mesh.volume() < 0.0) mesh.faces.row(1).swap(mesh.faces.row(2));
  return mesh;
}

}  // namespace tactex::geometry
