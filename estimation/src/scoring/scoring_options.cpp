#include "tactex/estimation/scoring/scoring_options.hpp"

namespace tactex::estimation {

const robot::ParameterList<ScoringOptions>& ScoringOptions::parameters() {
  static const robot::ParameterList<ScoringOptions> list = [] {
    robot::ParameterList<ScoringOptions> built("ScoringOptions");
    built
        .integer("theta_bins", &ScoringOptions::theta_bins, "", robot::ValueRange::atLeast(16),
                 "polar-angle bins of the contours, a multiple of the axial rotation count")
        .real("slab_width", &ScoringOptions::slab_width, "m", robot::ValueRange::positive(),
              "slab width along the insertion axis (the height of one section)")
        .real("success_error", &ScoringOptions::success_error, "m",
              robot::ValueRange::nonNegative(),
              "insertion error below which a sample counts as a fit (0: the paper's eq. 3 "
              "against the hole itself)");
    return built;
  }();
  return list;
}

void ScoringOptions::validate() const {
  parameters().validate(*this);
}

}  // namespace tactex::estimation
