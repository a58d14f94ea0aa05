// The one number that says whether an object goes through its hole: an insertion error (how far
// the object's projected sections stick out of the hole's contour at worst; DESIGN.md
// "Insertion error") below it counts as inserted. The hole generator requires every orientation
// outside the target's family to miss by at least this much (sim::FitFamilyOptions), the
// evaluation judges success by it (TrulyFits, campaigns, paper-mode missions) and the belief's
// fit probability is that of an error below it (estimation::ScoringOptions), so a task's
// uniqueness, its success and the robot's own stop all mean the same thing. Why 2 mm and not the
// paper's 3: docs/results/ideal_band_and_success.md.
#pragma once

namespace tactex::robot {

inline constexpr double kInsertionTolerance = 0.002;  // m

}  // namespace tactex::robot
