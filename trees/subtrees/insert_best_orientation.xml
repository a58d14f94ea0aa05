<?xml version="1.0" encoding="UTF-8"?>
<!-- Insert in the belief's best orientation: with the object still in hand, check that the
     predicted object passes the hole, turn it to that orientation, plan the approach around
     the work cell, and go in. -->
<root BTCPP_format="4">
  <BehaviorTree ID="InsertBestOrientation">
    <Sequence>
      <GraspHeld reason="{reason}"/>
      <CheckClearance belief="{belief}" target="{best}" max_interference="0.003"
                      reason="{reason}"/>
      <SubTree ID="ReorientToTarget" target="{best}" reason="{reason}"/>
      <PlanApproach belief="{belief}" target="{best}" approach="{approach}" reason="{reason}"/>
      <Insert approach="{approach}" reason="{reason}"/>
    </Sequence>
  </BehaviorTree>
</root>
