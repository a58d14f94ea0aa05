#include "belief_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "node_support.hpp"
#include "tactex/estimation/scoring/acquisition_settings.hpp"
#include "tactex/nodes/mission_values.hpp"

namespace tactex::nodes {
namespace {

// At most `count` of the columns, drawn without replacement: the belief's cost grows with the
// cube of its points, and a dense tactile cloud repeats itself.
Eigen::Matrix3Xd subsample(const Eigen::Matrix3Xd& points, int count, std::mt19937_64& rng) {
  if (points.cols() <= count) return points;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(points.cols()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(static_cast<std::size_t>(count));
  std::sort(order.begin(), order.end());
  Eigen::Matrix3Xd kept(3, count);
  for (int i = 0; i < count; ++i)
    kept.col(i) = points.col(order[static_cast<std::size_t>(i)]);
  return kept;
}

}  // namespace

UpdateBelief::UpdateBelief(const std::string& name, bt::NodeConfig config, MissionContext& context)
    : bt::ActionNode(name, std::move(config)), context_(context) {
  detail::checkLiteralParameters(*this, estimation::ShapeBeliefOptions::parameters());
}

bt::PortList UpdateBelief::providedPorts() {
  bt::PortList ports{
      bt::Required(bt::InputPort<PointsHandle>("points", "surface points, object frame")),
      bt::InputPort<BeliefHandle>("previous", "the belief to warm-start the fit from"),
      bt::InputPort<int>("max_points", "600",
                         "points the belief keeps at most (a random subset beyond), >= 16"),
      bt::OutputPort<BeliefHandle>("belief", "the fitted shape belief"), detail::reasonPort()};
  detail::addParameterPorts(ports, estimation::ShapeBeliefOptions::parameters());
  return ports;
}

bt::NodeStatus UpdateBelief::tick() {
  const auto points = requireInput<PointsHandle>("points");
  const int max_points = requireInput<int>("max_points");
  if (max_points < 16) {
    throw bt::NodeExecutionError("node " + describe() + ": port 'max_points' = " +
                                 std::to_string(max_points) + ", expected >= 16");
  }
  if (!points || points->cols() < 8) {
    return detail::failNode(*this, context_,
                            "too few points for a belief: " +
                                std::to_string(points ? points->cols() : 0) + " (need 8)");
  }
  auto options = detail::optionsFromPorts(*this, estimation::ShapeBeliefOptions::parameters());
  options.centre = context_.sensing->knownCentre();
  auto belief = std::make_shared<estimation::ShapeBelief>(options);
  if (auto previous = getInput<BeliefHandle>("previous"); previous && *previous) {
    *belief = **previous;  // warm start from the last fit's hyperparameters and centre
  }
  belief->fit(subsample(*points, max_points, context_.rng), context_.rng);
  context_.log.beliefUpdated(context_.log.step(), *belief);
  const estimation::GpHyperparameters& hyper = belief->hyperparameters();
  std::ostringstream text;
  text << belief->pointCount() << " points, length scale " << hyper.length_scale << ", signal sd "
       << std::sqrt(hyper.signal_variance) * 1e3 << " mm, noise sd "
       << std::sqrt(hyper.noise_variance) * 1e3 << " mm";
  detail::noteNode(*this, context_, text.str());
  setOutput("belief", BeliefHandle(std::move(belief)));
  return bt::NodeStatus::kSuccess;
}

ScoreOrientations::ScoreOrientations(const std::string& name, bt::NodeConfig config,
                                     MissionContext& context)
    : bt::ActionNode(name, std::move(config)), context_(context) {}

bt::PortList ScoreOrientations::providedPorts() {
  return {bt::Required(bt::InputPort<BeliefHandle>("belief", "the shape belief to sample")),
          bt::InputPort<int>("samples", "64", "joint surface samples per scoring pass, >= 2"),
          bt::OutputPort<ScoresHandle>("scores", "the belief, its samples and every score"),
          bt::OutputPort<TargetHandle>("best", "the orientation most likely to fit"),
          bt::OutputPort<double>("best_fit_probability", "its fit probability, in [0, 1]"),
          detail::reasonPort()};
}

bt::NodeStatus ScoreOrientations::tick() {
  const auto belief = requireInput<BeliefHandle>("belief");
  const int samples = requireInput<int>("samples");
  if (samples < 2) {
    throw bt::NodeExecutionError(
        "node " + describe() + ": port 'samples' = " + std::to_string(samples) + ", expected >= 2");
  }
  if (!belief || belief->empty()) return detail::failNode(*this, context_, "no belief to score");
  if (!scorer_) scorer_ = std::make_unique<estimation::FitScorer>(context_.scorer);
  auto scored = std::make_shared<ScoredBelief>();
  scored->belief = belief;
  scored->samples = belief->sample(context_.scorer->sharedGrid(), samples, context_.rng);
  scored->samples.holdRadiiAtLeast();
  scorer_->scoreOrientations(scored->samples, scored->scores);
  scored->best = estimation::bestOrientation(scored->scores);
  const int step = context_.log.step();
  context_.log.scored(step, scored->scores, scored->best);

  auto best = std::make_shared<OrientationTarget>();
  best->purpose = OrientationTarget::Purpose::kInsert;
  best->orientation_index = scored->best;
  best->orientation = context_.scorer->orientations().quaternion(scored->best);
  best->fit_probability = scored->scores.fit_probability[scored->best];
  std::ostringstream text;
  text << "best orientation " << scored->best << " of " << scored->scores.size()
       << ": fit probability " << best->fit_probability << ", mean score "
       << scored->scores.mean[scored->best] * 1e3 << " mm";
  detail::noteNode(*this, context_, text.str());
  detail::setOutputIfConnected(*this, "best_fit_probability", bt::Value(best->fit_probability));
  detail::setOutputIfConnected(*this, "best", bt::toValue(TargetHandle(std::move(best))));
  setOutput("scores", ScoresHandle(std::move(scored)));
  return bt::NodeStatus::kSuccess;
}

SelectSection::SelectSection(const std::string& name, bt::NodeConfig config,
                             MissionContext& context)
    : bt::ActionNode(name, std::move(config)), context_(context) {
  detail::checkLiteralParameters(*this, estimation::AcquisitionSettings::parameters());
}

bt::PortList SelectSection::providedPorts() {
  bt::PortList ports{
      bt::Required(bt::InputPort<ScoresHandle>("scores", "the scores to choose from")),
      bt::OutputPort<TargetHandle>("target", "the orientation whose section to explore next"),
      detail::reasonPort()};
  detail::addParameterPorts(ports, estimation::AcquisitionSettings::parameters());
  return ports;
}

bt::NodeStatus SelectSection::tick() {
  const auto scored = requireInput<ScoresHandle>("scores");
  if (!scored) return detail::failNode(*this, context_, "no scores to choose from");
  const auto settings =
      detail::optionsFromPorts(*this, estimation::AcquisitionSettings::parameters());
  const estimation::SectionChoice choice = estimation::acquire(
      *context_.scorer, scored->scores, scored->samples, settings, context_.rng);
  context_.log.selected(context_.log.step(), choice);
  auto target = std::make_shared<OrientationTarget>();
  target->purpose = OrientationTarget::Purpose::kExplore;
  target->orientation = choice.orientation;
  target->orientation_index = choice.orientation_index;
  target->fit_probability = choice.orientation_fit_probability;
  std::ostringstream text;
  text << choice.policy << " chose orientation " << choice.orientation_index << " (fit probability "
       << choice.orientation_fit_probability << "), section " << choice.section_index;
  detail::noteNode(*this, context_, text.str());
  setOutput("target", TargetHandle(std::move(target)));
  return bt::NodeStatus::kSuccess;
}

FitLikely::FitLikely(const std::string& name, bt::NodeConfig config, MissionContext& context)
    : bt::ConditionNode(name, std::move(config)), context_(context) {}

bt::PortList FitLikely::providedPorts() {
  return {bt::Required(bt::InputPort<double>("fit_probability", "the best orientation's")),
          bt::InputPort<double>("threshold", "0.8", "least fit probability to insert, in [0, 1]")};
}

bt::NodeStatus FitLikely::tick() {
  const double probability = requireInput<double>("fit_probability");
  const double threshold = requireInput<double>("threshold");
  if (!(threshold >= 0.0 && threshold <= 1.0)) {
    throw bt::NodeExecutionError("node " + describe() + ": port 'threshold' = " +
                                 robot::formatParameterValue(threshold) + ", expected in [0, 1]");
  }
  const bool likely = probability >= threshold;
  context_.log.note(name(), "fit probability " + robot::formatParameterValue(probability) +
                                (likely ? " >= " : " < ") + robot::formatParameterValue(threshold));
  return likely ? bt::NodeStatus::kSuccess : bt::NodeStatus::kFailure;
}

}  // namespace tactex::nodes
