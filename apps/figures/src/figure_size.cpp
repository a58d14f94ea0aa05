#include "tactex/figures/figure_size.hpp"

#include <stdexcept>

namespace tactex::figures {

namespace {

void requireSide(int side_px, const char* name, const std::string& figure) {
  if (side_px < kMinFigureSide || side_px > kMaxFigureSide) {
    throw std::invalid_argument(figure + ": size." + name + " is " + std::to_string(side_px) +
                                " px, expected " + std::to_string(kMinFigureSide) + ".." +
                                std::to_string(kMaxFigureSide));
  }
}

}  // namespace

void requireFigureSize(const FigureSize& size, const std::string& figure) {
  requireSide(size.width_px, "width_px", figure);
  requireSide(size.height_px, "height_px", figure);
}

}  // namespace tactex::figures
