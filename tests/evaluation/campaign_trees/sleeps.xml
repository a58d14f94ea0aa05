<?xml version="1.0" encoding="UTF-8"?>
<!-- Test policy: grasps, then waits 20 s: a mission that runs into the campaign's timeout. -->
<root BTCPP_format="4" main_tree_to_execute="Sleeps">
  <BehaviorTree ID="Sleeps">
    <Sequence>
      <Grasp reason="{reason}"/>
      <Sleep msec="20000"/>
    </Sequence>
  </BehaviorTree>
</root>
