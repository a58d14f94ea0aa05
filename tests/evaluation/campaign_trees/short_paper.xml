<?xml version="1.0" encoding="UTF-8"?>
<!-- Test policy (paper protocol): short_ucb.xml stopping on the truth (TrulyFits) instead of
     the belief: a budget of 2 and no insertion. -->
<root BTCPP_format="4" main_tree_to_execute="ShortExploration">
  <include path="../../../trees/subtrees/reorient_to_target.xml"/>
  <include path="../../../trees/subtrees/exploration_step.xml"/>

  <BehaviorTree ID="ShortExploration">
    <Sequence>
      <Script code="budget := 2; has_section := false"/>
      <Grasp reason="{reason}"/>
      <RetryUntilSuccessful num_attempts="{budget}">
        <Sequence>
          <SubTree ID="ExplorationStep" _autoremap="true"/>
          <Fallback>
            <TrulyFits scores="{scores}"/>
            <ForceFailure>
              <Sequence>
                <SelectSection scores="{scores}" target="{section}" policy="ucb" lambda="1"
                               reason="{reason}"/>
                <Script code="has_section := true"/>
              </Sequence>
            </ForceFailure>
          </Fallback>
        </Sequence>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
</root>
