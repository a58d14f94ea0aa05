#include "plot_stream.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "plot_style.hpp"

namespace tactex::figures::detail {

namespace {

std::mutex& plplotMutex() {
  static std::mutex mutex;
  return mutex;
}

constexpr const char* kDevice = "pngcairo";

bool deviceAvailable() {
  constexpr int kMaxDevices = 128;
  std::array<const char*, kMaxDevices> menu_storage{};
  std::array<const char*, kMaxDevices> name_storage{};
  const char** menu = menu_storage.data();
  const char** names = name_storage.data();
  int count = kMaxDevices;
  plgDevs(&menu, &names, &count);
  for (int i = 0; i < count; ++i) {
    if (names[i] != nullptr && std::strcmp(names[i], kDevice) == 0) return true;
  }
  return false;
}

// PLplot retries an unopenable output file and then exits the process, so the file is opened
// (and truncated) here first, where a failure can still be reported.
void requireWritable(const std::string& figure, const std::string& path) {
  if (path.empty()) throw std::invalid_argument(figure + ": the output path is empty");
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    throw std::invalid_argument(figure + ": cannot write the output file '" + path +
                                "': " + std::strerror(errno));
  }
  std::fclose(file);
}

}  // namespace

PlotStream::PlotStream(const std::string& figure, const std::string& png_path,
                       const FigureSize& size)
    : lock_(plplotMutex()), figure_(figure), path_(png_path), size_(size) {
  requireFigureSize(size, figure);
  requireWritable(figure, png_path);
  if (!deviceAvailable()) {
    throw std::runtime_error(figure + ": PLplot has no '" + kDevice +
                             "' device (Debian package plplot-driver-cairo)");
  }
  plgstrm(&previous_stream_);
  PLINT stream = 0;
  plmkstrm(&stream);
  open_ = true;
  plsError(&error_code_, error_message_.data());
  plsdev(kDevice);
  plsfnam(png_path.c_str());
  plspage(0.0, 0.0, size.width_px, size.height_px, 0, 0);
  useFigurePalette();
  plinit();
  pladv(0);
}

PlotStream::~PlotStream() {
  if (open_) end();
}

void PlotStream::end() {
  plend1();  // ends the current stream, which is this one: the lock keeps it current
  open_ = false;
  plsstrm(previous_stream_);
}

void PlotStream::finish() {
  end();
  if (error_code_ != 0) {
    throw std::runtime_error(figure_ + ": PLplot reported: " + error_message_.data());
  }
  std::error_code error;
  const auto bytes = std::filesystem::file_size(path_, error);
  if (error || bytes == 0) {
    throw std::runtime_error(figure_ + ": the file '" + path_ + "' came out empty");
  }
}

}  // namespace tactex::figures::detail
