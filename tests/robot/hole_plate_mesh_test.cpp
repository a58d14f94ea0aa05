// The hole plate mesh: closed, genus one, the volume of its polygonal annulus, the hole where
// the contour (dilated) says; and the default work cell around it.
#include "tactex/robot/hole_plate_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tactex/robot/work_cell.hpp"

namespace tactex::robot {
namespace {

// Area of the star polygon with corners at radius r_k along the angles theta_k (closed).
double starArea(const std::vector<double>& theta, const std::vector<double>& radius) {
  double area = 0.0;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    const std::size_t next = (k + 1) % theta.size();
    area += 0.5 * radius[k] * radius[next] * std::sin(theta[next] - theta[k]);
  }
  return area;
}

// Plate volume from the polar samples the mesh uses: thickness times the area between the rim
// polygon and the (dilated) hole polygon.
double annulusVolume(const HolePlate& plate, const std::vector<double>& theta,
                     const std::vector<double>& hole_radius) {
  std::vector<double> rim;
  for (double t : theta)
    rim.push_back(plate.rimRadius(t));
  return plate.thickness * (starArea(theta, rim) - starArea(theta, hole_radius));
}

TEST(HolePlateMesh, IsAClosedGenusOneSolidOfTheAnnulusVolume) {
  HolePlate plate;
  for (double hole_radius : {0.021, 0.025}) {
    plate.hole = HoleContour::circle(hole_radius, 72);
    const geometry::TriangleMesh mesh = holePlateMesh(plate);
    const geometry::MeshTopology topology = geometry::analyzeTopology(mesh);
    EXPECT_TRUE(topology.closedOrientedManifold()) << hole_radius;
    EXPECT_EQ(topology.euler_characteristic, 0) << hole_radius;  // one hole through it
    const double expected = annulusVolume(plate, plate.hole.theta(), plate.hole.radius());
    EXPECT_NEAR(mesh.volume(), expected, 1e-12 * expected) << hole_radius;
    EXPECT_NEAR(mesh.bounds().max().z(), 0.0, 1e-15);
    EXPECT_NEAR(mesh.bounds().min().z(), -plate.thickness, 1e-15);
    // The hole wall: the innermost vertices lie on the contour.
    const Eigen::RowVectorXd distance = mesh.vertices.topRows<2>().colwise().norm();
    EXPECT_NEAR(*std::min_element(distance.begin(), distance.end()), hole_radius, 1e-15)
        << hole_radius;
  }
}

TEST(HolePlateMesh, UniformPolarSamplesInterpolateTheContour) {
  HolePlate plate;
  const geometry::TriangleMesh mesh = holePlateMesh(plate, {120});
  EXPECT_TRUE(geometry::analyzeTopology(mesh).closedOrientedManifold());
  std::vector<double> theta;
  std::vector<double> radius;
  for (int k = 0; k < 120; ++k) {
    theta.push_back(2.0 * M_PI * k / 120);
    radius.push_back(plate.hole.radiusAt(theta.back()));
  }
  const double expected = annulusVolume(plate, theta, radius);
  EXPECT_NEAR(mesh.volume(), expected, 1e-12 * expected);
}

TEST(HolePlateMesh, RejectsAHoleThatReachesTheEdge) {
  HolePlate plate;
  plate.hole = HoleContour::circle(0.05);
  EXPECT_NO_THROW((void)holePlateMesh(plate));
  plate.hole = HoleContour::circle(0.09);
  EXPECT_THROW((void)holePlateMesh(plate), std::invalid_argument);
  EXPECT_THROW((void)holePlateMesh(HolePlate{}, {8}), std::invalid_argument);
}

TEST(WorkCell, StandardCellHasTheDefaultTableAndPlate) {
  const WorkCell cell = WorkCell::standard();
  const SupportSurface& table = cell.requireSupport("test");
  const HolePlate& plate = cell.requirePlate("test");
  EXPECT_EQ(table.height(), 0.0);
  EXPECT_EQ(table.size, Eigen::Vector2d(0.4, 0.4));
  EXPECT_EQ(plate.pose.translation(), Eigen::Vector3d(0.3, 0.0, 0.05));
  EXPECT_TRUE(plate.pose.linear().isIdentity(0.0));
  EXPECT_EQ(plate.thickness, 0.01);
  EXPECT_EQ(plate.size, Eigen::Vector2d(0.16, 0.16));
  const auto obstacles = cell.obstacles();
  ASSERT_EQ(obstacles.size(), 2u);
  EXPECT_EQ(obstacles[0].first, "support");
  EXPECT_NEAR(obstacles[0].second.bounds().max().z(), 0.0, 1e-15);
  EXPECT_NEAR(obstacles[0].second.volume(), 0.4 * 0.4 * 0.02, 1e-15);
  EXPECT_EQ(obstacles[1].first, "plate");
  EXPECT_NEAR(obstacles[1].second.bounds().max().z(), 0.05, 1e-15);
  EXPECT_THROW((void)WorkCell{}.requirePlate("test"), std::invalid_argument);
  EXPECT_THROW((void)WorkCell{}.requireSupport("test"), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::robot
