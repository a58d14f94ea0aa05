// Where a stepwise motion is (SurfacePressMotion, InsertionMotion, ReorientationExecution):
// each tick advances it by one control period, and halt() stops the hand at once.
#pragma once

namespace tactex::control {

enum class MotionStatus {
  kIdle,       // not started
  kRunning,    // tick again next control period
  kSucceeded,  // finished; the report says what was done
  kFailed,     // finished without doing it; the report says why
  kHalted,     // stopped by halt(): rates and flange twist commanded to zero
};

// "idle", "running", "succeeded", "failed", "halted".
[[nodiscard]] const char* motionStatusName(MotionStatus status);

// True for kSucceeded, kFailed and kHalted: ticking changes nothing any more.
[[nodiscard]] bool isFinished(MotionStatus status);

}  // namespace tactex::control
