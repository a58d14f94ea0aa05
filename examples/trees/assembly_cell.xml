<?xml version="1.0" encoding="UTF-8"?>
<!-- The assembly cell's tree, run once per part by examples/assembly_cell.cpp. It reuses the
     shipped subtrees (one exploration step, insertion in the best orientation) with the cell's
     own policy: explore until the belief gives the best orientation a fit probability of
     {threshold}, then insert once; a part that never gets there within {budget} steps, or
     whose insertion fails, goes to the reject bin instead of being retried, so a jam never
     blocks the line. Whatever happens, ReportPart (the cell's own node) records the part. -->
<root BTCPP_format="4" main_tree_to_execute="AssemblePart">
  <include path="../../trees/subtrees/reorient_to_target.xml"/>
  <include path="../../trees/subtrees/exploration_step.xml"/>
  <include path="../../trees/subtrees/insert_best_orientation.xml"/>

  <BehaviorTree ID="AssemblePart">
    <Sequence>
      <Script code="budget := 10; threshold := 0.8; steps := 0; has_section := false;
                    exploration_failed := false; inserted := false; reason := '';
                    best_fit_probability := 0.0"/>
      <ForceSuccess>
        <Sequence>
          <Grasp reason="{reason}"/>
          <!-- One attempt per exploration step; the loop ends when the belief is confident, or
               when a step fails (the else branch), keeping that step's reason. -->
          <RetryUntilSuccessful num_attempts="{budget}"
              _onFailure="reason = 'rejected: no orientation reached the fit threshold within the budget'">
            <Sequence>
              <Script code="steps += 1"/>
              <IfThenElse>
                <SubTree ID="ExplorationStep" _autoremap="true"/>
                <Fallback>
                  <FitLikely fit_probability="{best_fit_probability}" threshold="{threshold}"/>
                  <ForceFailure>
                    <Sequence>
                      <SelectSection scores="{scores}" target="{section}" policy="ucb" lambda="1"
                                     reason="{reason}"/>
                      <Script code="has_section = true"/>
                    </Sequence>
                  </ForceFailure>
                </Fallback>
                <Script code="exploration_failed = true"/>
              </IfThenElse>
            </Sequence>
          </RetryUntilSuccessful>
          <ScriptCondition code="!exploration_failed"/>
          <SubTree ID="InsertBestOrientation" _autoremap="true"/>
          <Script code="inserted = true"/>
        </Sequence>
      </ForceSuccess>
      <ReportPart part="{part}" inserted="{inserted}" steps="{steps}"
                  fit_probability="{best_fit_probability}" reason="{reason}"/>
    </Sequence>
  </BehaviorTree>
</root>
