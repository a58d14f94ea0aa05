<?xml version="1.0"?>
<!-- Uses CloseGripper from the example plugin:
     tactex exec examples/trees/plugin_grip.xml --plugin build/lib/libtactex_example_gripper_plugin.so -->
<root BTCPP_format="4">
  <BehaviorTree ID="Grip">
    <CloseGripper target_width="0.03" width="{width}"/>
  </BehaviorTree>
</root>
