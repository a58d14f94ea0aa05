#include "tactex/nodes/mission_context.hpp"

#include <cmath>
#include <stdexcept>

namespace tactex::nodes {

void MissionLog::add(std::shared_ptr<MissionListener> listener) {
  if (listener) listeners_.push_back(std::move(listener));
}

void MissionLog::note(const std::string& node, const std::string& text) {
  for (const auto& listener : listeners_)
    listener->note(node, text);
}

void MissionLog::failed(const std::string& node, const std::string& reason) {
  for (const auto& listener : listeners_)
    listener->failed(node, reason);
}

void MissionLog::explored(int step, const robot::SensedSection& section) {
  for (const auto& listener : listeners_)
    listener->explored(step, section);
}

void MissionLog::beliefUpdated(int step, const estimation::ShapeBelief& belief) {
  for (const auto& listener : listeners_)
    listener->beliefUpdated(step, belief);
}

void MissionLog::scored(int step, const estimation::OrientationScores& scores, int best) {
  for (const auto& listener : listeners_)
    listener->scored(step, scores, best);
}

void MissionLog::selected(int step, const estimation::SectionChoice& choice) {
  for (const auto& listener : listeners_)
    listener->selected(step, choice);
}

void MissionContext::requireComplete() const {
  if (grasper == nullptr) throw std::invalid_argument("MissionContext: no grasper");
  if (sensing == nullptr) throw std::invalid_argument("MissionContext: no object sensing");
  (void)cell.requireSupport("the insertion mission (surface presses)");
  const robot::HolePlate& plate = cell.requirePlate("the insertion mission");
  if (!scorer) throw std::invalid_argument("MissionContext: no scorer model");
  // The scorer must score against the plate's hole: compare its radii with the hole's.
  const Eigen::VectorXd& radii = scorer->holeRadii();
  const int bins = static_cast<int>(radii.size());
  for (int k = 0; k < bins; ++k) {
    const double theta = 2.0 * M_PI * k / bins;
    if (std::abs(radii[k] - plate.hole.radiusAt(theta)) > 1e-4) {
      throw std::invalid_argument(
          "MissionContext: the scorer was built for another hole than the plate's (radius at " +
          std::to_string(theta) + " rad differs by " +
          std::to_string(std::abs(radii[k] - plate.hole.radiusAt(theta))) + " m)");
    }
  }
  if (!(control_period > 0.0)) {
    throw std::invalid_argument("MissionContext: control period must be > 0");
  }
}

}  // namespace tactex::nodes
