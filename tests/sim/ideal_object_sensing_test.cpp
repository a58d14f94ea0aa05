// Idealized sensing (the paper's protocol): a section is the band of true surface points about
// the contact plane, by default one 5 mm scoring section, and with touchable_only (the
// default) the part of it a straight roller can reach.
#include "tactex/sim/ideal_object_sensing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::sim {
namespace {

// A cube in the hand with the given pose; the roller axis at zero pitch is hand y.
class CubeInHand final : public Oracle {
 public:
  explicit CubeInHand(double side) : mesh_(geometry::boxMesh(Eigen::Vector3d::Constant(side))) {}
  const geometry::TriangleMesh& objectMesh() const override { return mesh_; }
  Eigen::Isometry3d objectPose() const override { return Eigen::Isometry3d::Identity(); }
  Eigen::Isometry3d objectInHand() const override { return Eigen::Isometry3d::Identity(); }

 private:
  geometry::TriangleMesh mesh_;
};

robot::SensedSection sense(const IdealSensingOptions& options) {
  const CubeInHand cube(0.030);
  IdealObjectSensing sensing(cube, robot::GripperModel{}, options);
  sensing.beginSection();
  return sensing.endSection();
}

TEST(IdealObjectSensing, ASectionIsTheBandAboutTheContactPlane) {
  IdealSensingOptions options;
  options.half_width = 0.005;
  const robot::SensedSection section = sense(options);
  ASSERT_TRUE(section.sensed()) << section.reason;
  EXPECT_EQ(section.new_points.cols(), options.points_per_section);
  EXPECT_TRUE(section.axis.isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // Every point lies on the cube's surface and within the band along the roller axis.
  for (Eigen::Index i = 0; i < section.new_points.cols(); ++i) {
    const Eigen::Vector3d p = section.new_points.col(i);
    EXPECT_LE(std::abs(p.y()), options.half_width + 1e-12);
    EXPECT_NEAR(p.cwiseAbs().maxCoeff(), 0.015, 1e-9);
  }
}

TEST(IdealObjectSensing, ByDefaultASectionIsOneScoringSectionAllAround) {
  // The 30 mm cube's four side faces are parallel to the roller axis (y): a roller pressing
  // from any direction across y touches them, so the default band (|y| <= 2.5 mm) is
  // reachable all around, and area-uniform sampling puts a quarter of it on each face.
  const IdealSensingOptions options;
  EXPECT_DOUBLE_EQ(options.half_width, 0.0025);
  EXPECT_TRUE(options.touchable_only);
  const robot::SensedSection section = sense(options);
  ASSERT_TRUE(section.sensed()) << section.reason;
  ASSERT_EQ(section.new_points.cols(), options.points_per_section);
  int per_face[4] = {0, 0, 0, 0};  // +x, -x, +z, -z
  for (Eigen::Index i = 0; i < section.new_points.cols(); ++i) {
    const Eigen::Vector3d p = section.new_points.col(i);
    ASSERT_LE(std::abs(p.y()), options.half_width + 1e-12);
    if (std::abs(std::abs(p.x()) - 0.015) < 1e-9) {
      ++per_face[p.x() > 0.0 ? 0 : 1];
    } else {
      ASSERT_NEAR(std::abs(p.z()), 0.015, 1e-9) << p.transpose();
      ++per_face[p.z() > 0.0 ? 2 : 3];
    }
  }
  // Binomial(150, 1/4): mean 37.5, standard deviation 5.3; +-3.3 deviations.
  for (const int count : per_face) {
    EXPECT_GE(count, 20);
    EXPECT_LE(count, 55);
  }
}

TEST(IdealObjectSensing, ARollerReachesTheSupportLineAndTheGelDepthBelowIt) {
  // A band about z: a dense ring at 20 mm, one point at each of 17.1 and 16.9 mm from the
  // axis (2.9 and 3.1 mm under the ring's support line) and a ring at 10 mm (the wall of a
  // hollow). With 3 mm of gel a roller reaches the outer ring and the 17.1 mm point only; the
  // 360 support directions find the ring's support line to within 0.8 micrometres, far
  // below the 0.1 mm either point is away from the depth.
  const int ring = 720;
  Eigen::Matrix3Xd band(3, 2 * ring + 2);
  for (int k = 0; k < ring; ++k) {
    const double angle = 2.0 * M_PI * (k + 0.3) / ring;
    band.col(k) << 0.020 * std::cos(angle), 0.020 * std::sin(angle), 0.001;
    band.col(ring + k) << 0.010 * std::cos(angle), 0.010 * std::sin(angle), -0.001;
  }
  band.col(2 * ring) << 0.0171 * std::cos(1.0), 0.0171 * std::sin(1.0), 0.0;
  band.col(2 * ring + 1) << 0.0169 * std::cos(2.0), 0.0169 * std::sin(2.0), 0.0;
  const Eigen::Matrix3Xd reached = rollerReachable(band, Eigen::Vector3d::UnitZ(), 0.003);
  ASSERT_EQ(reached.cols(), ring + 1);
  for (Eigen::Index i = 0; i < reached.cols(); ++i) {
    const double radius = reached.col(i).head<2>().norm();
    EXPECT_TRUE(std::abs(radius - 0.020) < 1e-12 || std::abs(radius - 0.0171) < 1e-12) << radius;
  }
  EXPECT_EQ(rollerReachable(Eigen::Matrix3Xd(3, 0), Eigen::Vector3d::UnitZ(), 0.003).cols(), 0);
}

TEST(IdealObjectSensing, ARollerCannotReachTheMiddleOfAnEndCap) {
  // A band of +-20 mm (the sensor's axial length) covers the whole 30 mm cube, end caps
  // (|y| = 15 mm) included. A roller pressing from any direction across y touches the side
  // faces; its 3 mm of gel reaches cap points only within 3 mm of a side, never the cap's
  // middle.
  IdealSensingOptions options;
  options.half_width = 0.02;
  options.touchable_only = false;
  options.points_per_section = 400;
  const auto is_mid_cap = [](const Eigen::Vector3d& p) {
    return std::abs(std::abs(p.y()) - 0.015) < 1e-9 && std::abs(p.x()) < 0.0115 &&
           std::abs(p.z()) < 0.0115;
  };
  int mid_cap_everything = 0;
  const robot::SensedSection everything = sense(options);
  for (Eigen::Index i = 0; i < everything.new_points.cols(); ++i)
    mid_cap_everything += is_mid_cap(everything.new_points.col(i));
  // The caps' middles are 2 x 23 x 23 of 6 x 30 x 30 mm^2 of the area: about 20 of 400.
  EXPECT_GT(mid_cap_everything, 5);

  options.touchable_only = true;
  const robot::SensedSection touched = sense(options);
  ASSERT_TRUE(touched.sensed()) << touched.reason;
  for (Eigen::Index i = 0; i < touched.new_points.cols(); ++i)
    EXPECT_FALSE(is_mid_cap(touched.new_points.col(i))) << touched.new_points.col(i).transpose();
}

TEST(IdealObjectSensing, KnowsTheTrueCentreAndAccumulatesSections) {
  const CubeInHand cube(0.030);
  IdealObjectSensing sensing(cube, robot::GripperModel{});
  ASSERT_TRUE(sensing.knownCentre().has_value());
  EXPECT_TRUE(sensing.knownCentre()->isZero());
  sensing.beginSection();
  const auto first = sensing.endSection();
  sensing.beginSection();
  const auto second = sensing.endSection();
  EXPECT_EQ(second.all_points.cols(), first.new_points.cols() + second.new_points.cols());
  EXPECT_THROW((void)sensing.endSection(), std::logic_error);
}

TEST(IdealObjectSensing, ABandBeyondTheObjectSensesNothing) {
  // The 30 mm cube spans |y| <= 15 mm; a 5 mm band about y = -20 mm misses it.
  const CubeInHand cube(0.030);
  std::mt19937_64 rng(3);
  const IdealSensingOptions options;
  EXPECT_EQ(idealSectionPoints(cube, Eigen::Vector3d::UnitY(), -0.020, options, rng).cols(), 0);
  EXPECT_GT(idealSectionPoints(cube, Eigen::Vector3d::UnitY(), -0.014, options, rng).cols(), 0);
  EXPECT_THROW((void)idealSectionPoints(cube, Eigen::Vector3d(0.0, 2.0, 0.0), 0.0, options, rng),
               std::invalid_argument);
}

TEST(IdealObjectSensing, OptionsOutOfRangeAreRefusedByName) {
  const CubeInHand cube(0.030);
  IdealSensingOptions options;
  options.half_width = -0.01;
  try {
    IdealObjectSensing sensing(cube, robot::GripperModel{}, options);
    FAIL() << "a negative half-width was accepted";
  } catch (const robot::InvalidParameter& error) {
    EXPECT_NE(std::string(error.what()).find("half_width"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace tactex::sim
