// The values the insertion nodes pass to each other through ports. Large or structured values
// travel as shared pointers to immutable data, so a blackboard copy is cheap and a node that
// reads one cannot change what another wrote.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "tactex/control/approach_planner.hpp"
#include "tactex/control/reorientation_plan.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"
#include "tactex/estimation/belief/surface_samples.hpp"
#include "tactex/estimation/scoring/acquisition.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/executive/convert.hpp"
#include "tactex/robot/object_sensing.hpp"

namespace tactex::nodes {

// An orientation of the object to reach: world <- object with the hole's insertion axis as
// world z (the scorer's convention), and why it is wanted.
struct OrientationTarget {
  enum class Purpose { kInsert, kExplore };
  Purpose purpose = Purpose::kInsert;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  int orientation_index = -1;    // in the scorer's orientation grid
  double fit_probability = 0.0;  // what the belief said of it when it was chosen
};

// Belief and the scores drawn from it at one step.
struct ScoredBelief {
  std::shared_ptr<const estimation::ShapeBelief> belief;
  estimation::SurfaceSamples samples;
  estimation::OrientationScores scores;
  int best = -1;  // bestOrientation(scores)
};

// A reorientation plan with what it was planned for.
struct PlannedReorientation {
  control::ReorientationPlan plan;
  Eigen::Quaterniond flange_target = Eigen::Quaterniond::Identity();  // flange <- object
  OrientationTarget target;
  double half_separation = 0.0;  // m, the lever the plan assumes
};

// An approach path with the object pose it was planned for.
struct PlannedApproach {
  control::ApproachPath path;
  OrientationTarget target;
  double required_descent = 0.0;  // m the flange goes down from the path's end to insert
};

using PointsHandle = std::shared_ptr<const Eigen::Matrix3Xd>;
using BeliefHandle = std::shared_ptr<const estimation::ShapeBelief>;
using ScoresHandle = std::shared_ptr<const ScoredBelief>;
using PlanHandle = std::shared_ptr<const PlannedReorientation>;
using ApproachHandle = std::shared_ptr<const PlannedApproach>;
using TargetHandle = std::shared_ptr<const OrientationTarget>;

}  // namespace tactex::nodes

// Port type names for messages and the Groot2 model; these values are made by nodes only, so
// none has a literal form in the XML.
namespace tactex::bt {
#define TACTEX_NODES_PORT_TYPE(Type, Name)     \
  template <>                                  \
  struct TypeTraits<Type> {                    \
    static constexpr bool kHasParser = false;  \
    static std::string name() { return Name; } \
  }
TACTEX_NODES_PORT_TYPE(tactex::nodes::PointsHandle, "Points");
TACTEX_NODES_PORT_TYPE(tactex::nodes::BeliefHandle, "ShapeBelief");
TACTEX_NODES_PORT_TYPE(tactex::nodes::ScoresHandle, "ScoredBelief");
TACTEX_NODES_PORT_TYPE(tactex::nodes::PlanHandle, "ReorientationPlan");
TACTEX_NODES_PORT_TYPE(tactex::nodes::ApproachHandle, "ApproachPath");
TACTEX_NODES_PORT_TYPE(tactex::nodes::TargetHandle, "OrientationTarget");
#undef TACTEX_NODES_PORT_TYPE
}  // namespace tactex::bt
