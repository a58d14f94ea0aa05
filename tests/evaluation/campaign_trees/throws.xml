<?xml version="1.0" encoding="UTF-8"?>
<!-- Test policy: explores once, then asks for one sample per scoring pass, which
     ScoreOrientations refuses by throwing when it ticks: a mission that ends in an exception. -->
<root BTCPP_format="4" main_tree_to_execute="Throws">
  <BehaviorTree ID="Throws">
    <Sequence>
      <Grasp reason="{reason}"/>
      <ExploreSection points="{points}" reason="{reason}"/>
      <UpdateBelief points="{points}" previous="{belief}" belief="{belief}" reason="{reason}"/>
      <ScoreOrientations belief="{belief}" samples="1" scores="{scores}" reason="{reason}"/>
    </Sequence>
  </BehaviorTree>
</root>
