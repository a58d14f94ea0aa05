// The score map a person reads after a scoring pass, shared by `tactex score` and `tactex run`:
// per tilt of the insertion axis (azimuth across, polar angle down), the best mean score over
// the rotations about the axis (top) and the standard deviation of that orientation's score
// (below), in mm, with one orientation marked.
#pragma once

#include <string>

#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/estimation/scoring/orientation_grid.hpp"
#include "tactex/figures/score_map.hpp"

namespace tactex::cli {

// The figure for `scores` over `grid`, marking `marked_orientation` (its angles, mean score
// and fit probability in the legend). Throws std::invalid_argument when the scores do not
// have one entry per orientation of the grid or the mark is not one of them.
[[nodiscard]] figures::ScoreMapFigure orientationScoreMap(
    const estimation::OrientationGrid& grid, const estimation::OrientationScores& scores,
    int marked_orientation, std::string title);

// orientationScoreMap, written as a PNG (figures::writeScoreMap).
void writeOrientationScoreMap(const estimation::OrientationGrid& grid,
                              const estimation::OrientationScores& scores, int marked_orientation,
                              std::string title, const std::string& png_path);

}  // namespace tactex::cli
