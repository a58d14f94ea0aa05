// What the insertion nodes share: the robot they drive and what the robot is given. A
// MissionContext holds only the robot boundary (a grasper, its object sensing), the work cell
// with the hole, and the scoring model built from that hole; it has no way to reach a
// simulator's ground truth. Every value that flows between nodes goes through ports.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"
#include "tactex/estimation/scoring/acquisition.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/estimation/scoring/fit_scorer_model.hpp"
#include "tactex/robot/object_sensing.hpp"
#include "tactex/robot/observed_grasper.hpp"
#include "tactex/robot/work_cell.hpp"

namespace tactex::nodes {

// What happened in the mission, as it happens: the run command's progress display and its
// recorder listen to these. Every method has an empty default.
class MissionListener {
 public:
  virtual ~MissionListener() = default;
  // A node says what it did or why it failed (one line with the numbers).
  virtual void note(const std::string& /*node*/, const std::string& /*text*/) {}
  virtual void failed(const std::string& /*node*/, const std::string& /*reason*/) {}
  // One exploration step finished sensing its section.
  virtual void explored(int /*step*/, const robot::SensedSection& /*section*/) {}
  // The belief was refitted on `points` points.
  virtual void beliefUpdated(int /*step*/, const estimation::ShapeBelief& /*belief*/) {}
  // Every orientation was scored; `best` is the index of the most likely fit.
  virtual void scored(int /*step*/, const estimation::OrientationScores& /*scores*/, int /*best*/) {
  }
  // The acquisition chose the next section.
  virtual void selected(int /*step*/, const estimation::SectionChoice& /*choice*/) {}
};

// Fans every event out to the listeners added to it.
class MissionLog final : public MissionListener {
 public:
  void add(std::shared_ptr<MissionListener> listener);
  void note(const std::string& node, const std::string& text) override;
  void failed(const std::string& node, const std::string& reason) override;
  void explored(int step, const robot::SensedSection& section) override;
  void beliefUpdated(int step, const estimation::ShapeBelief& belief) override;
  void scored(int step, const estimation::OrientationScores& scores, int best) override;
  void selected(int step, const estimation::SectionChoice& choice) override;

  // Exploration steps so far (ExploreSection counts them).
  [[nodiscard]] int step() const { return step_; }
  void beginStep() { ++step_; }

 private:
  std::vector<std::shared_ptr<MissionListener>> listeners_;
  int step_ = 0;
};

struct MissionContext {
  // The grasper every motion drives; wraps the robot's grasper so that `sensing` sees every
  // frame. Both must outlive the trees built with this context.
  robot::ObservedGrasper* grasper = nullptr;
  robot::ObjectSensing* sensing = nullptr;
  robot::WorkCell cell;  // must hold the support surface and the hole plate
  // Scores orientations against cell.plate->hole; shared, immutable.
  std::shared_ptr<const estimation::FitScorerModel> scorer;
  MissionLog log;
  std::mt19937_64 rng{1};        // every random draw of every node
  double control_period = 0.01;  // s per grasper step

  // Throws std::invalid_argument naming what is missing (grasper, sensing, support surface,
  // plate, scorer) or a scorer built for another hole than the plate's.
  void requireComplete() const;
};

}  // namespace tactex::nodes
