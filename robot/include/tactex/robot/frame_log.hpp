// Recorded SensorFrames on disk, the format `tactex sim roll` writes and
// `tactex reconstruct --frames` reads; a hardware driver can write the same.
//
// One binary file, little-endian, no padding:
//   header  : 8 bytes "TXFRAMES", uint32 version (1), uint32 rows, uint32 cols,
//             float64 roller_radius, roller_length, finger_offset, axial_length, arc_angle,
//             gel_thickness (the GripperModel the frames were taken with; limits are not stored)
//   frames  : repeated until the end of the file, each
//             float64 time, float64 joints[7], float64 flange[12] (rotation row-major, then
//             translation), then for the left and the right roller float32 depth[rows * cols]
//             and uint8 valid[rows * cols], row-major.
// A file whose size is not a whole number of frames is rejected, naming the file.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::robot {

class FrameLogWriter {
 public:
  FrameLogWriter(const std::string& path, const GripperModel& model);
  // Validates the frame against the model first; throws std::invalid_argument if it is bad.
  void append(const SensorFrame& frame);
  [[nodiscard]] int framesWritten() const { return frames_; }

 private:
  std::string path_;
  GripperModel model_;
  std::ofstream out_;
  int frames_ = 0;
};

struct FrameLog {
  GripperModel model;
  std::vector<SensorFrame> frames;
};

// Reads and validates every frame; errors name the file and the frame index.
FrameLog readFrameLog(const std::string& path);

}  // namespace tactex::robot
