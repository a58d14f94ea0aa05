// EVALUATION code: this library reads the simulator's ground truth (the true mesh, the true
// insertion error). Nothing on the robot side (estimation, control, nodes) may include it.
//
// The paper's own evaluation loop ("paper mode", DESIGN.md "Stopping"): the GP is fed the true
// surface points of each explored section (the ideal mode's band, sim::idealSectionPoints) and
// a mission counts the exploration steps until the true insertion error of the belief's best
// orientation is below the success threshold. Each step: sense the section -> update the
// belief -> draw joint samples -> score every orientation -> check the truth of the best one
// -> acquire the next section.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <random>
#include <vector>

#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"
#include "tactex/estimation/scoring/acquisition.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/robot/insertion_tolerance.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/ideal_object_sensing.hpp"

namespace tactex::evaluation {

struct PaperModeSettings {
  estimation::AcquisitionSettings acquisition;
  int budget = 10;               // exploration steps at most (the first grasp is step 1)
  int points_per_section = 150;  // true surface points fed to the belief per explored section
  // The band a step senses about the section's plane, and whether only what a roller touches
  // there (sim::IdealSensingOptions, whose defaults these are).
  double band_half_width = sim::IdealSensingOptions{}.half_width;  // m
  bool touchable_only = sim::IdealSensingOptions{}.touchable_only;
  int samples = 64;                                   // joint surface samples per scoring pass
  double success_error = robot::kInsertionTolerance;  // m; true error that counts as inserted
  // Hyperparameters are refitted on all points after each step while the belief holds at most
  // this many points; past it, new points extend the factor with the mean and scale
  // re-profiled (ShapeBelief::addPoints), which is what keeps long missions affordable.
  int full_refit_max_points = 600;
  // true: the belief's radii are measured from the object frame's origin (its volume
  // centroid), as in the paper, whose GP lived in the object frame. false: from the centroid
  // of the first section's points, as a robot without that knowledge must; the hole then
  // receives the object off its axis by the estimate's error, which the 1 mm clearance rarely
  // absorbs (README "Tuning and comparing exploration policies" for what that costs).
  bool known_object_centre = true;
  // The shape belief's model and fit (its centre is set by known_object_centre).
  estimation::ShapeBeliefOptions belief;
};

// Where a step explores: an orientation (world <- object, insertion axis world z) and the
// height of the section's centre above the belief's centre (m). The rollers then turn the
// object about world z and sense the ideal mode's band about that height.
struct ExploredSection {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  double height = 0.0;
};

struct PaperModeStep {
  ExploredSection explored;
  int points = 0;                     // belief points after this step
  int best_orientation = -1;          // the belief's best orientation after this step
  double best_fit_probability = 0.0;  // what the belief says of it
  double best_true_error = 0.0;       // what the truth says of it (m)
  estimation::SectionChoice next;     // the acquisition's choice (unset on the last step)
};

struct PaperModeResult {
  bool success = false;
  int steps = 0;  // steps used: the step that succeeded, or the budget
  std::vector<PaperModeStep> history;
};

// One insertion task with everything that does not change between its missions: the true
// mesh, the scoring model against its hole and the sample grid. The model may be shared by
// tasks on several threads (paperModeScorerModel builds one); a task itself holds the buffers
// of its scorer, so each thread runs missions through its own PaperModeTask.
class PaperModeTask {
 public:
  // Builds its own model over `orientations`. Throws std::invalid_argument when the task's
  // mesh is not a closed manifold.
  explicit PaperModeTask(sim::InsertionTask task, estimation::OrientationGrid orientations =
                                                      estimation::OrientationGrid::tiltGrid());
  // Scores against `model`, which must have been built against this task's hole (checked on
  // the resampled hole radii): throws std::invalid_argument otherwise, for a null model, or
  // for a mesh that is not a closed manifold.
  PaperModeTask(sim::InsertionTask task, std::shared_ptr<const estimation::FitScorerModel> model);
  ~PaperModeTask();
  PaperModeTask(PaperModeTask&&) noexcept;
  PaperModeTask& operator=(PaperModeTask&&) noexcept;

  // One mission from `first` with `settings`; every random draw (sensing, GP restarts,
  // samples, the random policy) comes from `rng`. Throws std::invalid_argument for a budget
  // below 1, fewer than 8 points per section, fewer than 2 samples, a bad band half-width or
  // success error, and robot::InvalidParameter for acquisition settings that do not validate
  // (an unregistered policy, a lambda that is not finite and >= 0), before anything runs; and
  // std::invalid_argument when `first` misses the object. A later section that misses it
  // (chosen beyond the true object's ends) senses nothing and still counts as a step.
  [[nodiscard]] PaperModeResult run(const ExploredSection& first, const PaperModeSettings& settings,
                                    std::mt19937_64& rng);

  [[nodiscard]] const sim::InsertionTask& task() const;
  [[nodiscard]] const estimation::FitScorer& scorer() const;
  [[nodiscard]] const std::shared_ptr<const estimation::FitScorerModel>& model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The scoring model paper mode uses for `task`: its hole, the 64 x 32 latitude-longitude
// direction grid, `orientations` and the default scoring options.
[[nodiscard]] std::shared_ptr<const estimation::FitScorerModel> paperModeScorerModel(
    const sim::InsertionTask& task,
    estimation::OrientationGrid orientations = estimation::OrientationGrid::tiltGrid());

// The smallest true insertion error of `task` over the candidate orientations, the object's
// true centroid on the hole axis: what a mission can reach at best, since it inserts in a
// candidate orientation (m).
[[nodiscard]] double bestCandidateError(
    const sim::InsertionTask& task,
    const estimation::OrientationGrid& candidates = estimation::OrientationGrid::tiltGrid());

// The paper's 72 initial grasps (12 azimuths x 6 polar angles), each through the centre.
[[nodiscard]] std::vector<ExploredSection> initialGrasps();

}  // namespace tactex::evaluation
