// What a user sets for the fit scores (fit_scorer_model.hpp), from a tree or a command line.
#pragma once

#include "tactex/robot/insertion_tolerance.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::estimation {

struct ScoringOptions {
  int theta_bins = 360;       // polar-angle bins; a multiple of the axial rotation count
  double slab_width = 0.005;  // section width along the insertion axis (m)
  double success_error = robot::kInsertionTolerance;  // insertion error that counts as a fit (m)

  // Every field above with its unit, range and meaning.
  static const robot::ParameterList<ScoringOptions>& parameters();
  // Throws robot::InvalidParameter for the first field out of its range. That theta_bins is a
  // multiple of the axial rotation count is checked where the orientation grid is known
  // (FitScorerModel).
  void validate() const;
};

}  // namespace tactex::estimation
