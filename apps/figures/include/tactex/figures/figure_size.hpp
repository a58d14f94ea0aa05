// The pixel size of a figure file, shared by every figure kind.
#pragma once

#include <string>

namespace tactex::figures {

struct FigureSize {
  int width_px = 1000;
  int height_px = 700;
};

// Smallest and largest side a figure accepts: below the minimum the title, axis labels and
// colour bar no longer fit; the maximum keeps a mistyped size from allocating gigabytes.
inline constexpr int kMinFigureSide = 240;
inline constexpr int kMaxFigureSide = 8000;

// Throws std::invalid_argument, naming `figure` and the offending side, unless both sides lie
// in [kMinFigureSide, kMaxFigureSide].
void requireFigureSize(const FigureSize& size, const std::string& figure);

}  // namespace tactex::figures
