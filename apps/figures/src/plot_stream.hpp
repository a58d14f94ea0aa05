// One PLplot stream that draws one page into a PNG file through the pngcairo device.
//
// PLplot keeps a process-wide current stream, so a PlotStream holds a process-wide lock for its
// lifetime: figures drawn from several threads take turns, and the stream that was current
// before (another part of the program may use PLplot) is current again afterwards. PLplot's
// own error reports are routed into the stream (plsError) instead of the terminal; finish()
// turns them into an exception. Callers validate their input first: PLplot exits the process
// on some errors (an unopenable file among them), which the constructor rules out.
#pragma once

#include <plplot.h>

#include <array>
#include <mutex>
#include <string>

#include "tactex/figures/figure_size.hpp"

namespace tactex::figures::detail {

class PlotStream {
 public:
  // Opens the stream with a white background and the figure palette (plot_style.hpp) and
  // starts the page. Throws std::invalid_argument naming `figure` when the size is out of range
  // or `png_path` cannot be opened for writing, std::runtime_error when PLplot lacks the
  // pngcairo device.
  PlotStream(const std::string& figure, const std::string& png_path, const FigureSize& size);
  ~PlotStream();
  PlotStream(const PlotStream&) = delete;
  PlotStream& operator=(const PlotStream&) = delete;
  PlotStream(PlotStream&&) = delete;
  PlotStream& operator=(PlotStream&&) = delete;

  // Ends the page and writes the file. Throws std::runtime_error naming the figure when PLplot
  // reported an error while drawing or the file came out empty.
  void finish();

  [[nodiscard]] const FigureSize& size() const { return size_; }

 private:
  void end();

  std::unique_lock<std::mutex> lock_;
  std::string figure_;
  std::string path_;
  FigureSize size_;
  PLINT previous_stream_ = 0;
  bool open_ = false;
  PLINT error_code_ = 0;
  std::array<char, 1024> error_message_{};
};

}  // namespace tactex::figures::detail
