// The tactile sensor model against geometry: a pressed plate, a sphere's analytic cap, the
// brute-force reference on random poses, noise statistics and bad input.
#include "tactex/sim/tactile_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "sim/kinematic_test_meshes.hpp"
#include "sim/tactile_reference.hpp"
#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::sim {
namespace {

const robot::GripperModel kModel{};
const double kR = kModel.roller_radius;
const double kGel = kModel.sensor.gel_thickness;

Eigen::Isometry3d translation(const Eigen::Vector3d& offset) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = offset;
  return pose;
}

double pixelDepth(const robot::TactileMap& map, int row, int col) {
  return static_cast<double>(map.depth(row, col));
}

// A plate whose inner face is the plane x = r - press in the roller frame.
struct PressedPlate {
  geometry::TriangleMesh mesh = geometry::boxMesh(2.0 * Eigen::Vector3d(0.005, 0.03, 0.03));
  Eigen::Isometry3d pose;
  double press;
  explicit PressedPlate(double press_depth)
      : pose(translation({kR - press_depth + 0.005, 0.0, 0.0})), press(press_depth) {}
  // Along the pixel ray at angle phi the plane is at radius (r - press) / cos(phi).
  [[nodiscard]] double analyticDepth(int row) const {
    return std::max(0.0, kR - (kR - press) / std::cos(kModel.sensor.arcAngle(row)));
  }
};

TEST(TactileRendererTest, FlatPlatePressedOneMillimetreReadsOneMillimetre) {
  const PressedPlate plate(0.001);
  const TactileRenderer renderer(kModel, plate.mesh);
  std::mt19937_64 rng(7);
  robot::TactileMap map;
  renderer.render(plate.pose, 0.0, rng, map);
  ASSERT_EQ(map.depth.rows(), kModel.sensor.rows);
  ASSERT_EQ(map.depth.cols(), kModel.sensor.cols);

  // The two central rows look almost straight at the plate: 1 mm up to the curvature term.
  const double centre_phi = kModel.sensor.arcAngle(kModel.sensor.rows / 2);
  const double curvature_term = (kR - plate.press) * (1.0 / std::cos(centre_phi) - 1.0);
  for (int row : {kModel.sensor.rows / 2 - 1, kModel.sensor.rows / 2}) {
    for (int col = 0; col < kModel.sensor.cols; ++col) {
      EXPECT_NEAR(pixelDepth(map, row, col), 0.001, curvature_term + 1e-7);
      EXPECT_EQ(map.valid(row, col), 1);
    }
  }
  // Every pixel follows the plane's depth along its ray, and contact exactly where it is > 0.
  for (int row = 0; row < kModel.sensor.rows; ++row) {
    for (int col = 0; col < kModel.sensor.cols; ++col) {
      EXPECT_NEAR(pixelDepth(map, row, col), plate.analyticDepth(row), 1e-7);
      EXPECT_EQ(map.valid(row, col), plate.analyticDepth(row) > 0.0 ? 1 : 0);
    }
  }
}

// Depth of a true sphere along a pixel ray, saturated at the gel thickness.
double sphereDepth(const Eigen::Vector3d& centre, double radius, int row, int col) {
  const Eigen::Vector3d origin(0.0, kModel.sensor.axialPosition(col), 0.0);
  const Eigen::Vector3d ray = kModel.pixelRay(row);
  const Eigen::Vector3d to_centre = centre - origin;
  const double along = to_centre.dot(ray);
  const double discriminant = along * along - to_centre.squaredNorm() + radius * radius;
  if (discriminant < 0.0) return 0.0;
  const double enter = along - std::sqrt(discriminant);
  const double leave = along + std::sqrt(discriminant);
  if (leave < kR - kGel) return 0.0;
  return std::clamp(kR - enter, 0.0, kGel);
}

void expectSphericalCap(double press, int levels) {
  const double radius = 0.012;
  const geometry::TriangleMesh sphere = geometry::sphereMesh(radius, levels);
  // Faceting: the mesh lies between its inscribed radius and the sphere; along a ray that
  // enters at up to ~60 degrees from the normal the depth differs by at most twice that gap.
  const double tolerance = 2.0 * (radius - test::inscribedRadius(sphere)) + 1e-9;
  const double tilt = 0.1;  // rad around the roller, so the cap is off the central row
  const Eigen::Vector3d centre =
      (kR - press + radius) * Eigen::Vector3d(std::cos(tilt), 0.0, std::sin(tilt)) +
      Eigen::Vector3d(0.0, 0.004, 0.0);
  const TactileRenderer renderer(kModel, sphere);
  std::mt19937_64 rng(1);
  robot::TactileMap map;
  renderer.render(translation(centre), 0.0, rng, map);
  int contact = 0;
  for (int row = 0; row < kModel.sensor.rows; ++row) {
    for (int col = 0; col < kModel.sensor.cols; ++col) {
      const double expected = sphereDepth(centre, radius, row, col);
      EXPECT_NEAR(pixelDepth(map, row, col), expected, tolerance) << row << "," << col;
      if (expected > tolerance) {
        EXPECT_EQ(map.valid(row, col), 1);
      }
      if (expected == 0.0) {
        EXPECT_EQ(map.valid(row, col), 0);
      }
      contact += map.valid(row, col);
    }
  }
  // The cap's footprint: a disc of radius ~sqrt(2 R_eff press) on a 0.625 x 0.75 mm grid.
  EXPECT_GT(contact, 20);
}

TEST(TactileRendererTest, SphereReadsTheAnalyticCap) {
  expectSphericalCap(0.0015, 4);
}

TEST(TactileRendererTest, DeepSphereSaturatesAtTheGelThickness) {
  expectSphericalCap(0.0045, 4);
}

Eigen::Isometry3d randomContactPose(const geometry::TriangleMesh& mesh, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> press(0.0, 0.004), axial(-0.015, 0.015),
      around(-0.008, 0.008);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::Quaterniond(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized().matrix();
  const double nearest_x = (pose.linear() * mesh.vertices).row(0).minCoeff();
  pose.translation() = Eigen::Vector3d(kR - press(rng) - nearest_x, axial(rng), around(rng));
  return pose;
}

TEST(TactileRendererTest, FastPathMatchesBruteForceReference) {
  const std::vector<geometry::TriangleMesh> meshes{
      geometry::boxMesh(2.0 * Eigen::Vector3d(0.02, 0.015, 0.01), 3), geometry::sphereMesh(0.01, 3),
      test::makeTorus(0.012, 0.004, 32, 16)};
  std::mt19937_64 rng(42);
  int contact_pixels = 0;
  int saturated_pixels = 0;
  for (const geometry::TriangleMesh& mesh : meshes) {
    const TactileRenderer renderer(kModel, mesh);
    for (int trial = 0; trial < 8; ++trial) {
      const Eigen::Isometry3d pose = randomContactPose(mesh, rng);
      robot::TactileMap map;
      renderer.render(pose, 0.0, rng, map);
      const std::vector<double> reference = test::referenceDepths(kModel, mesh, pose);
      for (int row = 0; row < kModel.sensor.rows; ++row) {
        for (int col = 0; col < kModel.sensor.cols; ++col) {
          const double expected = reference[row * kModel.sensor.cols + col];
          // float storage: 3 mm in single precision is exact to ~2e-10 m
          ASSERT_NEAR(pixelDepth(map, row, col), expected, 1e-9)
              << "mesh with " << mesh.faceCount() << " faces, trial " << trial << ", pixel " << row
              << "," << col;
          ASSERT_EQ(map.valid(row, col), expected > 0.0 ? 1 : 0);
          contact_pixels += expected > 0.0;
          saturated_pixels += expected == kGel;
        }
      }
    }
  }
  // The poses must exercise contact and saturation, or the comparison proves little.
  EXPECT_GT(contact_pixels, 1000);
  EXPECT_GT(saturated_pixels, 20);
}

TEST(TactileRendererTest, NoContactAndFullySwallowedPatch) {
  std::mt19937_64 rng(3);
  robot::TactileMap map;
  const TactileRenderer sphere(kModel, geometry::sphereMesh(0.01, 2));
  sphere.render(translation({0.05, 0.0, 0.0}), 0.001, rng, map);
  EXPECT_EQ(map.contactPixelCount(), 0);
  EXPECT_EQ(map.depth.maxCoeff(), 0.0f);
  // A box enclosing the whole roller: every core point is inside, no surface crosses the gel.
  const TactileRenderer box(kModel, geometry::boxMesh(2.0 * Eigen::Vector3d(0.05, 0.05, 0.05)));
  box.render(Eigen::Isometry3d::Identity(), 0.0, rng, map);
  EXPECT_EQ(map.contactPixelCount(), kModel.sensor.pixelCount());
  EXPECT_NEAR(map.depth.minCoeff(), kGel, 1e-9);
  EXPECT_NEAR(map.depth.maxCoeff(), kGel, 1e-9);
}

TEST(TactileRendererTest, DepthNoiseHasTheConfiguredSpreadAndIsClamped) {
  const PressedPlate plate(0.0015);
  const TactileRenderer renderer(kModel, plate.mesh);
  std::mt19937_64 rng(11);
  robot::TactileMap clean, noisy, again;
  renderer.render(plate.pose, 0.0, rng, clean);
  const double sigma = 1e-4;
  std::mt19937_64 rng_a(5), rng_b(5);
  renderer.render(plate.pose, sigma, rng_a, noisy);
  renderer.render(plate.pose, sigma, rng_b, again);
  EXPECT_EQ(noisy.depth, again.depth);  // same seed, same frame
  EXPECT_EQ(noisy.valid, clean.valid);

  // Residuals on pixels at least 5 sigma from both clamps are N(0, sigma).
  double sum = 0.0, sum_sq = 0.0;
  int n = 0;
  for (int p = 0; p < clean.depth.size(); ++p) {
    const double d = clean.depth.data()[p];
    if (d < 5 * sigma || d > kGel - 5 * sigma) continue;
    const double residual = noisy.depth.data()[p] - d;
    sum += residual;
    sum_sq += residual * residual;
    ++n;
  }
  ASSERT_GT(n, 300);
  const double mean = sum / n;
  const double spread = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_LT(std::abs(mean), 4.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(spread / sigma, 1.0, 5.0 / std::sqrt(2.0 * n));

  // Noise far larger than the gel: still inside [0, gel thickness], the mask unchanged.
  renderer.render(plate.pose, 0.01, rng, noisy);
  EXPECT_GE(noisy.depth.minCoeff(), 0.0f);
  EXPECT_LE(noisy.depth.maxCoeff(), static_cast<float>(kGel));
  EXPECT_EQ(noisy.valid, clean.valid);
}

// Renderers share the tree of a mesh they were built from (object_tree.hpp): a mesh that
// differs in one vertex must render as itself, also after the same mesh was used before.
TEST(TactileRendererTest, MeshesThatDifferInOneVertexRenderAsThemselves) {
  const geometry::TriangleMesh sphere = geometry::sphereMesh(0.01, 3);
  // The vertex facing the roller (-x from the centre) pushed 1 mm inward.
  geometry::TriangleMesh dented = sphere;
  Eigen::Index facing = 0;
  (-dented.vertices.row(0)).maxCoeff(&facing);
  dented.vertices.col(facing) *= 0.9;
  const Eigen::Isometry3d pose = translation({kR - 0.002 + 0.01, 0.0, 0.0});
  std::mt19937_64 rng(5);
  std::vector<robot::TactileMap> maps;
  const geometry::TriangleMesh* const order[] = {&sphere, &dented, &sphere, &dented};
  for (const geometry::TriangleMesh* mesh : order) {
    const TactileRenderer renderer(kModel, *mesh);
    robot::TactileMap map;
    renderer.render(pose, 0.0, rng, map);
    const std::vector<double> reference = test::referenceDepths(kModel, *mesh, pose);
    for (int row = 0; row < kModel.sensor.rows; ++row) {
      for (int col = 0; col < kModel.sensor.cols; ++col) {
        ASSERT_NEAR(pixelDepth(map, row, col), reference[row * kModel.sensor.cols + col], 1e-9)
            << "mesh " << maps.size() << ", pixel " << row << "," << col;
      }
    }
    maps.push_back(map);
  }
  EXPECT_NE(maps[0].depth, maps[1].depth) << "the dent must reach the sensor";
  EXPECT_EQ(maps[0].depth, maps[2].depth);
  EXPECT_EQ(maps[1].depth, maps[3].depth);
}

TEST(TactileRendererTest, RejectsOpenMeshesAndBadArguments) {
  geometry::TriangleMesh open = geometry::boxMesh(2.0 * Eigen::Vector3d(0.01, 0.01, 0.01));
  open.faces.conservativeResize(3, open.faceCount() - 1);
  EXPECT_THROW(TactileRenderer(kModel, open), std::invalid_argument);

  const TactileRenderer renderer(kModel, geometry::sphereMesh(0.01, 1));
  std::mt19937_64 rng(1);
  robot::TactileMap map;
  EXPECT_THROW(renderer.render(Eigen::Isometry3d::Identity(), -1e-4, rng, map),
               std::invalid_argument);
  EXPECT_THROW(renderer.render(Eigen::Isometry3d::Identity(), NAN, rng, map),
               std::invalid_argument);
  EXPECT_THROW(renderer.render(translation({NAN, 0.0, 0.0}), 0.0, rng, map), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::sim
