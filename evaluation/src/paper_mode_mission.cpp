// EVALUATION code: reads ground truth (see the header).
#include "tactex/evaluation/paper_mode_mission.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "tactex/estimation/belief/shape_belief.hpp"
#include "tactex/sim/ideal_object_sensing.hpp"
#include "tactex/sim/insertion_error.hpp"
#include "tactex/sim/oracle.hpp"

namespace tactex::evaluation {
namespace {

// Paper mode senses the object in its own frame: the mesh is all the oracle needs to give.
class ObjectFrameOracle final : public sim::Oracle {
 public:
  explicit ObjectFrameOracle(const geometry::TriangleMesh& mesh) : mesh_(mesh) {}
  [[nodiscard]] const geometry::TriangleMesh& objectMesh() const override { return mesh_; }
  [[nodiscard]] Eigen::Isometry3d objectPose() const override {
    return Eigen::Isometry3d::Identity();
  }
  [[nodiscard]] Eigen::Isometry3d objectInHand() const override {
    return Eigen::Isometry3d::Identity();
  }

 private:
  const geometry::TriangleMesh& mesh_;
};

void requireUsable(const PaperModeSettings& settings) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("PaperModeTask::run: " + what);
  };
  if (settings.budget < 1) fail("budget " + std::to_string(settings.budget) + ", expected >= 1");
  if (settings.points_per_section < 8) {
    fail("points_per_section " + std::to_string(settings.points_per_section) + ", expected >= 8");
  }
  if (settings.samples < 2) {
    fail("samples " + std::to_string(settings.samples) + ", expected >= 2");
  }
  if (!(settings.band_half_width > 0.0) || !std::isfinite(settings.band_half_width)) {
    fail("band_half_width " + std::to_string(settings.band_half_width) +
         " m, expected finite and > 0");
  }
  if (!(settings.success_error > 0.0) || !std::isfinite(settings.success_error)) {
    fail("success_error " + std::to_string(settings.success_error) + " m, expected finite and > 0");
  }
  try {
    settings.acquisition.validate();
  } catch (const robot::InvalidParameter& refusal) {
    throw robot::InvalidParameter(std::string("PaperModeTask::run: ") + refusal.what());
  }
}

// The section the rollers explore while turning the object about world z at `section`, in
// the object frame (the plane's normal and its offset along it); `centre` is the belief's
// centre (the object frame's origin before any belief). What it senses there is the ideal
// mode's band (sim::idealSectionPoints).
std::pair<Eigen::Vector3d, double> planeOf(const ExploredSection& section,
                                           const Eigen::Vector3d& centre) {
  const Eigen::Vector3d normal = section.orientation.conjugate() * Eigen::Vector3d::UnitZ();
  return {normal, normal.dot(centre) + section.height};
}

// The robot puts the belief's centre on the hole axis, so the truth is judged for the mesh
// seen from that centre.
geometry::TriangleMesh meshAbout(const geometry::TriangleMesh& mesh,
                                 const Eigen::Vector3d& centre) {
  geometry::TriangleMesh shifted = mesh;
  shifted.vertices.colwise() -= centre;
  return shifted;
}

}  // namespace

struct PaperModeTask::Impl {
  Impl(sim::InsertionTask insertion_task, std::shared_ptr<const estimation::FitScorerModel> model)
      : task(std::move(insertion_task)),
        oracle(task.mesh),
        scorer(requireModelOf(task, std::move(model))) {}

  static std::unique_ptr<Impl> withOwnModel(sim::InsertionTask task,
                                            estimation::OrientationGrid orientations) {
    auto model = paperModeScorerModel(task, std::move(orientations));
    return std::make_unique<Impl>(std::move(task), std::move(model));
  }

  static std::shared_ptr<const estimation::FitScorerModel> requireModelOf(
      const sim::InsertionTask& task, std::shared_ptr<const estimation::FitScorerModel> model) {
    if (!model) throw std::invalid_argument("PaperModeTask: no scoring model");
    const Eigen::VectorXd hole = task.hole.resampleUniform(model->options().theta_bins);
    if (hole != model->holeRadii()) {
      throw std::invalid_argument(
          "PaperModeTask: the scoring model was built against another hole than the task's");
    }
    return model;
  }

  static void update(estimation::ShapeBelief& belief, const Eigen::Matrix3Xd& points,
                     const PaperModeSettings& settings, std::mt19937_64& rng) {
    if (belief.empty()) {
      belief.fit(points, rng);
      return;
    }
    (void)belief.addPoints(points);
    if (belief.pointCount() <= settings.full_refit_max_points) belief.refitHyperparameters(rng);
  }

  sim::InsertionTask task;
  ObjectFrameOracle oracle;
  estimation::FitScorer scorer;
  estimation::OrientationScores scores;
};

PaperModeTask::PaperModeTask(sim::InsertionTask task, estimation::OrientationGrid orientations)
    : impl_(Impl::withOwnModel(std::move(task), std::move(orientations))) {}
PaperModeTask::PaperModeTask(sim::InsertionTask task,
                             std::shared_ptr<const estimation::FitScorerModel> model)
    : impl_(std::make_unique<Impl>(std::move(task), std::move(model))) {}
PaperModeTask::~PaperModeTask() = default;
PaperModeTask::PaperModeTask(PaperModeTask&&) noexcept = default;
PaperModeTask& PaperModeTask::operator=(PaperModeTask&&) noexcept = default;

const sim::InsertionTask& PaperModeTask::task() const {
  return impl_->task;
}
const estimation::FitScorer& PaperModeTask::scorer() const {
  return impl_->scorer;
}
const std::shared_ptr<const estimation::FitScorerModel>& PaperModeTask::model() const {
  return impl_->scorer.sharedModel();
}

PaperModeResult PaperModeTask::run(const ExploredSection& first, const PaperModeSettings& settings,
                                   std::mt19937_64& rng) {
  requireUsable(settings);
  sim::IdealSensingOptions sensing;
  sensing.points_per_section = settings.points_per_section;
  sensing.half_width = settings.band_half_width;
  sensing.touchable_only = settings.touchable_only;
  estimation::ShapeBeliefOptions belief_options = settings.belief;
  belief_options.centre.reset();
  if (settings.known_object_centre) belief_options.centre = Eigen::Vector3d::Zero();
  estimation::ShapeBelief belief(belief_options);
  std::unique_ptr<sim::InsertionErrorEvaluator> truth;
  PaperModeResult result;
  ExploredSection section = first;
  for (int step = 1; step <= settings.budget; ++step) {
    PaperModeStep record;
    record.explored = section;
    const Eigen::Vector3d centre = belief.empty() ? Eigen::Vector3d::Zero() : belief.centre();
    const auto [normal, offset] = planeOf(section, centre);
    const Eigen::Matrix3Xd sensed =
        sim::idealSectionPoints(impl_->oracle, normal, offset, sensing, rng);
    // A section chosen beyond the true object's ends senses nothing; the step still counts.
    if (sensed.cols() > 0) impl_->update(belief, sensed, settings, rng);
    if (belief.empty()) {
      throw std::invalid_argument("PaperModeTask::run: the first section (height " +
                                  std::to_string(section.height) + " m) misses the object");
    }
    if (!truth) {
      truth = std::make_unique<sim::InsertionErrorEvaluator>(
          meshAbout(impl_->task.mesh, belief.centre()), impl_->task.hole);
    }
    record.points = belief.pointCount();

    estimation::SurfaceSamples samples =
        belief.sample(impl_->scorer.model().sharedGrid(), settings.samples, rng);
    samples.holdRadiiAtLeast();
    impl_->scorer.scoreOrientations(samples, impl_->scores);
    record.best_orientation = estimation::bestOrientation(impl_->scores);
    record.best_fit_probability = impl_->scores.fit_probability[record.best_orientation];
    record.best_true_error =
        truth->insertionError(impl_->scorer.orientations().rotation(record.best_orientation));
    result.steps = step;
    if (record.best_true_error < settings.success_error) {
      result.success = true;
      result.history.push_back(record);
      break;
    }
    if (step < settings.budget) {
      record.next =
          estimation::acquire(impl_->scorer, impl_->scores, samples, settings.acquisition, rng);
      section.orientation = record.next.orientation;
      section.height = record.next.section_height;
    }
    result.history.push_back(record);
  }
  return result;
}

std::shared_ptr<const estimation::FitScorerModel> paperModeScorerModel(
    const sim::InsertionTask& task, estimation::OrientationGrid orientations) {
  return std::make_shared<const estimation::FitScorerModel>(
      task.hole,
      std::make_shared<const estimation::DirectionGrid>(estimation::DirectionGrid::latLong(64, 32)),
      std::move(orientations));
}

double bestCandidateError(const sim::InsertionTask& task,
                          const estimation::OrientationGrid& candidates) {
  sim::InsertionErrorEvaluator truth(task.mesh, task.hole);
  double best = std::numeric_limits<double>::infinity();
  for (int o = 0; o < candidates.size() && best > 0.0; ++o) {
    best = std::min(best, truth.insertionError(candidates.rotation(o)));
  }
  return best;
}

std::vector<ExploredSection> initialGrasps() {
  std::vector<ExploredSection> grasps;
  for (const estimation::InitialSection& initial : estimation::initialSections()) {
    grasps.push_back({initial.orientation, initial.section_height});
  }
  return grasps;
}

}  // namespace tactex::evaluation
