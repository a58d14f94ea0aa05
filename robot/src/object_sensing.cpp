#include "tactex/robot/object_sensing.hpp"

namespace tactex::robot {

const char* toString(SectionStatus status) {
  switch (status) {
    case SectionStatus::kSensed:
      return "sensed";
    case SectionStatus::kNoContact:
      return "no contact";
    case SectionStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace tactex::robot
