// EVALUATION code: how well a fitted shape belief knows the outline the scorer cuts sections
// from. The scorer reads the belief as a radius per direction from its centre, and the exact
// field it should reproduce is the outline: the outermost crossing of the true surface along
// each ray (defined for any object, star-shaped about the centre or not). This fits the belief
// to true surface points, then compares its posterior with that field over a dense, nearly
// equal-area set of directions:
//
//   calibration  share of true outline radii inside mean +- 2 sd of the latent radius (the
//                noise-free surface, what the scorer samples); the share with the fitted
//                observation noise added to the variance is reported beside it
//   error        median and 90th percentile of |mean - true| over the directions
//
// It reads the true mesh, so only evaluation code and tests use it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tactex/estimation/belief/shape_belief.hpp"
#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::evaluation {

// `count` unit directions on a Fibonacci spiral: every direction stands for about the same
// solid angle, so shares over them are shares of the sphere. Throws std::invalid_argument for
// count < 1.
[[nodiscard]] Eigen::Matrix3Xd sphereDirections(int count);

// The distance from `centre` along each direction (unit columns) to the last crossing of the
// mesh's surface: the outline radius. NaN where the ray meets no face (a centre outside the
// solid can see past it).
[[nodiscard]] Eigen::VectorXd outermostCrossings(const geometry::TriangleMesh& mesh,
                                                 const Eigen::Vector3d& centre,
                                                 const Eigen::Matrix3Xd& directions);

// Where the fitted points come from.
enum class CalibrationPoints {
  kSurface,  // uniform by area over the whole true surface (what the paper's GP was fed)
  kOutline,  // the same, keeping only points that are the outermost crossing of their own ray
};

[[nodiscard]] const char* toString(CalibrationPoints points);
// "surface" or "outline"; throws std::invalid_argument naming the text otherwise.
[[nodiscard]] CalibrationPoints parseCalibrationPoints(const std::string& text);

// `count` points uniform by area over the mesh's surface; with kOutline, points hidden behind
// another crossing of their ray from `centre` are redrawn until `count` remain. Throws
// std::invalid_argument for count < 1 or a mesh without area.
[[nodiscard]] Eigen::Matrix3Xd trueSurfacePoints(const geometry::TriangleMesh& mesh,
                                                 const Eigen::Vector3d& centre,
                                                 CalibrationPoints which, int count,
                                                 std::mt19937_64& rng);

struct BeliefCalibration {
  int directions = 0;           // directions compared (those whose ray meets the surface)
  int missed = 0;               // directions whose ray meets nothing, left out
  double coverage = 0.0;        // share of true radii within mean +- 2 latent sd
  double coverage_noisy = 0.0;  // the same with the fitted noise variance added
  double median_error = 0.0;    // m, |mean - true|
  double p90_error = 0.0;       // m
  double max_error = 0.0;       // m
  double p90_overshoot = 0.0;   // m, 90th percentile of max(mean - true, 0)
  double median_sd = 0.0;       // m, latent posterior sd
  double p90_sd = 0.0;          // m
  // Share of directions where the belief is confident (2 sd below 1 mm, the hole's clearance)
  // and wrong (the truth outside its band): what no exploration policy can find.
  double confidently_wrong = 0.0;
};

// Compares the belief along `directions` with the true outline radii `truth` (NaN: left out),
// both measured from the belief's centre. Throws std::invalid_argument for sizes that differ or
// a truth without any finite radius.
[[nodiscard]] BeliefCalibration compareWithOutline(const estimation::ShapeBelief& belief,
                                                   const Eigen::Matrix3Xd& directions,
                                                   const Eigen::VectorXd& truth);

struct BeliefCalibrationSettings {
  std::vector<std::uint64_t> seeds;  // generated tasks (sim::generateTask)
  std::vector<int> point_counts{150, 600, 1500};
  CalibrationPoints points = CalibrationPoints::kSurface;
  int directions = 10000;
  std::uint64_t seed = 1;  // the points and the fit's restarts derive from it per task and count
  estimation::ShapeBeliefOptions belief;  // its centre is set to the object frame's origin
  // Also score every candidate orientation against the task's hole with this many joint
  // samples and judge the best one by the truth: the belief's ceiling, what a mission fed
  // these points could insert at best (0: not scored).
  int score_samples = 0;
};

struct BeliefCalibrationRow {
  std::uint64_t task_seed = 0;
  int points = 0;
  BeliefCalibration calibration;
  estimation::GpHyperparameters hyperparameters;
  double fit_seconds = 0.0;
  // With score_samples: the true insertion error of the belief's best orientation (m) and the
  // fit probability the belief gives it; NaN otherwise.
  double best_true_error = std::numeric_limits<double>::quiet_NaN();
  double best_fit_probability = std::numeric_limits<double>::quiet_NaN();
  std::string error;  // non-empty when the fit threw; the numbers are then unset
};

// One row per task and point count, in that order; `progress` (if set) is called after each.
// The belief is centred on the object frame's origin (the volume centroid), as the ideal mode's
// sensing knows it.
[[nodiscard]] std::vector<BeliefCalibrationRow> evaluateBeliefCalibration(
    const BeliefCalibrationSettings& settings,
    const std::function<void(const BeliefCalibrationRow&)>& progress = {});

}  // namespace tactex::evaluation
