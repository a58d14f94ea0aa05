<?xml version="1.0" encoding="UTF-8"?>
<!-- EVALUATION, the paper's protocol: the random baseline of trees/baselines/random.xml, stopping
     where the paper counted exploration steps, at the first step whose best orientation
     truly fits (TrulyFits: the simulator's true insertion error below
     robot::kInsertionTolerance, 2 mm, the margin the holes are unique by), then inserting
     in it; out of budget it inserts in the best orientation found. TrulyFits is registered
     only by `tactex campaign --protocol paper`: these trees do not load anywhere else. -->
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
                <TrulyFits scores="{scores}"/>
                <SubTree ID="InsertBestOrientation" _autoremap="true"/>
              </Sequence>
              <ForceFailure>
                <Sequence>
                  <SelectSection scores="{scores}" target="{section}" policy="random" lambda="1"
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
