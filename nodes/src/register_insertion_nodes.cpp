#include "tactex/nodes/register_insertion_nodes.hpp"

#include "belief_nodes.hpp"
#include "grasp_nodes.hpp"
#include "insertion_nodes.hpp"
#include "node_support.hpp"
#include "reorientation_nodes.hpp"

namespace tactex::nodes {

void registerInsertionNodes(bt::Factory& factory, MissionContext& context) {
  using detail::registerMissionNode;
  registerMissionNode<Grasp>(factory, "Grasp", context,
                             "close the fingers on the object until both hold it");
  registerMissionNode<ExploreSection>(
      factory, "ExploreSection", context,
      "roll the object one full turn about the roller axis, sensing that section");
  registerMissionNode<GraspHeld>(factory, "GraspHeld", context,
                                 "the object is still between the rollers");
  registerMissionNode<UpdateBelief>(factory, "UpdateBelief", context,
                                    "fit the Gaussian-process shape belief to the points");
  registerMissionNode<ScoreOrientations>(
      factory, "ScoreOrientations", context,
      "Monte-Carlo fit scores of every candidate orientation against the hole");
  registerMissionNode<SelectSection>(factory, "SelectSection", context,
                                     "choose the next section to explore (policy by name)");
  registerMissionNode<FitLikely>(factory, "FitLikely", context,
                                 "the best orientation's fit probability reaches the threshold");
  registerMissionNode<PlanReorientation>(factory, "PlanReorientation", context,
                                         "an in-hand reorientation plan to the target (Ipopt)");
  registerMissionNode<ReorientWithSurfacePress>(
      factory, "ReorientWithSurfacePress", context,
      "follow the plan, pressing the object on the surface to change the roller pitch");
  registerMissionNode<PlanApproach>(factory, "PlanApproach", context,
                                    "a collision-free path to above the hole (OMPL, FCL)");
  registerMissionNode<CheckClearance>(factory, "CheckClearance", context,
                                      "the predicted object passes the hole (FCL)");
  registerMissionNode<Insert>(factory, "Insert", context,
                              "follow the approach path and descend into the hole");
}

const std::vector<std::string>& insertionNodeIds() {
  static const std::vector<std::string> ids{
      "Grasp",        "ExploreSection",    "GraspHeld",
      "UpdateBelief", "ScoreOrientations", "SelectSection",
      "FitLikely",    "PlanReorientation", "ReorientWithSurfacePress",
      "PlanApproach", "CheckClearance",    "Insert",
  };
  return ids;
}

}  // namespace tactex::nodes
