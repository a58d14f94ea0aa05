// What a user sets for the fit scores (fit_scorer_model.hpp), from a tree or a command line.
#pragma once

namespace tactex::estimation {

struct ScoringOptions {
  int theta_bins = 360;          // polar-angle bins; a multiple of the axial rotation count
  double slab_width = 0.005;     // section width along the insertion axis (m)
  double success_error = 0.003;  // insertion error that counts as a fit (m)
};

}  // namespace tactex::estimation
