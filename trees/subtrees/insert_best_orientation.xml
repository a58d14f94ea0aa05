<?xml version="1.0" encoding="UTF-8"?>
<!-- Insert in the belief's best orientation: with the object still in hand, check that the
     predicted object passes the hole, turn it to that orientation, plan the approach around
     the work cell, and go in. The clearance check refuses only what the belief is sure of:
     its surface two posterior standard deviations inside the mean must still jam. Judged on the
     mean shape, 13 of its 43 refusals over 15 objects x 8 grasps were orientations that fit:
     their unexplored parts were merely guessed too wide. -->
<root BTCPP_format="4">
  <BehaviorTree ID="InsertBestOrientation">
    <Sequence>
      <GraspHeld reason="{reason}"/>
      <CheckClearance belief="{belief}" target="{best}" std_multiple="-2" max_interference="0.003"
                      reason="{reason}"/>
      <SubTree ID="ReorientToTarget" target="{best}" reason="{reason}"/>
      <PlanApproach belief="{belief}" target="{best}" approach="{approach}" reason="{reason}"/>
      <Insert approach="{approach}" reason="{reason}"/>
    </Sequence>
  </BehaviorTree>
</root>
