<?xml version="1.0"?>
<!-- Raises a made-up fit probability with each exploration step until it passes 0.9. -->
<root BTCPP_format="4">
  <BehaviorTree ID="ExploreUntilConfident">
    <Sequence>
      <Script code="confidence := 0.3"/>
      <Repeat num_cycles="-1" _while="confidence &lt; 0.9 &amp;&amp; steps &lt; max_steps">
        <Script code="steps += 1; confidence := confidence + (1.0 - confidence) * 0.45"/>
      </Repeat>
    </Sequence>
  </BehaviorTree>

  <TreeNodesModel>
    <SubTree ID="ExploreUntilConfident">
      <input_port name="max_steps" default="10">exploration budget</input_port>
      <inout_port name="steps">steps taken so far</inout_port>
      <output_port name="confidence">fit probability reached</output_port>
    </SubTree>
  </TreeNodesModel>
</root>
