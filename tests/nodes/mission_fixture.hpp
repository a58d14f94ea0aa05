// A mission context over the kinematic world with the tactile sensing: what a node test
// needs. The context gets the grasper and the sensing only; the world's oracle stays here.
#pragma once

#include <memory>

#include "tactex/estimation/reconstruction/tactile_object_sensing.hpp"
#include "tactex/evaluation/paper_mode_mission.hpp"
#include "tactex/evaluation/simulated_mission.hpp"
#include "tactex/nodes/mission_context.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::test {

struct KinematicMission {
  explicit KinematicMission(int object = 0, int grasp = 0)
      : task(sim::canonicalTask(object)),
        world(config(task), options(), task.mesh, evaluation::initialGraspInHand(grasp)),
        sensing(world.grasper().model()),
        grasper(world.grasper(), sensing) {
    context.grasper = &grasper;
    context.sensing = &sensing;
    context.cell = config(task).cell;
    context.scorer = evaluation::paperModeScorerModel(task);
    context.requireComplete();
  }

  static sim::WorldConfig config(const sim::InsertionTask& task) {
    sim::WorldConfig config;
    config.cell.plate->hole = task.hole;
    return config;
  }
  static sim::KinematicOptions options() {
    sim::KinematicOptions options;
    options.hang_below_axes = 0.010;
    return options;
  }

  sim::InsertionTask task;
  sim::KinematicWorld world;
  estimation::TactileObjectSensing sensing;
  robot::ObservedGrasper grasper;
  nodes::MissionContext context;
};

}  // namespace tactex::test
