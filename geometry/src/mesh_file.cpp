#include "tactex/geometry/mesh_file.hpp"

#include <vtkAlgorithm.h>
#include <vtkCleanPolyData.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <string>

#include "ply_structure.hpp"
#include "tactex/geometry/file_extension.hpp"
#include "vtk_mesh_convert.hpp"

namespace tactex::geometry {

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

vtkSmartPointer<vtkAlgorithm> makeReader(const std::string& path) {
  const std::string extension = lowerCaseExtension(path);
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
    // VTK's PLY reader crashes on a malformed file instead of reporting it; check first.
    detail::checkPlyStructure(path);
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
  // The executive adds its own "algorithm returned failure" report; keep it off the terminal.
  algorithm.GetExecutive()->AddObserver(vtkCommand::ErrorEvent, collector);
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

TriangleMesh readMesh(const std::string& path, double unit_scale) {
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

  TriangleMesh mesh = fromVtkPolyData(*merged->GetOutput());
  if (mesh.faceCount() == 0) {
    throw std::invalid_argument(path + ": the file holds no triangles");
  }
  if (!mesh.vertices.allFinite()) {
    throw std::invalid_argument(path + ": the file holds non-finite coordinates");
  }
  mesh.vertices *= unit_scale;
  return mesh;
}

TriangleMesh loadObjectMesh(const std::string& path, double unit_scale) {
  return centredSolid(readMesh(path, unit_scale), path);
}

void writeStl(const std::string& path, const TriangleMesh& mesh) {
  requireWritable(path);
  vtkSmartPointer<vtkPolyData> poly = toVtkPolyData(mesh);
  vtkNew<vtkSTLWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(poly);
  writer->SetFileTypeToBinary();
  if (writer->Write() != 1) throw std::invalid_argument(path + ": could not write the STL file");
}

void writePly(const std::string& path, const Eigen::Matrix3Xd& vertices,
              const Eigen::Matrix3Xi& faces, const std::vector<VertexProperty>& properties) {
  for (const VertexProperty& property : properties) {
    if (property.values.size() != vertices.cols()) {
      throw std::invalid_argument(path + ": vertex property '" + property.name + "' has " +
                                  std::to_string(property.values.size()) + " values, expected " +
                                  std::to_string(vertices.cols()) + " (one per vertex)");
    }
  }
  std::ofstream out(path);
  if (!out) throw std::invalid_argument(path + ": cannot open the file for writing");
  out << "ply\nformat ascii 1.0\nelement vertex " << vertices.cols()
      << "\nproperty double x\nproperty double y\nproperty double z\n";
  for (const VertexProperty& property : properties)
    out << "property double " << property.name << '\n';
  if (faces.cols() > 0) {
    out << "element face " << faces.cols() << "\nproperty list uchar int vertex_indices\n";
  }
  out << "end_header\n" << std::setprecision(17);
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) {
    out << vertices(0, i) << ' ' << vertices(1, i) << ' ' << vertices(2, i);
    for (const VertexProperty& property : properties)
      out << ' ' << property.values(i);
    out << '\n';
  }
  for (Eigen::Index f = 0; f < faces.cols(); ++f)
    out << "3 " << faces(0, f) << ' ' << faces(1, f) << ' ' << faces(2, f) << '\n';
  out.flush();
  if (!out) throw std::invalid_argument(path + ": writing the PLY file failed");
}

}  // namespace tactex::geometry
