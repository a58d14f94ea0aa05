// The reconstruction figure: a readable PNG with three coloured projections, and bad input
// rejected with the field named.
#include "tactex/figures/reconstruction_plot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "apps/png_probe.hpp"
#include "apps/truth_mesh.hpp"

namespace tactex::figures {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Points on a sphere of 25 mm radius over an octahedron with vertices at 30 mm: distances to
// the truth run from nearly 0 (towards the vertices) to 25 - 30 / sqrt(3) = 7.7 mm (over the
// face centres), so the points use the whole colour ramp.
ReconstructionFigure sphereOverOctahedron() {
  const testing::TestMesh mesh = testing::octahedron(0.03);
  ReconstructionFigure figure;
  figure.title = "test reconstruction";
  figure.truth_vertices_m = mesh.vertices;
  figure.truth_faces = mesh.faces;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  figure.reconstructed_m.resize(3, 400);
  for (Eigen::Index i = 0; i < figure.reconstructed_m.cols(); ++i) {
    const Eigen::Vector3d direction(normal(rng), normal(rng), normal(rng));
    figure.reconstructed_m.col(i) = 0.025 * direction.normalized();
  }
  return figure;
}

TEST(ReconstructionPlotTest, WritesThreeColouredProjections) {
  const std::string path = ::testing::TempDir() + "/reconstruction.png";
  writeReconstructionFigure(sphereOverOctahedron(), path, {1200, 500});
  const testing::PngImage image = testing::readPng(path);
  ASSERT_EQ(image.width, 1200);
  ASSERT_EQ(image.height, 500);
  for (int panel = 0; panel < 3; ++panel) {
    const testing::Region plot{panel / 3.0 + 0.08, (panel + 1) / 3.0 - 0.1, 0.25, 0.7};
    EXPECT_GT(testing::distinctColours(image, plot), 30) << panel;
    EXPECT_GT(testing::nonWhiteFraction(image, plot), 0.2) << panel;
  }
  std::remove(path.c_str());
}

TEST(ReconstructionPlotTest, TruePointsAndOneProjection) {
  ReconstructionFigure figure = sphereOverOctahedron();
  figure.truth_faces.resize(3, 0);
  figure.projections = {Projection::kXZ};
  const std::string path = ::testing::TempDir() + "/reconstruction_points.png";
  writeReconstructionFigure(figure, path, {640, 600});
  const testing::PngImage image = testing::readPng(path);
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 600);
  EXPECT_GT(testing::distinctColours(image, {0.15, 0.7, 0.2, 0.7}), 30);
  std::remove(path.c_str());
}

TEST(ReconstructionPlotTest, BadInputNamesTheProblem) {
  const std::string path = ::testing::TempDir() + "/reconstruction_bad.png";
  const auto rejects = [&](const ReconstructionFigure& figure, const std::string& what) {
    EXPECT_THAT([&] { writeReconstructionFigure(figure, path); },
                ThrowsMessage<std::invalid_argument>(HasSubstr(what)))
        << what;
  };
  ReconstructionFigure no_points = sphereOverOctahedron();
  no_points.reconstructed_m.resize(3, 0);
  rejects(no_points, "reconstructed_m is empty");
  ReconstructionFigure no_truth = sphereOverOctahedron();
  no_truth.truth_vertices_m.resize(3, 0);
  rejects(no_truth, "truth_vertices_m is empty");
  ReconstructionFigure bad_face = sphereOverOctahedron();
  bad_face.truth_faces(0, 0) = -1;
  rejects(bad_face, "truth_faces holds an index outside 0..5");
  ReconstructionFigure nan = sphereOverOctahedron();
  nan.reconstructed_m(2, 17) = NAN;
  rejects(nan, "reconstructed_m column 17");
  ReconstructionFigure twice = sphereOverOctahedron();
  twice.projections = {Projection::kXY, Projection::kXY};
  rejects(twice, "projections names a plane twice");
  ReconstructionFigure none = sphereOverOctahedron();
  none.projections.clear();
  rejects(none, "projections is empty");
  EXPECT_THAT([&] { writeReconstructionFigure(sphereOverOctahedron(), "/nonexistent-dir/r.png"); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("/nonexistent-dir/r.png")));
}

}  // namespace
}  // namespace tactex::figures
