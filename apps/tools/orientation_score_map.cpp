#include "orientation_score_map.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace tactex::cli {
namespace {

constexpr double kDegree = 3.141592653589793 / 180.0;

// Whole degrees in [0, 360), as the map's azimuth axis shows them.
std::string degrees(double radians) {
  const double wrapped = std::fmod(std::fmod(radians / kDegree, 360.0) + 360.0, 360.0);
  std::ostringstream text;
  text << std::fixed << std::setprecision(0) << wrapped << "°";
  return text.str();
}

}  // namespace

figures::ScoreMapFigure orientationScoreMap(const estimation::OrientationGrid& grid,
                                            const estimation::OrientationScores& scores,
                                            int marked_orientation, std::string title) {
  if (scores.size() != grid.size() || scores.stddev.size() != scores.mean.size() ||
      scores.fit_probability.size() != scores.mean.size()) {
    throw std::invalid_argument("score map: " + std::to_string(scores.size()) +
                                " scores for a grid of " + std::to_string(grid.size()) +
                                " orientations");
  }
  if (marked_orientation < 0 || marked_orientation >= grid.size()) {
    throw std::invalid_argument("score map: marked orientation " +
                                std::to_string(marked_orientation) + " is not in 0.." +
                                std::to_string(grid.size() - 1));
  }
  const int tilts = grid.tiltCount();
  figures::ScoreMapFigure figure;
  figure.title = std::move(title);
  figure.tilt_polar_deg.resize(tilts);
  figure.tilt_azimuth_deg.resize(tilts);
  figures::TiltMapPanel best_mean{"best mean score over the rotation about the insertion axis",
                                  "mean score (mm)", Eigen::VectorXd(tilts)};
  figures::TiltMapPanel best_std{"standard deviation of that orientation's score",
                                 "standard deviation (mm)", Eigen::VectorXd(tilts)};
  for (int t = 0; t < tilts; ++t) {
    int best = grid.index(t, 0);
    for (int a = 1; a < grid.axialCount(); ++a) {
      if (scores.mean[grid.index(t, a)] > scores.mean[best]) best = grid.index(t, a);
    }
    const estimation::OrientationAngles angles = grid.angles(grid.index(t, 0));
    figure.tilt_polar_deg[t] = angles.tilt_polar / kDegree;
    figure.tilt_azimuth_deg[t] = angles.tilt_azimuth / kDegree;
    best_mean.values[t] = 1000.0 * scores.mean[best];
    best_std.values[t] = 1000.0 * scores.stddev[best];
  }
  figure.panels = {best_mean, best_std};
  figure.marked_tilt = grid.tiltOf(marked_orientation);
  const estimation::OrientationAngles marked = grid.angles(marked_orientation);
  std::ostringstream label;
  label << "best: tilt polar " << degrees(marked.tilt_polar) << ", azimuth "
        << degrees(marked.tilt_azimuth) << ", axial " << degrees(marked.axial) << "; mean score "
        << std::fixed << std::setprecision(2) << 1000.0 * scores.mean[marked_orientation]
        << " mm, P(fit) " << scores.fit_probability[marked_orientation];
  figure.marked_label = label.str();
  return figure;
}

void writeOrientationScoreMap(const estimation::OrientationGrid& grid,
                              const estimation::OrientationScores& scores, int marked_orientation,
                              std::string title, const std::string& png_path) {
  figures::writeScoreMap(orientationScoreMap(grid, scores, marked_orientation, std::move(title)),
                         png_path);
}

}  // namespace tactex::cli
