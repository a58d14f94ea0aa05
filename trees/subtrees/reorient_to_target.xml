<?xml version="1.0" encoding="UTF-8"?>
<!-- Turn the object in hand to {target}: plan with Ipopt, then follow the plan, pressing the
     object on the support surface wherever the plan changes the roller pitch. -->
<root BTCPP_format="4">
  <BehaviorTree ID="ReorientToTarget">
    <Sequence>
      <PlanReorientation target="{target}" plan="{plan}" reason="{reason}"/>
      <ReorientWithSurfacePress plan="{plan}" reason="{reason}"/>
    </Sequence>
  </BehaviorTree>
</root>
