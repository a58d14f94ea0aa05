// The files `tactex reconstruct` writes.
#include "tactex/estimation/belief/belief_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "belief/belief_test_support.hpp"

namespace tactex::estimation {
namespace {

struct PlyHeader {
  int vertices = -1;
  int faces = 0;
  bool has_std = false;
};

PlyHeader readHeader(std::ifstream& in) {
  PlyHeader header;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ply");
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream words(line);
    std::string a, b, c;
    words >> a >> b >> c;
    if (a == "element" && b == "vertex") header.vertices = std::stoi(c);
    if (a == "element" && b == "face") header.faces = std::stoi(c);
    if (a == "property" && c == "std") header.has_std = true;
  }
  return header;
}

TEST(BeliefIo, ExportsMeanMeshCloudAndHyperparameters) {
  std::mt19937_64 rng(51);
  const Eigen::Vector3d centre(0.01, 0.02, 0.03);
  const Eigen::Matrix3Xd cloud = testing::sphereBands(centre, 0.02, 150, 0.003, 0.001, rng);
  const auto dir = std::filesystem::temp_directory_path() / "tactex_belief_io_test";
  std::filesystem::remove_all(dir);
  BeliefExportOptions options;
  options.mesh_azimuths = 24;
  options.mesh_rings = 12;
  const BeliefExport written = fitAndExportBelief(cloud, dir.string(), rng, options);

  std::ifstream mesh_file(written.mean_mesh_path);
  ASSERT_TRUE(mesh_file) << written.mean_mesh_path;
  const PlyHeader mesh_header = readHeader(mesh_file);
  EXPECT_EQ(mesh_header.vertices, 24 * 12 + 2);
  EXPECT_TRUE(mesh_header.has_std);
  geometry::TriangleMesh mesh;
  mesh.vertices.resize(3, mesh_header.vertices);
  Eigen::VectorXd std_dev(mesh_header.vertices);
  for (int i = 0; i < mesh_header.vertices; ++i) {
    mesh_file >> mesh.vertices(0, i) >> mesh.vertices(1, i) >> mesh.vertices(2, i) >> std_dev(i);
  }
  mesh.faces.resize(3, mesh_header.faces);
  for (int f = 0; f < mesh_header.faces; ++f) {
    int three = 0;
    mesh_file >> three >> mesh.faces(0, f) >> mesh.faces(1, f) >> mesh.faces(2, f);
    ASSERT_EQ(three, 3);
  }
  ASSERT_TRUE(mesh_file);
  EXPECT_NO_THROW(geometry::requireClosedManifold(mesh, written.mean_mesh_path));
  EXPECT_GT(std_dev.minCoeff(), 0.0);
  // The mean of a sphere seen from inside it: every vertex within a few noise levels.
  const Eigen::VectorXd distance = (mesh.vertices.colwise() - centre).colwise().norm();
  EXPECT_LT((distance.array() - 0.02).abs().maxCoeff(), 0.003);

  std::ifstream cloud_file(written.cloud_path);
  const PlyHeader cloud_header = readHeader(cloud_file);
  EXPECT_EQ(cloud_header.vertices, cloud.cols());
  EXPECT_EQ(cloud_header.faces, 0);
  double x, y, z, s;
  cloud_file >> x >> y >> z >> s;
  EXPECT_NEAR(x, cloud(0, 0), 1e-15);
  EXPECT_GT(s, 0.0);

  std::ifstream json(written.hyperparameters_path);
  std::stringstream text;
  text << json.rdbuf();
  EXPECT_NE(text.str().find("\"length_scale\": "), std::string::npos);
  EXPECT_NE(text.str().find("\"noise_variance_m2\": "), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tactex::estimation
