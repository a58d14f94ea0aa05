#include "tactex/estimation/reconstruction/tactile_object_sensing.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tactex::estimation {

TactileObjectSensing::TactileObjectSensing(const robot::GripperModel& model,
                                           const ReconstructorOptions& options)
    : model_(model), reconstructor_(model, options) {}

void TactileObjectSensing::observe(const robot::SensorFrame& frame) {
  robot::validateSensorFrame(frame, model_);
  joints_ = frame.joints;
  try {
    reconstructor_.addFrame(frame);
  } catch (const std::invalid_argument& error) {
    // The frame itself was valid (checked above), so the tracker refused it for what it shows
    // (the contacts crossed while the object left the grasp): skip it, keep the state.
    ++skipped_frames_;
    last_skip_reason_ = error.what();
  }
}

void TactileObjectSensing::setObjectPressed(bool pressed) {
  reconstructor_.setPitchDragsObject(!pressed);
}

void TactileObjectSensing::beginSection() {
  section_first_skip_ = skipped_frames_;
  cloud_size_before_ = reconstructor_.cloud().cols();
  turned_before_ = reconstructor_.turnedAngle();
}

robot::SensedSection TactileObjectSensing::endSection() {
  robot::SensedSection section;
  const Eigen::Vector3d axis_in_hand =
      (robot::GripperModel::rollerAxis(joints_[robot::kLeftPitch]) +
       robot::GripperModel::rollerAxis(joints_[robot::kRightPitch]))
          .normalized();
  if (!reconstructor_.tracking()) {
    section.status = robot::SectionStatus::kNoContact;
    section.reason = "the rollers never touched the object on both sides";
    return section;
  }
  const RevolutionSummary summary = reconstructor_.closeRevolution();
  section.axis = reconstructor_.currentPose().rotation().transpose() * axis_in_hand;
  section.all_points = reconstructor_.cloud();
  const Eigen::Index added =
      std::max<Eigen::Index>(0, section.all_points.cols() - cloud_size_before_);
  section.new_points = section.all_points.rightCols(added);
  const int skipped = skipped_frames_ - section_first_skip_;
  const double turned = reconstructor_.turnedAngle() - turned_before_;
  std::ostringstream reason;
  reason << section.all_points.cols() << " cloud points (" << added << " new), turned "
         << turned * 180.0 / M_PI << " deg, " << summary.loop_closures << " loop closures";
  if (skipped > 0) reason << ", " << skipped << " frames skipped (" << last_skip_reason_ << ")";
  section.reason = reason.str();
  section.status = section.all_points.cols() >= 8 ? robot::SectionStatus::kSensed
                                                  : robot::SectionStatus::kFailed;
  return section;
}

Eigen::Isometry3d TactileObjectSensing::objectInHand() const {
  return reconstructor_.currentPose();
}

}  // namespace tactex::estimation
