// Binary frame recordings: fixed-size records so a reader can check a file's integrity from its
// size alone and report a truncated recording instead of returning garbage.
#include "tactex/robot/frame_log.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace tactex::robot {
namespace {

constexpr char kMagic[8] = {'T', 'X', 'F', 'R', 'A', 'M', 'E', 'S'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 8 + 3 * 4 + 6 * 8;

std::size_t frameBytes(int rows, int cols) {
  const auto pixels = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  return (1 + kJointCount + 12) * 8 + 2 * pixels * (4 + 1);
}

template <typename T>
void put(std::ofstream& out, const T& value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <typename T>
T take(const char*& cursor) {
  T value;
  std::memcpy(&value, cursor, sizeof(T));
  cursor += sizeof(T);
  return value;
}

SensorFrame decodeFrame(const char* cursor, const GripperModel& model) {
  SensorFrame frame;
  frame.time = take<double>(cursor);
  for (int j = 0; j < kJointCount; ++j)
    frame.joints[j] = take<double>(cursor);
  Eigen::Matrix3d rotation;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      rotation(r, c) = take<double>(cursor);
  }
  frame.flange_pose.linear() = rotation;
  for (int r = 0; r < 3; ++r)
    frame.flange_pose.translation()[r] = take<double>(cursor);
  const int rows = model.sensor.rows;
  const int cols = model.sensor.cols;
  const auto pixels = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  for (TactileMap& map : frame.tactile) {
    map.resize(rows, cols);
    std::memcpy(map.depth.data(), cursor, pixels * sizeof(float));
    cursor += pixels * sizeof(float);
    std::memcpy(map.valid.data(), cursor, pixels);
    cursor += pixels;
  }
  return frame;
}

}  // namespace

FrameLogWriter::FrameLogWriter(const std::string& path, const GripperModel& model)
    : path_(path), model_(model), out_(path, std::ios::binary | std::ios::trunc) {
  model_.validate();
  if (!out_) throw std::invalid_argument(path + ": cannot create the frame log");
  out_.write(kMagic, sizeof(kMagic));
  put(out_, kVersion);
  put(out_, static_cast<std::uint32_t>(model.sensor.rows));
  put(out_, static_cast<std::uint32_t>(model.sensor.cols));
  for (double value :
       {model.roller_radius, model.roller_length, model.finger_offset, model.sensor.axial_length,
        model.sensor.arc_angle, model.sensor.gel_thickness}) {
    put(out_, value);
  }
}

void FrameLogWriter::append(const SensorFrame& frame) {
  validateSensorFrame(frame, model_);
  put(out_, frame.time);
  for (int j = 0; j < kJointCount; ++j)
    put(out_, frame.joints[j]);
  const Eigen::Matrix3d rotation = frame.flange_pose.linear();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      put(out_, rotation(r, c));
  }
  for (int r = 0; r < 3; ++r)
    put(out_, frame.flange_pose.translation()[r]);
  for (const TactileMap& map : frame.tactile) {
    out_.write(reinterpret_cast<const char*>(map.depth.data()),
               static_cast<std::streamsize>(map.depth.size() * sizeof(float)));
    out_.write(reinterpret_cast<const char*>(map.valid.data()),
               static_cast<std::streamsize>(map.valid.size()));
  }
  out_.flush();
  if (!out_)
    throw std::invalid_argument(path_ + ": writing frame " + std::to_string(frames_) + " failed");
  ++frames_;
}

FrameLog readFrameLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the frame log");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw std::invalid_argument(path +
                                ": not a tactex frame log (expected the 'TXFRAMES' "
                                "header)");
  }
  const char* cursor = bytes.data() + sizeof(kMagic);
  const auto version = take<std::uint32_t>(cursor);
  if (version != kVersion) {
    throw std::invalid_argument(path + ": frame log version " + std::to_string(version) +
                                ", expected " + std::to_string(kVersion));
  }
  FrameLog log;
  log.model.sensor.rows = static_cast<int>(take<std::uint32_t>(cursor));
  log.model.sensor.cols = static_cast<int>(take<std::uint32_t>(cursor));
  log.model.roller_radius = take<double>(cursor);
  log.model.roller_length = take<double>(cursor);
  log.model.finger_offset = take<double>(cursor);
  log.model.sensor.axial_length = take<double>(cursor);
  log.model.sensor.arc_angle = take<double>(cursor);
  log.model.sensor.gel_thickness = take<double>(cursor);
  try {
    log.model.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": header: " + e.what());
  }
  const std::size_t record = frameBytes(log.model.sensor.rows, log.model.sensor.cols);
  const std::size_t body = bytes.size() - kHeaderBytes;
  if (body % record != 0) {
    throw std::invalid_argument(path + ": truncated: " + std::to_string(body % record) +
                                " bytes after frame " + std::to_string(body / record) +
                                " do not make a whole frame");
  }
  log.frames.reserve(body / record);
  for (std::size_t i = 0; i < body / record; ++i) {
    log.frames.push_back(decodeFrame(bytes.data() + kHeaderBytes + i * record, log.model));
    try {
      validateSensorFrame(log.frames.back(), log.model);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ": frame " + std::to_string(i) + ": " + e.what());
    }
  }
  return log;
}

}  // namespace tactex::robot
