#include "tactex/sim/mesh_io.hpp"

#include <vtkAlgorithm.h>
#include <vtkCleanPolyData.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "vtk_mesh_convert.hpp"

namespace tactex::sim {

namespace {

// Collects VTK's error and warning text instead of letting it go to the terminal, so the
// exception can carry it.
class MessageCollector : public vtkCommand {
 public:
  static MessageCollector* New() { return new MessageCollector; }
  void Execute(vtkObject*, unsigned long, void* call_data) override {
    if (call_data != nullptr && text.empty()) text = static_cast<const char*>(call_data);
  }
  std::string text;
};

std::string lowerExtension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

vtkSmartPointer<vtkAlgorithm> makeReader(const std::string& path) {
  const std::string extension = lowerExtension(path);
  if (extension == "stl") {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == "obj") {
    auto reader = vtkSmartPointer<vtkOBJReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == "ply") {
    // The PLY reader reports a bad header through its executive, not itself; ask first.
    if (vtkPLYReader::CanReadFile(path.c_str()) == 0) {
      throw std::invalid_argument(path + ": not a PLY file (bad or missing header)");
    }
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  throw std::invalid_argument(path + ": unknown mesh type '." + extension +
                              "', expected .stl, .obj or .ply");
}

// Runs a pipeline stage, turning a VTK error into an exception that names the file.
void runReporting(vtkAlgorithm& algorithm, const std::string& path) {
  vtkNew<MessageCollector> collector;
  algorithm.AddObserver(vtkCommand::ErrorEvent, collector);
  algorithm.AddObserver(vtkCommand::WarningEvent, collector);
  algorithm.Update();
  if (algorithm.GetErrorCode() != 0 || !collector->text.empty()) {
    std::string detail = collector->text;
    while (!detail.empty() && std::isspace(static_cast<unsigned char>(detail.back()))) {
      detail.pop_back();
    }
    throw std::invalid_argument(path + ": could not be read as a mesh" +
                                (detail.empty() ? std::string() : ": " + detail));
  }
}

void requireReadable(const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw std::invalid_argument(path + ": cannot open the file for reading");
  if (probe.peek() == std::ifstream::traits_type::eof()) {
    throw std::invalid_argument(path + ": the file is empty");
  }
}

void requireWritable(const std::string& path) {
  std::ofstream probe(path, std::ios::binary | std::ios::trunc);
  if (!probe) throw std::invalid_argument(path + ": cannot open the file for writing");
}

}  // namespace

geometry::TriangleMesh readMesh(const std::string& path, double unit_scale) {
  if (!(unit_scale > 0.0) || !std::isfinite(unit_scale)) {
    throw std::invalid_argument(path + ": unit scale " + std::to_string(unit_scale) +
                                ", expected a finite positive factor");
  }
  requireReadable(path);
  vtkSmartPointer<vtkAlgorithm> reader = makeReader(path);
  runReporting(*reader, path);

  // Polygons to triangles, then one point per position: STL stores every triangle's corners
  // separately, and the topology check needs shared vertices.
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(reader->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  vtkNew<vtkCleanPolyData> merged;
  merged->SetInputConnection(triangles->GetOutputPort());
  merged->PointMergingOn();
  merged->SetTolerance(0.0);
  merged->ConvertPolysToLinesOff();
  merged->ConvertLinesToPointsOff();
  runReporting(*merged, path);

  geometry::TriangleMesh mesh = fromVtkPolyData(*merged->GetOutput());
  if (mesh.faceCount() == 0) {
    throw std::invalid_argument(path + ": the file holds no triangles");
  }
  if (!mesh.vertices.allFinite()) {
    throw std::invalid_argument(path + ": the file holds non-finite coordinates");
  }
  mesh.vertices *= unit_scale;
  return mesh;
}

geometry::TriangleMesh loadObjectMesh(const std::string& path, double unit_scale) {
  geometry::TriangleMesh mesh = readMesh(path, unit_scale);
  geometry::requireClosedManifold(mesh, path);
  const Eigen::Vector3d centroid = mesh.volumeCentroid();
  mesh.vertices.colwise() -= centroid;
  return mesh;
}

namespace {

// VTK's STL and PLY writers share this interface; both files are written binary.
template <typename VtkWriter>
void writeBinary(const std::string& path, const geometry::TriangleMesh& mesh, const char* format) {
  requireWritable(path);
  vtkSmartPointer<vtkPolyData> poly = toVtkPolyData(mesh);
  vtkNew<VtkWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(poly);
  writer->SetFileTypeToBinary();
  if (writer->Write() != 1) {
    throw std::invalid_argument(path + ": could not write the " + format + " file");
  }
}

}  // namespace

void writeStl(const std::string& path, const geometry::TriangleMesh& mesh) {
  writeBinary<vtkSTLWriter>(path, mesh, "STL");
}

void writePly(const std::string& path, const geometry::TriangleMesh& mesh) {
  writeBinary<vtkPLYWriter>(path, mesh, "PLY");
}

}  // namespace tactex::sim
