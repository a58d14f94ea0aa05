// What a user sets for the fit scores (fit_scorer_model.hpp), from a tree or a command line.
#pragma once

#include "tactex/robot/insertion_tolerance.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::estimation {

struct ScoringOptions {
  int theta_bins = 360;       // polar-angle bins; a multiple of the axial rotation count
  double slab_width = 0.005;  // section width along the insertion axis (m)
  // The insertion error below which a sample fits (m); the scores are taken against the hole
  // grown by it (fit_scorer.hpp), so 0 scores against the hole itself, as the paper's eq. 3.
  double success_error = robot::kInsertionTolerance;

  // Every field above with its unit, range and meaning.
  static const robot::ParameterList<ScoringOptions>& parameters();
  // Throws robot::InvalidParameter for the first field out of its range. That theta_bins is a
  // multiple of the axial rotation count is checked where the orientation grid is known
  // (FitScorerModel).
  void validate() const;
};

}  // namespace tactex::estimation
