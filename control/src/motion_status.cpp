#include "tactex/control/motion_status.hpp"

namespace tactex::control {

const char* motionStatusName(MotionStatus status) {
  switch (status) {
    case MotionStatus::kIdle:
      return "idle";
    case MotionStatus::kRunning:
      return "running";
    case MotionStatus::kSucceeded:
      return "succeeded";
    case MotionStatus::kFailed:
      return "failed";
    case MotionStatus::kHalted:
      return "halted";
  }
  return "unknown";
}

bool isFinished(MotionStatus status) {
  return status == MotionStatus::kSucceeded || status == MotionStatus::kFailed ||
         status == MotionStatus::kHalted;
}

}  // namespace tactex::control
