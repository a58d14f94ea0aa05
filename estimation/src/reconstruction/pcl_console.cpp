#include "pcl_console.hpp"

#include <pcl/console/print.h>

#include <cstdlib>

namespace tactex::estimation::detail {

void quietPclConsole() {
  static const bool quieted = [] {
    if (std::getenv("PCL_VERBOSITY_LEVEL") != nullptr) return false;
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  static_cast<void>(quieted);
}

}  // namespace tactex::estimation::detail
