<?xml version="1.0" encoding="UTF-8"?>
<!-- Baseline: the same mission, exploring the section of the most uncertain orientation.
     Grasp, then up to {budget} exploration steps; after each, insert when the best
     orientation fits with probability 0.8 or more, else let the acquisition policy choose the
     next section. Out of budget, insert in the best orientation found. -->
<root BTCPP_format="4" main_tree_to_execute="InsertUnknownObject">
  <include path="../subtrees/reorient_to_target.xml"/>
  <include path="../subtrees/exploration_step.xml"/>
  <include path="../subtrees/insert_best_orientation.xml"/>

  <BehaviorTree ID="InsertUnknownObject">
    <Sequence>
      <Script code="budget := 10; has_section := false"/>
      <Grasp reason="{reason}"/>
      <Fallback>
        <RetryUntilSuccessful num_attempts="{budget}">
          <Sequence>
            <SubTree ID="ExplorationStep" _autoremap="true"/>
            <Fallback>
              <Sequence>
                <FitLikely fit_probability="{best_fit_probability}" threshold="0.8"/>
                <SubTree ID="InsertBestOrientation" _autoremap="true"/>
              </Sequence>
              <ForceFailure>
                <Sequence>
                  <SelectSection scores="{scores}" target="{section}" policy="explore" lambda="1"
                                 reason="{reason}"/>
                  <Script code="has_section := true"/>
                </Sequence>
              </ForceFailure>
            </Fallback>
          </Sequence>
        </RetryUntilSuccessful>
        <SubTree ID="InsertBestOrientation" _autoremap="true"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
