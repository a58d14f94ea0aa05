#include "tactex/robot/work_cell_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace tactex::robot {
namespace {

namespace fs = std::filesystem;

// A scratch folder per test case.
fs::path scratchFolder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path folder = fs::temp_directory_path() / (std::string("tactex_cell_") + info->name() +
                                                       "_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  return folder;
}

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

const char* kUnitCubeStl = R"(solid cube
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 0 1 0
vertex 1 1 0
endloop
endfacet
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 1 1 0
vertex 1 0 0
endloop
endfacet
facet normal 0 0 1
outer loop
vertex 0 0 1
vertex 1 0 1
vertex 1 1 1
endloop
endfacet
endsolid cube
)";

std::string holeText() {
  std::string text = "tactex-hole 1\n";
  for (int i = 0; i < 32; ++i)
    text += std::to_string(2 * M_PI * i / 32) + " 0.015\n";
  return text;
}

void expectErrorMentions(const std::string& text, const std::string& folder,
                         const std::string& expected) {
  try {
    (void)parseWorkCell(text, "cell.txt", folder);
    FAIL() << "expected an error mentioning " << expected;
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
  }
}

TEST(WorkCellFile, ReadsTheShippedDefaultCell) {
  // The examples folder sits two levels above this test file.
  const fs::path shipped = fs::path(TACTEX_SOURCE_DIR) / "examples/cells/default_cell.txt";
  const WorkCell cell = readWorkCellFile(shipped.string());
  ASSERT_TRUE(cell.support.has_value());
  ASSERT_TRUE(cell.plate.has_value());
  ASSERT_EQ(cell.boxes.size(), 1u);
  EXPECT_EQ(cell.boxes[0].name, "wall");
  EXPECT_NEAR(cell.plate->pose.translation().x(), 0.3, 1e-12);
  EXPECT_NEAR(cell.plate->hole.radiusAt(1.0), 0.021, 1e-12);
  EXPECT_EQ(cell.obstacles().size(), 3u);
}

TEST(WorkCellFile, ReadsMeshesRelativeToTheCellFileWithPoseAndScale) {
  const fs::path folder = scratchFolder();
  writeFile(folder / "cube.stl", kUnitCubeStl);
  writeFile(folder / "hole.txt", holeText());
  writeFile(folder / "cell.txt",
            "tactex-cell 1\n"
            "mesh clamp cube.stl 1 2 3 0 0 1.5707963267948966 scale 0.01\n"
            "plate 0 0 0.05 0 0 0 0.01 0.1 0.1 hole hole.txt\n");
  const WorkCell cell = readWorkCellFile((folder / "cell.txt").string());
  ASSERT_EQ(cell.meshes.size(), 1u);
  const geometry::TriangleMesh& mesh = cell.meshes[0].mesh;
  EXPECT_EQ(mesh.faceCount(), 3);
  // The cube's (1, 0, 0) corner, scaled to 1 cm and turned a quarter about z, lands at
  // (1, 2.01, 3).
  bool found = false;
  for (int i = 0; i < mesh.vertexCount(); ++i) {
    found = found || (mesh.vertices.col(i) - Eigen::Vector3d(1, 2.01, 3)).norm() < 1e-9;
  }
  EXPECT_TRUE(found);
  fs::remove_all(folder);
}

TEST(WorkCellFile, ParseErrorsNameFileAndLine) {
  const fs::path folder = scratchFolder();
  writeFile(folder / "hole.txt", holeText());
  const std::string dir = folder.string();
  expectErrorMentions("box a 1 1 1 0 0 0 0 0 0\n", dir, "cell.txt:1: expected 'tactex-cell 1'");
  expectErrorMentions("tactex-cell 1\n# comment\nbox a 1 x 1 0 0 0 0 0 0\n", dir,
                      "cell.txt:3: box size y 'x' is not a finite number");
  expectErrorMentions("tactex-cell 1\nbox a 1 1 1 0 0 0 0 0\n", dir,
                      "cell.txt:2: missing pose yaw");
  expectErrorMentions("tactex-cell 1\nbox a 1 1 1 0 0 0 0 0 0\nbox a 1 1 1 0 0 0 0 0 0\n", dir,
                      "cell.txt:3: duplicate fixture name 'a'");
  expectErrorMentions("tactex-cell 1\ncylinder c 1 2\n", dir, "cell.txt:2: unknown record");
  expectErrorMentions("tactex-cell 1\nbox a -1 1 1 0 0 0 0 0 0\n", dir,
                      "cell.txt:2: box size x must be > 0");
  expectErrorMentions("tactex-cell 1\n\nmesh m missing.stl 0 0 0 0 0 0\n", dir,
                      "cell.txt:3: mesh file");
  fs::remove_all(folder);
}

TEST(WorkCellFile, PlateWithoutAHoleIsAClearError) {
  const fs::path folder = scratchFolder();
  writeFile(folder / "bad_hole.txt", "tactex-hole 1\n0 0.01\n1 0.01\n");
  const std::string dir = folder.string();
  expectErrorMentions("tactex-cell 1\nplate 0 0 0 0 0 0 0.01 0.1 0.1\n", dir,
                      "cell.txt:2: the hole plate has no hole");
  // A hole file that holds no usable contour is reported through the plate's line.
  expectErrorMentions("tactex-cell 1\nplate 0 0 0 0 0 0 0.01 0.1 0.1 hole bad_hole.txt\n", dir,
                      "cell.txt:2: hole plate:");
  fs::remove_all(folder);
}

}  // namespace
}  // namespace tactex::robot
