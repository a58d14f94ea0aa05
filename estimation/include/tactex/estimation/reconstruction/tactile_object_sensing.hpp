// The deployable object sensing: every frame goes to a TactileReconstructor, a section ends
// with its revolution closed (loop closure, pose graph), and the points are the merged
// cloud. The object frame is the reconstructor's (origin at the first contact midpoint).
#pragma once

#include <string>

#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"
#include "tactex/robot/object_sensing.hpp"

namespace tactex::estimation {

class TactileObjectSensing final : public robot::ObjectSensing {
 public:
  // Throws like TactileReconstructor's constructor.
  explicit TactileObjectSensing(const robot::GripperModel& model,
                                const ReconstructorOptions& options = {});

  // Validates the frame (a bad one throws, nothing changes) and tracks it. A frame the
  // tracker cannot use (crossed contacts while the grasp is lost) is skipped and counted.
  void observe(const robot::SensorFrame& frame) override;
  void setObjectPressed(bool pressed) override;
  void beginSection() override;
  [[nodiscard]] robot::SensedSection endSection() override;
  [[nodiscard]] Eigen::Isometry3d objectInHand() const override;
  [[nodiscard]] std::string name() const override { return "tactile"; }

  [[nodiscard]] const TactileReconstructor& reconstructor() const { return reconstructor_; }
  [[nodiscard]] int skippedFrames() const { return skipped_frames_; }

 private:
  robot::GripperModel model_;
  TactileReconstructor reconstructor_;
  robot::JointVector joints_ = robot::JointVector::Zero();
  int skipped_frames_ = 0;
  std::string last_skip_reason_;
  int section_first_skip_ = 0;
  Eigen::Index cloud_size_before_ = 0;
  double turned_before_ = 0.0;
};

}  // namespace tactex::estimation
