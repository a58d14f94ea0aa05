// holdGrip re-aims each finger a squeeze inside its reading, never past where its roller would
// reach the grasp centre, and refuses a squeeze that is negative or not finite.
#include "tactex/control/grip_hold.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "fake_grasper.hpp"

namespace tactex::control {
namespace {

TEST(GripHold, SetpointsGoTheSqueezeInsideTheReadings) {
  testing::FakeGrasper grasper;
  grasper.surface_height = 0.08;  // 1 cm above the hanging object: pushed up, fingers open
  grasper.step(0.01);
  const double reading = grasper.latest().joints[robot::kLeftFinger];
  ASSERT_GT(reading, 0.0);
  holdGrip(grasper, 0.005);
  EXPECT_DOUBLE_EQ(grasper.finger_setpoints[0], reading - 0.005);
  EXPECT_DOUBLE_EQ(grasper.finger_setpoints[1],
                   grasper.latest().joints[robot::kRightFinger] - 0.005);
}

TEST(GripHold, ALostObjectIsNotChasedPastTheGraspCentre) {
  testing::FakeGrasper grasper;  // fingers read 0: nothing pushes them open
  const robot::GripperModel& model = grasper.model();
  // Where a roller's surface comes within 1 mm of the grasp centre.
  const double innermost = model.roller_radius + 1e-3 - model.finger_offset;
  ASSERT_GT(innermost, model.limits.finger_min);
  holdGrip(grasper, 0.05);
  EXPECT_DOUBLE_EQ(grasper.finger_setpoints[0], innermost);
  EXPECT_DOUBLE_EQ(grasper.finger_setpoints[1], innermost);
}

TEST(GripHold, RefusesANegativeOrNonFiniteSqueeze) {
  testing::FakeGrasper grasper;
  EXPECT_THROW(holdGrip(grasper, -0.001), std::invalid_argument);
  EXPECT_THROW(holdGrip(grasper, std::nan("")), std::invalid_argument);
  EXPECT_TRUE(std::isnan(grasper.finger_setpoints[0])) << "a refused squeeze moved a finger";
}

}  // namespace
}  // namespace tactex::control
