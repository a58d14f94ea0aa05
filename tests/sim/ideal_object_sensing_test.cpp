// Idealized sensing (the paper's protocol): a section is the band of true surface points about
// the contact plane, and with touchable_only the part of it a straight roller can reach.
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

TEST(IdealObjectSensing, ARollerCannotReachTheMiddleOfAnEndCap) {
  // The band (+-20 mm) covers the whole 30 mm cube, end caps (|y| = 15 mm) included. A roller
  // pressing from any direction across y touches the side faces; its 3 mm of gel reaches cap
  // points only within 3 mm of a side, never the cap's middle.
  IdealSensingOptions options;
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
