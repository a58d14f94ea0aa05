// CheckClearance judges the belief's surface the tree names: the mean shape, or the shape a
// number of posterior standard deviations inside it. A belief that knows only a cap about
// the insertion axis (a 8 mm sphere there) and keeps its prior (mean 12 mm, 3 mm spread) over
// the equator that the outline is made of predicts an object 2 mm wider than a 10 mm hole: the
// mean shape jams by 2 mm, the shape 2 sd inside it (about 6 mm at the equator) passes.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "mission_fixture.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/nodes/mission_values.hpp"
#include "tactex/nodes/register_insertion_nodes.hpp"

namespace tactex {
namespace {

constexpr double kCapRadius = 0.008;
constexpr double kPriorMean = 0.012;
constexpr double kPriorSpread = 0.003;
constexpr double kHoleRadius = 0.010;

std::shared_ptr<const estimation::ShapeBelief> capBelief() {
  Eigen::Matrix3Xd points(3, 60);
  for (int i = 0; i < points.cols(); ++i) {
    const double polar = 0.3 * (i % 6) / 5.0;  // within 17 degrees of +z
    const double azimuth = 2.0 * M_PI * (i / 6) / 10.0;
    points.col(i) =
        kCapRadius * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth),
                                     std::sin(polar) * std::sin(azimuth), std::cos(polar));
  }
  estimation::ShapeBeliefOptions options;
  options.centre = Eigen::Vector3d::Zero();
  auto belief = std::make_shared<estimation::ShapeBelief>(options);
  estimation::GpHyperparameters fixed;
  fixed.length_scale = 0.3;
  fixed.signal_variance = kPriorSpread * kPriorSpread;
  fixed.noise_variance = 1e-10;
  fixed.mean = kPriorMean;
  belief->fit(points, fixed);
  return belief;
}

bt::NodeStatus checkWith(test::KinematicMission& mission, const std::string& std_multiple) {
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, mission.context);
  bt::Tree tree = factory.createTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><CheckClearance belief=\"{belief}\" "
      "target=\"{target}\" max_interference=\"0.001\" std_multiple=\"" +
      std_multiple + "\"/></BehaviorTree></root>");
  auto target = std::make_shared<nodes::OrientationTarget>();
  tree.rootBlackboard()->set("belief", bt::toValue(nodes::BeliefHandle(capBelief())));
  tree.rootBlackboard()->set("target", bt::toValue(nodes::TargetHandle(target)));
  return tree.tickWhileRunning();
}

TEST(CheckClearance, TheMeanShapeJamsWhereTheShapeTwoDeviationsInsidePasses) {
  test::KinematicMission mission;
  mission.context.cell.plate->hole = robot::HoleContour::circle(kHoleRadius, 360);
  EXPECT_EQ(checkWith(mission, "0"), bt::NodeStatus::kFailure);
  EXPECT_EQ(checkWith(mission, "-2"), bt::NodeStatus::kSuccess);
}

TEST(CheckClearance, ANonNumericDeviationCountIsRefusedWhenTheTreeLoads) {
  test::KinematicMission mission;
  try {
    (void)checkWith(mission, "nan");
    FAIL() << "the tree loaded";
  } catch (const bt::LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("std_multiple"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tactex
