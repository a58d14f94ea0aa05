// Mesh files through VTK, the PLY writer and the extension helper.
#include "tactex/geometry/mesh_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "tactex/geometry/file_extension.hpp"
#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::geometry {
namespace {

namespace fs = std::filesystem;

class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = fs::temp_directory_path() /
                 ("tactex_mesh_io_" +
                  std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string path(const std::string& name) const { return (directory_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }

  fs::path directory_;
};

void expectThrowMentioning(const std::function<void()>& call, const std::string& first,
                           const std::string& second = "") {
  try {
    call();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(first), std::string::npos) << message;
    if (!second.empty()) {
      EXPECT_NE(message.find(second), std::string::npos) << message;
    }
  }
}

// The unit cube as six quads, one of them written clockwise when `flip_one` (a user error).
std::string cubeObj(bool drop_one = false) {
  std::string text =
      "# unit cube\n"
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
      "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\n";
  if (!drop_one) text += "f 2 4 8 6\n";
  return text;
}

TEST_F(MeshIo, StlAndPlyRoundTripKeepTheMesh) {
  const TriangleMesh mesh = sphereMesh(0.02, 3);
  for (const std::string name : {"object.stl", "object.ply", "OBJECT.STL"}) {
    const std::string file = path(name);
    if (name.find(".ply") != std::string::npos) {
      writePly(file, mesh.vertices, mesh.faces);
    } else {
      writeStl(file, mesh);
    }
    const TriangleMesh back = readMesh(file);
    // STL stores corners per triangle; merging coincident corners restores the indexed mesh.
    EXPECT_EQ(back.vertexCount(), mesh.vertexCount()) << name;
    EXPECT_EQ(back.faceCount(), mesh.faceCount()) << name;
    EXPECT_TRUE(analyzeTopology(back).closedOrientedManifold()) << name;
    // Single precision in the files: relative error about 1e-7 per coordinate.
    EXPECT_NEAR(back.volume(), mesh.volume(), 1e-5 * mesh.volume()) << name;
    EXPECT_TRUE(back.bounds().min().isApprox(mesh.bounds().min(), 1e-5)) << name;
  }
}

TEST_F(MeshIo, ObjQuadsAreTriangulatedAndScaled) {
  const std::string file = write("cube.obj", cubeObj());
  const TriangleMesh mesh = readMesh(file, 0.02);  // a 20 mm cube
  EXPECT_EQ(mesh.faceCount(), 12);
  EXPECT_EQ(mesh.vertexCount(), 8);
  EXPECT_NEAR(mesh.volume(), 0.02 * 0.02 * 0.02, 1e-12);
  const TriangleMesh object = loadObjectMesh(file, 0.02);
  EXPECT_LT(object.volumeCentroid().norm(), 1e-12);
  EXPECT_NEAR(object.bounds().max().x(), 0.01, 1e-12);
}

TEST_F(MeshIo, OpenUserMeshIsRejectedNamingTheFile) {
  const std::string file = write("open.obj", cubeObj(true));
  EXPECT_NO_THROW((void)readMesh(file));
  expectThrowMentioning([&] { (void)loadObjectMesh(file); }, file, "boundary");
}

TEST_F(MeshIo, NonManifoldUserMeshIsRejectedNamingTheFile) {
  // The cube plus a fin on its bottom edge from vertex 1 to vertex 2.
  const std::string file = write("fin.obj", cubeObj() + "v 0.5 -1 -1\nf 1 2 9\n");
  expectThrowMentioning([&] { (void)loadObjectMesh(file); }, file, "non-manifold");
}

TEST_F(MeshIo, UnreadableFilesAreRejectedNamingTheFile) {
  const std::string missing = path("missing.stl");
  expectThrowMentioning([&] { (void)readMesh(missing); }, missing, "cannot open");
  const std::string empty = write("empty.ply", "");
  expectThrowMentioning([&] { (void)readMesh(empty); }, empty, "empty");
  const std::string unknown = write("shape.step", "ISO-10303-21;");
  expectThrowMentioning([&] { (void)readMesh(unknown); }, unknown, ".step");
  const std::string garbage = write("garbage.ply", "this is not a ply file\n");
  expectThrowMentioning([&] { (void)readMesh(garbage); }, garbage);
  const std::string no_triangles = write("points.obj", "v 0 0 0\nv 1 0 0\n");
  expectThrowMentioning([&] { (void)readMesh(no_triangles); }, no_triangles, "no triangles");
  expectThrowMentioning([&] { (void)readMesh(write("cube.obj", cubeObj()), -1.0); }, "scale");
}

TEST_F(MeshIo, UnwritablePathIsRejectedNamingIt) {
  const std::string file = path("no_such_dir/out.stl");
  expectThrowMentioning([&] { writeStl(file, boxMesh(Eigen::Vector3d::Constant(0.02))); }, file);
}

TEST_F(MeshIo, PlyCarriesNamedVertexPropertiesAtFullPrecision) {
  const TriangleMesh mesh = boxMesh(Eigen::Vector3d(0.1, 0.2, 0.3));
  const Eigen::VectorXd spread = Eigen::VectorXd::LinSpaced(mesh.vertexCount(), 0.1, 0.8) / 3.0;
  const std::string file = path("box.ply");
  writePly(file, mesh.vertices, mesh.faces, {{"std", spread}});
  std::ifstream in(file);
  std::string line;
  std::string header;
  while (std::getline(in, line) && line != "end_header")
    header += line + "\n";
  EXPECT_NE(header.find("element vertex 8\n"), std::string::npos) << header;
  EXPECT_NE(header.find("property double std\n"), std::string::npos) << header;
  EXPECT_NE(header.find("element face 12\n"), std::string::npos) << header;
  double x = 0.0, y = 0.0, z = 0.0, s = 0.0;
  in >> x >> y >> z >> s;
  EXPECT_EQ(Eigen::Vector3d(x, y, z), Eigen::Vector3d(mesh.vertices.col(0)));
  EXPECT_EQ(s, spread(0));
  const TriangleMesh back = readMesh(file);
  EXPECT_EQ(back.faceCount(), 12);
  EXPECT_NEAR(back.volume(), mesh.volume(), 1e-6 * mesh.volume());
}

TEST_F(MeshIo, PlyPropertyCountMustMatchTheVertices) {
  EXPECT_THROW(writePly(path("unused.ply"), Eigen::Matrix3Xd::Zero(3, 4), Eigen::Matrix3Xi(),
                        {{"std", Eigen::VectorXd::Zero(3)}}),
               std::invalid_argument);
}

TEST(FileExtension, IsTheLowerCaseSuffixOfTheFileName) {
  EXPECT_EQ(lowerCaseExtension("parts/Clamp.STL"), "stl");
  EXPECT_EQ(lowerCaseExtension("cloud.tar.PCD"), "pcd");
  EXPECT_EQ(lowerCaseExtension("folder.v2/readme"), "");
  EXPECT_EQ(lowerCaseExtension("noextension"), "");
}

}  // namespace
}  // namespace tactex::geometry
