// Heat maps of a per-orientation quantity over the tilt of the insertion axis: for each tilt
// direction (polar angle from the object's +z axis, azimuth about it) one value, typically the
// best over the rotations about the insertion axis. Panels one above the other, each with its own
// colour bar; one tilt can be marked (the best orientation).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tactex/figures/figure_size.hpp"

namespace tactex::figures {

struct TiltMapPanel {
  std::string title;       // over the panel, e.g. "best mean score over axial rotation"
  std::string quantity;    // colour-bar label with the unit, e.g. "mean score (mm)"
  Eigen::VectorXd values;  // one per tilt, in the unit the label names
};

struct ScoreMapFigure {
  std::string title;
  Eigen::VectorXd tilt_polar_deg;    // per tilt, in [0, 180]
  Eigen::VectorXd tilt_azimuth_deg;  // per tilt, any finite angle (drawn modulo 360)
  std::vector<TiltMapPanel> panels;  // at least one
  int marked_tilt = -1;              // index of the tilt to mark in every panel; -1: none
  std::string marked_label;          // legend text of the mark, e.g. "best: axial 35°"
};

// Writes `figure` as a PNG of `size`. Each map cell shows the value of the nearest tilt
// direction on the sphere, so any tilt set (latitude rings, a Fibonacci lattice) fills the
// map. Throws std::invalid_argument naming the field when a panel has no tilts or a count
// differs from the tilt count, an angle or value is not finite, the polar angle lies outside
// [0, 180], the mark is out of range, or the size or path is unusable (figure_size.hpp).
void writeScoreMap(const ScoreMapFigure& figure, const std::string& png_path,
                   const FigureSize& size = {1000, 1000});

}  // namespace tactex::figures
