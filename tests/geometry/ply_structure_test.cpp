// Malformed PLY files through readMesh: each one here crashed VTK 9.1's reader (a segfault or
// an abort) before the structure check; now each is refused with the file and the place.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "tactex/geometry/mesh_file.hpp"

namespace tactex::geometry {
namespace {

namespace fs = std::filesystem;

class PlyStructure : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("tactex_ply_structure_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string write(const std::string& text) const {
    const std::string path = (directory_ / "mesh.ply").string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // readMesh refuses the file with a message holding the path and `expected`.
  void expectRefused(const std::string& text, const std::string& expected) const {
    const std::string path = write(text);
    try {
      (void)readMesh(path);
      FAIL() << "readMesh accepted:\n" << text;
    } catch (const std::invalid_argument& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
  }

  fs::path directory_;
};

const std::string kVertexHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\n";
const std::string kFaceHeader = "element face 4\nproperty list uchar int vertex_indices\n";
const std::string kVertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const std::string kFaces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST_F(PlyStructure, AWellFormedTetrahedronIsRead) {
  const TriangleMesh mesh =
      readMesh(write(kVertexHeader + kFaceHeader + "end_header\n" + kVertices + kFaces));
  EXPECT_EQ(mesh.vertexCount(), 4);
  EXPECT_EQ(mesh.faceCount(), 4);
}

TEST_F(PlyStructure, ATruncatedAsciiBodyNamesTheElementAndRow) {
  expectRefused(kVertexHeader + kFaceHeader + "end_header\n0 0 0\n1 0\n",
                "element 'vertex' (header line 3, 4 rows): row 2 ends before 'z'");
  expectRefused(kVertexHeader + kFaceHeader + "end_header\n" + kVertices + "3 0 2 1\n3 0\n",
                "element 'face' (header line 7, 4 rows): row 2 ends inside list "
                "'vertex_indices' (1 of 3 entries)");
}

TEST_F(PlyStructure, AVertexElementWithoutCoordinatesIsRefused) {
  expectRefused("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n2\n3\n",
                "has no scalar property 'y'");
  expectRefused("ply\nformat ascii 1.0\nelement vertex 3\nend_header\n", "no scalar property 'x'");
  expectRefused("ply\nformat ascii 1.0\nend_header\n", "declares no 'vertex' element");
}

TEST_F(PlyStructure, AFaceElementWithoutIndicesIsRefused) {
  expectRefused(
      kVertexHeader + "element face 1\nproperty int foo\nend_header\n" + kVertices + "7\n",
      "element 'face' (header line 7) has no list property 'vertex_indices'");
}

TEST_F(PlyStructure, ANegativeListLengthIsRefused) {
  expectRefused(kVertexHeader + kFaceHeader + "end_header\n" + kVertices + "-3 0 1 2\n",
                "gives '-3' as the length of list 'vertex_indices'");
}

TEST_F(PlyStructure, ATruncatedBinaryBodyIsRefused) {
  std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\n" +
      kFaceHeader + "end_header\n";
  std::string body(4 * 3 * sizeof(float), '\0');  // four vertices at the origin
  expectRefused(header + body.substr(0, 10), "row 1 ends before 'z'");
  // One face whose list says 3 indices but holds one.
  const std::string face = std::string(1, '\3') + std::string(4, '\0');
  expectRefused(header + body + face, "row 1 ends inside list 'vertex_indices' (3 entries)");
}

TEST_F(PlyStructure, AHeaderErrorNamesItsLine) {
  expectRefused("not a mesh\n", "header line 1: expected the magic word 'ply'");
  expectRefused("ply\nformat ascii 1.0\nelement vertex 1\nelemnt face 1\nend_header\n",
                "header line 4: unexpected 'elemnt'");
  expectRefused("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
                "header line 4: unknown property type 'float128'");
  expectRefused(kVertexHeader, "no end_header line");
}

}  // namespace
}  // namespace tactex::geometry
